// Generated office floors (edi generate).
#include "edi/engine/generator.hpp"

#include "edi/engine/level_loader.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>

using namespace edi;
using namespace edi::engine;

TEST_CASE("generate: 2,000 seeds, every level valid, the same seed the same file", "[generate]") {
  std::map<std::string, int> tasks, shapes;
  std::set<std::string> sizes;
  int closed = 0, misplaced = 0, unknown_furniture = 0, known_furniture = 0, misplaced_furniture = 0, walkers = 0,
      carts = 0, wet = 0, branch_doors = 0;
  int crossers = 0, by_doors = 0;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    INFO("seed " << seed);
    const auto doc = generate_level(seed, GenerateKind::any);
    const std::string text = doc.dump();
    const LoadedLevel loaded = load_level_text(text, doc["name"].get<std::string>() + ".json");  // throws if not valid
    if (seed % 100 == 0) CHECK(generate_level(seed, GenerateKind::any).dump() == text);          // bit for bit
    const Level& L = loaded.level;
    ++tasks[doc["task"]["kind"].get<std::string>()];
    const std::string title = doc["title"];
    for (const char* s : {"straight", " L ", " T ", "crossing"})
      if (title.find(s) != std::string::npos) ++shapes[s];
    sizes.insert(std::to_string(static_cast<int>(L.size.x())) + "x" + std::to_string(static_cast<int>(L.size.y())));
    for (const auto& d : L.doors) {
      if (d.state == DoorState::closed) ++closed;
      if (d.map.offset.norm() > 0) ++misplaced;
    }
    for (const auto& f : L.furniture) {
      (f.map.known ? known_furniture : unknown_furniture) += 1;
      misplaced_furniture += f.map.known && f.map.offset.norm() > 0 ? 1 : 0;
    }
    for (const auto& p : L.people) {
      walkers += p.path.empty() ? 0 : 1;
      crossers += p.id == "crosser" ? 1 : 0;
      for (const auto& d : L.doors)
        if (p.path.empty() && (p.at - d.at).norm() < 1.2) ++by_doors;
    }
    carts += static_cast<int>(L.carts.size());
    wet += static_cast<int>(L.zones.size());
    for (const auto& p : L.places)
      if (p.id == "Corr-north" || p.id == "Corr-south") ++branch_doors;
  }
  // Every ingredient the generator promises turns up, in every kind of floor.
  CHECK(tasks["goto"] > 500);
  CHECK(tasks["fetch"] > 400);
  CHECK(tasks["localize"] > 200);
  for (const char* s : {"straight", " L ", " T ", "crossing"}) CHECK(shapes[s] > 200);
  CHECK(sizes.size() > 20);  // floors of many sizes, turned both ways
  CHECK(closed > 100);
  CHECK(misplaced > 1000);
  CHECK(unknown_furniture > 500);
  CHECK(known_furniture > 1000);  // most desks are on the map, some of them out of place
  CHECK(misplaced_furniture > 300);
  CHECK(walkers > 300);
  CHECK(crossers > 200);  // across the corridor, room to room
  CHECK(by_doors > 200);  // standing beside a doorway
  CHECK(carts > 150);
  CHECK(wet > 300);
  CHECK(branch_doors > 1000);
}

TEST_CASE("generate: a kind asked for is the task, and a closed door has another way round", "[generate]") {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    CHECK(generate_level(seed, GenerateKind::go_to)["task"]["kind"] == "goto");
    CHECK(generate_level(seed, GenerateKind::fetch)["task"]["kind"] == "fetch");
    const auto loc = generate_level(seed, GenerateKind::localize);
    CHECK(loc["task"]["kind"] == "localize");
    CHECK(loc["pass"].contains("max_position_error_m"));
  }
  CHECK(generate_kind("goto") == GenerateKind::go_to);
  CHECK_FALSE(generate_kind("wander").has_value());
}

TEST_CASE("generate: the time limit pays for the way round a closed door the map believes open", "[generate]") {
  // A goto's limit is 90 s and 3 s a metre of the way. The way is never shorter than the
  // straight Manhattan distance; and where the target room's door is shut (the map has it
  // open), it goes to that door, back out and round through the room's other door:
  // never shorter than start -> shut door -> other door -> target, less the 0.4 m the
  // robot stops in front of the shut door.
  auto manhattan = [](const nlohmann::ordered_json& a, double bx, double by) {
    return std::abs(a[0].get<double>() - bx) + std::abs(a[1].get<double>() - by);
  };
  int round = 0;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    INFO("seed " << seed);
    const auto doc = generate_level(seed, GenerateKind::go_to);
    const double limit = doc["pass"]["time_limit_s"];
    const auto& start = doc["robot"]["at"];
    nlohmann::ordered_json rect;
    for (const auto& p : doc["places"])
      if (p["id"] == doc["task"]["place"]) rect = p["rect"];
    const double x0 = rect[0], y0 = rect[1], x1 = rect[2], y1 = rect[3];
    const double tx = (x0 + x1) / 2, ty = (y0 + y1) / 2;
    CHECK(limit >= 90 + 3 * manhattan(start, tx, ty) - 1);  // (positions and limit rounded)
    const nlohmann::ordered_json* shut = nullptr;
    const nlohmann::ordered_json* other = nullptr;
    for (const auto& d : doc["doors"]) {
      const double x = d["at"][0], y = d["at"][1];
      const bool on_x = (std::abs(x - x0) < 0.05 || std::abs(x - x1) < 0.05) && y > y0 && y < y1;
      const bool on_y = (std::abs(y - y0) < 0.05 || std::abs(y - y1) < 0.05) && x > x0 && x < x1;
      if (!on_x && !on_y) continue;
      (d.value("state", "open") == "closed" ? shut : other) = &d;
    }
    if (!shut || !other) continue;
    const auto& s = (*shut)["at"];
    const auto& o = (*other)["at"];
    // From the corridor, with the shut door the nearer way in by 2 m: the map's way is
    // through it.
    bool in_corridor = false;
    for (const auto& p : doc["places"])
      if (p["kind"] == "corridor" && start[0] >= p["rect"][0] && start[0] <= p["rect"][2] && start[1] >= p["rect"][1] &&
          start[1] <= p["rect"][3])
        in_corridor = true;
    if (!in_corridor ||
        manhattan(start, s[0], s[1]) + manhattan(s, tx, ty) > manhattan(start, o[0], o[1]) + manhattan(o, tx, ty) - 2)
      continue;
    ++round;
    const double way = manhattan(start, s[0], s[1]) + manhattan(s, o[0], o[1]) + manhattan(o, tx, ty) - 0.8;
    CHECK(limit >= 90 + 3 * way - 1);
  }
  CHECK(round > 5);  // the case comes up
}
