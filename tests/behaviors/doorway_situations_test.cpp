// Situations at doors that stalled the fuzzy mind on generated floors, each as a small
// level run end to end in the world, as drawn and mirrored and turned (a mind with no
// preferred side passes every variant).
#include "edi/engine/episode.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/level_transform.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

using namespace edi;
using Json = nlohmann::ordered_json;

namespace {

engine::EpisodeResult run(const Json& doc, std::uint64_t seed) {
  engine::EpisodeOptions opt;
  opt.seed = seed;
  return engine::run_episode(engine::load_level_text(doc.dump(), "situation.json").level, opt);
}

std::vector<std::pair<std::string, Json>> variants(const Json& doc) {
  std::vector<std::pair<std::string, Json>> out{{"drawn", doc}};
  for (const auto t : {engine::LevelTransform::mirror_x, engine::LevelTransform::mirror_y,
                       engine::LevelTransform::rotate_90, engine::LevelTransform::rotate_180})
    out.emplace_back(engine::transform_suffix(t), engine::transform_level(doc, t, ".", "."));
  return out;
}

bool noted(const engine::EpisodeResult& r, const std::string& what) {
  return std::any_of(r.events.begin(), r.events.end(),
                     [&](const engine::Event& e) { return e.what.rfind(what, 0) == 0; });
}

}  // namespace

TEST_CASE("mind: stalled facing a jamb, the robot turns on the spot to the free way and goes on", "[mind][situation]") {
  // A corridor C (x 4..6) with a room A off its west wall, through door D at y = 4. The
  // robot stands on the door's line, 0.15 m off its axis, facing into the room toward the
  // jamb's corner; its goal S is up the corridor. FOLLOW turns it toward the corridor's way
  // (north, into the jamb), KEEP-OFF turns it back: without a way out of the stall it stood
  // there until the time ran out, on every seed and heading.
  const int heading = GENERATE(100, 145, 160);
  Json doc = Json::parse(R"({"format": "edi-level/1", "name": "jamb", "size": [10.0, 8.0],
    "walls": [{"points": [[0,0],[10,0],[10,8],[0,8]], "closed": true},
              {"points": [[4,0],[4,8]]}, {"points": [[6,0],[6,8]]},
              {"points": [[0,2],[4,2]]}, {"points": [[0,6],[4,6]]}],
    "places": [{"id": "C", "kind": "corridor", "rect": [4,0,6,8]},
               {"id": "A", "kind": "room", "rect": [0,2,4,6]},
               {"id": "S", "kind": "spot", "rect": [4.6,6.6,5.4,7.4]}],
    "doors": [{"id": "D", "at": [4.0, 4.0], "width": 1.0}],
    "robot": {"at": [4.0, 4.15], "heading_deg": 0},
    "task": {"kind": "goto", "place": "S"}, "pass": {"time_limit_s": 60}})");
  doc["robot"]["heading_deg"] = heading;
  int stalls = 0;
  for (const auto& [name, level] : variants(doc))
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const auto r = run(level, seed);
      INFO(name << " heading " << heading << " seed " << seed);
      CHECK(r.passed);
      stalls += noted(r, "stalled");
    }
  // The way out is the escape, not luck: the stall is seen (it is what the test is about).
  CHECK(stalls > 0);
}

TEST_CASE("mind: a crossing's target is beyond a door the map has a little inside its room", "[mind][situation]") {
  // The map's room R reaches 0.55 m down into the corridor C (its wall drawn off), while
  // the door D between them is on the real wall, y = 2.4. The point that names the area a
  // crossing leads into was taken half a metre inside R's edge: at y = 2.35, on the
  // corridor's side of the door, so CROSS led back out and circled in front of the door
  // until the time ran out.
  const Json doc = Json::parse(R"({"format": "edi-level/1", "name": "inside", "size": [10.0, 7.0],
    "walls": [{"points": [[0,0],[10,0],[10,7],[0,7]], "closed": true}, {"points": [[0,2.4],[10,2.4]]}],
    "places": [{"id": "C", "kind": "corridor", "rect": [0,0,10,2.4]},
               {"id": "R", "kind": "room", "rect": [0,1.85,10,7]},
               {"id": "S", "kind": "spot", "rect": [4.6,5.0,5.4,5.8]}],
    "doors": [{"id": "D", "at": [5.0, 2.4], "width": 1.0}],
    "robot": {"at": [2.0, 1.2], "heading_deg": 0},
    "task": {"kind": "goto", "place": "S"}, "pass": {"time_limit_s": 60}})");
  for (const auto& [name, level] : variants(doc))
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      INFO(name << " seed " << seed);
      CHECK(run(level, seed).passed);
    }
}
