#include "support/scale_level.hpp"

#include "edi/engine/level_loader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace edi::test {

// A w x h floor in rooms of about 10 x 10 m (wall rows with a 2 m gap in each room's side),
// `people` walkers looping between two random points of free floor, `carts` carts, Edi
// wandering from the middle of the first room.
engine::Level scale_floor(double w, double h, int people, int carts) {
  std::uint64_t s = 12345;
  auto uniform = [&](double lo, double hi) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(s >> 11) / 9007199254740992.0;
  };
  nlohmann::json j;
  j["format"] = "edi-level/1";
  j["name"] = "scale";
  j["size"] = {w, h};
  j["walls"] = nlohmann::json::array({{{"points", {{0, 0}, {w, 0}, {w, h}, {0, h}}}, {"closed", true}}});
  const int nx = std::max(1, static_cast<int>(std::round(w / 10))),
            ny = std::max(1, static_cast<int>(std::round(h / 10)));
  const double rw = w / nx, rh = h / ny;
  // Interior walls: each room's side split round a 2 m doorway in its middle.
  for (int i = 1; i < nx; ++i)
    for (int k = 0; k < ny; ++k) {
      const double x = i * rw, y0 = k * rh, y1 = (k + 1) * rh, mid = (y0 + y1) / 2;
      j["walls"].push_back({{"points", {{x, y0}, {x, mid - 1}}}});
      j["walls"].push_back({{"points", {{x, mid + 1}, {x, y1}}}});
    }
  for (int k = 1; k < ny; ++k)
    for (int i = 0; i < nx; ++i) {
      const double y = k * rh, x0 = i * rw, x1 = (i + 1) * rw, mid = (x0 + x1) / 2;
      j["walls"].push_back({{"points", {{x0, y}, {mid - 1, y}}}});
      j["walls"].push_back({{"points", {{mid + 1, y}, {x1, y}}}});
    }
  // Anywhere at least 0.6 m from the room's walls, in room (i, k).
  auto spot = [&](int i, int k) {
    return nlohmann::json{uniform(i * rw + 0.6, (i + 1) * rw - 0.6), uniform(k * rh + 0.6, (k + 1) * rh - 0.6)};
  };
  const double robot_x = std::min(rw, 10.0) / 2, robot_y = std::min(rh, 10.0) / 2;
  j["carts"] = nlohmann::json::array();
  std::vector<std::pair<double, double>> taken;  // carts' and people's places, kept apart
  for (int c = 0; c < carts; ++c) {
    // Along the top of the rooms in turn, in rows 1 m apart when a room takes several.
    const int room = c % (nx * ny), slot = c / (nx * ny), per_row = std::max(1, static_cast<int>((rw - 2) / 1.2));
    const int i = room % nx, k = room / nx;
    const double cx = i * rw + 1.0 + (slot % per_row) * 1.2, cy = (k + 1) * rh - 1.0 - (slot / per_row) * 1.0;
    j["carts"].push_back({{"id", "c" + std::to_string(c)}, {"center", {cx, cy}}, {"size", {0.9, 0.5}}});
    taken.emplace_back(cx, cy);
  }
  j["people"] = nlohmann::json::array();
  for (int p = 0, tries = 0; p < people && tries < 100 * people; ++tries) {
    const int i = static_cast<int>(uniform(0, nx - 1e-9)), k = static_cast<int>(uniform(0, ny - 1e-9));
    const auto a = spot(i, k), b = spot(i, k);
    const double ax = a[0].get<double>(), ay = a[1].get<double>();
    if (std::hypot(ax - robot_x, ay - robot_y) < 1.5) continue;
    if (std::any_of(taken.begin(), taken.end(),
                    [&](const auto& q) { return std::hypot(ax - q.first, ay - q.second) < 0.8; }))
      continue;
    taken.emplace_back(ax, ay);
    j["people"].push_back({{"id", "p" + std::to_string(p)},
                           {"at", a},
                           {"path", {a, b}},
                           {"speed_mps", 0.8},
                           {"loop", true},
                           {"radius", 0.2}});
    ++p;
  }
  j["robot"] = {{"at", {robot_x, robot_y}}, {"heading_deg", 0}};
  j["task"] = {{"kind", "wander"}, {"duration_s", 600}};
  return engine::load_level_text(j.dump(), "scale.json").level;
}

}  // namespace edi::test
