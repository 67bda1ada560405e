// Input computation for each fuzzy behavior. The rules themselves are in behaviors/rules/.
#include "edi/behaviors/fuzzy_behaviors.hpp"

#include <cmath>
#include <cstdlib>
#include <numbers>

#ifndef EDI_RULES_DIR
#define EDI_RULES_DIR "behaviors/rules"
#endif

namespace edi::behaviors {
namespace {

RuleSet load(const std::string& dir, const char* file, const ControlSpace& space) { return load_rules(dir + "/" + file, space); }

double bearing_deg(const Pose2& pose, const Vec2& p) {
  const Vec2 d = p - pose.position();
  return rad_to_deg(wrap_angle(std::atan2(d.y(), d.x()) - pose.theta_rad));
}

}  // namespace

std::string default_rules_dir() {
  if (const char* env = std::getenv("EDI_RULES_DIR"); env && *env) return env;
  return EDI_RULES_DIR;
}

Sectors sectors(const SensingMemory& memory, double radius_m) {
  Sectors s;
  for (const Vec2& p : memory.points()) {
    const double a = rad_to_deg(std::atan2(p.y(), p.x()));
    const double d = std::max(0.0, p.norm() - radius_m);
    if (a >= 0 && a < 40) s.front_left_m = std::min(s.front_left_m, d);
    else if (a < 0 && a > -40) s.front_right_m = std::min(s.front_right_m, d);
    else if (a >= 40 && a < 80) s.left_m = std::min(s.left_m, d);
    else if (a <= -40 && a > -80) s.right_m = std::min(s.right_m, d);
  }
  return s;
}

void FuzzyBehavior::set(const char* input, double value) {
  const int i = rules_.input(input);
  if (i < 0) throw RuleError(rules_.file(), 1, 1, std::string("the rules do not declare the input '") + input + "' that " + name_ + " sets");
  rules_.set_input(i, value);
}

KeepOff::KeepOff(const std::string& dir, const ControlSpace& space) : FuzzyBehavior("KEEP-OFF", load(dir, "keep_off.rules", space)) {}

void KeepOff::update(const BehaviorInputs& in) {
  const Sectors s = sectors(*in.recent, in.radius_m);
  set("front_left_m", s.front_left_m);
  set("front_right_m", s.front_right_m);
  set("left_m", s.left_m);
  set("right_m", s.right_m);
  set("balance_m", (s.front_left_m + s.left_m) - (s.front_right_m + s.right_m));
  rules_mut().update_predicates();
}

Follow::Follow(const std::string& dir, const ControlSpace& space, std::string corridor, Vec2 toward)
    : FuzzyBehavior("FOLLOW(" + corridor + ")", load(dir, "follow.rules", space)), corridor_(std::move(corridor)), toward_(toward) {}

void Follow::update(const BehaviorInputs& in) {
  const CorridorDescriptor* c = in.descriptors->corridor(corridor_);
  double axis = c ? c->axis_rad : in.pose.theta_rad;
  Vec2 dir{std::cos(axis), std::sin(axis)};
  if (dir.dot(toward_ - in.pose.position()) < 0) axis += std::numbers::pi, dir = -dir;
  const Vec2 n{-dir.y(), dir.x()};
  set("lane_offset_m", c ? n.dot(c->point - in.pose.position()) : 0.0);
  set("lane_angle_deg", rad_to_deg(wrap_angle(axis - in.pose.theta_rad)));
  rules_mut().update_predicates();
}

Cross::Cross(const std::string& dir, const ControlSpace& space, std::string door)
    : FuzzyBehavior("CROSS(" + door + ")", load(dir, "cross.rules", space)), door_(std::move(door)) {}

void Cross::update(const BehaviorInputs& in) {
  const DoorDescriptor* d = in.descriptors->door(door_);
  if (!d) {
    set("aim_bearing_deg", 0.0);
    rules_mut().update_predicates();
    return;
  }
  // The crossing direction: the door's normal, pointing away from the side we came from.
  Vec2 n{-std::sin(d->wall_angle_rad), std::cos(d->wall_angle_rad)};
  const double along_now = n.dot(in.pose.position() - d->center);
  if (side_ == 0) side_ = along_now <= 0 ? 1 : -1;
  n *= side_;
  const double along = n.dot(in.pose.position() - d->center);          // < 0 before the door
  const double lateral = Vec2(-n.y(), n.x()).dot(in.pose.position() - d->center);
  // Off the axis and still before the door: aim at a point on the axis in front of it;
  // on the axis, aim through the opening.
  Vec2 aim = d->center + 1.0 * n;
  if (along < -0.3 && std::abs(lateral) > 0.12) aim = d->center + std::max(0.3, 0.5 * -along) * -n;
  set("aim_bearing_deg", bearing_deg(in.pose, aim));
  rules_mut().update_predicates();
}

Sense::Sense(const std::string& dir, const ControlSpace& space, std::string corridor)
    : FuzzyBehavior("SENSE(" + corridor + ")", load(dir, "sense.rules", space)), corridor_(std::move(corridor)) {}

void Sense::update(const BehaviorInputs& in) {
  const CorridorDescriptor* c = in.descriptors->corridor(corridor_);
  set("corridor_distance_m", c ? c->area.distance(in.pose.position()) : 1e3);
  const double skew = c ? std::abs(std::remainder(c->axis_rad - in.pose.theta_rad, std::numbers::pi)) : 0.0;
  set("lane_skew_deg", rad_to_deg(skew));
  rules_mut().update_predicates();
}

Find::Find(const std::string& dir, const ControlSpace& space, std::string door)
    : FuzzyBehavior("FIND(" + door + ")", load(dir, "find.rules", space)), door_(std::move(door)) {}

void Find::update(const BehaviorInputs& in) {
  const DoorDescriptor* d = in.descriptors->door(door_);
  const Vec2 p = in.pose.position();
  if (!d) {
    set("stretch_distance_m", 1e3), set("wall_distance_m", 1e3);
  } else {
    // Alongside: the distance along the wall beyond the stretch's ends.
    const Vec2 dir = d->span_b - d->span_a;
    const double len = dir.norm();
    const Vec2 u = len > 1e-9 ? Vec2(dir / len) : Vec2(std::cos(d->wall_angle_rad), std::sin(d->wall_angle_rad));
    const double t = u.dot(p - d->span_a);
    set("stretch_distance_m", std::max({0.0, -t, t - len}));
    set("wall_distance_m", std::abs(Vec2(-u.y(), u.x()).dot(p - d->span_a)));
  }
  rules_mut().update_predicates();
}

Vec2 target_point(const Descriptors& d, const std::string& id, const Vec2& fallback) {
  if (const auto* p = d.place(id)) return p->rect.center();
  for (const auto& door : d.doors())
    if (door.id == id) return door.center;
  return fallback;
}

Face::Face(const std::string& dir, const ControlSpace& space, std::string target, Vec2 fallback)
    : FuzzyBehavior("FACE(" + target + ")", load(dir, "face.rules", space)), target_(std::move(target)), fallback_(fallback) {}

void Face::update(const BehaviorInputs& in) {
  set("target_bearing_deg", bearing_deg(in.pose, target_point(*in.descriptors, target_, fallback_)));
  rules_mut().update_predicates();
}

Reach::Reach(const std::string& dir, const ControlSpace& space, std::string place, Vec2 fallback)
    : FuzzyBehavior("REACH(" + place + ")", load(dir, "reach.rules", space)), place_(std::move(place)), fallback_(fallback) {}

void Reach::update(const BehaviorInputs& in) {
  const Vec2 p = target_point(*in.descriptors, place_, fallback_);
  const Vec2 here = in.pose.position();
  // The way round what the map knows (a desk between the robot and the door): towards the
  // next corner of it, replanned every two seconds or when the target moves.
  Vec2 aim = p;
  if (in.paths && context_ > 0.05) {
    if (++since_plan_ >= 20 || (p - planned_for_).norm() > 0.3) {
      way_ = in.paths->path(here, p);
      planned_for_ = p, since_plan_ = 0;
    }
    while (way_.size() > 1 && (way_.front() - here).norm() < 0.35) way_.erase(way_.begin());
    if (!way_.empty()) aim = way_.front();
  } else {
    way_.clear(), planned_for_ = {1e9, 1e9};
  }
  set("target_bearing_deg", bearing_deg(in.pose, aim));
  set("target_distance_m", (p - here).norm());
  rules_mut().update_predicates();
}

double Reach::here() const { return rules().predicate_values()[static_cast<std::size_t>(rules().predicate("target_here"))]; }

Still::Still(const std::string& dir, const ControlSpace& space) : FuzzyBehavior("STILL", load(dir, "still.rules", space)) {}

}  // namespace edi::behaviors
