// The golden episode table: every shipped level, seeds 1-3, run headless, and each
// episode's state_hash (every body's pose and velocity, hashed at the episode's end) compared with
// tests/data/golden_hashes.tsv. As in Box2D's determinism test, any change of behavior shows here, and a deliberate one
// is recorded by regenerating the table (`make golden`, which sets EDI_GOLDEN_WRITE), so that its diff is seen in
// review.
#include "edi/engine/atomic_file.hpp"
#include "edi/engine/episode.hpp"
#include "edi/engine/level_loader.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace edi;
using namespace edi::engine;

namespace {

constexpr std::uint64_t kSeeds[] = {1, 2, 3};
const char* const kTable = "tests/data/golden_hashes.tsv";

struct Row {
  bool passed = false;
  std::string sim_time_s, state_hash;
  [[nodiscard]] std::string text() const {
    return std::string(passed ? "pass" : "fail") + "\t" + sim_time_s + "\t" + state_hash;
  }
};

std::vector<std::string> shipped_levels() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(test::source_path("levels")))
    if (e.path().extension() == ".json" && e.path().filename() != "level.schema.json")
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

Row run(const std::string& file, std::uint64_t seed) {
  const EpisodeResult r = run_episode(load_level(test::source_path("levels/" + file)).level, {seed, {}});
  char t[32];
  std::snprintf(t, sizeof t, "%.1f", r.sim_time_s);
  return {r.passed, t, r.metrics.at("state_hash").get<std::string>()};
}

// "level.json\tseed" -> the rest of the line.
std::map<std::string, std::string> read_table(const std::string& path) {
  std::map<std::string, std::string> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto a = line.find('\t'), b = line.find('\t', a + 1);
    if (a == std::string::npos || b == std::string::npos) continue;
    rows[line.substr(0, b)] = line.substr(b + 1);
  }
  return rows;
}

}  // namespace

TEST_CASE("golden: every shipped level, seeds 1-3, ends in the state hash of the table", "[golden]") {
  std::ostringstream out;
  out << "# level\tseed\tresult\tsim_time_s\tstate_hash  (make golden rewrites this file)\n";
  const auto table = read_table(test::source_path(kTable));
  const char* write = std::getenv("EDI_GOLDEN_WRITE");
  const auto levels = shipped_levels();
  REQUIRE(levels.size() >= 10);
  for (const auto& file : levels)
    for (const std::uint64_t seed : kSeeds) {
      const std::string key = file + "\t" + std::to_string(seed);
      const std::string got = run(file, seed).text();
      out << key << "\t" << got << "\n";
      if (write) continue;
      INFO(key << ": not as in " << kTable
               << "; if the change of behavior is meant, run `make golden` and commit the table");
      const auto it = table.find(key);
      CHECK((it == table.end() ? std::string("(missing)") : it->second) == got);
    }
  if (write) write_file_atomic(write, out.str());
}
