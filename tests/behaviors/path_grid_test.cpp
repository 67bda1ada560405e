// The prior map's free space: REACH's way round the desk and through doors.
#include "edi/behaviors/path_grid.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/prior_map.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

using namespace edi;
using behaviors::PathGrid;

namespace {
edi::PriorMap coffee_map() {
  return engine::build_prior_map(engine::load_level(test::source_path("levels/coffee_run.json")).level, 1);
}
// How near the way from `from` comes to something, by `distance` from a point of it
// (sampled 40 times a leg).
template <class F>
double nearest_along(const Vec2& from, const std::vector<Vec2>& way, F distance) {
  double near = 1e9;
  Vec2 at = from;
  for (const auto& p : way) {
    for (int s = 0; s <= 40; ++s) near = std::min(near, distance(at + (p - at) * (s / 40.0)));
    at = p;
  }
  return near;
}
// How near it comes to any of `points`.
double nearest_to(const Vec2& from, const std::vector<Vec2>& way, const std::vector<Vec2>& points) {
  return nearest_along(from, way, [&](const Vec2& q) {
    double d = 1e9;
    for (const auto& x : points) d = std::min(d, (q - x).norm());
    return d;
  });
}
const edi::MapObstacle* desk_of(const edi::PriorMap& map) {
  for (const auto& f : map.furniture)
    if (f.id == "desk") return &f;
  return nullptr;
}
double length(const Vec2& from, const std::vector<Vec2>& way) {
  double l = 0;
  Vec2 at = from;
  for (const auto& p : way) {
    l += (p - at).norm();
    at = p;
  }
  return l;
}
}  // namespace

TEST_CASE("path grid: out of the office round the desk and through its door", "[path]") {
  const PathGrid grid(coffee_map(), 0.25);
  const Vec2 start{4.1, 3.95}, beyond{3.0, 7.8};  // below the desk; in the corridor past Door-Office
  const auto way = grid.path(start, beyond);
  REQUIRE(way.size() >= 2);
  CHECK((way.back() - beyond).norm() < 1e-9);
  // Every leg is on free floor, and the way is not much longer than the walk round the
  // desk's west end (1.4 m west, 3.9 m north).
  Vec2 at = start;
  for (const auto& p : way) {
    CHECK(grid.clear(at, p));
    at = p;
  }
  CHECK(length(start, way) < 7.0);
  // It goes round the west end, the open side, and through the doorway's middle.
  bool west = false;
  at = start;
  for (const auto& p : way) {
    for (int s = 0; s <= 20; ++s) {
      const Vec2 q = at + (p - at) * (s / 20.0);
      west = west || (q.x() < 3.2 && q.y() > 4.3 && q.y() < 5.7);
    }
    at = p;
  }
  CHECK(west);
}

TEST_CASE("path grid: keeps off what the map knows where there is room", "[path]") {
  const PathGrid grid(coffee_map(), 0.25);
  // Along the library's shelf-2 (x 10.8-13.2, y 12-12.6): the way passes it with room to spare.
  const Vec2 a{11.0, 11.0}, b{13.0, 13.6};
  const auto way = grid.path(a, b);
  REQUIRE_FALSE(way.empty());
  Vec2 at = a;
  double tightest = 1e9;
  for (const auto& p : way) {
    for (int s = 0; s <= 20; ++s) tightest = std::min(tightest, grid.clearance(at + (p - at) * (s / 20.0)));
    at = p;
  }
  CHECK(tightest >= 0.15);
  CHECK(grid.clearance({4.1, 3.0}) == Approx(PathGrid::kComfort_m));  // open floor
  CHECK(grid.clearance({4.1, 5.0}) == 0.0);                           // on the desk
}

TEST_CASE("path grid: through a door the map puts a little off its wall, for every seed's map", "[path]") {
  const auto level = engine::load_level(test::source_path("levels/coffee_run.json")).level;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const PathGrid grid(engine::build_prior_map(level, seed), 0.25);
    CHECK_FALSE(grid.path({4.1, 3.95}, {3.0, 7.8}).empty());
  }
}

TEST_CASE("path grid: no way through a door the map believes closed", "[path]") {
  auto map = coffee_map();
  for (auto& d : map.doors) d.state = edi::DoorState::closed;
  const PathGrid grid(map, 0.25);
  CHECK(grid.path({4.1, 3.95}, {3.0, 7.8}).empty());
}

TEST_CASE("path grid: the way home round the desk keeps the furniture margin off its corner", "[path]") {
  // From the office door to the Desk spot, round the desk's west end: the way's corners
  // keep the furniture margin more off the desk (as the map has it) than the walls'.
  const auto map = coffee_map();
  const edi::MapObstacle* desk = desk_of(map);
  REQUIRE(desk);
  auto nearest = [&](const PathGrid& grid) {
    const Vec2 from{3.0, 6.6}, to{4.1, 3.95};
    const auto way = grid.path(from, to);
    REQUIRE(way.size() >= 2);
    return nearest_along(from, way, [&](const Vec2& point) {
      const Vec2 q = rotate(point - desk->center, -desk->angle_rad);
      return std::hypot(std::max(0.0, std::abs(q.x()) - desk->size.x() / 2),
                        std::max(0.0, std::abs(q.y()) - desk->size.y() / 2));
    });
  };
  const double plain = nearest(PathGrid(map, 0.25)), wide = nearest(PathGrid(map, 0.25, 0.1, 0.2));
  CHECK(plain >= 0.25);
  CHECK(wide >= 0.25 + 0.2);
  CHECK(wide > plain + 0.1);
}

TEST_CASE("path grid: round what the sonars found where the map does not have it, not round echoes off its walls",
          "[path]") {
  // The desk's outline as the sonars found it, 0.35 m west of where the map has it: the
  // way home round the map's desk passes nearer its real corner than the robot's radius.
  const auto map = coffee_map();
  const edi::MapObstacle* desk = desk_of(map);
  REQUIRE(desk);
  std::vector<Vec2> sensed;
  const Vec2 c = desk->center + Vec2(-0.35, 0), h = desk->size / 2;
  for (double t = -1; t <= 1 + 1e-9; t += 0.1) {
    sensed.push_back(c + Vec2(t * h.x(), -h.y())), sensed.push_back(c + Vec2(t * h.x(), h.y()));
    sensed.push_back(c + Vec2(-h.x(), t * h.y())), sensed.push_back(c + Vec2(h.x(), t * h.y()));
  }
  const PathGrid grid(map, 0.25);
  const Vec2 from{3.0, 6.6}, to{4.1, 3.95};
  const auto plain = grid.path(from, to), round = grid.path(from, to, sensed);
  REQUIRE(plain.size() >= 2);
  REQUIRE(round.size() >= 2);
  CHECK((round.back() - to).norm() < 1e-9);
  CHECK(nearest_to(from, plain, sensed) < 0.2);
  CHECK(nearest_to(from, round, sensed) >= 0.25);
  // Echoes on the map's walls are those walls: the cones' smear narrows Door-Office's
  // opening to 0.4 m in the grid, and taken for obstacles those echoes would close it.
  const edi::MapDoor* door = nullptr;
  for (const auto& d : map.doors)
    if (d.id == "Door-Office") door = &d;
  REQUIRE(door);
  const std::vector<Vec2> jambs{door->at + Vec2(-0.2, 0), door->at + Vec2(0.2, 0)};
  const Vec2 office{3.0, 6.0}, corridor{3.0, 7.8};
  const auto out = grid.path(office, corridor, jambs);
  REQUIRE(out.size() >= 1);
  CHECK((out.back() - corridor).norm() < 1e-9);
  CHECK(length(office, out) < 2.5);
}
