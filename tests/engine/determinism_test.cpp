// The same level and seed give the same episode, bit for bit.
#include "edi/engine/episode.hpp"
#include "edi/engine/level_loader.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

using namespace edi;
using namespace edi::engine;

namespace {
std::string episode_text(const Level& L, std::uint64_t seed) {
  auto j = to_json(run_episode(L, {seed, {}}));
  j.erase("wall_time_s");
  return j.dump();
}
}  // namespace

TEST_CASE("determinism: the same level and seed give the same episode.json", "[determinism]") {
  const Level L = load_level(test::source_path("levels/coffee_run.json")).level;
  Level shorter = L;
  shorter.pass.time_limit_s = 120;
  const std::string a = episode_text(shorter, 3), b = episode_text(shorter, 3), c = episode_text(shorter, 4);
  CHECK(a == b);
  CHECK(a != c);
}

TEST_CASE("determinism: golden hash of the world after 20 s of empty_room, seed 1", "[determinism][golden]") {
  // If this changes, the physics, the sensors or the mind changed: check that the change
  // was meant, then update the constant.
  const Level L = load_level(test::source_path("levels/empty_room.json")).level;
  World w(L, {1, true});
  for (int i = 0; i < 20 * 60; ++i) w.step();
  char hash[20];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(w.state_hash()));
  CHECK(std::string(hash) == "8781dde6ac5d2c37");
}
