// The semantic checks of the level format (see README "Authoring a level").
#include "level_semantics.hpp"

#include "edi/core/files.hpp"
#include "edi/engine/errors.hpp"
#include "edi/engine/level_geometry.hpp"

#include "edi/engine/prior_map.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace edi::engine {
namespace {

std::string num(double x) {
  std::ostringstream ss;
  ss.precision(3);
  ss << x;
  return ss.str();
}
std::string point_text(const Vec2& p) { return "[" + num(p.x()) + ", " + num(p.y()) + "]"; }
std::string idx(const char* array, std::size_t i) { return std::string("/") + array + "/" + std::to_string(i); }

struct Checker {
  Level& L;
  std::vector<std::string> warnings;

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    throw InputError(L.file, pointer, message);
  }

  void check_rect(const Rect& r, const std::string& ptr, bool on_floor) const {
    if (!(r.x0 < r.x1 && r.y0 < r.y1))
      fail(ptr, "found [" + num(r.x0) + ", " + num(r.y0) + ", " + num(r.x1) + ", " + num(r.y1) +
                    "], expected [x0, y0, x1, y1] with x0 < x1 and y0 < y1");
    constexpr double eps = 1e-9;
    if (on_floor && (r.x0 < -eps || r.y0 < -eps || r.x1 > L.size.x() + eps || r.y1 > L.size.y() + eps))
      fail(ptr,
           "rect lies outside the floor; expected it within [0, 0, " + num(L.size.x()) + ", " + num(L.size.y()) + "]");
  }

  void check_on_floor(const Vec2& p, double margin, const std::string& ptr, const char* what) const {
    if (p.x() - margin < -1e-9 || p.y() - margin < -1e-9 || p.x() + margin > L.size.x() + 1e-9 ||
        p.y() + margin > L.size.y() + 1e-9)
      fail(ptr, std::string(what) + " at " + point_text(p) + " is off the floor; expected within [0, 0, " +
                    num(L.size.x()) + ", " + num(L.size.y()) + "]");
  }

  void unique_ids() const {
    std::map<std::string, std::string> seen;
    auto add = [&](const std::string& id, const std::string& ptr) {
      auto [it, fresh] = seen.emplace(id, ptr);
      if (!fresh) fail(ptr, "duplicate id '" + id + "' (first used at " + it->second + "); expected ids to be unique");
    };
    for (std::size_t i = 0; i < L.places.size(); ++i) add(L.places[i].id, idx("places", i) + "/id");
    for (std::size_t i = 0; i < L.doors.size(); ++i) add(L.doors[i].id, idx("doors", i) + "/id");
    for (std::size_t i = 0; i < L.furniture.size(); ++i) add(L.furniture[i].id, idx("furniture", i) + "/id");
    for (std::size_t i = 0; i < L.carts.size(); ++i) add(L.carts[i].id, idx("carts", i) + "/id");
    for (std::size_t i = 0; i < L.people.size(); ++i) add(L.people[i].id, idx("people", i) + "/id");
  }

  void attach_doors() {
    for (std::size_t i = 0; i < L.doors.size(); ++i) {
      DoorDef& d = L.doors[i];
      double best = INFINITY;
      for (std::size_t w = 0; w < L.walls.size(); ++w) {
        const auto segs = wall_segments(L.walls[w]);
        for (std::size_t s = 0; s < segs.size(); ++s) {
          const double dist = distance_to_segment(d.at, segs[s].first, segs[s].second);
          if (dist < best) {
            best = dist;
            d.wall_index = static_cast<int>(w);
            d.segment_index = static_cast<int>(s);
          }
        }
      }
      if (d.wall_index < 0) fail(idx("doors", i) + "/at", "door is on no wall; the level has no walls");
      const WallDef& wall = L.walls[d.wall_index];
      const auto seg = wall_segments(wall)[d.segment_index];
      if (best > wall.thickness_m / 2 + 1e-6)
        fail(idx("doors", i) + "/at", "door at " + point_text(d.at) + " is on no wall: the nearest wall is " +
                                          num(best) + " m away; expected within half its thickness (" +
                                          num(wall.thickness_m / 2) + " m)");
      const Vec2 dir = (seg.second - seg.first).normalized();
      const double t = (d.at - seg.first).dot(dir), len = (seg.second - seg.first).norm();
      if (t - d.width_m / 2 < -1e-6 || t + d.width_m / 2 > len + 1e-6)
        fail(idx("doors", i) + "/width",
             "a door " + num(d.width_m) + " m wide at " + point_text(d.at) +
                 " runs past the end of its wall segment; expected it to fit within the segment");
      d.at = seg.first + t * dir;  // onto the wall's centre line
      d.wall_angle_rad = std::atan2(dir.y(), dir.x());
      d.wall_thickness_m = wall.thickness_m;
    }
  }

  // The room or corridor at p (a spot only if nothing else is there): the smallest area.
  const PlaceDef* area_at(const Vec2& p) const {
    const PlaceDef* best = nullptr;
    for (const auto& pl : L.places) {
      if (!pl.rect.contains(p)) continue;
      const bool better = !best || (best->kind == PlaceKind::spot && pl.kind != PlaceKind::spot) ||
                          ((best->kind == PlaceKind::spot) == (pl.kind == PlaceKind::spot) &&
                           pl.rect.width() * pl.rect.height() < best->rect.width() * best->rect.height());
      if (better) best = &pl;
    }
    return best;
  }

  void door_connections() {
    for (std::size_t i = 0; i < L.doors.size(); ++i) {
      DoorDef& d = L.doors[i];
      for (std::size_t k = 0; k < d.connects.size(); ++k)
        if (!L.place(d.connects[k]))
          fail(idx("doors", i) + "/connects/" + std::to_string(k),
               "unknown place '" + d.connects[k] + "'; expected the id of a place");
      const Vec2 n{-std::sin(d.wall_angle_rad), std::cos(d.wall_angle_rad)};
      const double probe = d.wall_thickness_m / 2 + 0.3;
      const PlaceDef* a = area_at(d.at + probe * n);
      const PlaceDef* b = area_at(d.at - probe * n);
      if (a && b && a != b) {
        std::vector<std::string> derived{a->id, b->id};
        if (d.connects.empty()) {
          d.connects = derived;
        } else if (!((d.connects[0] == a->id && d.connects[1] == b->id) ||
                     (d.connects[0] == b->id && d.connects[1] == a->id))) {
          fail(idx("doors", i) + "/connects", "found [\"" + d.connects[0] + "\", \"" + d.connects[1] +
                                                  "\"], but the places on each side of the door are '" + a->id +
                                                  "' and '" + b->id + "'");
        }
      }
    }
  }

  // How far the disc (p, r) is from everything solid at t = 0; negative means overlap.
  // Bodies are checked in order (robot, people, carts), and each only against the static
  // world and the bodies checked before it, so an overlap is reported on the later body.
  double clearance(const Vec2& p, double r, const std::vector<WallPiece>& solid, const void* self) const {
    double best = INFINITY;
    const bool is_robot = self == &L.robot;
    const bool is_person = !is_robot && self >= static_cast<const void*>(L.people.data()) &&
                           self < static_cast<const void*>(L.people.data() + L.people.size());
    for (const auto& w : solid) best = std::min(best, distance_to_piece(p, w) - r);
    for (const auto& f : L.furniture)
      best = std::min(
          best,
          (f.circle ? (p - f.center).norm() - f.radius_m : distance_to_box(p, f.center, f.size, f.angle_rad)) - r);
    if (is_robot) return best;
    best = std::min(best, (p - L.robot.at).norm() - L.robot.radius_m - r);
    for (const auto& q : L.people) {
      if (&q == self) break;  // people after this one check against it
      best = std::min(best, (p - q.at).norm() - q.radius_m - r);
    }
    if (is_person) return best;
    for (const auto& q : L.people) best = std::min(best, (p - q.at).norm() - q.radius_m - r);
    for (const auto& c : L.carts) {
      if (&c == self) break;
      best = std::min(best, distance_to_box(p, c.center, c.size, c.angle_rad) - r);
    }
    return best;
  }

  void bodies_start_free() const {
    // Solid at t = 0: walls with open doors cut; closed doors are leaves.
    auto solid = cut_walls(L, [](const DoorDef&) { return true; });
    for (const auto& d : L.doors)
      if (d.state == DoorState::closed) solid.push_back(door_leaf(d));
    // Furniture on the floor and clear of the walls (against one is fine, even a little into
    // it, as a box set down askew): points over it, 10 cm in from its outline, must be on the
    // floor and in no wall.
    for (std::size_t i = 0; i < L.furniture.size(); ++i) {
      const auto& f = L.furniture[i];
      const std::string ptr = idx("furniture", i) + "/center";
      for (int k = 0; k < 25; ++k) {
        const double u = (k % 5) / 4.0 - 0.5, v = (k / 5) / 4.0 - 0.5;
        if (f.circle && std::hypot(u, v) > 0.5) continue;
        const Vec2 q =
            f.circle
                ? Vec2(f.center + 2 * std::max(0.0, f.radius_m - 0.1) * Vec2(u, v))
                : Vec2(f.center +
                       rotate({u * std::max(0.0, f.size.x() - 0.2), v * std::max(0.0, f.size.y() - 0.2)}, f.angle_rad));
        if (q.x() < 0 || q.y() < 0 || q.x() > L.size.x() || q.y() > L.size.y())
          fail(ptr, "furniture '" + f.id + "' at " + point_text(f.center) +
                        " reaches off the floor; expected it within [0, 0, " + num(L.size.x()) + ", " +
                        num(L.size.y()) + "]");
        for (const auto& w : solid)
          if (distance_to_piece(q, w) <= 0)  // 0 inside
            fail(ptr, "furniture '" + f.id + "' at " + point_text(f.center) +
                          " runs into a wall; expected it on free floor (against a wall is fine)");
      }
    }
    const auto& R = L.robot;
    check_on_floor(R.at, R.radius_m, "/robot/at", "the robot");
    if (clearance(R.at, R.radius_m, solid, &R) < 0)
      fail("/robot/at", "the robot at " + point_text(R.at) +
                            " starts inside a wall, furniture or another body; expected free floor");
    for (std::size_t i = 0; i < L.people.size(); ++i) {
      const auto& p = L.people[i];
      check_on_floor(p.at, p.radius_m, idx("people", i) + "/at", "the person");
      if (clearance(p.at, p.radius_m, solid, &p) < 0)
        fail(idx("people", i) + "/at",
             "person '" + p.id + "' starts inside a wall, furniture or another body; expected free floor");
      for (std::size_t k = 0; k < p.path.size(); ++k)
        check_on_floor(p.path[k], 0, idx("people", i) + "/path/" + std::to_string(k), "the waypoint");
    }
    for (std::size_t i = 0; i < L.carts.size(); ++i) {
      const auto& c = L.carts[i];
      check_on_floor(c.center, c.size.norm() / 2, idx("carts", i) + "/center", "the cart");
      // A box overlaps a disc-free test poorly; sample it all over (a thin wall may cross
      // its middle), 5 cm in from its outline (a cart may stand against a wall). Distances
      // are 0 inside a wall or a box.
      for (int k = 0; k < 25; ++k) {
        const double u = (k % 5) / 4.0 - 0.5, v = (k / 5) / 4.0 - 0.5;
        const Vec2 q =
            c.center + rotate({u * std::max(0.0, c.size.x() - 0.1), v * std::max(0.0, c.size.y() - 0.1)}, c.angle_rad);
        if (clearance(q, 0.0, solid, &c) <= 0)
          fail(idx("carts", i) + "/center",
               "cart '" + c.id + "' starts inside a wall, furniture or another body; expected free floor");
      }
    }
  }

  const PlaceDef& task_place(const std::string& id, const char* key) const {
    if (id.empty())
      fail("/task", std::string("missing required key '") + key + "' for a " +
                        (L.task.spec.kind == edi::TaskSpec::Kind::go_to ? "goto" : "fetch") + " task");
    const PlaceDef* p = L.place(id);
    if (!p) {
      std::string known;
      for (const auto& q : L.places) known += (known.empty() ? "'" : ", '") + q.id + "'";
      fail(std::string("/task/") + key, "unknown place '" + id + "'; expected one of " +
                                            (known.empty() ? "the level's places (it has none)" : known));
    }
    return *p;
  }

  void target_reachable(const PlaceDef& place, const char* key) {
    auto open_now = [](const DoorDef& d) { return d.state == DoorState::open; };
    auto open_ever = [](const DoorDef& d) {
      if (d.state == DoorState::open) return true;
      for (const auto& e : d.events)
        if (e.state == DoorState::open) return true;
      return false;
    };
    if (reachable(L, L.robot.at, place.rect, L.robot.radius_m, open_now)) return;
    const std::string msg =
        "'" + place.id + "' cannot be reached from the robot's start through the doors open at t = 0";
    if (reachable(L, L.robot.at, place.rect, L.robot.radius_m, open_ever)) {
      warnings.push_back(std::string("/task/") + key + ": warning: " + msg + " (a door event opens the way later)");
      return;
    }
    fail(std::string("/task/") + key, msg + "; expected a reachable place");
  }

  void task() {
    using K = edi::TaskSpec::Kind;
    const auto& t = L.task.spec;
    for (std::size_t k = 0; k < t.route.size(); ++k)
      check_on_floor(t.route[k], 0, "/task/route/" + std::to_string(k), "the route point");
    if (t.kind == K::go_to) {
      target_reachable(task_place(t.place, "place"), "place");
    } else if (t.kind == K::fetch) {
      const PlaceDef& pickup = task_place(t.pickup, "pickup");
      const PlaceDef& deliver = task_place(t.deliver, "deliver");
      target_reachable(pickup, "pickup");
      target_reachable(deliver, "deliver");
      if (L.task.coffee.freeboard_m >= L.task.coffee.fill_m)
        fail("/task/coffee/freeboard_m", "found " + num(L.task.coffee.freeboard_m) + ", expected less than fill_m (" +
                                             num(L.task.coffee.fill_m) + ")");
    }
  }

  void run() {
    for (std::size_t i = 0; i < L.walls.size(); ++i)
      for (std::size_t k = 0; k < L.walls[i].points.size(); ++k)
        check_on_floor(L.walls[i].points[k], 0, idx("walls", i) + "/points/" + std::to_string(k), "the wall point");
    for (std::size_t i = 0; i < L.places.size(); ++i) check_rect(L.places[i].rect, idx("places", i) + "/rect", true);
    for (std::size_t i = 0; i < L.zones.size(); ++i) check_rect(L.zones[i].rect, idx("zones", i) + "/rect", false);
    if (L.robot.sonar.min_range_m >= L.robot.sonar.range_m)
      fail("/robot/sonar/min_range_m", "found " + num(L.robot.sonar.min_range_m) + ", expected less than range_m (" +
                                           num(L.robot.sonar.range_m) + ")");
    unique_ids();
    attach_doors();
    door_connections();
    bodies_start_free();
    if (L.robot.belief.kind == edi::Belief::Kind::uncertain)
      check_on_floor(L.robot.belief.pose.position(), 0, "/robot/belief/at", "the believed position");
    task();
    plan();
  }

  // A hand-written plan: read now, beside the level, into the task. Whether it parses
  // against the map is the mind's to say (check_for_mind, MindType::check).
  void plan() {
    auto& spec = L.task.spec;
    if (spec.plan_file.empty()) return;
    const std::string path = (std::filesystem::path(L.file).parent_path() / spec.plan_file).string();
    auto text = read_file(path);
    if (!text)
      fail("/task/plan", "cannot read the plan file '" + path + "'; expected a context-rule file beside the level");
    spec.plan_file = path;
    spec.plan_text = std::move(*text);
  }
};

}  // namespace

std::vector<std::string> check_level_semantics(Level& level) {
  Checker c{level, {}};
  c.run();
  return c.warnings;
}

}  // namespace edi::engine
