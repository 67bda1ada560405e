#include "edi/behaviors/sensing_memory.hpp"

#include <algorithm>
#include <cmath>

namespace edi::behaviors {

void SensingMemory::update(const Perception& p) {
  // The robot moved by d (in its old frame): a point fixed in the world moves by -d.
  const auto& d = p.odometry;
  const double c = std::cos(-d.dtheta_rad), s = std::sin(-d.dtheta_rad);
  auto carry = [&](Vec2& q) {
    const Vec2 t = q - Vec2(d.dx_m, d.dy_m);
    q = {c * t.x() - s * t.y(), s * t.x() + c * t.y()};
  };
  for (Vec2& q : points_) carry(q);
  for (Segment& b : beams_) carry(b.a), carry(b.b);
  for (Vec2& o : origins_) carry(o);
  pose_ = compose(pose_, {d.dx_m, d.dy_m, d.dtheta_rad});
  for (const auto& r : p.sonar) {
    const double beam = std::abs(wrap_angle(r.angle_rad));
    if (beam < min_beam_ || beam > max_beam_) continue;
    const Vec2 mount(r.mount_x_m, r.mount_y_m), end = mount + r.range_m * unit(r.angle_rad);
    beams_.push_back({mount, end});
    if (beams_.size() > capacity_) beams_.pop_front();
    if (!r.has_echo()) continue;
    points_.push_back(end);
    origins_.push_back(mount);
    ++added_;
    if (points_.size() > capacity_) points_.pop_front(), origins_.pop_front();
  }
}

OccupancyGrid::OccupancyGrid() : OccupancyGrid(Def{}) {}

OccupancyGrid::OccupancyGrid(Def def) : def_(def), cells_(static_cast<std::size_t>(def.cells) * def.cells, 0.0f) {
  origin_ = Vec2(-def.cells * def.cell_m / 2, -def.cells * def.cell_m / 2);
}

long OccupancyGrid::index(const Vec2& p) const {
  const int i = static_cast<int>(std::floor((p.x() - origin_.x()) / def_.cell_m));
  const int j = static_cast<int>(std::floor((p.y() - origin_.y()) / def_.cell_m));
  if (i < 0 || j < 0 || i >= def_.cells || j >= def_.cells) return -1;
  return static_cast<long>(j) * def_.cells + i;
}

float* OccupancyGrid::cell(const Vec2& p) {
  const long k = index(p);
  return k < 0 ? nullptr : &cells_[static_cast<std::size_t>(k)];
}

double OccupancyGrid::at(const Vec2& p) const {
  const long k = index(p);
  return k < 0 ? 0.0 : cells_[static_cast<std::size_t>(k)];
}

void OccupancyGrid::recenter(const Vec2& center) {
  // Shift by whole cells so that cells keep their place in the odometry frame.
  const double half = def_.cells * def_.cell_m / 2;
  const int di = static_cast<int>(std::floor((center.x() - half - origin_.x()) / def_.cell_m));
  const int dj = static_cast<int>(std::floor((center.y() - half - origin_.y()) / def_.cell_m));
  if (std::abs(di) < def_.cells / 5 && std::abs(dj) < def_.cells / 5) return;
  std::vector<float> moved(cells_.size(), 0.0f);
  for (int j = 0; j < def_.cells; ++j)
    for (int i = 0; i < def_.cells; ++i) {
      const int si = i + di, sj = j + dj;
      if (si >= 0 && sj >= 0 && si < def_.cells && sj < def_.cells)
        moved[static_cast<std::size_t>(j) * def_.cells + i] = cells_[static_cast<std::size_t>(sj) * def_.cells + si];
    }
  cells_.swap(moved);
  origin_ += Vec2(di * def_.cell_m, dj * def_.cell_m);
}

void OccupancyGrid::update(const Pose2& pose, const std::vector<SonarReading>& readings) {
  recenter(pose.position());
  for (auto& c : cells_) c = std::max(0.0f, c - static_cast<float>(def_.decay));
  for (const auto& r : readings) {
    const Vec2 mount = rotate({r.mount_x_m, r.mount_y_m}, pose.theta_rad) + pose.position();
    const Vec2 dir = unit(pose.theta_rad + r.angle_rad);
    const double free_to = r.has_echo() ? r.range_m - def_.cell_m : std::min(r.range_m, 3.0);
    for (const double off : {0.0, -0.35 * def_.cone_rad, 0.35 * def_.cone_rad}) {
      if (off != 0.0 && def_.cone_rad <= 0.0) break;
      const Vec2 ray = rotate(dir, off);
      for (double t = 0; t < free_to; t += def_.cell_m)
        if (float* c = cell(mount + t * ray)) *c = std::max(0.0f, *c - static_cast<float>(def_.miss));
    }
    if (r.has_echo())
      if (float* c = cell(mount + r.range_m * dir)) *c = std::min(1.0f, *c + static_cast<float>(def_.hit));
  }
}

std::vector<Vec2> OccupancyGrid::occupied(double threshold) const {
  std::vector<Vec2> out;
  for (int j = 0; j < def_.cells; ++j)
    for (int i = 0; i < def_.cells; ++i)
      if (cells_[static_cast<std::size_t>(j) * def_.cells + i] > threshold)
        out.push_back(origin_ + Vec2((i + 0.5) * def_.cell_m, (j + 0.5) * def_.cell_m));
  return out;
}

}  // namespace edi::behaviors
