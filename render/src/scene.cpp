#include "edi/render/scene.hpp"

#include "edi/engine/level_geometry.hpp"
#include "edi/render/canvas.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace edi::render {
namespace {

// Blending only what is translucent: llvmpipe blends every fragment it is asked to, and
// opaque fills (floor, walls) are most of a frame.
void color(const Rgba& c) {
  if (c[3] < 1.0f)
    glEnable(GL_BLEND);
  else
    glDisable(GL_BLEND);
  glColor4f(c[0], c[1], c[2], c[3]);
}

void quad(const Vec2& center, const Vec2& size, double angle) {
  glBegin(GL_QUADS);
  for (const Vec2& p : box_corners(center, size, angle)) glVertex2d(p.x(), p.y());
  glEnd();
}

void disc(const Vec2& c, double r, int segments = 32) {
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(c.x(), c.y());
  for (int i = 0; i <= segments; ++i) {
    const double a = 2 * std::numbers::pi * i / segments;
    glVertex2d(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  glEnd();
}

// A body's shapes, as the engine has them now.
void draw_shapes(const std::vector<engine::BodyShape>& shapes) {
  for (const auto& shape : shapes) {
    if (shape.circle) {
      disc(shape.center, shape.radius_m);
      continue;
    }
    glBegin(GL_POLYGON);
    for (int i = 0; i < shape.corner_count; ++i)
      glVertex2d(shape.corners[static_cast<std::size_t>(i)].x(), shape.corners[static_cast<std::size_t>(i)].y());
    glEnd();
  }
}

}  // namespace

View fit_view(const Vec2& size_m, int map_width, int hud_width) {
  View v;
  const double margin_m = kFloorMargin_m;
  v.px_per_m = map_width / (size_m.x() + 2 * margin_m);
  v.map_width = map_width;
  v.width = map_width + hud_width;
  v.height = std::max(360, static_cast<int>(std::ceil((size_m.y() + 2 * margin_m) * v.px_per_m)));
  v.x0_m = -margin_m;
  v.y0_m = -margin_m - (v.height / v.px_per_m - size_m.y() - 2 * margin_m) / 2;
  return v;
}

View frame_view(const Vec2& size_m, int width, int height, int hud_width) {
  View v;
  const double margin_m = kFloorMargin_m;
  v.width = width;
  v.height = height;
  v.map_width = width - hud_width;
  v.px_per_m = std::min(v.map_width / (size_m.x() + 2 * margin_m), height / (size_m.y() + 2 * margin_m));
  v.x0_m = size_m.x() / 2 - v.map_width / v.px_per_m / 2;
  v.y0_m = size_m.y() / 2 - height / v.px_per_m / 2;
  return v;
}

double follow_px_per_m(const View& floor) { return std::max(floor.px_per_m, floor.height / 9.0); }

View follow_view(const View& floor, const Vec2& size_m, const Vec2& center, double px_per_m) {
  View v = floor;
  v.px_per_m = px_per_m;
  const double margin_m = kFloorMargin_m;
  // Per axis: centred on `center`, clamped to the floor and its margin where the floor is
  // the larger, the floor centred where the view is.
  auto place = [&](double c, double floor_m, double view_m) {
    const double lo = -margin_m, hi = floor_m + margin_m;
    if (hi - lo <= view_m) return (lo + hi) / 2 - view_m / 2;
    return std::clamp(c - view_m / 2, lo, hi - view_m);
  };
  v.x0_m = place(center.x(), size_m.x(), v.map_width / px_per_m);
  v.y0_m = place(center.y(), size_m.y(), v.height / px_per_m);
  return v;
}

Camera resolve_camera(Camera camera, const View& floor) {
  if (camera != Camera::automatic) return camera;
  return floor.px_per_m >= kMinFloorPxPerM ? Camera::floor : Camera::follow;
}

namespace {
Rgb8 rgb(const Rgba& c) {
  return {static_cast<unsigned char>(std::lround(c[0] * 255)), static_cast<unsigned char>(std::lround(c[1] * 255)),
          static_cast<unsigned char>(std::lround(c[2] * 255))};
}
// A world rectangle's corners in pixels.
std::array<Vec2, 4> box_px(const View& v, const Vec2& lo, const Vec2& hi) {
  return {v.to_pixel(lo), v.to_pixel({hi.x(), lo.y()}), v.to_pixel(hi), v.to_pixel({lo.x(), hi.y()})};
}
}  // namespace

// --- Layer: shapes in pixels, painted on the CPU ---------------------------------------

void Layer::add(Item item, const Vec2* points, int n) {
  item.first = static_cast<std::uint32_t>(points_.size());
  item.count = static_cast<std::uint32_t>(n);
  double top = points[0].y(), bottom = points[0].y();
  for (int k = 1; k < n; ++k) top = std::min(top, points[k].y()), bottom = std::max(bottom, points[k].y());
  item.top = static_cast<float>(top - item.radius - 1);
  item.bottom = static_cast<float>(bottom + item.radius + 1);
  items_.push_back(item);
  points_.insert(points_.end(), points, points + n);
}

void Layer::polygon(const Vec2* corners, int n, Rgb8 color, double alpha) {
  if (n >= 3) add({Item::Kind::polygon, color, static_cast<float>(alpha), 0, 0, 0, 0, 0}, corners, n);
}

void Layer::disc(const Vec2& center, double r, Rgb8 color, double alpha) {
  add({Item::Kind::disc, color, static_cast<float>(alpha), 0, 0, static_cast<float>(r), 0, 0}, &center, 1);
}

void Layer::line(const Vec2& a, const Vec2& b, double width, Rgb8 color, double alpha) {
  if (width <= 1.5) {
    const Vec2 ends[2] = {a, b};
    add({Item::Kind::line, color, static_cast<float>(alpha), 0, 0, 0, 0, 0}, ends, 2);
    return;
  }
  const Vec2 d = b - a;
  const double len = d.norm();
  if (len <= 0) return;
  const Vec2 n = Vec2(-d.y(), d.x()) * (width / 2 / len);
  const Vec2 q[4] = {a + n, b + n, b - n, a - n};
  polygon(q, 4, color, alpha);
}

void Layer::paint(Image& img, const Vec2& offset, const Box& clip) const {
  std::vector<Vec2> corners;
  for (const Item& it : items_) {
    if (it.bottom + offset.y() < clip.y0 || it.top + offset.y() >= clip.y1) continue;
    const Vec2* p = points_.data() + it.first;
    switch (it.kind) {
      case Item::Kind::polygon:
        corners.assign(p, p + it.count);
        for (Vec2& c : corners) c += offset;
        fill_convex(img, corners.data(), static_cast<int>(corners.size()), it.color, it.alpha, clip);
        break;
      case Item::Kind::disc:
        fill_disc(img, p->x() + offset.x(), p->y() + offset.y(), it.radius, it.color, it.alpha, clip);
        break;
      case Item::Kind::line: draw_line(img, p[0] + offset, p[1] + offset, it.color, it.alpha, clip); break;
    }
  }
}

void Layer::clear() {
  items_.clear();
  points_.clear();
}

// --- compose: a frame's pixels, on any thread ------------------------------------------

void compose(const Frame& f, Image& out) { compose(f, out, 0, f.height); }

void compose(const Frame& f, Image& out, int y0, int y1) {
  y0 = std::max(0, y0);
  y1 = std::min(f.height, y1);
  const Rgb8 bg = rgb(SceneRenderer::kBackground);
  const Image& base = f.base->image;
  // The static layer's window, row by row; where the window leaves it (far past the floor),
  // the background.
  const int x_lo = std::clamp(-f.dx, 0, f.map_width), x_hi = std::clamp(base.width - f.dx, x_lo, f.map_width);
  for (int y = y0; y < y1; ++y) {
    const int sy = y + f.dy;
    if (sy < 0 || sy >= base.height || x_lo == x_hi) {
      fill_rect(out, 0, y, f.map_width, y + 1, bg);
      continue;
    }
    if (x_lo > 0) fill_rect(out, 0, y, x_lo, y + 1, bg);
    std::memcpy(out.pixel(x_lo, y), base.pixel(x_lo + f.dx, sy), 4 * static_cast<std::size_t>(x_hi - x_lo));
    if (x_hi < f.map_width) fill_rect(out, x_hi, y, f.map_width, y + 1, bg);
  }
  f.layer.paint(out, {0, 0}, {0, y0, f.map_width, y1});
  const Box& b = f.inset;
  if (b.width() > 0 && f.inset_base && b.y0 - 2 < y1 && b.y1 + 2 > y0) {
    fill_rect(out, b.x0 - 2, std::max(y0, b.y0 - 2), b.x1 + 2, std::min(y1, b.y1 + 2), {242, 242, 242});
    const Image& small = f.inset_base->image;
    for (int y = std::max(y0, b.y0); y < std::min({y1, b.y1, b.y0 + small.height}); ++y)
      std::memcpy(out.pixel(b.x0, y), small.pixel(0, y - b.y0),
                  4 * static_cast<std::size_t>(std::min(b.width(), small.width)));
    f.inset_layer.paint(out, {static_cast<double>(b.x0), static_cast<double>(b.y0)},
                        {b.x0, std::max(y0, b.y0), b.x1, std::min(y1, b.y1)});
  }
}

// --- SceneRenderer ----------------------------------------------------------------------

SceneRenderer::SceneRenderer(View view) : view_(view), gl_(view.map_width, view.height) {}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::set_view(const View& v) {
  if (v.width != view_.width || v.height != view_.height || v.map_width != view_.map_width)
    throw RenderError("a camera must keep the frame's size");
  view_ = v;
}

// The static world into one GL frame: cleared to the floor, the margins round the floor in
// the background colour, wet floors, walls and furniture.
void SceneRenderer::gl_static(const engine::World& world, const View& v) {
  gl_.bind(tile_);
  glViewport(0, 0, v.map_width, v.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double w = v.map_width / v.px_per_m, h = v.height / v.px_per_m, x0 = v.x0_m, y0 = v.y0_m;
  glOrtho(x0, x0 + w, y0, y0 + h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const engine::Level& L = world.level();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(kFloor[0], kFloor[1], kFloor[2], 1);
  glClear(GL_COLOR_BUFFER_BIT);
  // Alpha stays as cleared, opaque: blending a wet floor would lower it, and frames are
  // written as RGBA.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  color(kBackground);
  quad({(x0 + 0) / 2, y0 + h / 2}, {-x0, h}, 0);                                            // left of the floor
  quad({(L.size.x() + x0 + w) / 2, y0 + h / 2}, {x0 + w - L.size.x(), h}, 0);               // right
  quad({L.size.x() / 2, (y0 + 0) / 2}, {L.size.x(), -y0}, 0);                               // below
  quad({L.size.x() / 2, (L.size.y() + y0 + h) / 2}, {L.size.x(), y0 + h - L.size.y()}, 0);  // above
  color(kWet);
  for (const auto& z : world.zones) quad(z.def.rect.center(), {z.def.rect.width(), z.def.rect.height()}, 0);
  for (std::size_t i = 0; i < world.bodies.size(); ++i) {
    const engine::BodyComp& b = world.bodies.at(i);
    if (b.kind != engine::BodyKind::wall && b.kind != engine::BodyKind::furniture) continue;
    color(b.kind == engine::BodyKind::wall ? kWall : kFurniture);
    engine::body_shapes(b, shapes_);
    draw_shapes(shapes_);
  }
  gl_.finish();
}

std::shared_ptr<const StaticLayer> SceneRenderer::draw_static(const engine::World& world, const View& region) {
  std::shared_ptr<StaticLayer> out;
  for (auto& s : spare_)
    if (s.use_count() == 1) out = s;  // held by the spares alone
  if (!out) {
    out = std::make_shared<StaticLayer>();
    if (spare_.size() < 3) spare_.push_back(out);
  }
  out->view = region;
  // Every pixel is drawn over below: the buffer keeps its memory and is not cleared.
  out->image.width = region.width;
  out->image.height = region.height;
  out->image.rgba.resize(static_cast<std::size_t>(region.width) * region.height * 4);
  // In tiles the size of the GL frame, top row first.
  const int tw = gl_.width(), th = gl_.height();
  const double ppm = region.px_per_m, top_m = region.y0_m + region.height / ppm;
  for (int ty = 0; ty < region.height; ty += th)
    for (int tx = 0; tx < region.width; tx += tw) {
      View tile;
      tile.px_per_m = ppm;
      tile.width = tile.map_width = tw;
      tile.height = th;
      tile.x0_m = region.x0_m + tx / ppm;
      tile.y0_m = top_m - (ty + th) / ppm;
      gl_static(world, tile);
      const auto cols = static_cast<std::size_t>(std::min(tw, region.width - tx));
      for (int r = 0; r < std::min(th, region.height - ty); ++r)
        std::memcpy(out->image.pixel(tx, ty + r), tile_.pixel(0, r), 4 * cols);
    }
  return out;
}

namespace {
// The floor and its margin: past it a frame shows only the background, which compose()
// paints itself.
struct Span {
  double lo, hi;
};
Span clip_span(double lo, double hi, double floor_lo, double floor_hi) {
  return {std::max(lo, floor_lo), std::min(hi, floor_hi)};
}
}  // namespace

Frame SceneRenderer::frame(const engine::World& world, const Overlay& overlay) {
  Frame f;
  f.map_width = view_.map_width;
  f.height = view_.height;
  const double ppm = view_.px_per_m, margin_m = kFloorMargin_m;
  const Vec2 size = world.level().size;
  // What of the view the static layer must hold: the view within the floor and its margin.
  const Span need_x = clip_span(view_.x0_m, view_.x0_m + view_.map_width / ppm, -margin_m, size.x() + margin_m);
  const Span need_y = clip_span(view_.y0_m, view_.y0_m + view_.height / ppm, -margin_m, size.y() + margin_m);
  auto holds = [&](const StaticLayer& b) {
    const double bx1 = b.view.x0_m + b.view.width / ppm, by1 = b.view.y0_m + b.view.height / ppm, eps = 1.0 / ppm;
    return b.view.px_per_m == ppm && need_x.lo >= b.view.x0_m - eps && need_x.hi <= bx1 + eps &&
           need_y.lo >= b.view.y0_m - eps && need_y.hi <= by1 + eps;
  };
  if (!base_ || !holds(*base_)) {
    // A new static layer: the whole floor and its margin where that is at most
    // kWholeFloorPixels, drawn once; on a larger floor the view and up to half of it more on
    // every side (at most 1,024 pixels), so that a camera that follows Edi draws it again
    // only after some metres.
    const double floor_px = (size.x() + 2 * margin_m) * ppm * (size.y() + 2 * margin_m) * ppm;
    const bool whole = floor_px <= kWholeFloorPixels;
    const double gx = whole ? size.x() + 2 * margin_m : std::min(view_.map_width / 2.0, 1024.0) / ppm;
    const double gy = whole ? size.y() + 2 * margin_m : std::min(view_.height / 2.0, 1024.0) / ppm;
    const Span rx = clip_span(view_.x0_m - gx, view_.x0_m + view_.map_width / ppm + gx, -margin_m, size.x() + margin_m);
    const Span ry = clip_span(view_.y0_m - gy, view_.y0_m + view_.height / ppm + gy, -margin_m, size.y() + margin_m);
    View region;
    region.px_per_m = ppm;
    region.x0_m = rx.lo;
    region.y0_m = ry.lo;
    region.width = region.map_width = std::max(1, static_cast<int>(std::ceil((rx.hi - rx.lo) * ppm)) + 1);
    region.height = std::max(1, static_cast<int>(std::ceil((ry.hi - ry.lo) * ppm)) + 1);
    base_ = draw_static(world, region);
  }
  // The camera onto the static layer's pixels: whole-pixel offsets, so the two agree.
  const View& bv = base_->view;
  const double base_top = bv.y0_m + bv.height / ppm;
  f.dx = static_cast<int>(std::lround((view_.x0_m - bv.x0_m) * ppm));
  f.dy = static_cast<int>(std::lround((base_top - (view_.y0_m + view_.height / ppm)) * ppm));
  view_.x0_m = bv.x0_m + f.dx / ppm;
  view_.y0_m = base_top - f.dy / ppm - view_.height / ppm;
  f.base = base_;
  draw_bodies(world, view_, f.layer);
  draw_mind(world, overlay, f.layer);
  if (overlay.inset.width() > 0) {
    View iv = overlay.inset_view;
    iv.width = iv.map_width = overlay.inset.width();
    iv.height = overlay.inset.height();
    if (!inset_base_ || inset_base_->view.px_per_m != iv.px_per_m || inset_base_->view.width != iv.width ||
        inset_base_->view.height != iv.height)
      inset_base_ = draw_static(world, iv);
    f.inset_base = inset_base_;
    f.inset = overlay.inset;
    draw_bodies(world, iv, f.inset_layer);
    // Edi large enough to see, and the rectangle the camera shows.
    f.inset_layer.disc(iv.to_pixel(world.robot_pose().position()),
                       std::max(3.0, world.level().robot.radius_m * iv.px_per_m), rgb(kEdi));
    const Vec2 lo{view_.x0_m, view_.y0_m}, hi{view_.x0_m + view_.map_width / ppm, view_.y0_m + view_.height / ppm};
    const auto c = box_px(iv, lo, hi);
    for (int k = 0; k < 4; ++k) f.inset_layer.line(c[k], c[(k + 1) % 4], 2, {230, 26, 26});
  }
  return f;
}

// What moves of the world: doors (a leaf that shuts), carts, people.
void SceneRenderer::draw_bodies(const engine::World& world, const View& v, Layer& layer) {
  std::array<Vec2, 8> px{};
  for (std::size_t i = 0; i < world.bodies.size(); ++i) {
    const engine::BodyComp& b = world.bodies.at(i);
    Rgba c{};
    switch (b.kind) {
      case engine::BodyKind::wall:
      case engine::BodyKind::furniture:
      case engine::BodyKind::robot: continue;  // static layer; Edi last, over everything
      case engine::BodyKind::door: c = engine::body_solid(b) ? kDoorClosed : kDoorOpen; break;
      case engine::BodyKind::cart: c = kCart; break;
      case engine::BodyKind::person: c = kPerson; break;
    }
    engine::body_shapes(b, shapes_);
    for (const auto& shape : shapes_) {
      if (shape.circle) {
        layer.disc(v.to_pixel(shape.center), shape.radius_m * v.px_per_m, rgb(c), c[3]);
        continue;
      }
      for (int k = 0; k < shape.corner_count; ++k)
        px[static_cast<std::size_t>(k)] = v.to_pixel(shape.corners[static_cast<std::size_t>(k)]);
      layer.polygon(px.data(), shape.corner_count, rgb(c), c[3]);
    }
  }
}

void SceneRenderer::draw_mind(const engine::World& world, const Overlay& overlay, Layer& layer) {
  const View& v = view_;
  const double ppm = v.px_per_m;
  const Pose2 truth = world.robot_pose();
  const auto* host = world.minds.find(world.robot());
  const edi::Mind* mind = host ? host->mind.get() : nullptr;
  const std::optional<GridView> grid = mind ? mind->occupancy_grid() : std::nullopt;
  if (overlay.mind && grid) {
    // The occupancy grid, faintly, in the mind's frame (drawn as if that were the world's):
    // a row's neighbouring cells of the same shade (tenths) are one rectangle.
    const GridView& g = *grid;
    const int n = g.cells;
    const double cm = g.cell_m;
    const Vec2 o = g.origin;
    auto shade = [&](int i, int j) {
      const float val = g.values[static_cast<std::size_t>(j) * n + i];
      return val < 0.15f ? 0 : static_cast<int>(std::lround(10 * val));
    };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n;) {
        const int q = shade(i, j);
        int end = i + 1;
        while (end < n && shade(end, j) == q) ++end;
        if (q > 0) {
          const auto c = box_px(v, {o.x() + i * cm, o.y() + j * cm}, {o.x() + end * cm, o.y() + (j + 1) * cm});
          layer.polygon(c.data(), 4, {51, 51, 77}, 0.035 * q);
        }
        i = end;
      }
  }
  if (overlay.sonar) {
    // Cones with an echo filled to the echo, cones without one as their two edges, the
    // echoes as dots.
    const auto& s = world.sonars.get(world.robot());
    auto edge = [&](const edi::SonarReading& r, double side) {
      const Vec2 mount = truth.position() + rotate({r.mount_x_m, r.mount_y_m}, truth.theta_rad);
      const double a = truth.theta_rad + r.angle_rad + side * s.def.cone_rad / 2;
      return std::pair<Vec2, Vec2>{mount, mount + r.range_m * unit(a)};
    };
    for (const auto& r : s.latest) {
      const auto [m, e0] = edge(r, -1);
      const Vec2 e1 = edge(r, 1).second;
      if (r.has_echo()) {
        const Vec2 cone[3] = {v.to_pixel(m), v.to_pixel(e0), v.to_pixel(e1)};
        layer.polygon(cone, 3, {255, 217, 51}, 0.18);
      } else {
        layer.line(v.to_pixel(m), v.to_pixel(e0), 1, {255, 217, 51}, 0.3);
        layer.line(v.to_pixel(m), v.to_pixel(e1), 1, {255, 217, 51}, 0.3);
      }
    }
    for (const auto& r : s.latest)
      if (r.has_echo()) {
        const Vec2 mount = truth.position() + rotate({r.mount_x_m, r.mount_y_m}, truth.theta_rad);
        const double a = truth.theta_rad + r.angle_rad;
        layer.disc(v.to_pixel(mount + r.range_m * unit(a)), std::max(1.2, 0.035 * ppm), {217, 26, 26});
      }
  }
  if (overlay.mind && mind) {
    const Pose2 est = mind->view().estimate;
    // Descriptors as double lines (Fig. 5): a corridor's two walls as the mind places them.
    for (const auto& c : mind->seen_corridors()) {
      const Vec2 dir = unit(c.axis_rad), n = left_normal(dir);
      const double half_len = std::max(c.area.width(), c.area.height()) / 2;
      const Vec2 mid = c.point + dir * dir.dot(c.area.center() - c.point);
      for (double side : {-1.0, 1.0}) {
        const Vec2 e = mid + side * n * (c.width_m / 2);
        layer.line(v.to_pixel(e - dir * half_len), v.to_pixel(e + dir * half_len), 2, {26, 140, 64},
                   0.5 + 0.5 * c.degree);
      }
    }
    for (const auto& d : mind->seen_doors()) {
      const Vec2 dir = unit(d.wall_angle_rad), n = left_normal(dir);
      for (double side : {-1.0, 1.0}) {
        const Vec2 jamb = d.center + side * dir * (d.width_m / 2);
        layer.line(v.to_pixel(jamb - n * 0.3), v.to_pixel(jamb + n * 0.3), 2, {26, 140, 64}, 0.5 + 0.5 * d.degree);
      }
    }
    // Walls it perceives now, placed through its own pose estimate.
    for (const Segment& w : mind->seen_walls())
      layer.line(v.to_pixel(est.position() + rotate(w.a, est.theta_rad)),
                 v.to_pixel(est.position() + rotate(w.b, est.theta_rad)), 3, {0, 153, 230}, 0.9);
    // The fuzzy location (Figs. 12-13): its core as an ellipse, and a cone for the heading.
    const auto& loc = mind->view().location;
    if (loc.present && !loc.vacuous) {
      const Vec2 c = loc.pose.position();
      const double rx = std::max(0.05, loc.half_x_m), ry = std::max(0.05, loc.half_y_m);
      std::array<Vec2, 40> ellipse{};
      for (int i = 0; i < 40; ++i) {
        const double a = 2 * std::numbers::pi * i / 40;
        ellipse[static_cast<std::size_t>(i)] = v.to_pixel({c.x() + rx * std::cos(a), c.y() + ry * std::sin(a)});
      }
      layer.polygon(ellipse.data(), 40, {242, 115, 13}, 0.25);
      const double half = std::max(deg_to_rad(2.0), loc.half_theta_rad), len = 0.8;
      for (double side : {-1.0, 1.0}) {
        const double a = loc.pose.theta_rad + side * half;
        layer.line(v.to_pixel(c), v.to_pixel(c + len * unit(a)), 2, {242, 115, 13}, 0.9);
      }
    }
  }
  // The trajectory, a dot a second (Fig. 6), not under Edi.
  const double r = world.level().robot.radius_m;
  if (overlay.trail)
    for (const Vec2& p : *overlay.trail)
      if ((p - truth.position()).norm() > r) layer.disc(v.to_pixel(p), std::max(1.2, 0.04 * ppm), {26, 26, 26}, 0.8);
  if (!overlay.robot) return;
  // Edi: purple, with its heading.
  layer.disc(v.to_pixel(truth.position()), r * ppm, rgb(kEdi));
  layer.line(v.to_pixel(truth.position()), v.to_pixel(truth.position() + rotate({r, 0}, truth.theta_rad)), 3,
             {255, 255, 255});
}

Image SceneRenderer::draw(const engine::World& world, const Overlay& overlay) {
  Image img;
  draw_into(img, world, overlay);
  return img;
}

void SceneRenderer::draw_into(Image& img, const engine::World& world, const Overlay& overlay) {
  if (img.width != view_.width || img.height != view_.height) img = Image(view_.width, view_.height);
  compose(frame(world, overlay), img);
}

Image SceneRenderer::draw_level(const engine::World& world, const edi::PriorMap& map) {
  Overlay o;
  o.sonar = false;
  o.mind = false;
  Frame f = frame(world, o);
  // The prior map, dashed, where it differs from the truth.
  const View& v = view_;
  const Rgb8 blue = rgb(kMap);
  auto dashed = [&](const Vec2& a, const Vec2& b, double dash_m) {
    const double len = (b - a).norm();
    if (len <= 0) return;
    const Vec2 d = (b - a) / len;
    for (double t = 0; t < len; t += 2 * dash_m)
      f.layer.line(v.to_pixel(a + t * d), v.to_pixel(a + std::min(len, t + dash_m) * d), 2, blue, kMap[3]);
  };
  const engine::Level& L = world.level();
  std::vector<std::pair<Vec2, Vec2>> truth;
  for (const auto& w : L.walls)
    for (const auto& s : engine::wall_segments(w)) truth.push_back(s);
  auto differs = [&](const Vec2& a, const Vec2& b) {
    for (const auto& [ta, tb] : truth)
      if (((a - ta).norm() < 0.02 && (b - tb).norm() < 0.02) || ((a - tb).norm() < 0.02 && (b - ta).norm() < 0.02))
        return false;
    return true;
  };
  for (const auto& w : map.walls)
    if (differs(w.a, w.b)) dashed(w.a, w.b, 0.25);
  for (const auto& d : map.doors) {
    const engine::DoorDef* real = nullptr;
    for (const auto& t : L.doors)
      if (t.id == d.id) real = &t;
    const bool moved = !real || (real->at - d.at).norm() > 0.02;
    const bool state = real && real->state != d.state;
    if (!moved && !state && d.position_known) continue;
    const Vec2 dir = unit(d.wall_angle_rad), n = left_normal(dir);
    const Vec2 a = d.at - dir * (d.width_m / 2), b = d.at + dir * (d.width_m / 2);
    dashed(a + n * 0.15, b + n * 0.15, 0.1);
    dashed(a - n * 0.15, b - n * 0.15, 0.1);
  }
  for (const auto& fu : map.furniture) {
    if (fu.circle) {
      f.layer.disc(v.to_pixel(fu.center), fu.radius_m * v.px_per_m, blue, 0.3);
      continue;
    }
    Vec2 c[4];
    const auto corners = box_corners(fu.center, fu.size, fu.angle_rad);
    for (int k = 0; k < 4; ++k) c[k] = v.to_pixel(corners[static_cast<std::size_t>(k)]);
    f.layer.polygon(c, 4, blue, 0.3);
  }
  Image img(view_.width, view_.height);
  compose(f, img);
  return img;
}

}  // namespace edi::render
