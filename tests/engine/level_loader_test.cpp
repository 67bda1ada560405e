// The level loader: every level in levels/ loads, and every bad level in
// tests/data/bad_levels/ fails with its expected JSON Pointer and message.
#include "edi/engine/level_loader.hpp"
#include "edi/engine/errors.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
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
    CHECK(std::any_of(cases.begin(), cases.end(),
                      [&](const BadCase& c) { return c.file == entry.path().filename().string(); }));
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
  CHECK(L.robot.belief.kind == edi::Belief::Kind::exact);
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

TEST_CASE("level format: the schema's defaults are the values a level without those keys gets", "[level]") {
  // level.hpp's initializers are the format's defaults, and the parser keeps them where a
  // key is absent; the schema's `default` keys must say the same, and every one of them
  // must be in this table (so a default added to either side shows here).
  using nlohmann::json;
  std::ifstream in(test::source_path("levels/level.schema.json"));
  const json schema = json::parse(in);
  std::map<std::string, json> declared;  // "definition/property" ("/property" at the top) -> default
  for (const auto& [k, v] : schema["properties"].items())
    if (v.contains("default")) declared["/" + k] = v["default"];
  for (const auto& [def, body] : schema["definitions"].items())
    if (body.contains("properties"))
      for (const auto& [k, v] : body["properties"].items())
        if (v.contains("default")) declared[def + "/" + k] = v["default"];

  const Level L = test::level_from_json(R"({
    "format": "edi-level/1", "name": "defaults", "size": [10, 6],
    "walls": [{"points": [[0, 0], [10, 0], [10, 6], [0, 6]], "closed": true}, {"points": [[5, 0], [5, 6]]}],
    "places": [{"id": "A", "kind": "room", "rect": [0, 0, 5, 6]}, {"id": "B", "kind": "room", "rect": [5, 0, 10, 6]},
               {"id": "Bar", "kind": "spot", "rect": [7, 2, 8, 3]}, {"id": "Desk", "kind": "spot", "rect": [1, 4, 2, 5]}],
    "doors": [{"id": "D", "at": [5, 3]}],
    "furniture": [{"center": [2, 1.5]}], "carts": [{"center": [8, 5]}], "people": [{"at": [9, 1]}],
    "zones": [{"rect": [1, 1, 2, 2]}],
    "robot": {"at": [1.5, 3]},
    "task": {"kind": "fetch", "pickup": "Bar", "deliver": "Desk"}
  })");
  const auto deg = [](double rad) { return rad_to_deg(rad); };
  const auto pt = [](const Vec2& v) { return json::array({v.x(), v.y()}); };
  const auto& W = L.walls.at(1);
  const auto& D = L.doors.at(0);
  const auto& F = L.furniture.at(0);
  const auto& C = L.carts.at(0);
  const auto& P = L.people.at(0);
  const auto& R = L.robot;
  const std::map<std::string, json> got = {
      {"/title", L.title},
      {"/description", L.description},
      {"/seed", L.seed},
      {"object_map/offset", pt(W.map.offset)},
      {"object_map/rotate_deg", deg(W.map.rotate_rad)},
      {"door_map/known", D.map.known},
      {"door_map/offset", pt(D.map.offset)},
      {"door_map/position", D.map.position_unknown ? "unknown" : "known"},
      {"wall/closed", W.closed},
      {"wall/thickness", W.thickness_m},
      {"door/width", D.width_m},
      {"door/state", D.state == DoorState::open ? "open" : "closed"},
      {"obstacle/shape", F.circle ? "circle" : "box"},
      {"obstacle/size", pt(F.size)},
      {"obstacle/radius", F.radius_m},
      {"obstacle/angle_deg", deg(F.angle_rad)},
      {"cart/size", pt(C.size)},
      {"cart/angle_deg", deg(C.angle_rad)},
      {"cart/mass_kg", C.mass_kg},
      {"person/radius", P.radius_m},
      {"person/speed_mps", P.speed_mps},
      {"person/loop", P.loop},
      {"person/pause_s", P.pause_s},
      {"person/start_s", P.start_s},
      {"person/sway_m", P.sway_m},
      {"zone/kind", L.zones.at(0).kind},
      {"sonar/layout", R.sonar.transducers.size() == ring16().size() ? "ring16" : "custom"},
      {"sonar/range_m", R.sonar.range_m},
      {"sonar/min_range_m", R.sonar.min_range_m},
      {"sonar/cone_deg", deg(R.sonar.cone_rad)},
      {"sonar/noise_m", R.sonar.noise_m},
      {"sonar/noise_rel", R.sonar.noise_rel},
      {"sonar/specular_deg", deg(R.sonar.specular_rad)},
      {"sonar/rate_hz", R.sonar.rate_hz},
      {"odometry/noise_rel", R.odometry.noise_rel},
      {"odometry/heading_noise_deg_per_m", deg(R.odometry.heading_noise_rad_per_m)},
      {"robot/heading_deg", deg(R.heading_rad)},
      {"robot/radius", R.radius_m},
      {"robot/max_speed_mps", R.max_speed_mps},
      {"robot/max_turn_dps", deg(R.max_turn_rps)},
      {"robot/belief", R.belief.kind == edi::Belief::Kind::exact ? "exact" : "other"},
      {"robot/localization", R.localization.kind == edi::LocalizationSpec::Kind::grid ? "grid" : "other"},
      {"disturbances/people_m", L.disturbances.people_m},
      {"disturbances/carts_m", L.disturbances.carts_m},
      {"disturbances/map_m", L.map_noise.max_offset_m},
      {"disturbances/zones_m", L.disturbances.zones_m},
      {"global_map/position_noise_m", L.map_noise.position_noise_m},
      {"global_map/heading_noise_deg", deg(L.map_noise.heading_noise_rad)},
      {"coffee/poured_c", L.task.coffee.poured_c},
      {"coffee/ambient_c", L.task.coffee.ambient_c},
      {"coffee/cooling_tau_s", L.task.coffee.cooling_tau_s},
      {"coffee/cup_radius_m", L.task.coffee.cup_radius_m},
      {"coffee/fill_m", L.task.coffee.fill_m},
      {"coffee/freeboard_m", L.task.coffee.freeboard_m},
      {"task/handoff_s", L.task.spec.handoff_s},
      {"pass/time_limit_s", L.pass.time_limit_s},
      {"pass/max_collisions", L.pass.max_collisions},
      {"pass/min_clearance_people_m", L.pass.min_clearance_people_m},
      {"pass/no_spill", L.pass.no_spill},
      {"pass/min_coffee_c", L.pass.min_coffee_c},
      {"pass/min_distance_m", L.pass.min_distance_m},
  };
  const auto same = [](const json& a, const json& b) {
    if (a.is_number() && b.is_number()) return std::abs(a.get<double>() - b.get<double>()) < 1e-9;
    if (a.is_array() && b.is_array() && a.size() == b.size()) {
      for (std::size_t i = 0; i < a.size(); ++i)
        if (std::abs(a[i].get<double>() - b[i].get<double>()) >= 1e-9) return false;
      return true;
    }
    return a == b;
  };
  for (const auto& [key, value] : declared) {
    INFO(key << ": the schema says " << value.dump());
    REQUIRE(got.count(key) == 1);
    INFO("a level without it gets " << got.at(key).dump());
    CHECK(same(value, got.at(key)));
  }
  for (const auto& [key, value] : got) {
    INFO(key << " is in the table but has no default in the schema");
    CHECK(declared.count(key) == 1);
  }
  // The defaults that hang on another key.
  CHECK(L.task.spec.duration_s == TaskDef::kDuration_s);
  CHECK(L.zones.at(0).friction == ZoneDef::kWetFriction);
  CHECK_FALSE(F.map.known);
}
