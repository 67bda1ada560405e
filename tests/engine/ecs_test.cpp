#include "edi/engine/ecs.hpp"

#include <catch2/catch.hpp>

using namespace edi::engine;

TEST_CASE("ecs: components are found by entity and iterate densely", "[ecs]") {
  EntityRegistry reg;
  Pool<int> pool;
  const Entity a = reg.create(), b = reg.create(), c = reg.create();
  pool.add(a, 10);
  pool.add(c, 30);
  CHECK(pool.has(a));
  CHECK_FALSE(pool.has(b));
  CHECK(pool.get(c) == 30);
  CHECK(pool.find(b) == nullptr);
  CHECK(pool.size() == 2);
  int sum = 0;
  for (int v : pool) sum += v;
  CHECK(sum == 40);
  CHECK(pool.owner(1) == c);
}

TEST_CASE("ecs: a handle with another generation is not the same entity", "[ecs]") {
  Pool<int> pool;
  const Entity e{3, 0};
  pool.add(e, 1);
  CHECK_FALSE(pool.has(Entity{3, 1}));
  CHECK(Entity::unpack(Entity{7, 9}.packed()) == Entity{7, 9});
  CHECK_FALSE(Entity{}.valid());
}
