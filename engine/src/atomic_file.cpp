#include "edi/engine/atomic_file.hpp"

#include "edi/engine/errors.hpp"

#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace edi::engine {

namespace {

[[noreturn]] void fail(const std::string& path, int err) {
  throw InputError(path, "", std::string("cannot write: ") + std::strerror(err));
}

// A temporary name beside the target, then a rename over it.
void replace_regular(const std::string& shown, const std::string& path, std::string_view data) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) fail(shown, errno);
  const bool ok = std::fwrite(data.data(), 1, data.size(), f) == data.size();
  const int write_err = errno;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = !ok ? write_err : errno;
    std::remove(tmp.c_str());
    fail(shown, err ? err : EIO);
  }
}

// Straight into what is already there and is not a regular file: it is opened, written and
// closed, never replaced.
void write_through(const std::string& shown, std::FILE* f, std::string_view data, bool close) {
  const bool ok = std::fwrite(data.data(), 1, data.size(), f) == data.size() && std::fflush(f) == 0;
  const int err = errno;
  const bool closed = !close || std::fclose(f) == 0;
  if (!ok || !closed) fail(shown, err ? err : EIO);
}

// Where a chain of symlinks ends (the last link's target, which may not exist yet).
std::string link_target(const std::string& path) {
  std::filesystem::path p = path;
  std::error_code ec;
  for (int hops = 0; hops < 40 && std::filesystem::is_symlink(p, ec); ++hops) {
    const std::filesystem::path t = std::filesystem::read_symlink(p, ec);
    if (ec) break;
    p = t.is_absolute() ? t : p.parent_path() / t;
  }
  return p.string();
}

}  // namespace

void write_file_atomic(const std::string& path, std::string_view data) {
  if (path == "-") return write_through("standard output", stdout, data, false);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw InputError(path, "", "cannot write: is a directory; expected a file");
    if (!S_ISREG(st.st_mode)) {  // a device, a FIFO, a socket: through the path as it is
      std::FILE* f = std::fopen(path.c_str(), "wb");
      if (!f) fail(path, errno);
      return write_through(path, f, data, true);
    }
  }
  // A regular file, or none yet: replaced whole, where the links (if any) lead.
  replace_regular(path, link_target(path), data);
}

void ensure_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(dir, "",
                     "cannot create output directory: " + (ec ? ec.message() : std::string("not a directory")));
  const std::string probe = (std::filesystem::path(dir) / ".edi-write-test").string();
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) throw InputError(dir, "", std::string("output directory is not writable: ") + std::strerror(errno));
  std::fclose(f);
  std::remove(probe.c_str());
}

}  // namespace edi::engine
