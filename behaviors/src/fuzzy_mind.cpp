#include "edi/behaviors/fuzzy_mind.hpp"

#include "edi/behaviors/planner.hpp"

#include <algorithm>
#include <cmath>

namespace edi::behaviors {
namespace {

// "NAME(ARG)" -> NAME, ARG
std::pair<std::string, std::string> split_call(const std::string& s) {
  const auto open = s.find('(');
  if (open == std::string::npos || s.back() != ')') return {s, ""};
  return {s.substr(0, open), s.substr(open + 1, s.size() - open - 2)};
}

double ramp_down(double x, double a, double b) { return FuzzySet::ramp_down(a, b)(x); }

constexpr double kHandoffMargin_s = 1.0;  // wait this much past handoff_s before leaving

}  // namespace

FuzzyMind::FuzzyMind(const MindSetup& setup, FuzzyMindDef def)
    : setup_(setup), def_(std::move(def)), space_(def_.resolution), odometry_(setup.belief.pose), recent_(def_.recent_points),
      // Walls are fitted to the side beams only: an oblique beam's nearest echo comes from
      // the edge of its cone, not its axis, and would bend the wall toward the robot.
      trail_(def_.trail_points, deg_to_rad(65), deg_to_rad(115)), descriptors_(setup.map, def_.anchoring), des_(space_) {
  if (!setup.task.plan_text.empty()) {
    plan_text_ = setup.task.plan_text;
  } else {
    try {
      plan_text_ = make_plan(setup.map, setup.belief.pose, setup.task);
    } catch (const NoPlan&) {
      plan_text_ = "IF 1 THEN STILL\n";  // no way on the map: wait rather than wander
    }
  }
  const std::string plan_file = setup.task.plan_file.empty() ? "(default plan)" : setup.task.plan_file;
  RuleParseOptions opt;
  opt.external_predicate = [](const std::string& n) {
    const auto [head, arg] = split_call(n);
    if (arg.empty()) return head == "obstacle" || head == "fetching" || head == "waiting" || head == "delivering";
    return head == "at" || head == "near" || head == "in" || head == "anchored" || head == "reached" || head == "closed";
  };
  RuleSet context = parse_rules(plan_text_, plan_file, space_, opt);
  std::vector<BlendNode*> nodes;
  for (const auto& r : context.rules()) {
    const bool have = std::any_of(behaviors_.begin(), behaviors_.end(), [&](const auto& b) { return b->name() == r.behavior; });
    if (have) continue;
    behaviors_.push_back(make_behavior(r.behavior, r.line));
    nodes.push_back(behaviors_.back().get());
  }
  plan_ = std::make_unique<Blend>("plan", std::move(context), nodes, space_);
  view_.has_estimate = setup.belief.kind != Belief::Kind::ignorance;
  view_.estimate = odometry_.pose();
  for (auto* n : nodes) view_.activations.push_back({n->name(), 0.0});
}

Vec2 FuzzyMind::place_point(const std::string& id, int line) const {
  if (const auto* p = descriptors_.place(id)) return p->rect.center();
  for (const auto& d : setup_.map.doors)
    if (d.id == id) return d.at;
  throw RuleError(setup_.task.plan_file.empty() ? "(default plan)" : setup_.task.plan_file, line, 1,
                  "found unknown place or door '" + id + "'; expected an id from the level's map");
}

std::unique_ptr<FuzzyBehavior> FuzzyMind::make_behavior(const std::string& name, int line) {
  const auto [head, arg] = split_call(name);
  const std::string& dir = def_.rules_dir;
  if (head == "KEEP-OFF" && arg.empty()) return std::make_unique<KeepOff>(dir, space_);
  if (head == "STILL" && arg.empty()) return std::make_unique<Still>(dir, space_);
  if (head == "FOLLOW" && descriptors_.corridor(arg)) {
    const std::string& goal = setup_.task.kind == TaskSpec::Kind::fetch ? setup_.task.pickup : setup_.task.place;
    const Vec2 toward = goal.empty() ? odometry_.pose().position() + rotate({100, 0}, odometry_.pose().theta_rad) : place_point(goal, line);
    return std::make_unique<Follow>(dir, space_, arg, toward);
  }
  if (head == "CROSS" && descriptors_.door(arg)) return std::make_unique<Cross>(dir, space_, arg);
  if (head == "FACE" && !arg.empty()) return std::make_unique<Face>(dir, space_, arg, place_point(arg, line));
  if ((head == "REACH" || head == "GOTO" || head == "GO-TO") && !arg.empty())
    return std::make_unique<Reach>(dir, space_, arg, place_point(arg, line));
  throw RuleError(setup_.task.plan_file.empty() ? "(default plan)" : setup_.task.plan_file, line, 1,
                  "found behavior '" + name +
                      "'; expected KEEP-OFF, STILL, FOLLOW(corridor), CROSS(door), FACE(place), or REACH(place) with ids from the map");
}

double FuzzyMind::predicate(const std::string& name) const {
  const auto [head, arg] = split_call(name);
  const Vec2 here = odometry_.pose().position();
  if (head == "obstacle") return ramp_down(sectors_.front_m(), 0.25, 0.7);  // reference: alpha, tightened for doorways
  if (head == "fetching") return phase_ == Phase::fetching;
  if (head == "waiting") return phase_ == Phase::waiting;
  if (head == "delivering") return phase_ == Phase::delivering;
  if (head == "anchored") return descriptors_.anchored(arg);
  if (head == "closed") return descriptors_.closed(arg);
  double d = 1e9;
  if (const auto* p = descriptors_.place(arg)) d = p->rect.distance(here);
  else
    for (const auto& door : descriptors_.doors())
      if (door.id == arg) d = (door.center - here).norm();
  if (head == "at" || head == "in") return ramp_down(d, 0.0, 0.5);
  if (head == "near") return ramp_down(d, 0.75, 1.5);
  if (head == "reached") {
    for (const auto& b : behaviors_)
      if (b->name() == "REACH(" + arg + ")") return static_cast<const Reach&>(*b).here();
    return ramp_down(d, 0.0, 0.3);
  }
  return 0.0;
}

void FuzzyMind::update_task_phase(const Perception& p) {
  if (setup_.task.kind != TaskSpec::Kind::fetch) return;
  const double moved = std::hypot(p.odometry.dx_m, p.odometry.dy_m);
  still_cycles_ = (moved < 0.002 && std::abs(p.odometry.dtheta_rad) < 0.005) ? still_cycles_ + 1 : 0;
  if (phase_ == Phase::fetching && predicate("reached(" + setup_.task.pickup + ")") > 0.5 && still_cycles_ >= 3) {
    phase_ = Phase::waiting;
    wait_started_s_ = p.time_s;
  } else if (phase_ == Phase::waiting && p.time_s - wait_started_s_ >= setup_.task.handoff_s + kHandoffMargin_s) {
    phase_ = Phase::delivering;
  }
}

Command FuzzyMind::step(const Perception& p) {
  odometry_.apply(p.odometry);
  const Pose2 pose = odometry_.pose();
  recent_.update(p);
  trail_.update(p);
  grid_.update(pose, p.sonar);
  percepts_ = extract_features(trail_.points());
  descriptors_.anchor(percepts_, pose);
  sectors_ = sectors(recent_, setup_.body.radius_m);
  update_task_phase(p);

  // FOLLOW goes along its corridor toward the current goal: the pickup, then the delivery.
  if (setup_.task.kind == TaskSpec::Kind::fetch) {
    const std::string& goal = phase_ == Phase::delivering ? setup_.task.deliver : setup_.task.pickup;
    for (auto& b : behaviors_)
      if (auto* f = dynamic_cast<Follow*>(b.get())) f->set_toward(target_point(descriptors_, goal, f->toward()));
  }
  const BehaviorInputs in{pose, &recent_, &descriptors_, setup_.body.radius_m};
  for (auto& b : behaviors_) b->update(in);
  RuleSet& cxt = plan_->context();
  for (std::size_t i = 0; i < cxt.predicates().size(); ++i)
    if (cxt.predicates()[i].input < 0) cxt.set_predicate(static_cast<int>(i), predicate(cxt.predicate_names()[i]));

  des_.clear();
  plan_->desirability(des_);
  const auto turn = defuzzify(space_.var(ControlSpace::kTurn), des_, ControlSpace::kTurn, def_.turn_defuzzifier);
  const auto speed = defuzzify(space_.var(ControlSpace::kSpeed), des_, ControlSpace::kSpeed, def_.speed_defuzzifier);

  const Command cmd = velocity_layer(speed.value_or(space_.var(ControlSpace::kSpeed).fallback),
                                     deg_to_rad(turn.value_or(space_.var(ControlSpace::kTurn).fallback)));

  view_.estimate = pose;
  for (std::size_t i = 0; i < plan_->activations().size(); ++i) view_.activations[i].degree = plan_->activations()[i].context;
  return cmd;
}

double FuzzyMind::SmoothRamp::step(double target, double max_rate, double max_jerk, double dt) {
  // Aim to close the gap in ~0.4 s, within the rate bound, changing the rate smoothly.
  const double want = std::clamp((target - value) / 0.4, -max_rate, max_rate);
  rate += std::clamp(want - rate, -max_jerk * dt, max_jerk * dt);
  value += rate * dt;
  if ((rate > 0 && value > target) || (rate < 0 && value < target)) value = target, rate = 0;
  return value;
}

Command FuzzyMind::velocity_layer(double speed, double turn) {
  // Never faster than half the clearance in a lane ahead as wide as the robot (reference:
  // the speed cap), nor than the body allows. Braking for the cap is immediate.
  double ahead = 0.8;
  for (const Vec2& q : recent_.points())
    if (q.x() > 0 && std::abs(q.y()) < setup_.body.radius_m + 0.05) ahead = std::min(ahead, q.x() - setup_.body.radius_m);
  // Half the clearance beyond a 5 cm stand-off: it stops short of what is ahead.
  const double cap = std::max(0.0, ahead - 0.05) / 2;
  double target = std::clamp(speed, -0.2, setup_.body.max_speed_mps);
  if (target > 0) target = std::min(target, cap);
  constexpr double dt = 0.1;
  Command cmd;
  cmd.speed_mps = speed_ramp_.step(target, def_.max_accel_mps2, def_.max_jerk_mps3, dt);
  if (cmd.speed_mps > cap) cmd.speed_mps = speed_ramp_.value = cap, speed_ramp_.rate = 0;
  cmd.turn_rps = turn_ramp_.step(std::clamp(turn, -setup_.body.max_turn_rps, setup_.body.max_turn_rps), def_.max_turn_accel_rps2,
                                 def_.max_turn_jerk_rps3, dt);
  return cmd;
}

std::unique_ptr<Mind> make_mind(const MindSetup& setup) { return std::make_unique<FuzzyMind>(setup); }

}  // namespace edi::behaviors
