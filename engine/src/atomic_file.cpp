#include "edi/engine/atomic_file.hpp"

#include "edi/engine/errors.hpp"

#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace edi::engine {

void write_file_atomic(const std::string& path, std::string_view data) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw InputError(path, "", std::string("cannot write: ") + std::strerror(errno));
  const bool ok = std::fwrite(data.data(), 1, data.size(), f) == data.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw InputError(path, "", std::string("cannot write: ") + std::strerror(err));
  }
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
