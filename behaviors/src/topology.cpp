#include "edi/behaviors/topology.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace edi::behaviors {
namespace {

// How far off its true line a map's wall may be drawn: a surveyed office plan is out by
// up to 0.3 m (the generator's map errors), and a wall that far off the boundary between
// two places still closes it. No further: a junction's opening, 1.8 m or more, keeps more
// than 0.6 m of its width clear of the walls that end at it. Pinned by "topology: a wall
// the map draws 0.3 m off the boundary between two rooms still walls it".
constexpr double kWallDrawnOff_m = 0.4;

// Is p on some wall of the map, as far as the map's walls may be off?
bool walled(const PriorMap& map, const Vec2& p) {
  for (const auto& w : map.walls)
    if (distance_to_segment(p, w.a, w.b) <= w.thickness_m / 2 + kWallDrawnOff_m) return true;
  return false;
}

// A map's places are only roughly drawn: a sliver of overlap, or of gap, between two
// rectangles is a shared boundary, not a way through (nor shared floor).
constexpr double sliver = 0.3;

// Where two areas that only abut meet: the middle line of the sliver between their
// rectangles, along the boundary; nothing where they overlap (or meet at a corner).
std::optional<Segment> shared_edge(const Rect& a, const Rect& b) {
  const double x0 = std::max(a.x0, b.x0), x1 = std::min(a.x1, b.x1);
  const double y0 = std::max(a.y0, b.y0), y1 = std::min(a.y1, b.y1);
  const bool vertical = x1 - x0 <= sliver, horizontal = y1 - y0 <= sliver;
  if (vertical == horizontal) return std::nullopt;
  if (vertical) return Segment{{(x0 + x1) / 2, y0}, {(x0 + x1) / 2, y1}};
  return Segment{{x0, (y0 + y1) / 2}, {x1, (y0 + y1) / 2}};
}

// Two areas are directly connected when their rectangles overlap, or share a boundary
// with at least 0.6 m of it free of walls. Returns the middle of the opening.
std::optional<Vec2> direct_opening(const PriorMap& map, const Rect& a, const Rect& b) {
  const double x0 = std::max(a.x0, b.x0), x1 = std::min(a.x1, b.x1);
  const double y0 = std::max(a.y0, b.y0), y1 = std::min(a.y1, b.y1);
  if (x1 < x0 - sliver || y1 < y0 - sliver) return std::nullopt;                        // apart
  if (x1 - x0 > sliver && y1 - y0 > sliver) return Vec2((x0 + x1) / 2, (y0 + y1) / 2);  // overlapping
  // Along a shared boundary (the middle of the sliver): walk it and find the longest
  // stretch without a wall.
  Vec2 from{x0, y0}, to{x1, y1};
  if (x1 - x0 <= sliver)
    from.x() = to.x() = (x0 + x1) / 2;
  else
    from.y() = to.y() = (y0 + y1) / 2;
  const double len = (to - from).norm();
  if (len < 0.6) return std::nullopt;
  const int n = static_cast<int>(std::ceil(len / 0.05));
  int run = 0, best = 0, best_end = 0;
  for (int i = 0; i <= n; ++i) {
    const Vec2 p = from + (to - from) * (static_cast<double>(i) / n);
    run = walled(map, p) ? 0 : run + 1;
    if (run > best) {
      best = run;
      best_end = i;
    }
  }
  if (best * len / n < 0.6) return std::nullopt;
  const double mid = (best_end - best / 2.0) / n;
  return from + (to - from) * mid;
}

}  // namespace

TopologicalMap::TopologicalMap(const PriorMap& map) {
  for (const auto& p : map.places) nodes_.push_back({p.id, p.kind, p.rect, -1});
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].kind == PlaceKind::spot) nodes_[i].area = area_at(nodes_[i].rect.center());
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    for (std::size_t j = i + 1; j < nodes_.size(); ++j) {
      if (nodes_[i].kind == PlaceKind::spot || nodes_[j].kind == PlaceKind::spot) continue;
      if (auto at = direct_opening(map, nodes_[i].rect, nodes_[j].rect)) {
        TopoEdge e{static_cast<int>(i), static_cast<int>(j), "", *at, DoorState::open, std::nullopt};
        e.shared_edge = shared_edge(nodes_[i].rect, nodes_[j].rect);
        edges_.push_back(std::move(e));
      }
    }
  for (const auto& d : map.doors) {
    if (d.connects.size() != 2) continue;
    const int a = node(d.connects[0]), b = node(d.connects[1]);
    if (a < 0 || b < 0) continue;
    // A door joins the areas on its two sides; between two areas it replaces any
    // "direct" connection the wall gap would otherwise suggest.
    std::erase_if(edges_, [&](const TopoEdge& e) {
      return e.door.empty() && ((e.a == a && e.b == b) || (e.a == b && e.b == a));
    });
    edges_.push_back({a, b, d.id, d.at, d.state, std::nullopt});
  }
}

int TopologicalMap::node(const std::string& id) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].id == id) return static_cast<int>(i);
  return -1;
}

int TopologicalMap::area_at(const Vec2& p) const {
  int best = -1;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const auto& n = nodes_[i];
    if (n.kind == PlaceKind::spot || !n.rect.contains(p)) continue;
    if (best < 0 || n.rect.width() * n.rect.height() < nodes_[static_cast<std::size_t>(best)].rect.width() *
                                                           nodes_[static_cast<std::size_t>(best)].rect.height())
      best = static_cast<int>(i);
  }
  return best;
}

int TopologicalMap::area_of(int n) const {
  if (n < 0) return -1;
  const auto& node = nodes_[static_cast<std::size_t>(n)];
  return node.kind == PlaceKind::spot ? node.area : n;
}

void TopologicalMap::set_door_state(const std::string& door, DoorState state) {
  for (auto& e : edges_)
    if (e.door == door) e.state = state;
}

}  // namespace edi::behaviors
