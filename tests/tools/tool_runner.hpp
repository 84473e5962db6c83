#pragma once
// Test helper: run the real executables (build/tools/...) with arguments, in the foreground
// (exit status and captured output) or in the background (a pid to signal and wait for).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace sph::test {

inline const std::string kBin = std::string(SPH_BINARY_DIR) + "/tools/";

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

struct ToolResult {
  int code = -1;  // exit status; 128 + signal when killed by one
  std::string err, out;
};

// Exit status of a waitpid() status word: the code, or 128 + the signal.
inline int exit_code(int st) { return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0); }

// Starts build/tools/TOOL ARGS with stdout and stderr to the given files, one OpenMP thread.
inline pid_t spawn_tool(const std::string& tool, const std::vector<std::string>& args, const std::string& out_file,
                        const std::string& err_file) {
  std::vector<std::string> argv_s{kBin + tool};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_s{"OMP_NUM_THREADS=1"};
  for (char** e = environ; *e; ++e)
    if (std::string(*e).rfind("OMP_NUM_THREADS=", 0) != 0) env_s.emplace_back(*e);
  std::vector<char*> env;
  for (auto& e : env_s) env.push_back(e.data());
  env.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), env.data()) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

// Runs build/tools/TOOL ARGS to the end (at most 120 s); output captured beside `scratch`.
inline ToolResult run_tool(const std::string& tool, const std::vector<std::string>& args,
                           const std::filesystem::path& scratch) {
  const std::string o = (scratch / "tool.stdout").string(), e = (scratch / "tool.stderr").string();
  ToolResult r;
  const pid_t pid = spawn_tool(tool, args, o, e);
  if (pid < 0) return r;
  int st = 0;
  for (int k = 0; k < 12000; ++k) {  // 120 s
    if (waitpid(pid, &st, WNOHANG) == pid) {
      r.code = exit_code(st);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (r.code < 0) {
    kill(pid, SIGKILL);
    waitpid(pid, &st, 0);
    r.code = 124;
  }
  r.out = slurp(o);
  r.err = slurp(e);
  return r;
}

}  // namespace sph::test
