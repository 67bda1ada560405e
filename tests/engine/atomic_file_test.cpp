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
  // A file-size limit of 4 kB stands in for a full disk (as `ulimit -f` does), in a child
  // process so that the limit stays there.
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit small{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &small);
    try {
      write_file_atomic(f.string(), std::string(100000, 'x'));
    } catch (const InputError& e) {
      ::_exit(std::string(e.what()).find("episode.json") != std::string::npos ? 0 : 2);
    }
    ::_exit(1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);  // 1: no error; 2: an error not naming the file
  CHECK(slurp(f) == "the old episode");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);  // no temporary left
  fs::remove_all(dir);
}
