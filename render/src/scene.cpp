#include "edi/render/scene.hpp"

#include "edi/behaviors/fuzzy_mind.hpp"
#include "edi/engine/level_geometry.hpp"

#include <GL/gl.h>

#include <cmath>
#include <numbers>

namespace edi::render {
namespace {

void color(const Rgba& c) { glColor4f(c[0], c[1], c[2], c[3]); }

void quad(const Vec2& center, const Vec2& size, double angle) {
  const Vec2 hx = rotate({size.x() / 2, 0}, angle), hy = rotate({0, size.y() / 2}, angle);
  glBegin(GL_QUADS);
  const Vec2 corners[4] = {center - hx - hy, center + hx - hy, center + hx + hy, center - hx + hy};
  for (const Vec2& p : corners) glVertex2d(p.x(), p.y());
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

// Every fixture of a body, as it lies in the world.
void body_shapes(const b2Body* body) {
  for (const b2Fixture* f = body->GetFixtureList(); f; f = f->GetNext()) {
    const b2Transform& xf = body->GetTransform();
    if (f->GetType() == b2Shape::e_circle) {
      const auto* c = static_cast<const b2CircleShape*>(f->GetShape());
      const b2Vec2 p = b2Mul(xf, c->m_p);
      disc({p.x, p.y}, c->m_radius);
    } else if (f->GetType() == b2Shape::e_polygon) {
      const auto* poly = static_cast<const b2PolygonShape*>(f->GetShape());
      glBegin(GL_POLYGON);
      for (int i = 0; i < poly->m_count; ++i) {
        const b2Vec2 p = b2Mul(xf, poly->m_vertices[i]);
        glVertex2d(p.x, p.y);
      }
      glEnd();
    }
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

SceneRenderer::SceneRenderer(View view) : view_(view), gl_(view.width, view.height) {}

SceneRenderer::~SceneRenderer() {
  if (grid_texture_) {
    gl_.make_current();
    glDeleteTextures(1, &grid_texture_);
  }
}

unsigned SceneRenderer::grid_texture() {
  if (!grid_texture_) {
    glGenTextures(1, &grid_texture_);
    glBindTexture(GL_TEXTURE_2D, grid_texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  return grid_texture_;
}

void SceneRenderer::begin_frame() {
  gl_.make_current();
  glViewport(0, 0, view_.width, view_.height);
  glClearColor(kBackground[0], kBackground[1], kBackground[2], 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(view_.x0_m, view_.x0_m + view_.width / view_.px_per_m, view_.y0_m, view_.y0_m + view_.height / view_.px_per_m, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void SceneRenderer::draw_world(const engine::World& world) {
  const engine::Level& L = world.level();
  color(kFloor);
  quad(L.size / 2, L.size, 0);
  color(kWet);
  for (const auto& z : world.zones) quad(z.def.rect.center(), {z.def.rect.width(), z.def.rect.height()}, 0);
  for (std::size_t i = 0; i < world.bodies.size(); ++i) {
    const engine::BodyComp& b = world.bodies.at(i);
    switch (b.kind) {
      case engine::BodyKind::wall: color(kWall); break;
      case engine::BodyKind::door: color(b.body->IsEnabled() ? kDoorClosed : kDoorOpen); break;
      case engine::BodyKind::furniture: color(kFurniture); break;
      case engine::BodyKind::cart: color(kCart); break;
      case engine::BodyKind::person: color(kPerson); break;
      case engine::BodyKind::robot: continue;  // drawn last, over everything
    }
    body_shapes(b.body);
  }
}

void SceneRenderer::draw_mind(const engine::World& world, const Overlay& overlay) {
  const Pose2 truth = world.robot_pose();
  const auto* host = world.minds.find(world.robot());
  const auto* fuzzy = host ? dynamic_cast<const behaviors::FuzzyMind*>(host->mind.get()) : nullptr;
  if (overlay.mind && fuzzy) {
    // The occupancy grid, faintly, in the mind's frame (drawn as if that were the world's):
    // one texture on one quad, not a quad per cell.
    const auto& g = fuzzy->grid();
    const int n = g.def().cells;
    std::vector<unsigned char> texels(static_cast<std::size_t>(n) * n * 4);
    for (std::size_t k = 0; k < g.cells().size(); ++k) {
      const float v = g.cells()[k];
      texels[4 * k] = 51, texels[4 * k + 1] = 51, texels[4 * k + 2] = 77;
      texels[4 * k + 3] = static_cast<unsigned char>(v < 0.15f ? 0 : std::lround(255 * 0.35f * v));
    }
    glBindTexture(GL_TEXTURE_2D, grid_texture());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    glEnable(GL_TEXTURE_2D);
    glColor4f(1, 1, 1, 1);
    const Vec2 o = g.origin(), e = o + Vec2(n * g.def().cell_m, n * g.def().cell_m);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0), glVertex2d(o.x(), o.y());
    glTexCoord2f(1, 0), glVertex2d(e.x(), o.y());
    glTexCoord2f(1, 1), glVertex2d(e.x(), e.y());
    glTexCoord2f(0, 1), glVertex2d(o.x(), e.y());
    glEnd();
    glDisable(GL_TEXTURE_2D);
  }
  // The trajectory, one dot a second (Fig. 6).
  glColor4f(0.1f, 0.1f, 0.1f, 0.8f);
  if (overlay.trail)
    for (const Vec2& p : *overlay.trail) disc(p, 0.04, 8);
  if (overlay.sonar) {
    const auto& s = world.sonars.get(world.robot());
    for (const auto& r : s.latest) {
      const Vec2 mount = truth.position() + rotate({r.mount_x_m, r.mount_y_m}, truth.theta_rad);
      const double a = truth.theta_rad + r.angle_rad, half = s.def.cone_rad / 2;
      glColor4f(1.0f, 0.85f, 0.2f, r.has_echo() ? 0.18f : 0.07f);
      glBegin(GL_TRIANGLES);
      glVertex2d(mount.x(), mount.y());
      glVertex2d(mount.x() + r.range_m * std::cos(a - half), mount.y() + r.range_m * std::sin(a - half));
      glVertex2d(mount.x() + r.range_m * std::cos(a + half), mount.y() + r.range_m * std::sin(a + half));
      glEnd();
      if (r.has_echo()) {
        glColor4f(0.85f, 0.1f, 0.1f, 1);
        disc(mount + r.range_m * Vec2(std::cos(a), std::sin(a)), 0.035, 8);
      }
    }
  }
  if (overlay.mind && fuzzy) {
    const Pose2 est = fuzzy->view().estimate;
    // Descriptors as double lines (Fig. 5): a corridor's two walls as the mind places them.
    for (const auto& c : fuzzy->descriptors().corridors()) {
      const Vec2 dir{std::cos(c.axis_rad), std::sin(c.axis_rad)}, n{-dir.y(), dir.x()};
      const double half_len = std::max(c.area.width(), c.area.height()) / 2;
      const Vec2 mid = c.point + dir * dir.dot(c.area.center() - c.point);
      glColor4f(0.1f, 0.55f, 0.25f, 0.5f + 0.5f * static_cast<float>(c.anchor.degree));
      for (double side : {-1.0, 1.0}) {
        const Vec2 edge = mid + side * n * (c.width_m / 2);
        segment(edge - dir * half_len, edge + dir * half_len, 2);
      }
    }
    for (const auto& d : fuzzy->descriptors().doors()) {
      const Vec2 dir{std::cos(d.wall_angle_rad), std::sin(d.wall_angle_rad)}, n{-dir.y(), dir.x()};
      glColor4f(0.1f, 0.55f, 0.25f, 0.5f + 0.5f * static_cast<float>(d.anchor.degree));
      for (double side : {-1.0, 1.0}) {
        const Vec2 jamb = d.center + side * dir * (d.width_m / 2);
        segment(jamb - n * 0.3, jamb + n * 0.3, 2);
      }
    }
    // Walls it perceives now, placed through its own pose estimate.
    glColor4f(0.0f, 0.6f, 0.9f, 0.9f);
    for (const auto& w : fuzzy->percepts().walls)
      segment(est.position() + rotate(w.a, est.theta_rad), est.position() + rotate(w.b, est.theta_rad), 3);
  }
  if (!overlay.robot) return;
  // Edi: purple, with its heading.
  color(kEdi);
  disc(truth.position(), world.level().robot.radius_m);
  glColor4f(1, 1, 1, 1);
  segment(truth.position(), truth.position() + rotate({world.level().robot.radius_m, 0}, truth.theta_rad), 3);
}

Image SceneRenderer::draw(const engine::World& world, const Overlay& overlay) {
  begin_frame();
  draw_world(world);
  draw_mind(world, overlay);
  return gl_.read();
}

Image SceneRenderer::draw_level(const engine::World& world, const behaviors::PriorMap& map) {
  begin_frame();
  draw_world(world);
  color(kEdi);
  const Pose2 r = world.robot_pose();
  disc(r.position(), world.level().robot.radius_m);
  glColor4f(1, 1, 1, 1);
  segment(r.position(), r.position() + rotate({world.level().robot.radius_m, 0}, r.theta_rad), 3);
  // The prior map, dashed, where it differs from the truth.
  color(kMap);
  const engine::Level& L = world.level();
  std::vector<std::pair<Vec2, Vec2>> truth;
  for (const auto& w : L.walls)
    for (const auto& s : engine::wall_segments(w)) truth.push_back(s);
  auto differs = [&](const Vec2& a, const Vec2& b) {
    for (const auto& [ta, tb] : truth)
      if (((a - ta).norm() < 0.02 && (b - tb).norm() < 0.02) || ((a - tb).norm() < 0.02 && (b - ta).norm() < 0.02)) return false;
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
    glColor4f(kMap[0], kMap[1], kMap[2], 0.3f);
    if (f.circle) disc(f.center, f.radius_m);
    else quad(f.center, f.size, f.angle_rad);
  }
  return gl_.read();
}

}  // namespace edi::render
