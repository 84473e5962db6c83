#include "io/output_target.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include <fmt/format.h>

#include "io/output_error.hpp"
#include "io/run_dir.hpp"
#include "io/run_lock.hpp"

namespace sph {

namespace fs = std::filesystem;

namespace {

std::string kind_text(fs::file_type t) {
  switch (t) {
    case fs::file_type::regular: return "a file";
    case fs::file_type::directory: return "a folder";
    case fs::file_type::symlink: return "a symbolic link";
    case fs::file_type::block: return "a block device";
    case fs::file_type::character: return "a character device";
    case fs::file_type::fifo: return "a named pipe";
    case fs::file_type::socket: return "a socket";
    default: return "a special file";
  }
}

std::string head(const fs::path& p, std::size_t n) {
  std::ifstream f(p, std::ios::binary);
  std::string s(n, '\0');
  f.read(s.data(), static_cast<std::streamsize>(n));
  s.resize(static_cast<std::size_t>(f.gcount()));
  return s;
}

// Does the existing, regular file `p` hold what a tool writes as `kind` (or nothing)?
bool is_our_kind(const fs::path& p, OutputKind kind) {
  const std::string h = head(p, 4096);
  if (h.empty()) return true;
  switch (kind) {
    case OutputKind::Hdf5: return h.compare(0, 8, "\x89HDF\r\n\x1a\n") == 0;
    case OutputKind::Csv: return h.find('\0') == std::string::npos;
    case OutputKind::Vtu: return h.find("<VTKFile") != std::string::npos;
  }
  return false;
}

const char* kind_name(OutputKind kind) {
  switch (kind) {
    case OutputKind::Hdf5: return "an HDF5 file";
    case OutputKind::Csv: return "a text (CSV) file";
    case OutputKind::Vtu: return "a VTU file";
  }
  return "?";
}

// `p` is `dir` or lies inside it (both made absolute and normal, links resolved where they exist).
bool inside(const fs::path& p, const fs::path& dir) {
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(fs::absolute(p, ec), ec), b = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  auto ia = a.begin();
  for (auto ib = b.begin(); ib != b.end(); ++ib, ++ia) {
    if (ib->empty() && std::next(ib) == b.end()) break;  // a trailing '/'
    if (ia == a.end() || *ia != *ib) return false;
  }
  return true;
}

}  // namespace

void check_output_file(const std::string& out, OutputKind kind, const std::vector<std::string>& inputs) {
  if (out.empty()) return;
  const fs::path p(out);
  std::error_code ec;
  for (const auto& in : inputs) {
    if (in.empty()) continue;
    const bool folder = fs::is_directory(fs::status(in, ec));
    if (folder ? inside(p, in) : inside(p, in) || (fs::exists(p, ec) && fs::equivalent(p, in, ec)))
      throw OutputError(fmt::format("{}: {} an input of this command ({}); the output may not replace or go into "
                                    "its input: choose another -o", out, folder ? "lies inside" : "is", in));
  }
  const auto st = fs::status(p, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_regular_file(st))
    throw OutputError(fmt::format("{}: exists and is {}, not a file; give the name of {} to write", out,
                                  kind_text(st.type()), kind_name(kind)));
  if (!is_our_kind(p, kind))
    throw OutputError(fmt::format("{}: exists and is not {}; it is not replaced: remove it or choose another -o",
                                  out, kind_name(kind)));
}

void check_output_folder(const std::string& dir, const std::vector<std::string>& inputs) {
  std::error_code ec;
  for (const auto& in : inputs)
    if (!in.empty() && (inside(dir, in) || inside(in, dir)))
      throw OutputError(fmt::format("{}: the output folder would hold or lie inside an input of this command ({}): "
                                    "choose another -o", dir, in));
  const auto st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw OutputError(fmt::format("{}: exists and is {}, not a folder: choose another -o", dir, kind_text(st.type())));
}

void write_text_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0)
    throw OutputError(fmt::format("{}: cannot write: {}", path,
                                  errno == ELOOP ? tmp + " is a symbolic link (remove it)" : std::strerror(errno)));
  std::size_t done = 0;
  int err = 0;
  while (done < text.size() && !err) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) err = w < 0 ? errno : ENOSPC;
    else done += static_cast<std::size_t>(w);
  }
  if (::close(fd) != 0 && !err) err = errno;
  if (!err && ::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (err) {
    ::unlink(tmp.c_str());
    throw OutputError(fmt::format("{}: cannot write: {}", path, std::strerror(err)));
  }
}

std::ofstream open_output_stream(const std::string& path, bool append) {
  // made (or checked) with O_NOFOLLOW first; the stream then opens the file this made
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0)
    throw OutputError(fmt::format("{}: cannot write: {}", path,
                                  errno == ELOOP ? "it is a symbolic link (remove it)" : std::strerror(errno)));
  ::close(fd);
  std::ofstream s(path, append ? std::ios::app : std::ios::trunc);
  if (!s) throw OutputError(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  return s;
}

void prepare_run_dir(const std::string& run_dir) {
  const fs::path dir(run_dir);
  std::error_code ec;
  const auto st = fs::status(dir, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st))
      throw OutputError(fmt::format("{}: exists and is {}, not a folder; sphrun writes a folder of output files: "
                                    "choose another -o", run_dir, kind_text(st.type())));
    // a folder of another kind: not empty, without run.log or sphrun.lock (not even the case
    // file's: a fresh run deletes frames/, monitors/, energy.csv ... there)
    bool empty = true, ours = false;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      empty = false;
      const std::string name = it->path().filename().string();
      ours = ours || name == "run.log" || name == RunLock::file_name();  // every sphrun output has them
    }
    if (!empty && !ours)
      throw OutputError(fmt::format("{}: a folder that holds other files and no sphrun output (no run.log); sphrun "
                                    "would delete and replace its frames/, monitors/, energy.csv ...: give a new or "
                                    "empty folder, or one of an earlier run", run_dir));
  } else {
    fs::create_directories(dir, ec);
    if (ec) throw OutputError(fmt::format("{}: cannot create the output folder: {}", run_dir, ec.message()));
  }
  // output files that are symlinks would take the writes (or the deletions) elsewhere
  std::vector<std::string> mine = run_outputs(run_dir);
  for (const char* f : {"run.log", "perf.csv"}) mine.push_back((dir / f).string());
  for (const auto& m : mine)
    if (fs::is_symlink(fs::symlink_status(m, ec)))
      throw OutputError(fmt::format("{}: is a symbolic link; sphrun does not write or delete through a link in its "
                                    "output folder: remove it", m));
}

}  // namespace sph
