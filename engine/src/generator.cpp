#include "edi/engine/generator.hpp"

#include "edi/engine/errors.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/level_transform.hpp"
#include "edi/engine/rng.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

namespace edi::engine {
namespace {

using Json = nlohmann::ordered_json;

double r2(double v) { return std::round(v * 100) / 100; }
Json pt(double x, double y) { return Json::array({r2(x), r2(y)}); }

enum class Shape { straight, L, T, cross };
const char* shape_name(Shape s) {
  switch (s) {
    case Shape::straight: return "straight";
    case Shape::L: return "L";
    case Shape::T: return "T";
    case Shape::cross: return "crossing";
  }
  return "";
}

struct Room {
  std::string id;
  double x0, y0, x1, y1;
  bool corridor_above;  ///< the corridor it opens on is above it (its door on y1), else below (y0)
  std::vector<std::string> doors;
  [[nodiscard]] double cx() const { return (x0 + x1) / 2; }
  [[nodiscard]] double cy() const { return (y0 + y1) / 2; }
};

struct Door {
  std::string id;
  double x, y, width;
  bool horizontal;  ///< on a wall along x
  bool to_corridor;
};

// One attempt at a floor; nothing when this attempt's draw is not a valid level (the caller
// draws again from the next attempt's stream).
class Floor {
public:
  Floor(std::uint64_t seed, int attempt, GenerateKind kind)
      : rng_(seed, "generate/" + std::to_string(attempt)),
        traffic_(seed, "generate/traffic/" + std::to_string(attempt)),
        seed_(seed),
        kind_(kind) {}

  Json build() {
    draw_layout();
    draw_rooms();
    draw_doors();
    draw_furniture();
    draw_task();
    draw_people_and_things();
    draw_traffic();
    return document();
  }

private:
  double u(double lo, double hi) { return rng_.uniform(lo, hi); }
  bool chance(double p) { return rng_.uniform() < p; }
  int pick(int n) { return std::min(n - 1, static_cast<int>(rng_.uniform() * n)); }

  void draw_layout() {
    const double x = rng_.uniform();
    shape_ = x < 0.25 ? Shape::straight : x < 0.45 ? Shape::L : x < 0.75 ? Shape::T : Shape::cross;
    width_m_ = std::round(u(18, 30));
    corridor_width_m_ = std::round(u(1.8, 2.8) * 10) / 10;
    corridor_south_m_ = std::round(u(4.0, 5.5) * 10) / 10;
    corridor_north_m_ = corridor_south_m_ + corridor_width_m_;
    height_m_ = std::round((corridor_north_m_ + u(4.0, 6.0)) * 2) / 2;
    branch_x_m_ = shape_ == Shape::L ? width_m_ - corridor_width_m_ : std::round(u(0.35, 0.65) * width_m_ * 10) / 10;
    overlap_ = chance(0.5);
    walls_.push_back({{"points", Json::array({pt(0, 0), pt(width_m_, 0), pt(width_m_, height_m_), pt(0, height_m_)})},
                      {"closed", true}});
    auto wall = [&](double ax, double ay, double bx, double by) {
      walls_.push_back({{"points", Json::array({pt(ax, ay), pt(bx, by)})}});
    };
    // The main corridor's walls, with gaps where a branch joins it.
    if (shape_ == Shape::cross) {
      wall(0, corridor_south_m_, branch_x_m_, corridor_south_m_);
      wall(branch_x_m_ + corridor_width_m_, corridor_south_m_, width_m_, corridor_south_m_);
    } else {
      wall(0, corridor_south_m_, width_m_, corridor_south_m_);
    }
    if (shape_ == Shape::straight) {
      wall(0, corridor_north_m_, width_m_, corridor_north_m_);
    } else {
      wall(0, corridor_north_m_, branch_x_m_, corridor_north_m_);
      if (shape_ != Shape::L) wall(branch_x_m_ + corridor_width_m_, corridor_north_m_, width_m_, corridor_north_m_);
      wall(branch_x_m_, corridor_north_m_, branch_x_m_, height_m_);
      if (shape_ != Shape::L)
        wall(branch_x_m_ + corridor_width_m_, corridor_north_m_, branch_x_m_ + corridor_width_m_, height_m_);
    }
    if (shape_ == Shape::cross) {
      wall(branch_x_m_, 0, branch_x_m_, corridor_south_m_);
      wall(branch_x_m_ + corridor_width_m_, 0, branch_x_m_ + corridor_width_m_, corridor_south_m_);
    }
    places_.push_back(place("Corr-main", "corridor", 0, corridor_south_m_, width_m_, corridor_north_m_));
    if (shape_ != Shape::straight)
      places_.push_back(place("Corr-north", "corridor", branch_x_m_, overlap_ ? corridor_south_m_ : corridor_north_m_,
                              branch_x_m_ + corridor_width_m_, height_m_));
    if (shape_ == Shape::cross)
      places_.push_back(place("Corr-south", "corridor", branch_x_m_, 0, branch_x_m_ + corridor_width_m_,
                              overlap_ ? corridor_north_m_ : corridor_south_m_));
  }

  static Json place(const std::string& id, const char* kind, double x0, double y0, double x1, double y1) {
    return {{"id", id}, {"kind", kind}, {"rect", Json::array({r2(x0), r2(y0), r2(x1), r2(y1)})}};
  }

  // The rooms of a band along the main corridor, split across by dividers.
  void band(double x0, double x1, double y0, double y1, bool corridor_above, int branch_side) {
    std::vector<double> cuts{x0};
    for (double at = x0; x1 - at > 0.01;) {
      double w = u(3.4, 6.0);
      if (x1 - (at + w) < 3.4) w = x1 - at;
      at = std::round((at + w) * 10) / 10;
      if (x1 - at < 0.3) at = x1;
      cuts.push_back(at);
    }
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      Room r{"R" + std::to_string(rooms_.size() + 1), cuts[k], y0, cuts[k + 1], y1, corridor_above, {}};
      rooms_.push_back(r);
      // Which room touches the branch corridor: its door may open onto the branch.
      if ((branch_side < 0 && k == 0) || (branch_side > 0 && k + 2 == cuts.size()))
        branch_room_.push_back(rooms_.size() - 1);
      if (k > 0) walls_.push_back({{"points", Json::array({pt(cuts[k], y0), pt(cuts[k], y1)})}});
    }
  }

  void draw_rooms() {
    // Below the main corridor, then above it.
    if (shape_ == Shape::cross) {
      band(0, branch_x_m_, 0, corridor_south_m_, true, +1);
      band(branch_x_m_ + corridor_width_m_, width_m_, 0, corridor_south_m_, true, -1);
    } else {
      band(0, width_m_, 0, corridor_south_m_, true, 0);
    }
    switch (shape_) {
      case Shape::straight: band(0, width_m_, corridor_north_m_, height_m_, false, 0); break;
      case Shape::L: band(0, branch_x_m_, corridor_north_m_, height_m_, false, +1); break;
      case Shape::T:
      case Shape::cross:
        band(0, branch_x_m_, corridor_north_m_, height_m_, false, +1);
        band(branch_x_m_ + corridor_width_m_, width_m_, corridor_north_m_, height_m_, false, -1);
        break;
    }
    for (const auto& r : rooms_) places_.push_back(place(r.id, "room", r.x0, r.y0, r.x1, r.y1));
  }

  void add_door(Room& r, double x, double y, bool horizontal, bool to_corridor) {
    Door d{"D" + std::to_string(doors_.size() + 1), r2(x),      r2(y),
           std::round(u(0.9, 1.1) * 20) / 20,       horizontal, to_corridor};
    doors_.push_back(d);
    r.doors.push_back(d.id);
  }

  void draw_doors() {
    for (std::size_t k = 0; k < rooms_.size(); ++k) {
      Room& r = rooms_[k];
      const bool onto_branch =
          std::find(branch_room_.begin(), branch_room_.end(), k) != branch_room_.end() && chance(0.5);
      if (onto_branch) {
        // On the branch's wall: the room's side that is the branch's.
        const double x = std::abs(r.x1 - branch_x_m_) < 0.05 ? r.x1 : r.x0;
        add_door(r, x, u(r.y0 + 1.0, r.y1 - 1.0), false, true);
      } else {
        add_door(r, u(r.x0 + 1.0, r.x1 - 1.0), r.corridor_above ? r.y1 : r.y0, true, true);
      }
    }
    // A second door, onto the next room of the band, for some.
    for (std::size_t k = 0; k + 1 < rooms_.size(); ++k) {
      Room &a = rooms_[k], &b = rooms_[k + 1];
      if (std::abs(a.x1 - b.x0) > 1e-6 || std::abs(a.y0 - b.y0) > 1e-6 || !chance(0.35)) continue;
      add_door(a, a.x1, u(a.y0 + 1.6, a.y1 - 1.6), false, false);
      b.doors.push_back(doors_.back().id);
    }
  }

  void draw_furniture() {
    for (const auto& r : rooms_) {
      if (!chance(0.65)) continue;
      // A desk along the outer wall, clear of the dividers.
      const double dw = std::round(u(1.2, 1.6) * 10) / 10, dh = std::round(u(0.6, 0.8) * 10) / 10;
      if (r.x1 - r.x0 < dw + 1.8) continue;
      const double cx = u(r.x0 + 0.8 + dw / 2, r.x1 - 0.8 - dw / 2);
      const double cy = r.corridor_above ? r.y0 + 0.2 + dh / 2 : r.y1 - 0.2 - dh / 2;
      Json f{{"id", "desk-" + r.id}, {"shape", "box"}, {"center", pt(cx, cy)}, {"size", Json::array({dw, dh})}};
      // Furniture is absent from a map unless it says it is known (level-format.md), so a
      // desk the map has says so. Pinned by "generate: 2,000 seeds, every level valid, the
      // same seed the same file".
      if (!chance(0.7)) {
        f["map"] = {{"known", false}};
      } else if (chance(0.3)) {
        f["map"] = {{"known", true}, {"offset", pt(u(-0.3, 0.3), u(-0.3, 0.3))}};
      } else {
        f["map"] = {{"known", true}};
      }
      furniture_.push_back(f);
    }
  }

  // Where the robot may stand in a room: its middle, away from the desk along the outer wall.
  static std::pair<double, double> room_spot(const Room& r) {
    return {r.cx(), r.cy() + (r.corridor_above ? 0.4 : -0.4)};
  }

  void draw_task() {
    GenerateKind k = kind_;
    if (k == GenerateKind::any) {
      const double x = rng_.uniform();
      k = x < 0.45 ? GenerateKind::go_to : x < 0.8 ? GenerateKind::fetch : GenerateKind::localize;
    }
    kind_ = k;
    const int n = static_cast<int>(rooms_.size());
    const int start_room = pick(n);
    int a = pick(n - 1);
    if (a >= start_room) ++a;
    in_corridor_ = chance(0.3);
    if (in_corridor_) {
      start_ = {u(1.5, width_m_ - 1.5), (corridor_south_m_ + corridor_north_m_) / 2};
    } else {
      start_ = room_spot(rooms_[static_cast<std::size_t>(start_room)]);
    }
    heading_ = std::round(u(-180, 180));
    const Room& ra = rooms_[static_cast<std::size_t>(a)];
    if (k == GenerateKind::go_to) {
      task_ = {{"kind", "goto"}, {"place", ra.id}};
      goals_ = {{ra.cx(), ra.cy()}};
    } else if (k == GenerateKind::fetch) {
      int b = pick(n - 1);
      if (b >= a) ++b;
      const Room& rb = rooms_[static_cast<std::size_t>(b)];
      const auto [px, py] = room_spot(ra);
      const auto [qx, qy] = room_spot(rb);
      places_.push_back(place("Bar", "spot", px - 0.5, py - 0.5, px + 0.5, py + 0.5));
      places_.push_back(place("Desk", "spot", qx - 0.5, qy - 0.5, qx + 0.5, qy + 0.5));
      task_ = {{"kind", "fetch"}, {"pickup", "Bar"}, {"deliver", "Desk"}, {"handoff_s", 5}};
      goals_ = {{px, py}, {qx, qy}};
    } else {
      task_ = {{"kind", "localize"}, {"duration_s", 120}};
    }
    // Doors closed that the map believes open: a room's corridor door, where its second door
    // leads round (the level is checked: a target cut off is another draw).
    for (const auto& r : rooms_)
      if (r.doors.size() >= 2 && chance(0.3)) closed_.push_back(r.doors.front());
    // The time limit, fair to the route: 90 s (150 for a fetch: the pour, two departures)
    // and 3 s a metre of the way a robot that knows the map would drive, finding a closed
    // door shut only on reaching it. Pinned by "generate: the time limit pays for the way
    // round a closed door the map believes open".
    time_limit_ =
        k == GenerateKind::localize ? 130.0 : std::round((k == GenerateKind::fetch ? 150 : 90) + 3.0 * route_length());
  }

  // The areas (rooms, corridors) as rectangles.
  [[nodiscard]] std::vector<std::array<double, 4>> area_rects() const {
    std::vector<std::array<double, 4>> out;
    for (const auto& r : rooms_) out.push_back({r.x0, r.y0, r.x1, r.y1});
    out.push_back({0, corridor_south_m_, width_m_, corridor_north_m_});
    if (shape_ != Shape::straight)
      out.push_back({branch_x_m_, corridor_north_m_, branch_x_m_ + corridor_width_m_, height_m_});
    if (shape_ == Shape::cross) out.push_back({branch_x_m_, 0, branch_x_m_ + corridor_width_m_, corridor_south_m_});
    return out;
  }

  // The points a way passes: each door's two sides, 0.4 m out on either side of its
  // centre (a way through a door goes from one to the other; one along a corridor past a
  // door touches neither), and where a branch meets the main corridor (in both).
  struct Waypoint {
    double x, y;
    int door = -1;  ///< the door it is a side of, if any
  };
  [[nodiscard]] std::vector<Waypoint> waypoints() const {
    std::vector<Waypoint> pts;
    for (std::size_t k = 0; k < doors_.size(); ++k) {
      const Door& d = doors_[k];
      const double ox = d.horizontal ? 0.0 : 0.4, oy = d.horizontal ? 0.4 : 0.0;
      pts.push_back({d.x - ox, d.y - oy, static_cast<int>(k)});
      pts.push_back({d.x + ox, d.y + oy, static_cast<int>(k)});
    }
    if (shape_ != Shape::straight) pts.push_back({branch_x_m_ + corridor_width_m_ / 2, corridor_north_m_});
    if (shape_ == Shape::cross) pts.push_back({branch_x_m_ + corridor_width_m_ / 2, corridor_south_m_});
    return pts;
  }

  // The shortest way from `from` to `to`, through the waypoints and no door in `shut`: each
  // leg inside one area, measured as the robot drives it there, along the axes
  // (Manhattan), and 0.8 m through a door. Returns its length and the waypoints passed, in
  // order; nothing if there is none.
  using Pt = std::pair<double, double>;
  [[nodiscard]] std::optional<std::pair<double, std::vector<std::size_t>>> shortest(
      Pt from, Pt to, const std::vector<Waypoint>& pts, const std::vector<bool>& shut) const {
    const auto areas = area_rects();
    std::vector<Pt> node{from, to};
    for (const auto& p : pts) node.emplace_back(p.x, p.y);
    const std::size_t n = node.size();
    auto inside = [](const std::array<double, 4>& a, const Pt& q) {
      return q.first >= a[0] - 0.05 && q.first <= a[2] + 0.05 && q.second >= a[1] - 0.05 && q.second <= a[3] + 0.05;
    };
    auto leg = [&](std::size_t i, std::size_t j) -> std::optional<double> {
      if (i >= 2 && j >= 2 && pts[i - 2].door >= 0 && pts[i - 2].door == pts[j - 2].door)
        return shut[static_cast<std::size_t>(pts[i - 2].door)] ? std::nullopt : std::optional<double>(0.8);
      for (const auto& a : areas)
        if (inside(a, node[i]) && inside(a, node[j]))
          return std::abs(node[i].first - node[j].first) + std::abs(node[i].second - node[j].second);
      return std::nullopt;
    };
    std::vector<double> dist(n, 1e18);
    std::vector<std::size_t> prev(n, n);
    std::vector<bool> done(n, false);
    dist[0] = 0;
    for (;;) {
      std::size_t u = n;
      for (std::size_t i = 0; i < n; ++i)
        if (!done[i] && dist[i] < 1e17 && (u == n || dist[i] < dist[u])) u = i;
      if (u == n || u == 1) break;
      done[u] = true;
      for (std::size_t v = 0; v < n; ++v)
        if (!done[v])
          if (const auto d = leg(u, v); d && dist[u] + *d < dist[v]) dist[v] = dist[u] + *d, prev[v] = u;
    }
    if (dist[1] > 1e17) return std::nullopt;
    std::vector<std::size_t> via;
    for (std::size_t v = prev[1]; v != 0 && v < n; v = prev[v]) via.insert(via.begin(), v - 2);
    return std::pair{dist[1], via};
  }

  // The length of the task's way as a robot that knows the map drives it: along the way
  // the map shows, up to the first door that is shut though the map has it open, and from
  // in front of it on the shortest way with that door known shut, and so on; goal after
  // goal.
  [[nodiscard]] double route_length() const {
    const std::vector<Waypoint> pts = waypoints();
    std::vector<bool> known_shut(doors_.size(), false);
    auto closed = [&](int k) {
      return std::find(closed_.begin(), closed_.end(), doors_[static_cast<std::size_t>(k)].id) != closed_.end();
    };
    double total = 0;
    Pt at = start_;
    for (const auto& goal : goals_) {
      for (std::size_t guard = 0; guard <= doors_.size(); ++guard) {
        const auto way = shortest(at, goal, pts, known_shut);
        if (!way) return total;  // (cannot be: the level check rejects a goal cut off)
        // The first door on it that is shut: the way goes from one side to the other.
        std::optional<std::size_t> front;
        for (std::size_t k = 0; k + 1 < way->second.size() && !front; ++k) {
          const Waypoint &p = pts[way->second[k]], &q = pts[way->second[k + 1]];
          if (p.door >= 0 && p.door == q.door && closed(p.door)) front = way->second[k];
        }
        if (!front) {
          total += way->first;
          break;
        }
        const Pt stop{pts[*front].x, pts[*front].y};
        const auto to_door = shortest(at, stop, pts, known_shut);
        total += to_door ? to_door->first : 0.0;
        at = stop;
        known_shut[static_cast<std::size_t>(pts[*front].door)] = true;
      }
      at = goal;
    }
    return total;
  }

  [[nodiscard]] bool clear_of(double x, double y, double r) const {
    if (std::hypot(x - start_.first, y - start_.second) < r + 1.5) return false;
    for (const auto& [px, py] : taken_)
      if (std::hypot(x - px, y - py) < r + 1.0) return false;
    for (const auto& d : doors_)
      if (std::hypot(x - d.x, y - d.y) < r + 1.2) return false;
    return true;
  }

  void draw_people_and_things() {
    const double yc = (corridor_south_m_ + corridor_north_m_) / 2;
    // People standing by a corridor's wall, a walker along it.
    const int standing = pick(4);
    for (int k = 0; k < standing; ++k) {
      const bool north = chance(0.5);
      const double x = u(1.0, width_m_ - 1.0), y = north ? corridor_north_m_ - 0.35 : corridor_south_m_ + 0.35;
      if (!clear_of(x, y, 0.25)) continue;
      taken_.emplace_back(x, y);
      people_.push_back(
          {{"id", "p" + std::to_string(people_.size() + 1)}, {"at", pt(x, y)}, {"sway_m", r2(u(0.03, 0.12))}});
    }
    if (shape_ != Shape::straight && chance(0.3)) {
      const double x = branch_x_m_ + corridor_width_m_ / 2 + (chance(0.5) ? -1 : 1) * (corridor_width_m_ / 2 - 0.35),
                   y = u(corridor_north_m_ + 1.0, height_m_ - 1.0);
      if (clear_of(x, y, 0.25)) {
        taken_.emplace_back(x, y);
        people_.push_back({{"id", "p" + std::to_string(people_.size() + 1)}, {"at", pt(x, y)}, {"sway_m", 0.05}});
      }
    }
    if (chance(0.4)) {
      const bool from_left = chance(0.5);
      const double x0 = from_left ? 1.5 : width_m_ - 1.5, x1 = from_left ? width_m_ - 1.5 : 1.5;
      if (std::hypot(x0 - start_.first, yc - start_.second) > 3.0) {
        taken_.emplace_back(x0, yc);
        people_.push_back({{"id", "walker"},
                           {"at", pt(x0, yc)},
                           {"path", Json::array({pt(x0, yc), pt(x1, yc)})},
                           {"speed_mps", r2(u(0.5, 0.9))},
                           {"loop", false},
                           {"start_s", std::round(u(0, 30))}});
      }
    }
    if (chance(0.4)) {
      const bool north = chance(0.5);
      const double x = u(2.0, width_m_ - 2.0), y = north ? corridor_north_m_ - 0.35 : corridor_south_m_ + 0.35;
      if (clear_of(x, y, 0.55)) {
        taken_.emplace_back(x, y);
        carts_.push_back({{"id", "cart"}, {"center", pt(x, y)}, {"size", Json::array({0.9, 0.5})}});
      }
    }
    if (chance(0.4)) {
      const double len = u(2.0, 4.0), x = u(1.0, width_m_ - 1.0 - len);
      zones_.push_back({{"kind", "wet"},
                        {"rect", Json::array({r2(x), r2(corridor_south_m_), r2(x + len), r2(corridor_north_m_)})},
                        {"friction", r2(u(0.15, 0.3))}});
    }
  }

  // People by doorways and a walker across the corridor, from a stream of their own (the
  // rest of the floor is drawn as it was before they came).
  void draw_traffic() {
    auto u2 = [&](double lo, double hi) { return traffic_.uniform(lo, hi); };
    auto chance2 = [&](double q) { return traffic_.uniform() < q; };
    auto clear = [&](double x, double y) {
      if (std::hypot(x - start_.first, y - start_.second) < 1.8) return false;
      for (const auto& [px, py] : taken_)
        if (std::hypot(x - px, y - py) < 1.2) return false;
      return true;
    };
    auto shut = [&](const Door& d) { return std::find(closed_.begin(), closed_.end(), d.id) != closed_.end(); };
    std::vector<const Door*> south, north;  // open doors on the main corridor's two walls
    for (const auto& d : doors_) {
      if (!d.to_corridor || !d.horizontal || shut(d)) continue;
      if (std::abs(d.y - corridor_south_m_) < 0.05) south.push_back(&d);
      if (std::abs(d.y - corridor_north_m_) < 0.05) north.push_back(&d);
    }
    // A person standing beside a doorway, in the corridor: the way in is narrower there.
    if (chance2(0.35)) {
      const auto& side = chance2(0.5) ? south : north;
      if (!side.empty()) {
        const Door& d = *side[std::min(side.size() - 1, static_cast<std::size_t>(traffic_.uniform() * side.size()))];
        const double x = d.x + (chance2(0.5) ? -1 : 1) * (d.width / 2 + 0.4);
        const double y = std::abs(d.y - corridor_south_m_) < 0.05 ? corridor_south_m_ + 0.35 : corridor_north_m_ - 0.35;
        if (x > 0.6 && x < width_m_ - 0.6 && clear(x, y)) {
          taken_.emplace_back(x, y);
          people_.push_back({{"id", "p" + std::to_string(people_.size() + 1)}, {"at", pt(x, y)}, {"sway_m", 0.05}});
        }
      }
    }
    // A walker across the corridor, from a room on one side to one on the other, and back.
    // (Not pausing: a walker pauses at every waypoint, and its waypoints by the doorways
    // would have it stand in the robot's way.)
    if (chance2(0.35) && !south.empty() && !north.empty()) {
      const Door& a = *south[std::min(south.size() - 1, static_cast<std::size_t>(traffic_.uniform() * south.size()))];
      const Door* b = nullptr;
      for (const Door* n : north)
        if (std::abs(n->x - a.x) < 6.0 && (!b || std::abs(n->x - a.x) < std::abs(b->x - a.x))) b = n;
      if (b) {
        const Json in_a = pt(a.x, corridor_south_m_ - 0.8), out_a = pt(a.x, corridor_south_m_ + 0.45),
                   out_b = pt(b->x, corridor_north_m_ - 0.45), in_b = pt(b->x, corridor_north_m_ + 0.8);
        if (clear(a.x, corridor_south_m_ - 0.8) && clear(b->x, corridor_north_m_ + 0.8)) {
          taken_.emplace_back(a.x, corridor_south_m_ - 0.8);
          people_.push_back({{"id", "crosser"},
                             {"at", in_a},
                             {"path", Json::array({in_a, out_a, out_b, in_b, out_b, out_a, in_a})},
                             {"speed_mps", r2(u2(0.5, 0.8))},
                             {"loop", true},
                             {"start_s", std::round(u2(0, 40))}});
        }
      }
    }
  }

  Json document() {
    static const char* kind_words[] = {"any", "goto", "fetch", "localize"};
    const std::string kind = kind_words[static_cast<int>(kind_)];
    Json doc;
    doc["format"] = "edi-level/1";
    doc["name"] = "gen_" + kind + "_" + std::to_string(seed_);
    doc["title"] = std::string("A generated office: a ") + shape_name(shape_) + " corridor, " +
                   std::to_string(rooms_.size()) + " rooms, " + kind;
    doc["description"] = "edi generate --seed " + std::to_string(seed_) + " --kind " + kind;
    doc["seed"] = 1;
    doc["size"] = Json::array({width_m_, height_m_});
    // Map errors: interior walls off by up to 0.3 m, doors misplaced along their wall by up
    // to 0.4 m.
    for (std::size_t k = 1; k < walls_.size(); ++k)
      if (chance(0.25)) walls_[k]["map"] = {{"offset", pt(u(-0.3, 0.3), u(-0.3, 0.3))}};
    doc["walls"] = walls_;
    doc["places"] = places_;
    Json doors = Json::array();
    for (const auto& d : doors_) {
      Json j{{"id", d.id}, {"at", pt(d.x, d.y)}, {"width", d.width}};
      const bool closed = std::find(closed_.begin(), closed_.end(), d.id) != closed_.end();
      if (closed) j["state"] = "closed";
      Json map = Json::object();
      if (closed) map["state"] = "open";
      if (chance(0.3)) {
        const double off = u(-0.4, 0.4);
        map["offset"] = d.horizontal ? pt(off, 0) : pt(0, off);
      }
      if (!map.empty()) j["map"] = map;
      doors.push_back(j);
    }
    doc["doors"] = doors;
    if (!furniture_.empty()) doc["furniture"] = furniture_;
    if (!carts_.empty()) doc["carts"] = carts_;
    if (!people_.empty()) doc["people"] = people_;
    if (!zones_.empty()) doc["zones"] = zones_;
    Json robot{{"at", pt(start_.first, start_.second)}, {"heading_deg", heading_}};
    if (kind_ == GenerateKind::localize) {
      if (chance(0.35)) {
        robot["belief"] = "ignorance";
      } else {
        robot["belief"] = {{"at", pt(start_.first + u(-0.3, 0.3), start_.second + u(-0.3, 0.3))},
                           {"heading_deg", std::round(heading_ + u(-8, 8))},
                           {"uncertainty", Json::array({0.6, 0.6, 15})}};
      }
    }
    doc["robot"] = robot;
    doc["task"] = task_;
    Json pass{{"time_limit_s", time_limit_}};
    if (kind_ == GenerateKind::localize) pass["max_position_error_m"] = 0.5;
    doc["pass"] = pass;
    return doc;
  }

  Rng rng_;
  Rng traffic_;  ///< people by doorways and across the corridor
  std::uint64_t seed_;
  GenerateKind kind_;
  Shape shape_ = Shape::straight;
  double width_m_ = 20, height_m_ = 12;  ///< the floor
  double corridor_width_m_ = 2;          ///< the corridors' width
  /// The main corridor runs along x between these two walls (its south and north sides).
  double corridor_south_m_ = 4, corridor_north_m_ = 6;
  double branch_x_m_ = 10;  ///< the west wall of the branch corridor (the L's, the T's, the crossing's)
  bool overlap_ = false, in_corridor_ = false;
  Json walls_ = Json::array(), places_ = Json::array(), furniture_ = Json::array(), people_ = Json::array(),
       carts_ = Json::array(), zones_ = Json::array(), task_;
  std::vector<Room> rooms_;
  std::vector<std::size_t> branch_room_;
  std::vector<Door> doors_;
  std::vector<std::string> closed_;
  std::vector<std::pair<double, double>> taken_;
  std::pair<double, double> start_{1, 1};
  std::vector<std::pair<double, double>> goals_;  ///< where the task takes the robot, in order
  double heading_ = 0, time_limit_ = 300;
};

}  // namespace

std::optional<GenerateKind> generate_kind(const std::string& word) {
  if (word == "any") return GenerateKind::any;
  if (word == "goto") return GenerateKind::go_to;
  if (word == "fetch") return GenerateKind::fetch;
  if (word == "localize") return GenerateKind::localize;
  return std::nullopt;
}

Json generate_level(std::uint64_t seed, GenerateKind kind) {
  // The floor's orientation is the seed's too: as drawn, mirrored, or turned.
  Rng orient(seed, "generate/orientation");
  const int o = std::min(5, static_cast<int>(orient.uniform() * 6));
  for (int attempt = 0; attempt < 200; ++attempt) {
    Json doc = Floor(seed, attempt, kind).build();
    if (o > 0) {
      const std::string name = doc["name"];
      doc = transform_level(doc, static_cast<LevelTransform>(o - 1), ".", ".");
      doc["name"] = name;
    }
    try {
      (void)load_level_text(doc.dump(), doc["name"].get<std::string>() + ".json");
      return doc;
    } catch (const InputError&) {
      // this draw is not a level (a target cut off by a closed door, a body on a wall): the next
    }
  }
  throw std::runtime_error("edi generate: no valid floor for seed " + std::to_string(seed));
}

}  // namespace edi::engine
