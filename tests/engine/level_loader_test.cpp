// The level loader: every level in levels/ loads, and every bad level in
// tests/data/bad_levels/ fails with its expected JSON Pointer and message.
#include "edi/engine/errors.hpp"
#include "edi/engine/level_loader.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace edi;
using namespace edi::engine;

namespace {

struct BadCase {
  std::string file, where, fragment;
};

std::vector<BadCase> bad_cases() {
  std::ifstream in(test::source_path("tests/data/bad_levels/cases.tsv"));
  std::vector<BadCase> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    BadCase c;
    std::getline(ss, c.file, '\t');
    std::getline(ss, c.where, '\t');
    std::getline(ss, c.fragment, '\t');
    out.push_back(c);
  }
  return out;
}

// The InputError the loader throws for `text`, or fails the test.
InputError load_error(const std::string& text) {
  try {
    (void)load_level_text(text, "x.json");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("the level loaded, but an error was expected");
  throw;
}

}  // namespace

TEST_CASE("loader: every level in levels/ loads", "[loader]") {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::source_path("levels"))) {
    if (entry.path().extension() != ".json" || is_json_schema_file(entry.path().string())) continue;
    INFO(entry.path());
    CHECK_NOTHROW(load_level(entry.path().string()));
    ++n;
  }
  CHECK(n >= 3);
}

TEST_CASE("loader: each bad level gives its pointer and message", "[loader][bad_levels]") {
  const auto cases = bad_cases();
  REQUIRE(cases.size() >= 50);  // issue 8's corpus: at least fifty
  // Every file of the corpus has its case: none is left untested.
  for (const auto& entry : std::filesystem::directory_iterator(test::source_path("tests/data/bad_levels"))) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path().filename());
    CHECK(std::any_of(cases.begin(), cases.end(), [&](const BadCase& c) { return c.file == entry.path().filename().string(); }));
  }
  for (const auto& c : cases) {
    const std::string path = test::source_path("tests/data/bad_levels/" + c.file);
    INFO(c.file);
    try {
      (void)load_level(path);
      FAIL_CHECK("loaded without error");
    } catch (const InputError& e) {
      CHECK(e.file() == path);
      CHECK(e.where() == c.where);
      CHECK_THAT(e.message(), Catch::Contains(c.fragment));
      CHECK(std::string(e.what()).find('\n') == std::string::npos);
    }
  }
}

TEST_CASE("loader: 100,000 nested arrays are refused without recursion", "[loader]") {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const InputError e = load_error(deep);
  CHECK(e.where() == "line 1, column 65");
  CHECK_THAT(e.message(), Catch::Contains("nested deeper than 64"));
}

TEST_CASE("loader: binary junk is a JSON error, never a crash", "[loader]") {
  std::mt19937 gen(12345);
  for (int trial = 0; trial < 50; ++trial) {
    std::string junk(200 + trial * 10, '\0');
    for (auto& ch : junk) ch = static_cast<char>(gen() & 0xff);
    const InputError e = load_error(junk);
    CHECK_THAT(e.where(), Catch::StartsWith("line "));
  }
}

TEST_CASE("loader: a file that is not there is one clear error", "[loader]") {
  try {
    (void)load_level("/nonexistent/level.json");
    FAIL("loaded");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("/nonexistent/level.json: cannot open file"));
  }
}

TEST_CASE("loader: defaults follow the level format", "[loader]") {
  const Level L = test::level_from_json(test::room_json(8, 6, 2, 3, 30));
  CHECK(L.seed == 1);
  CHECK(L.robot.radius_m == 0.25);
  CHECK(L.robot.max_speed_mps == 0.6);
  CHECK(L.robot.max_turn_rps == Approx(deg_to_rad(100)));
  CHECK(L.robot.heading_rad == Approx(deg_to_rad(30)));
  CHECK(L.robot.sonar.transducers.size() == 16);
  CHECK(L.robot.sonar.range_m == 5.0);
  CHECK(L.robot.sonar.specular_rad == Approx(deg_to_rad(60)));
  CHECK(L.robot.belief.kind == behaviors::Belief::Kind::exact);
  CHECK(L.pass.time_limit_s == 900);
  CHECK(L.pass.max_collisions == 0);
  CHECK(L.pass.min_clearance_people_m == 0.1);
  CHECK(L.walls.at(0).thickness_m == 0.15);
}

TEST_CASE("loader: ring16 is the Pioneer layout, front and rear", "[loader][sonar]") {
  const auto ring = ring16();
  REQUIRE(ring.size() == 16);
  std::vector<double> beams;
  for (const auto& t : ring) beams.push_back(rad_to_deg(t.beam_rad));
  for (double a : {10.0, 30.0, 50.0, 90.0, -10.0, -30.0, -50.0, -90.0, 170.0, 150.0, 130.0, -170.0, -150.0, -130.0})
    CHECK(std::count_if(beams.begin(), beams.end(), [a](double b) { return std::abs(b - a) < 1e-9; }) >= 1);
  // The two side beams of each array are mounted apart, not on one spot.
  CHECK(std::count_if(beams.begin(), beams.end(), [](double b) { return std::abs(b - 90.0) < 1e-9; }) == 2);
  CHECK(ring[0].mount_rad != ring[15].mount_rad);
}

TEST_CASE("loader: an unreachable target opened later by a door event is a warning", "[loader]") {
  std::string j = test::room_json(10, 6, 2, 3, 0, "",
                                  R"("places": [{"id": "West", "kind": "room", "rect": [0, 0, 5, 6]},
                                                {"id": "East", "kind": "room", "rect": [5, 0, 10, 6]}],
                                     "doors": [{"id": "D", "at": [5, 3], "state": "closed", "events": [{"at_s": 30, "state": "open"}]}])");
  j.insert(j.find("\"closed\": true}") + 15, R"(, {"points": [[5, 0], [5, 6]]})");
  const auto t = j.find(R"("task")");
  j.replace(t, j.find('}', t) + 1 - t, R"("task": {"kind": "goto", "place": "East"})");
  const auto loaded = load_level_text(j, "w.json");
  REQUIRE(loaded.warnings.size() == 1);
  CHECK_THAT(loaded.warnings[0], Catch::StartsWith("w.json: /task/place: warning:"));
}
