// Robustness: every file of Debian's assimp-testmodels package either loads or is refused with
// sph::InputError; none crashes or hangs. Each file is loaded in a forked child under alarm(),
// so a crash or hang inside assimp shows up as a failure naming the file instead of taking the
// test runner down. load_mesh passes only .stl/.obj/.ply/.off to assimp; all other files are
// refused by extension (cheaply), so the assimp importers exercised are exactly those four.
#include "mesh_import.hpp"
#include "mesh_test_shapes.hpp"
#include "params/input_error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sys/wait.h>
#include <unistd.h>

namespace {

const char* const kRoots[] = {"/usr/share/assimp/models", "/usr/share/assimp-testmodels"};
constexpr int kPerFileSeconds = 10;
constexpr double kTotalSeconds = 50;

enum Outcome { Loaded = 0, Refused = 1, OtherException = 2 };

// Runs load_mesh(file) in a child; returns the child's exit code, or -signal.
int load_in_child(const std::string& file) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::alarm(kPerFileSeconds);
    std::freopen("/dev/null", "w", stderr);  // warnings about dropped triangles
    int code = Loaded;
    try {
      sph::mesh::load_mesh(sph::mesh::test::at(file));
    } catch (const sph::InputError&) {
      code = Refused;
    } catch (...) {
      code = OtherException;
    }
    ::_exit(code);
  }
  if (pid < 0) return -1000;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) return -WTERMSIG(status);
  return WEXITSTATUS(status);
}

}  // namespace

TEST(AssimpTestModels, EveryFileLoadsOrIsRefused) {
  namespace fs = std::filesystem;
  std::string root;
  for (const char* r : kRoots)
    if (fs::is_directory(r)) root = r;
  if (root.empty()) GTEST_SKIP() << "assimp-testmodels is not installed";
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied))
    if (e.is_regular_file()) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());

  const auto start = std::chrono::steady_clock::now();
  int loaded = 0, refused = 0, tried_by_assimp = 0;
  for (const auto& f : files) {
    std::string ext = fs::path(f).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    tried_by_assimp += ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".off";
    const int r = load_in_child(f);
    if (r == Loaded) ++loaded;
    else if (r == Refused) ++refused;
    else if (r == -SIGALRM) ADD_FAILURE() << f << ": hangs (over " << kPerFileSeconds << " s)";
    else if (r < 0) ADD_FAILURE() << f << ": crashes with signal " << -r;
    else ADD_FAILURE() << f << ": throws something other than sph::InputError";
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed > kTotalSeconds) {
      ADD_FAILURE() << "stopped after " << elapsed << " s at " << f;
      break;
    }
  }
  std::printf("assimp-testmodels: %zu files, %d through assimp, %d loaded, %d refused\n",
              files.size(), tried_by_assimp, loaded, refused);
  EXPECT_GT(loaded, 5);
}
