#include "sonar_scene.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace edi::engine {
namespace {
constexpr int kMaxCells = 1 << 20;       // a grid finer than this for a huge floor gets coarser cells
constexpr std::size_t kFlatShapes = 32;  // at most this many moving shapes are not binned
}  // namespace

SonarScene::SonarScene(const b2World& physics, const Vec2& lo, const Vec2& hi, double cell_m) : lo_(lo) {
  const Vec2 size = (hi - lo).cwiseMax(Vec2(1e-3, 1e-3));
  double cell = std::max(cell_m, 1e-3);
  while ((size.x() / cell + 1) * (size.y() / cell + 1) > kMaxCells) cell *= 2;
  nx_ = static_cast<int>(std::ceil(size.x() / cell));
  ny_ = static_cast<int>(std::ceil(size.y() / cell));
  inv_cell_ = 1.0 / cell;
  static_.check_enabled = true;
  for (const b2Body* b = physics.GetBodyList(); b; b = b->GetNext())
    if (b->GetType() == b2_staticBody) add_body(static_, *b);
  bin(static_);
}

void SonarScene::refresh(const b2World& physics, std::int64_t step) {
  const auto bodies = static_cast<std::size_t>(physics.GetBodyCount());
  if (step == built_step_ && bodies == built_bodies_) return;
  built_step_ = step;
  built_bodies_ = bodies;
  dynamic_.segments.clear();
  dynamic_.circles.clear();
  for (const b2Body* b = physics.GetBodyList(); b; b = b->GetNext())
    if (b->GetType() != b2_staticBody) add_body(dynamic_, *b);  // (a person off the solver too)
  // A few moving shapes (an office's people and carts) are cheaper to test all, each with
  // its box against the cone's, than to bin every step and look up.
  dynamic_.flat = dynamic_.segments.size() + dynamic_.circles.size() <= kFlatShapes;
  if (!dynamic_.flat) bin(dynamic_);
}

// The body's circles and polygons in the world frame; sensors (which nothing echoes from)
// and other shape types (the world makes none) left out.
void SonarScene::add_body(Layer& layer, const b2Body& body) {
  const b2Transform& xf = body.GetTransform();
  for (const b2Fixture* f = body.GetFixtureList(); f; f = f->GetNext()) {
    if (f->IsSensor()) continue;
    if (f->GetType() == b2Shape::e_circle) {
      const auto* c = static_cast<const b2CircleShape*>(f->GetShape());
      const b2Vec2 p = b2Mul(xf, c->m_p);
      layer.circles.push_back({p.x, p.y, c->m_radius, &body});
    } else if (f->GetType() == b2Shape::e_polygon) {
      const auto* poly = static_cast<const b2PolygonShape*>(f->GetShape());
      const int n = poly->m_count;
      for (int i = 0; i < n; ++i) {
        const b2Vec2 a = b2Mul(xf, poly->m_vertices[i]), b = b2Mul(xf, poly->m_vertices[(i + 1) % n]);
        const b2Vec2 normal = b2Mul(xf.q, poly->m_normals[i]);
        const double ex = static_cast<double>(b.x) - a.x, ey = static_cast<double>(b.y) - a.y;
        const double len = std::hypot(static_cast<double>(normal.x), static_cast<double>(normal.y));
        layer.segments.push_back({a.x, a.y, ex, ey, normal.x / len, normal.y / len, ex * ex + ey * ey, &body});
      }
    }
  }
}

void SonarScene::cells_of(double x0, double y0, double x1, double y1, int& cx0, int& cy0, int& cx1, int& cy1) const {
  // (Truncation is the floor for what is not clamped to the first cell.)
  const auto cell = [this](double v, double lo, int n) {
    const double c = (v - lo) * inv_cell_;
    return c < 1 ? 0 : c >= n ? n - 1 : static_cast<int>(c);
  };
  cx0 = cell(x0, lo_.x(), nx_), cx1 = cell(x1, lo_.x(), nx_);
  cy0 = cell(y0, lo_.y(), ny_), cy1 = cell(y1, lo_.y(), ny_);
}

// Each shape into every cell its box overlaps: counted, then placed (a counting sort).
void SonarScene::bin(Layer& layer) {
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  layer.start.assign(cells + 1, 0);
  const auto each = [&](auto&& visit) {
    int cx0, cy0, cx1, cy1;
    for (std::size_t i = 0; i < layer.segments.size(); ++i) {
      const Segment& s = layer.segments[i];
      cells_of(std::min(s.ax, s.ax + s.ex), std::min(s.ay, s.ay + s.ey), std::max(s.ax, s.ax + s.ex),
               std::max(s.ay, s.ay + s.ey), cx0, cy0, cx1, cy1);
      for (int y = cy0; y <= cy1; ++y)
        for (int x = cx0; x <= cx1; ++x) visit(y * nx_ + x, static_cast<std::int32_t>(i));
    }
    for (std::size_t i = 0; i < layer.circles.size(); ++i) {
      const Circle& c = layer.circles[i];
      cells_of(c.cx - c.r, c.cy - c.r, c.cx + c.r, c.cy + c.r, cx0, cy0, cx1, cy1);
      for (int y = cy0; y <= cy1; ++y)
        for (int x = cx0; x <= cx1; ++x) visit(y * nx_ + x, ~static_cast<std::int32_t>(i));
    }
  };
  each([&](int cell, std::int32_t) { ++layer.start[static_cast<std::size_t>(cell) + 1]; });
  for (std::size_t c = 0; c < cells; ++c) layer.start[c + 1] += layer.start[c];
  layer.items.resize(layer.start[cells]);
  layer.next_slot.assign(layer.start.begin(), layer.start.end() - 1);
  each([&](int cell, std::int32_t item) { layer.items[layer.next_slot[static_cast<std::size_t>(cell)]++] = item; });
  // (Marks of the casts before still differ from every later cast's stamp.)
  layer.seen_segment.resize(layer.segments.size(), 0);
  layer.seen_circle.resize(layer.circles.size(), 0);
}

void SonarScene::begin_ring(const double box[4], const b2Body* self) {
  int cx0, cy0, cx1, cy1;
  cells_of(box[0], box[1], box[2], box[3], cx0, cy0, cx1, cy1);
  ring_ = cx1 - cx0 <= 2 && cy1 - cy0 <= 2;
  if (!ring_) return;
  ring_segments_.clear(), ring_circles_.clear();
  visit_solid(box, self, [&](const Segment* seg, const Circle* circle) {
    if (seg)
      ring_segments_.push_back(seg);
    else
      ring_circles_.push_back(circle);
  });
}

void SonarScene::next_stamp() {
  if (++stamp_ != 0) return;
  for (Layer* l : {&static_, &dynamic_}) {  // (wrapped: forget every mark)
    std::fill(l->seen_segment.begin(), l->seen_segment.end(), 0);
    std::fill(l->seen_circle.begin(), l->seen_circle.end(), 0);
  }
  stamp_ = 1;
}

// Each shape of both layers in the cells of the box, once (a new stamp), but `self`'s and
// the door leaves of open doors.
template <class Visit>
void SonarScene::visit_solid(const double box[4], const b2Body* self, Visit&& each) {
  next_stamp();
  for (Layer* layer : {&static_, &dynamic_})
    visit(*layer, box, [&](const Segment* seg, const Circle* circle) {
      const b2Body* body = seg ? seg->body : circle->body;
      if (body != self && (!layer->check_enabled || body->IsEnabled())) each(seg, circle);
    });
}

// Each shape of the layer in the cells of the box, once.
template <class Visit>
void SonarScene::visit(Layer& layer, const double box[4], Visit&& each) {
  if (layer.flat) {
    for (const Segment& seg : layer.segments) each(&seg, nullptr);
    for (const Circle& circle : layer.circles) each(nullptr, &circle);
    return;
  }
  if (layer.items.empty()) return;
  int cx0, cy0, cx1, cy1;
  cells_of(box[0], box[1], box[2], box[3], cx0, cy0, cx1, cy1);
  for (int y = cy0; y <= cy1; ++y)
    for (int x = cx0; x <= cx1; ++x) {
      const auto cell = static_cast<std::size_t>(y * nx_ + x);
      for (std::uint32_t j = layer.start[cell]; j < layer.start[cell + 1]; ++j) {
        const std::int32_t item = layer.items[j];
        if (item >= 0) {
          const auto i = static_cast<std::size_t>(item);
          if (layer.seen_segment[i] == stamp_) continue;
          layer.seen_segment[i] = stamp_;
          each(&layer.segments[i], nullptr);
        } else {
          const auto i = static_cast<std::size_t>(~item);
          if (layer.seen_circle[i] == stamp_) continue;
          layer.seen_circle[i] = stamp_;
          each(nullptr, &layer.circles[i]);
        }
      }
    }
}

void SonarScene::cast_cone(const Vec2& origin, const Vec2* dirs, int n, double range_m, const b2Body* self,
                           ConeRayHit* out) {
  double box[4] = {origin.x(), origin.y(), origin.x(), origin.y()};
  for (int k = 0; k < n; ++k) {
    const double x = origin.x() + range_m * dirs[k].x(), y = origin.y() + range_m * dirs[k].y();
    box[0] = std::min(box[0], x), box[1] = std::min(box[1], y), box[2] = std::max(box[2], x),
    box[3] = std::max(box[3], y);
    out[k] = {false, range_m, 0.0};
  }
  if (ring_) {
    for (const Segment* seg : ring_segments_) hit_segment(*seg, origin, dirs, n, box, out);
    for (const Circle* circle : ring_circles_) hit_circle(*circle, origin, dirs, n, box, out);
    return;
  }
  visit_solid(box, self, [&](const Segment* seg, const Circle* circle) {
    if (seg)
      hit_segment(*seg, origin, dirs, n, box, out);
    else
      hit_circle(*circle, origin, dirs, n, box, out);
  });
}

// Each ray keeps its nearest hit so far (out[k].range_m, at most the range), and a shape
// only replaces it with a nearer one.
void SonarScene::hit_segment(const Segment& s, const Vec2& origin, const Vec2* dirs, int n, const double box[4],
                             ConeRayHit* out) {
  // Facing the origin, else no ray from here meets it first.
  const double h = (origin.x() - s.ax) * s.nx + (origin.y() - s.ay) * s.ny;
  if (h <= 0) return;
  if (std::max(s.ax, s.ax + s.ex) < box[0] || std::min(s.ax, s.ax + s.ex) > box[2] ||
      std::max(s.ay, s.ay + s.ey) < box[1] || std::min(s.ay, s.ay + s.ey) > box[3])
    return;
  for (int k = 0; k < n; ++k) {
    const double dn = dirs[k].x() * s.nx + dirs[k].y() * s.ny;
    if (dn >= 0) continue;
    const double t = h / -dn;
    if (t > out[k].range_m || (out[k].hit && t >= out[k].range_m)) continue;
    const double px = origin.x() + t * dirs[k].x() - s.ax, py = origin.y() + t * dirs[k].y() - s.ay;
    const double along = px * s.ex + py * s.ey;
    if (along < 0 || along > s.len2) continue;
    out[k] = {true, t, -dn};
  }
}

void SonarScene::hit_circle(const Circle& c, const Vec2& origin, const Vec2* dirs, int n, const double box[4],
                            ConeRayHit* out) {
  const double sx = origin.x() - c.cx, sy = origin.y() - c.cy;
  const double b = sx * sx + sy * sy - c.r * c.r;
  if (b < 0) return;  // from inside: none
  if (c.cx + c.r < box[0] || c.cx - c.r > box[2] || c.cy + c.r < box[1] || c.cy - c.r > box[3]) return;
  for (int k = 0; k < n; ++k) {
    const double along = sx * dirs[k].x() + sy * dirs[k].y();
    const double sigma = along * along - b;
    if (along >= 0 || sigma < 0) continue;
    const double t = -(along + std::sqrt(sigma));
    if (t < 0 || t > out[k].range_m || (out[k].hit && t >= out[k].range_m)) continue;
    out[k] = {true, t, -(along + t) / c.r};
  }
}

}  // namespace edi::engine
