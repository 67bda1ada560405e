#include "edi/behaviors/fuzzy_localizer.hpp"

#include <algorithm>
#include <cmath>

namespace edi::behaviors {
namespace {

LocalizationDef localization_def(const MindSetup& setup) {
  LocalizationDef def;
  def.kind = setup.localization.kind;
  def.cell_m = setup.localization.cell_m;
  def.map_uncertainty_m = setup.localization.map_uncertainty_m;
  def.sonar_cone_rad = setup.body.sonar_cone_rad;
  return def;
}

}  // namespace

FuzzyLocalizer::FuzzyLocalizer(const MindSetup& setup)
    : map_(ApproximateMap::from(setup.map, setup.localization.map_uncertainty_m)),
      def_(localization_def(setup)),
      location_(make_location(map_, setup.belief, def_)),
      localized_(setup.belief.kind != Belief::Kind::ignorance),
      settled_(localized_) {}

std::optional<double> FuzzyLocalizer::possibility(const Pose2& pose) const {
  if (!location_) return std::nullopt;
  return location_->membership(pose);
}

void FuzzyLocalizer::update(const OdometryIncrement& inc, const Percepts& percepts, DeadReckoning& odometry) {
  if (!location_) return;
  location_->predict(inc);
  location_->observe(percepts);
  const LocationEstimate e = location_->estimate();
  view_ = {true, e.pose, e.half_x_m, e.half_y_m, e.half_theta_rad, e.reliability, e.vacuous};
  jump_gate_.ran(std::hypot(inc.dx_m, inc.dy_m));
  jump_gate_.start(e.vacuous ? JumpGate::kUnbounded : std::max(e.half_x_m, e.half_y_m),
                   e.vacuous ? JumpGate::kUnbounded : e.half_theta_rad);
  if (e.vacuous) {  // H started again from ignorance
    settled_ = false;
    settled_cycles_ = 0;
  }
  // H is used once it is reliable and narrow; until then the mind goes on by dead reckoning
  // and anchoring (the paper's tolerance), rather than on a wrong pose.
  const bool usable =
      !e.vacuous && e.reliability > 0.2 && e.half_x_m < 1.5 && e.half_y_m < 1.5 && e.half_theta_rad < deg_to_rad(30);
  known_.reset();
  if (!usable) return;
  if (settled_) known_ = Descriptors::PoseKnown{e.half_theta_rad, std::max(e.half_x_m, e.half_y_m)};

  if (!settled_) {
    // From ignorance (at the start, or after H gave up): once H has been one place, and
    // narrow, for a few seconds, it is the best there is.
    settled_cycles_ = location_->modes() == 1 && e.half_x_m < 1.0 && e.half_y_m < 1.0 ? settled_cycles_ + 1 : 0;
    if (settled_cycles_ < 30) return;
    settled_ = true;
    if (!localized_) {
      localized_ = true;
      odometry.reset(e.pose);
      return;
    }
  }
  // Dead reckoning corrected as little as H requires: towards the nearest point of H's
  // core, a part each cycle. Where H is wide (along a corridor) the dead-reckoned pose is as
  // good as any in it, and better than H's centre; across, H says more. Where the core is
  // narrow, it is the better guess: there, towards its centre.
  constexpr double k = 0.2;
  Pose2 pose = odometry.pose();
  const Vec2 edge = location_->nearest_core(pose.position());
  // A jump of H is not followed (jump_gate.hpp).
  const auto verdict = jump_gate_.judge(pose.position(), pose.theta_rad, edge, e.pose.theta_rad, e.half_theta_rad,
                                        std::max(e.half_x_m, e.half_y_m));
  if (verdict == JumpGate::Verdict::hold) return;
  if (verdict == JumpGate::Verdict::reset) {
    odometry.reset(e.pose);
    return;
  }
  if (verdict == JumpGate::Verdict::remake) {
    // H settled on a look-alike and stayed; the pose from a known start stands (jump_gate.hpp).
    const Belief round{Belief::Kind::uncertain, pose, jump_gate_.last_bound_m(), jump_gate_.last_bound_m(),
                       jump_gate_.last_bound_rad()};
    location_ = make_location(map_, round, def_);
    return;
  }
  const double sx = std::clamp(1.0 - 2 * e.half_x_m, 0.0, 1.0), sy = std::clamp(1.0 - 2 * e.half_y_m, 0.0, 1.0);
  const Vec2 target{edge.x() + sx * (e.pose.x_m - edge.x()), edge.y() + sy * (e.pose.y_m - edge.y())};
  pose.x_m += k * (target.x() - pose.x_m);
  pose.y_m += k * (target.y() - pose.y_m);
  // The heading likewise: into H's core, and toward its centre as far as the core is
  // narrow. H's cells take their headings from the walls they fit (to a degree or two), but
  // its half-width stays near 5 deg as dead reckoning widens it between fusions: kept only
  // inside the core, the pose could stay 5 deg off, a quarter of a metre at 3 m, enough to
  // miss a closed door's leaf or to tilt a corridor's descriptor.
  const double dth = wrap_angle(e.pose.theta_rad - pose.theta_rad);
  const double to_core = std::abs(dth) > e.half_theta_rad ? dth - std::copysign(e.half_theta_rad, dth) : 0.0;
  const double st = std::clamp(1.0 - e.half_theta_rad / deg_to_rad(12.5), 0.0, 1.0);
  pose.theta_rad = wrap_angle(pose.theta_rad + k * (to_core + st * (dth - to_core)));
  odometry.reset(pose);
}

}  // namespace edi::behaviors
