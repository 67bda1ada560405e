// Levels mirrored and turned (edi transform).
#include "edi/engine/level_transform.hpp"

#include "edi/engine/level_loader.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace edi;
using namespace edi::engine;
using Json = nlohmann::ordered_json;

namespace {

const LevelTransform kAll[] = {LevelTransform::mirror_x, LevelTransform::mirror_y, LevelTransform::rotate_90,
                               LevelTransform::rotate_180, LevelTransform::rotate_270};

std::vector<std::string> shipped_levels() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(test::source_path("levels")))
    if (e.path().extension() == ".json" && e.path().filename() != "level.schema.json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

Json read_json(const std::string& path) {
  std::ifstream in(path);
  return Json::parse(in);
}

// The distance from the robot's start to every door and to the middle of every place.
std::vector<double> distances(const Level& L) {
  std::vector<double> d;
  for (const auto& door : L.doors) d.push_back((door.at - L.robot.at).norm());
  for (const auto& p : L.places) d.push_back((p.rect.center() - L.robot.at).norm());
  for (const auto& f : L.furniture) d.push_back((f.center - L.robot.at).norm());
  for (const auto& p : L.people) d.push_back((p.at - L.robot.at).norm());
  return d;
}

}  // namespace

TEST_CASE("transform: every shipped level, mirrored or turned, is valid and the same office", "[transform]") {
  const std::string dir = test::source_path("levels");
  for (const auto& file : shipped_levels()) {
    const Level drawn = load_level(file).level;
    const Json doc = read_json(file);
    for (const auto t : kAll) {
      INFO(file << " " << transform_suffix(t));
      const Json out = transform_level(doc, t, dir, dir);
      const Level turned = load_level_text(out.dump(), dir + "/" + out["name"].get<std::string>() + ".json").level;
      CHECK(turned.name == drawn.name + "_" + transform_suffix(t));
      const bool quarter = t == LevelTransform::rotate_90 || t == LevelTransform::rotate_270;
      CHECK(turned.size.x() == (quarter ? drawn.size.y() : drawn.size.x()));
      // The same office: every door, place, piece of furniture and person as far from the
      // robot as in the drawn one, every place as large.
      const auto a = distances(drawn), b = distances(turned);
      REQUIRE(a.size() == b.size());
      for (std::size_t i = 0; i < a.size(); ++i) CHECK(b[i] == Approx(a[i]).margin(1e-6));
      for (std::size_t i = 0; i < drawn.places.size(); ++i)
        CHECK(turned.places[i].rect.width() * turned.places[i].rect.height() ==
              Approx(drawn.places[i].rect.width() * drawn.places[i].rect.height()));
      // The robot faces the same thing: the first door is at the same bearing, mirrored.
      if (!drawn.doors.empty()) {
        auto bearing = [](const Level& L) {
          const Vec2 v = L.doors[0].at - L.robot.at;
          return std::remainder(std::atan2(v.y(), v.x()) - L.robot.heading_rad, 2 * M_PI);
        };
        const bool mirror = t == LevelTransform::mirror_x || t == LevelTransform::mirror_y;
        CHECK(std::remainder(bearing(turned) - (mirror ? -1 : 1) * bearing(drawn), 2 * M_PI) == Approx(0).margin(1e-6));
      }
    }
  }
}

TEST_CASE("transform: a mirror twice, or four quarter turns, give the level back", "[transform]") {
  const std::string dir = test::source_path("levels");
  for (const auto& file : shipped_levels()) {
    INFO(file);
    Json doc = read_json(file);
    Json twice =
        transform_level(transform_level(doc, LevelTransform::mirror_x, dir, dir), LevelTransform::mirror_x, dir, dir);
    Json four = doc;
    for (int k = 0; k < 4; ++k) four = transform_level(four, LevelTransform::rotate_90, dir, dir);
    const Level a = load_level(file).level;
    for (const Json* j : {&twice, &four}) {
      const Level b = load_level_text(j->dump(), file).level;
      CHECK((b.robot.at - a.robot.at).norm() < 1e-6);
      CHECK(std::abs(std::remainder(b.robot.heading_rad - a.robot.heading_rad, 2 * M_PI)) < 1e-9);
      for (std::size_t i = 0; i < a.doors.size(); ++i) CHECK((b.doors[i].at - a.doors[i].at).norm() < 1e-6);
      for (std::size_t i = 0; i < a.places.size(); ++i)
        CHECK((b.places[i].rect.center() - a.places[i].rect.center()).norm() < 1e-6);
    }
  }
}

TEST_CASE("transform: offsets, map rotations, box sides, belief and a plan file move with the level", "[transform]") {
  const Json doc = Json::parse(R"({"format": "edi-level/1", "name": "t", "size": [10, 4],
    "walls": [{"points": [[0, 0], [10, 0], [10, 4], [0, 4]], "closed": true, "map": {"offset": [0.1, 0.2], "rotate_deg": 3}}],
    "furniture": [{"id": "b", "shape": "box", "center": [2, 1], "size": [1, 0.5], "angle_deg": 10}],
    "robot": {"at": [8, 2], "heading_deg": 30, "belief": {"at": [8, 2], "heading_deg": 30, "uncertainty": [0.5, 0.2, 10]},
              "sonar": {"layout": [{"angle_deg": 20}, {"angle_deg": -90}]}},
    "task": {"kind": "goto", "place": "A", "plan": "p.plan"}})");
  const Json mx = transform_level(doc, LevelTransform::mirror_x, "/a/levels", "/a/out");
  CHECK(mx["walls"][0]["map"]["offset"] == Json::array({-0.1, 0.2}));
  CHECK(mx["walls"][0]["map"]["rotate_deg"] == -3.0);
  CHECK(mx["furniture"][0]["center"] == Json::array({8.0, 1.0}));
  CHECK(mx["furniture"][0]["angle_deg"] == -10.0);
  CHECK(mx["robot"]["heading_deg"] == 150.0);
  CHECK(mx["robot"]["sonar"]["layout"][0]["angle_deg"] == -20.0);
  CHECK(mx["task"]["plan"] == "../levels/p.plan");
  const Json r90 = transform_level(doc, LevelTransform::rotate_90, "/a/levels", "/a/levels");
  CHECK(r90["size"] == Json::array({4, 10}));
  CHECK(r90["robot"]["at"] == Json::array({2.0, 8.0}));  // (H - y, x)
  CHECK(r90["robot"]["heading_deg"] == 120.0);
  CHECK(r90["walls"][0]["map"]["offset"] == Json::array({-0.2, 0.1}));
  CHECK(r90["furniture"][0]["size"] == Json::array({0.5, 1}));  // a quarter turn swaps the box's sides
  CHECK(r90["furniture"][0]["angle_deg"] == 10);
  CHECK(r90["robot"]["belief"]["uncertainty"] == Json::array({0.2, 0.5, 10}));
  CHECK(r90["robot"]["sonar"]["layout"][0]["angle_deg"] == 20);
  CHECK(r90["task"]["plan"] == "p.plan");
}
