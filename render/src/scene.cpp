#include "edi/render/scene.hpp"

#include "edi/behaviors/descriptors.hpp"
#include "edi/behaviors/features.hpp"
#include "edi/behaviors/sensing_memory.hpp"
#include "edi/engine/level_geometry.hpp"
#include "edi/render/canvas.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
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
void color(float r, float g, float b, float a) { color(Rgba{r, g, b, a}); }

void quad(const Vec2& center, const Vec2& size, double angle) {
  const Vec2 hx = rotate({size.x() / 2, 0}, angle), hy = rotate({0, size.y() / 2}, angle);
  glBegin(GL_QUADS);
  const Vec2 corners[4] = {center - hx - hy, center + hx - hy, center + hx + hy, center - hx + hy};
  for (const Vec2& p : corners) glVertex2d(p.x(), p.y());
  glEnd();
}

// Small discs in one batch of triangles (immediate mode costs per call).
void discs(const std::vector<Vec2>& centers, double r, int segments) {
  glBegin(GL_TRIANGLES);
  for (const Vec2& c : centers)
    for (int i = 0; i < segments; ++i) {
      const double a0 = 2 * std::numbers::pi * i / segments, a1 = 2 * std::numbers::pi * (i + 1) / segments;
      glVertex2d(c.x(), c.y());
      glVertex2d(c.x() + r * std::cos(a0), c.y() + r * std::sin(a0));
      glVertex2d(c.x() + r * std::cos(a1), c.y() + r * std::sin(a1));
    }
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

void segment(const Vec2& a, const Vec2& b, double width_px) {
  glLineWidth(static_cast<float>(width_px));
  glBegin(GL_LINES);
  glVertex2d(a.x(), a.y());
  glVertex2d(b.x(), b.y());
  glEnd();
}

void dashed(const Vec2& a, const Vec2& b, double dash_m, double width_px) {
  const double len = (b - a).norm();
  if (len <= 0) return;
  const Vec2 d = (b - a) / len;
  for (double t = 0; t < len; t += 2 * dash_m) segment(a + t * d, a + std::min(len, t + dash_m) * d, width_px);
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
  const double margin_m = 0.5;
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
  const double margin_m = 0.5;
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
  const double margin_m = 0.5;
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

// The GL frame is the map only: the HUD panel right of it is painted on the CPU, so
// llvmpipe neither clears nor reads it back.
SceneRenderer::SceneRenderer(View view) : view_(view), gl_(view.map_width, view.height) {}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::set_view(const View& v) {
  if (v.width != view_.width || v.height != view_.height || v.map_width != view_.map_width)
    throw RenderError("a camera must keep the frame's size");
  view_ = v;
}

void SceneRenderer::begin_frame(Image& target) {
  gl_.bind(target, view_.width);
  glViewport(0, 0, view_.map_width, view_.height);
  glClearColor(kBackground[0], kBackground[1], kBackground[2], 1);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(view_.x0_m, view_.x0_m + view_.map_width / view_.px_per_m, view_.y0_m,
          view_.y0_m + view_.height / view_.px_per_m, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void SceneRenderer::draw_world(const engine::World& world, const View& v) {
  const engine::Level& L = world.level();
  // The floor is most of the picture: clear to it, and paint the margins around it.
  glClearColor(kFloor[0], kFloor[1], kFloor[2], 1);
  glClear(GL_COLOR_BUFFER_BIT);
  color(kBackground);
  const double w = v.map_width / v.px_per_m, h = v.height / v.px_per_m, x0 = v.x0_m, y0 = v.y0_m;
  quad({(x0 + 0) / 2, y0 + h / 2}, {-x0, h}, 0);                                            // left of the floor
  quad({(L.size.x() + x0 + w) / 2, y0 + h / 2}, {x0 + w - L.size.x(), h}, 0);               // right
  quad({L.size.x() / 2, (y0 + 0) / 2}, {L.size.x(), -y0}, 0);                               // below
  quad({L.size.x() / 2, (L.size.y() + y0 + h) / 2}, {L.size.x(), y0 + h - L.size.y()}, 0);  // above
  color(kWet);
  for (const auto& z : world.zones) quad(z.def.rect.center(), {z.def.rect.width(), z.def.rect.height()}, 0);
  for (std::size_t i = 0; i < world.bodies.size(); ++i) {
    const engine::BodyComp& b = world.bodies.at(i);
    switch (b.kind) {
      case engine::BodyKind::wall: color(kWall); break;
      case engine::BodyKind::door: color(engine::body_solid(b) ? kDoorClosed : kDoorOpen); break;
      case engine::BodyKind::furniture: color(kFurniture); break;
      case engine::BodyKind::cart: color(kCart); break;
      case engine::BodyKind::person: color(kPerson); break;
      case engine::BodyKind::robot: continue;  // drawn last, over everything
    }
    engine::body_shapes(b, shapes_);
    draw_shapes(shapes_);
  }
}

void SceneRenderer::draw_mind(const engine::World& world, const Overlay& overlay, CpuLayer& layer) {
  const Pose2 truth = world.robot_pose();
  const auto* host = world.minds.find(world.robot());
  const behaviors::Mind* mind = host ? host->mind.get() : nullptr;
  const behaviors::OccupancyGrid* grid = mind ? mind->occupancy() : nullptr;
  if (overlay.mind && grid) {
    // The occupancy grid, faintly, in the mind's frame (drawn as if that were the world's):
    // the occupied cells, a few hundred, as one batch of quads. (A texture over the whole
    // grid cost llvmpipe a blended fragment per pixel of 10 m square, mostly empty.)
    const auto& g = *grid;
    const int n = g.def().cells;
    const double cm = g.def().cell_m;
    const Vec2 o = g.origin();
    // A row's neighbouring cells of the same shade (tenths) are one quad: a wall seen is a
    // line of cells, and llvmpipe's cost is mostly per primitive.
    auto shade = [&](int i, int j) {
      const float v = g.cells()[static_cast<std::size_t>(j) * n + i];
      return v < 0.15f ? 0 : static_cast<int>(std::lround(10 * v));
    };
    glEnable(GL_BLEND);
    glBegin(GL_QUADS);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n;) {
        const int q = shade(i, j);
        int end = i + 1;
        while (end < n && shade(end, j) == q) ++end;
        if (q > 0) {
          glColor4f(0.2f, 0.2f, 0.3f, 0.035f * static_cast<float>(q));
          const double x0 = o.x() + i * cm, x1 = o.x() + end * cm, y = o.y() + j * cm;
          glVertex2d(x0, y), glVertex2d(x1, y), glVertex2d(x1, y + cm), glVertex2d(x0, y + cm);
        }
        i = end;
      }
    glEnd();
  }
  if (overlay.sonar) {
    // Cones with an echo filled, to the echo (on the CPU: see CpuLayer); cones without one
    // as their two edges (a filled cone five metres long, sixteen times, was most of a
    // close-up frame's blending); the echoes as dots. One batch each.
    const auto& s = world.sonars.get(world.robot());
    auto edge = [&](const behaviors::SonarReading& r, double side) {
      const Vec2 mount = truth.position() + rotate({r.mount_x_m, r.mount_y_m}, truth.theta_rad);
      const double a = truth.theta_rad + r.angle_rad + side * s.def.cone_rad / 2;
      return std::pair<Vec2, Vec2>{mount, mount + r.range_m * Vec2(std::cos(a), std::sin(a))};
    };
    for (const auto& r : s.latest)
      if (r.has_echo()) {
        const auto [m, e0] = edge(r, -1);
        layer.cones.push_back({view_.to_pixel(m), view_.to_pixel(e0), view_.to_pixel(edge(r, 1).second)});
      }
    color(1.0f, 0.85f, 0.2f, 0.3f);
    glLineWidth(1);
    glBegin(GL_LINES);
    for (const auto& r : s.latest)
      if (!r.has_echo())
        for (double side : {-1.0, 1.0}) {
          const auto [m, e] = edge(r, side);
          glVertex2d(m.x(), m.y()), glVertex2d(e.x(), e.y());
        }
    glEnd();
    std::vector<Vec2> echoes;
    for (const auto& r : s.latest)
      if (r.has_echo()) {
        const Vec2 mount = truth.position() + rotate({r.mount_x_m, r.mount_y_m}, truth.theta_rad);
        const double a = truth.theta_rad + r.angle_rad;
        echoes.push_back(mount + r.range_m * Vec2(std::cos(a), std::sin(a)));
      }
    color(0.85f, 0.1f, 0.1f, 1);
    discs(echoes, 0.035, 8);
  }
  if (overlay.mind && mind) {
    const Pose2 est = mind->view().estimate;
    // Descriptors as double lines (Fig. 5): a corridor's two walls as the mind places them.
    const behaviors::Descriptors* descriptors = mind->descriptors();
    if (descriptors) {
      for (const auto& c : descriptors->corridors()) {
        const Vec2 dir{std::cos(c.axis_rad), std::sin(c.axis_rad)}, n{-dir.y(), dir.x()};
        const double half_len = std::max(c.area.width(), c.area.height()) / 2;
        const Vec2 mid = c.point + dir * dir.dot(c.area.center() - c.point);
        color(0.1f, 0.55f, 0.25f, 0.5f + 0.5f * static_cast<float>(c.anchor.degree));
        for (double side : {-1.0, 1.0}) {
          const Vec2 edge = mid + side * n * (c.width_m / 2);
          segment(edge - dir * half_len, edge + dir * half_len, 2);
        }
      }
      for (const auto& d : descriptors->doors()) {
        const Vec2 dir{std::cos(d.wall_angle_rad), std::sin(d.wall_angle_rad)}, n{-dir.y(), dir.x()};
        color(0.1f, 0.55f, 0.25f, 0.5f + 0.5f * static_cast<float>(d.anchor.degree));
        for (double side : {-1.0, 1.0}) {
          const Vec2 jamb = d.center + side * dir * (d.width_m / 2);
          segment(jamb - n * 0.3, jamb + n * 0.3, 2);
        }
      }
    }
    // Walls it perceives now, placed through its own pose estimate.
    color(0.0f, 0.6f, 0.9f, 0.9f);
    if (const behaviors::Percepts* percepts = mind->percepts())
      for (const auto& w : percepts->walls)
        segment(est.position() + rotate(w.a, est.theta_rad), est.position() + rotate(w.b, est.theta_rad), 3);
    // The fuzzy location (Figs. 12-13): its core as an ellipse, and a cone for the heading.
    const auto& loc = mind->view().location;
    if (loc.present && !loc.vacuous) {
      const Vec2 c = loc.pose.position();
      const double rx = std::max(0.05, loc.half_x_m), ry = std::max(0.05, loc.half_y_m);
      color(0.95f, 0.45f, 0.05f, 0.25f);
      glBegin(GL_TRIANGLE_FAN);
      glVertex2d(c.x(), c.y());
      for (int i = 0; i <= 40; ++i) {
        const double a = 2 * std::numbers::pi * i / 40;
        glVertex2d(c.x() + rx * std::cos(a), c.y() + ry * std::sin(a));
      }
      glEnd();
      color(0.95f, 0.45f, 0.05f, 0.9f);
      const double half = std::max(deg_to_rad(2.0), loc.half_theta_rad), len = 0.8;
      segment(c, c + len * Vec2(std::cos(loc.pose.theta_rad - half), std::sin(loc.pose.theta_rad - half)), 2);
      segment(c, c + len * Vec2(std::cos(loc.pose.theta_rad + half), std::sin(loc.pose.theta_rad + half)), 2);
    }
  }
  if (!overlay.robot) return;
  // Edi: purple, with its heading.
  color(kEdi);
  disc(truth.position(), world.level().robot.radius_m);
  color(1, 1, 1, 1);
  segment(truth.position(), truth.position() + rotate({world.level().robot.radius_m, 0}, truth.theta_rad), 3);
}

Image SceneRenderer::draw(const engine::World& world, const Overlay& overlay) {
  Image img;
  draw_into(img, world, overlay);
  return img;
}

void SceneRenderer::draw_into(Image& img, const engine::World& world, const Overlay& overlay) {
  draw_gl(img, world, overlay).paint(img);
}

CpuLayer SceneRenderer::draw_gl(Image& img, const engine::World& world, const Overlay& overlay) {
  CpuLayer layer;
  begin_frame(img);
  draw_world(world, view_);
  draw_mind(world, overlay, layer);
  if (overlay.inset.width() > 0) draw_inset(world, overlay);
  gl_.finish();
  if (overlay.inset.width() > 0) {
    // The cones and dots are painted later, over the whole map: the inset's pixels go back
    // over them.
    const Box& b = overlay.inset;
    layer.keep = {std::max(0, b.x0 - 2), std::max(0, b.y0 - 2), std::min(view_.map_width, b.x1 + 2),
                  std::min(view_.height, b.y1 + 2)};
    const auto row = static_cast<std::size_t>(4 * layer.keep.width());
    layer.kept.resize(row * static_cast<std::size_t>(layer.keep.height()));
    for (int y = layer.keep.y0; y < layer.keep.y1; ++y)
      std::copy_n(img.pixel(layer.keep.x0, y), row,
                  layer.kept.data() + row * static_cast<std::size_t>(y - layer.keep.y0));
  }
  // The trajectory, one dot a second (Fig. 6), a few pixels each: painted on the finished
  // image, where a dot costs a few pixel writes instead of llvmpipe's setup of a primitive,
  // which late in a long episode (900 dots) doubled the cost of a frame.
  if (overlay.trail) {
    const Vec2 robot = world.robot_pose().position();
    const double r = world.level().robot.radius_m;
    layer.dot_radius_px = std::max(1.2, 0.04 * view_.px_per_m);
    for (const Vec2& p : *overlay.trail)
      if ((p - robot).norm() > r) layer.dots.push_back(view_.to_pixel(p));
  }
  return layer;
}

// The whole floor in a corner, under a frame: the same world drawn again into a viewport of
// its own (GL's y runs up from the image's bottom row), Edi as a disc large enough to see,
// and the follow camera's rectangle.
void SceneRenderer::draw_inset(const engine::World& world, const Overlay& overlay) {
  const Box& b = overlay.inset;
  const View& iv = overlay.inset_view;
  const int gl_y = view_.height - b.y1;
  glEnable(GL_SCISSOR_TEST);
  glViewport(b.x0 - 2, gl_y - 2, b.width() + 4, b.height() + 4);  // a 2-px frame round it
  glScissor(b.x0 - 2, gl_y - 2, b.width() + 4, b.height() + 4);
  glClearColor(0.95f, 0.95f, 0.95f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glViewport(b.x0, gl_y, b.width(), b.height());
  glScissor(b.x0, gl_y, b.width(), b.height());
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(iv.x0_m, iv.x0_m + b.width() / iv.px_per_m, iv.y0_m, iv.y0_m + b.height() / iv.px_per_m, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  draw_world(world, View{iv.x0_m, iv.y0_m, iv.px_per_m, b.width(), b.height(), b.width()});
  color(kEdi);
  disc(world.robot_pose().position(), std::max(world.level().robot.radius_m, 3.0 / iv.px_per_m), 16);
  color(0.9f, 0.1f, 0.1f, 1);
  glLineWidth(2);
  const double x0 = view_.x0_m, y0 = view_.y0_m, x1 = x0 + view_.map_width / view_.px_per_m,
               y1 = y0 + view_.height / view_.px_per_m;
  glBegin(GL_LINE_LOOP);
  glVertex2d(x0, y0), glVertex2d(x1, y0), glVertex2d(x1, y1), glVertex2d(x0, y1);
  glEnd();
  glDisable(GL_SCISSOR_TEST);
}

void CpuLayer::paint(Image& img) const {
  for (const auto& c : cones) fill_triangle(img, c[0], c[1], c[2], {255, 217, 51}, 0.18);
  for (const Vec2& q : dots) fill_disc(img, q.x(), q.y(), dot_radius_px, {26, 26, 26}, 0.8);
  const auto row = static_cast<std::size_t>(4 * keep.width());
  for (int y = keep.y0; y < keep.y1 && !kept.empty(); ++y)
    std::copy_n(kept.data() + row * static_cast<std::size_t>(y - keep.y0), row, img.pixel(keep.x0, y));
}

Image SceneRenderer::draw_level(const engine::World& world, const behaviors::PriorMap& map) {
  Image img;
  begin_frame(img);
  draw_world(world, view_);
  color(kEdi);
  const Pose2 r = world.robot_pose();
  disc(r.position(), world.level().robot.radius_m);
  color(1, 1, 1, 1);
  segment(r.position(), r.position() + rotate({world.level().robot.radius_m, 0}, r.theta_rad), 3);
  // The prior map, dashed, where it differs from the truth.
  color(kMap);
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
    if (differs(w.a, w.b)) dashed(w.a, w.b, 0.25, 2);
  for (const auto& d : map.doors) {
    const engine::DoorDef* real = nullptr;
    for (const auto& t : L.doors)
      if (t.id == d.id) real = &t;
    const bool moved = !real || (real->at - d.at).norm() > 0.02;
    const bool state = real && real->state != d.state;
    if (!moved && !state && d.position_known) continue;
    const Vec2 dir{std::cos(d.wall_angle_rad), std::sin(d.wall_angle_rad)}, n{-dir.y(), dir.x()};
    const Vec2 a = d.at - dir * (d.width_m / 2), b = d.at + dir * (d.width_m / 2);
    dashed(a + n * 0.15, b + n * 0.15, 0.1, 2);
    dashed(a - n * 0.15, b - n * 0.15, 0.1, 2);
  }
  for (const auto& f : map.furniture) {
    color(kMap[0], kMap[1], kMap[2], 0.3f);
    if (f.circle)
      disc(f.center, f.radius_m);
    else
      quad(f.center, f.size, f.angle_rad);
  }
  gl_.finish();
  return img;
}

}  // namespace edi::render
