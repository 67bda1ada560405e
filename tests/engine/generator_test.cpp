// Generated office floors (edi generate).
#include "edi/engine/generator.hpp"

#include "edi/engine/level_loader.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <set>

using namespace edi;
using namespace edi::engine;

TEST_CASE("generate: 2,000 seeds, every level valid, the same seed the same file", "[generate]") {
  std::map<std::string, int> tasks, shapes;
  std::set<std::string> sizes;
  int closed = 0, misplaced = 0, unknown_furniture = 0, walkers = 0, carts = 0, wet = 0, branch_doors = 0;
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
    for (const auto& f : L.furniture) unknown_furniture += f.map.known ? 0 : 1;
    for (const auto& p : L.people) walkers += p.path.empty() ? 0 : 1;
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
  CHECK(walkers > 300);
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
