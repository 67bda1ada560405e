// Writing outputs: regular files replaced whole, links followed, devices, FIFOs and
// standard output written straight through and never replaced.
#include "edi/engine/atomic_file.hpp"
#include "edi/engine/errors.hpp"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <catch2/catch.hpp>

#include <unistd.h>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>

using namespace edi::engine;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("edi-output-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs `body` in a child process (so that a limit or a user it takes on stays there) and
// returns the child's exit code: `body`'s return value.
int in_child(const std::function<int()>& body) {
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) ::_exit(body());
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  return WEXITSTATUS(status);
}

// 0 when writing `path` fails with one error naming `name`; 1 when it is written; 2 when the
// error names something else.
int fails_naming(const fs::path& path, const std::string& data, const std::string& name) {
  try {
    write_file_atomic(path.string(), data);
  } catch (const InputError& e) {
    return std::string(e.what()).find(name) != std::string::npos ? 0 : 2;
  }
  return 1;
}

}  // namespace

TEST_CASE("output: a regular file is replaced whole, and no temporary is left beside it", "[output]") {
  const fs::path dir = fresh_dir("regular");
  const fs::path f = dir / "a.csv";
  std::ofstream(f) << "old contents, longer than the new";
  write_file_atomic(f.string(), "new");
  CHECK(slurp(f) == "new");
  write_file_atomic((dir / "b.csv").string(), "fresh");  // a new file
  CHECK(slurp(dir / "b.csv") == "fresh");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 2);
  fs::remove_all(dir);
}

TEST_CASE("output: a symlink is followed, its target written, and the link stays a link", "[output]") {
  const fs::path dir = fresh_dir("link");
  std::ofstream(dir / "real.csv") << "";
  fs::create_symlink("real.csv", dir / "link.csv");
  write_file_atomic((dir / "link.csv").string(), "through the link");
  CHECK(fs::is_symlink(dir / "link.csv"));
  CHECK(slurp(dir / "real.csv") == "through the link");
  // A chain of links, and a link whose target does not exist yet.
  fs::create_symlink("link.csv", dir / "link2.csv");
  write_file_atomic((dir / "link2.csv").string(), "two hops");
  CHECK(fs::is_symlink(dir / "link2.csv"));
  CHECK(slurp(dir / "real.csv") == "two hops");
  fs::create_symlink("later.csv", dir / "dangling.csv");
  write_file_atomic((dir / "dangling.csv").string(), "made");
  CHECK(fs::is_symlink(dir / "dangling.csv"));
  CHECK(slurp(dir / "later.csv") == "made");
  fs::remove_all(dir);
}

TEST_CASE("output: a FIFO with a reader gets the data, streaming, and stays a FIFO", "[output]") {
  const fs::path dir = fresh_dir("fifo");
  const fs::path fifo = dir / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  std::string got;
  std::thread reader([&] { got = slurp(fifo); });
  write_file_atomic(fifo.string(), "down the pipe");
  reader.join();
  CHECK(got == "down the pipe");
  struct stat st {};
  REQUIRE(::lstat(fifo.c_str(), &st) == 0);
  CHECK(S_ISFIFO(st.st_mode));
  fs::remove_all(dir);
}

TEST_CASE("output: /dev/null is written to, not replaced, and a directory is an error naming it", "[output]") {
  write_file_atomic("/dev/null", "into nothing");
  struct stat st {};
  REQUIRE(::lstat("/dev/null", &st) == 0);
  CHECK(S_ISCHR(st.st_mode));
  const fs::path dir = fresh_dir("dir");
  try {
    write_file_atomic(dir.string(), "x");
    FAIL("a directory was written over");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains(dir.string()) && Catch::Contains("is a directory"));
  }
  CHECK(fs::is_directory(dir));
  fs::remove_all(dir);
}

TEST_CASE("output: a full disk is one error, and the file there before is left as it was", "[output]") {
  const fs::path dir = fresh_dir("full");
  const fs::path f = dir / "episode.json";
  std::ofstream(f) << "the old episode";
  // A file-size limit of 4 kB stands in for a full disk (as `ulimit -f` does).
  CHECK(in_child([&] {
          std::signal(SIGXFSZ, SIG_IGN);
          const rlimit small{4096, 4096};
          ::setrlimit(RLIMIT_FSIZE, &small);
          return fails_naming(f, std::string(100000, 'x'), "episode.json");
        }) == 0);
  CHECK(slurp(f) == "the old episode");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);  // no temporary left
  fs::remove_all(dir);
}

TEST_CASE("output: a read-only directory is one error naming the file, for a user who cannot write there", "[output]") {
  const fs::path dir = fresh_dir("readonly");
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
  const fs::path f = dir / "trace.csv";
  // As root every directory is writable: the child gives up root for nobody's (65534), as
  // a user running edi would be (3: it could not).
  CHECK(in_child([&] {
          if (::getuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) return 3;
          return fails_naming(f, "rows", "trace.csv");
        }) == 0);
  CHECK(fs::is_empty(dir));
  fs::permissions(dir, fs::perms::owner_all);
  fs::remove_all(dir);
}
