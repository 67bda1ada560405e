#include "edi/behaviors/fuzzy_mind.hpp"

#include "edi/behaviors/planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace edi::behaviors {
namespace {

// "NAME(ARG)" -> NAME, ARG
std::pair<std::string, std::string> split_call(const std::string& s) {
  const auto open = s.find('(');
  if (open == std::string::npos || s.back() != ')') return {s, ""};
  return {s.substr(0, open), s.substr(open + 1, s.size() - open - 2)};
}

double ramp_down(double x, double a, double b) { return FuzzySet::ramp_down(a, b)(x); }

// REACH's way keeps half the map's declared uncertainty more off the map's furniture than
// off its walls: furniture may be out in the map by that much, and a way round a corner
// as mapped shaves the real one. Half, not all: a whole uncertainty closes gaps the way
// needs. Pinned by "path grid: the way home round the desk keeps the furniture margin off
// its corner".
constexpr double kFurnitureMargin = 0.5;

// A closed door's leaf is sought as far off the map's wall line as the map may be out,
// besides what the estimate may be off: a leaf sought only where the map has the wall is
// not found when the wall is elsewhere. Pinned by "anchoring: a closed door's leaf is
// sought as far off the map's wall as the map may be".
AnchoringDef anchoring_for(AnchoringDef def, const MindSetup& setup) {
  def.leaf_offset_m += setup.localization.map_uncertainty_m;
  def.sonar_cone_rad = setup.body.sonar_cone_rad;
  return def;
}

}  // namespace

FuzzyMind::FuzzyMind(const MindSetup& setup, FuzzyMindDef def)
    : setup_(setup),
      def_(std::move(def)),
      space_(ControlSpace::from_file(def_.rules_dir + "/terms.rules", def_.resolution)),
      odometry_(setup.belief.pose),
      paths_(setup.map, setup.body.radius_m, 0.1, kFurnitureMargin * setup.localization.map_uncertainty_m),
      recent_(def_.recent_points),
      // Walls are fitted to the side beams only: an oblique beam's nearest echo comes from
      // the edge of its cone, not its axis (extract_features puts such echoes back, but
      // the more askew the beam, the less an echo says).
      trail_(def_.trail_points, deg_to_rad(65), deg_to_rad(115)),
      grid_(OccupancyGrid::Def{.cone_rad = setup.body.sonar_cone_rad}),
      descriptors_(setup.map, anchoring_for(def_.anchoring, setup)),
      wall_vote_(FeatureDef{.cone_rad = setup.body.sonar_cone_rad}),
      topo_(setup.map),
      des_(space_) {
  // A robot that starts parked on a spot, knowing its pose, knows where that spot is
  // better than its map does: where it stands. The spot is the nearest one the start is
  // on, as far as the map may be off. Pinned by "mind: a spot the robot starts on, its pose
  // known, is where it stands, not so from a belief".
  if (setup.belief.kind == Belief::Kind::exact) {
    const Vec2 start = setup.belief.pose.position();
    const MapPlace* on = nullptr;
    for (const auto& p : setup.map.places)
      if (p.kind == PlaceKind::spot && p.rect.distance(start) <= setup.localization.map_uncertainty_m &&
          (!on || p.rect.distance(start) < on->rect.distance(start)))
        on = &p;
    if (on) descriptors_.recenter_spot(on->id, start);
  }
  view_.has_estimate = setup.belief.kind != Belief::Kind::ignorance;
  view_.estimate = odometry_.pose();
  localized_ = settled_ = view_.has_estimate;
  LocalizationDef ld;
  ld.kind = setup.localization.kind;
  ld.cell_m = setup.localization.cell_m;
  ld.map_uncertainty_m = setup.localization.map_uncertainty_m;
  ld.sonar_cone_rad = setup.body.sonar_cone_rad;
  location_def_ = ld;
  location_ = make_location(ApproximateMap::from(setup.map, ld.map_uncertainty_m), setup.belief, ld);
  if (!setup.task.plan_file.empty() || !setup.task.plan_text.empty()) {  // a hand-written plan, even an empty one
    install_plan(setup.task.plan_text);
    return;
  }
  planner_.emplace(Planner::from_dir(def_.rules_dir));
  try {
    task_plan_ = planner_->plan_task(setup.map, topo_, setup.belief.pose.position(), setup.task);
    install_plan(task_plan_.text);
  } catch (const NoPlan& e) {
    note(e.event());
    install_plan("IF 1 THEN STILL\n");  // no way on the map: wait rather than wander
    no_plan_since_s_ = 0.0;
  }
}

void FuzzyMind::install_plan(const std::string& text) {
  const std::string plan_file = setup_.task.plan_file.empty() ? "(default plan)" : setup_.task.plan_file;
  RuleParseOptions opt;
  auto known_head = [](const std::string& head) {
    const PredicateType* t = predicate_type(head);
    return t && t->takes_id;
  };
  auto known_id = [this](const std::string& id) {
    return descriptors_.place(id) || descriptors_.door(id) || descriptors_.corridor(id);
  };
  opt.external_predicate = [&](const std::string& n) {
    const auto [head, arg] = split_call(n);
    if (arg.empty()) {
      const PredicateType* t = predicate_type(head);
      return t && !t->takes_id;
    }
    return known_head(head) && known_id(arg);
  };
  opt.refusal = [&](const std::string& n) {
    const auto [head, arg] = split_call(n);
    if (arg.empty() || !known_head(head)) return std::string();
    return "found unknown place or door '" + arg + "' in '" + n + "'; expected an id from the level's map";
  };
  RuleSet context = parse_rules(text, plan_file, space_, opt);
  if (context.rules().empty())
    throw RuleError(plan_file, 1, 1, "found no rules; expected context rules, IF ... THEN BEHAVIOR");
  for (const auto& r : context.rules()) {
    const bool have =
        std::any_of(behaviors_.begin(), behaviors_.end(), [&](const auto& b) { return b->name() == r.behavior; });
    if (!have) behaviors_.push_back(make_behavior(r.behavior, r.line));
  }
  std::vector<BlendNode*> nodes;
  for (auto& b : behaviors_) nodes.push_back(b.get());
  plan_ = std::make_unique<Blend>("plan", std::move(context), nodes, space_);
  plan_text_ = text;
  for (std::size_t i = view_.activations.size(); i < behaviors_.size(); ++i)
    view_.activations.push_back({behaviors_[i]->name(), 0.0});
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
  const BehaviorType* type = find_behavior_type(head);
  bool fits = false;
  if (type) switch (type->arg) {
      case BehaviorArg::none: fits = arg.empty(); break;
      case BehaviorArg::corridor: fits = descriptors_.corridor(arg) != nullptr; break;
      case BehaviorArg::door: fits = descriptors_.door(arg) != nullptr; break;
      case BehaviorArg::target: fits = !arg.empty(); break;
    }
  if (!fits)
    throw RuleError(setup_.task.plan_file.empty() ? "(default plan)" : setup_.task.plan_file, line, 1,
                    "found behavior '" + name + "'; expected " + behavior_names_expected() + " with ids from the map");
  BehaviorArgs args{
      def_.rules_dir, space_, arg, {0, 0}, [&] {
        const std::string& goal = setup_.task.kind == TaskSpec::Kind::fetch ? setup_.task.pickup : setup_.task.place;
        return goal.empty() ? Vec2(odometry_.pose().position() + rotate({100, 0}, odometry_.pose().theta_rad))
                            : place_point(goal, line);
      }};
  if (type->arg == BehaviorArg::target) args.target = place_point(arg, line);
  return type->make(args);
}

std::optional<Vec2> FuzzyMind::into(const std::string& door, const std::string& place) const {
  const DoorDescriptor* dd = descriptors_.door(door);
  const auto* p = descriptors_.place(place);
  const MapDoor* md = nullptr;
  for (const auto& m : setup_.map.doors)
    if (m.id == door) md = &m;
  if (!dd || !p || !md) return std::nullopt;
  return door_normal_into(*dd, *md, p->rect);
}

bool FuzzyMind::inside_other(const std::string& id) const {
  for (const auto& n : topo_.nodes())
    if (n.kind != PlaceKind::spot && n.id != id && inside(n.id) > 0.5) return true;
  return false;
}

double FuzzyMind::inside(const std::string& id) const {
  // How deep inside the place: the estimate drifts, so a place is entered for sure only
  // some way past its edge (and a spot is "at" as soon as the robot is on it).
  const Vec2 here = odometry_.pose().position();
  const auto* p = descriptors_.place(id);
  if (!p) {  // a door: at it
    const auto c = descriptors_.door_center(id);
    return c ? ramp_down((*c - here).norm(), 0.0, 0.5) : 0.0;
  }
  const double d = p->rect.distance(here);
  if (p->kind == PlaceKind::spot) return ramp_down(d, 0.0, 0.5);
  const CorridorDescriptor* c = p->kind == PlaceKind::corridor ? descriptors_.corridor(id) : nullptr;
  const double depth = c ? corridor_depth(*c, here) : depth_in(p->rect, here);
  const auto through = FuzzySet::ramp_up(0.1, 0.6);  // the body clear of the doorway
  double v = through(depth);
  // Across an open junction, where two areas only share an edge (corridors that abut, in a
  // T or an L), in() hands over at the edge itself: each is 0.5 there. Measured from the
  // walls alone, each needs the body 0.35 m past the edge, and for 0.7 m neither holds;
  // the plan's step that crosses (REACH) needs the area it leaves, the next (FOLLOW) the
  // area it enters, and between them no behavior is in charge. Pinned by "mind: across
  // the edge where two corridors abut, some step of the plan is in charge all the way".
  const int self = topo_.node(id);
  for (const auto& e : topo_.edges()) {
    if (!e.shared_edge || (e.a != self && e.b != self)) continue;
    // Past the edge into this area (positive), beside the edge's extent.
    const Segment& edge = *e.shared_edge;
    const Vec2 along = (edge.b - edge.a).normalized();
    Vec2 into{-along.y(), along.x()};
    if (into.dot(topo_.nodes()[static_cast<std::size_t>(self)].rect.center() - edge.a) < 0) into = -into;
    const double past = into.dot(here - edge.a), t = along.dot(here - edge.a);
    if (t > 0 && t < (edge.b - edge.a).norm() && std::abs(past) < 1.0) v = std::max(v, through(past + 0.35));
  }
  // In a doorway, the door as perceived says better than the drifting estimate how far
  // through the robot is: past its line, on the place's side.
  for (const auto& md : setup_.map.doors) {
    if (std::find(md.connects.begin(), md.connects.end(), id) == md.connects.end()) continue;
    const auto at = descriptors_.door_center(md.id);
    const auto n = into(md.id, id);
    if (!at || !n || (*at - here).norm() > 1.2) continue;
    v = std::min(v, through(n->dot(here - *at)));
  }
  return v;
}

double FuzzyMind::distance_to(const std::string& id) const {
  const Vec2 here = odometry_.pose().position();
  if (const auto* p = descriptors_.place(id)) return p->rect.distance(here);
  if (const auto c = descriptors_.door_center(id)) return (*c - here).norm();
  return 1e9;  // nowhere yet for a door not found
}

const std::vector<FuzzyMind::PredicateType>& FuzzyMind::predicate_types() {
  using M = const FuzzyMind&;
  using S = const std::string&;
  static const std::vector<PredicateType> types = {
      // Something close ahead (reference: alpha, tightened for doorways).
      {"obstacle", false, [](M m, S, S) { return ramp_down(m.sectors_.front_m(), 0.25, 0.7); }},
      // The fetch's phases.
      {"fetching", false, [](M m, S, S) { return m.phase_ == Phase::fetching ? 1.0 : 0.0; }},
      {"waiting", false, [](M m, S, S) { return m.phase_ == Phase::waiting ? 1.0 : 0.0; }},
      {"delivering", false, [](M m, S, S) { return m.phase_ == Phase::delivering ? 1.0 : 0.0; }},
      {"anchored", true, [](M m, S, S id) { return m.descriptors_.anchored(id); }},
      {"closed", true, [](M m, S, S id) { return m.descriptors_.closed(id); }},
      {"at", true, [](M m, S, S id) { return m.inside(id); }},
      // Until its first step hands over, a leg's robot is where the leg was planned from:
      // in a doorway, where a replan may find it, in() holds on neither side, and no step
      // of the plan would be in context. Pinned by "mind: a leg planned from a doorway
      // starts: its first step is in context before the robot is through". Not once the
      // robot is well inside another area: it has left for where the plan does not go.
      {"in", true,
       [](M m, S name, S id) {
         if (m.planner_ && m.step_reached_ == 0)
           if (const Plan* leg = m.current_leg(); leg && leg->start == name && !m.inside_other(id)) return 1.0;
         return m.inside(id);
       }},
      // Abreast of a door in a 2.4 m corridor is near it.
      {"near", true, [](M m, S, S id) { return ramp_down(m.distance_to(id), 1.0, 2.0); }},
      // REACH's own degree of achievement, where a REACH of it is built; else on it.
      {"reached", true,
       [](M m, S, S id) {
         for (const auto& b : m.behaviors_)
           if (b->name() == "REACH(" + id + ")")
             if (const auto achieved = b->achieved()) return *achieved;
         return ramp_down(m.distance_to(id), 0.0, 0.3);
       }},
  };
  return types;
}

const FuzzyMind::PredicateType* FuzzyMind::predicate_type(const std::string& head) {
  for (const auto& t : predicate_types())
    if (head == t.head) return &t;
  return nullptr;
}

double FuzzyMind::predicate(const std::string& name) const {
  const auto [head, arg] = split_call(name);
  const PredicateType* type = predicate_type(head);
  return type ? type->eval(*this, name, arg) : 0.0;
}

void FuzzyMind::localize(const OdometryIncrement& inc) {
  if (!location_) return;
  location_->predict(inc);
  location_->observe(percepts_);
  const LocationEstimate e = location_->estimate();
  view_.location = {true, e.pose, e.half_x_m, e.half_y_m, e.half_theta_rad, e.reliability, e.vacuous};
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
      localized_ = view_.has_estimate = true;
      odometry_.reset(e.pose);
      return;
    }
  }
  // Dead reckoning corrected as little as H requires: towards the nearest point of H's
  // core, a part each cycle. Where H is wide (along a corridor) the dead-reckoned pose is as
  // good as any in it, and better than H's centre; across, H says more. Where the core is
  // narrow, it is the better guess: there, towards its centre.
  constexpr double k = 0.2;
  Pose2 pose = odometry_.pose();
  const Vec2 edge = location_->nearest_core(pose.position());
  // A jump of H is not followed (jump_gate.hpp).
  const auto verdict = jump_gate_.judge(pose.position(), pose.theta_rad, edge, e.pose.theta_rad, e.half_theta_rad,
                                        std::max(e.half_x_m, e.half_y_m));
  if (verdict == JumpGate::Verdict::hold) return;
  if (verdict == JumpGate::Verdict::reset) {
    odometry_.reset(e.pose);
    return;
  }
  if (verdict == JumpGate::Verdict::remake) {
    // H settled on a look-alike and stayed; the pose from a known start stands (jump_gate.hpp).
    const Belief round{Belief::Kind::uncertain, pose, jump_gate_.last_bound_m(), jump_gate_.last_bound_m(),
                       jump_gate_.last_bound_rad()};
    location_ = make_location(ApproximateMap::from(setup_.map, location_def_.map_uncertainty_m), round, location_def_);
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
  odometry_.reset(pose);
}

Command FuzzyMind::step(const Perception& p) {
  odometry_.apply(p.odometry);
  recent_.update(p);
  trail_.update(p);
  // (The map's x axis, in the trail's frame, as far as the mind knows its heading: the
  // wall vote's angles are laid on the map's walls.)
  percepts_ = extract_features(trail_, wall_vote_, trail_.pose().theta_rad - odometry_.pose().theta_rad);
  localize(p.odometry);
  const Pose2 pose = odometry_.pose();
  grid_.update(pose, p.sonar);
  descriptors_.anchor(percepts_, pose, known_);
  sectors_ = sectors(recent_, setup_.body.radius_m);
  update_task_phase(p);
  for (const auto& n : topo_.nodes())
    if (n.kind != PlaceKind::spot && inside(n.id) > 0.9) last_area_ = n.id;

  monitor(p.time_s);

  if (const Plan* leg = current_leg()) {
    // FOLLOW goes along its corridor toward what its step achieves: a door, an area.
    for (auto& b : behaviors_)
      if (b->toward())
        for (const auto& s : leg->steps)
          if (s.behavior == b->name()) b->set_toward(step_target(s, *b->toward()));
  } else if (setup_.task.kind == TaskSpec::Kind::fetch) {
    // A hand-written plan: FOLLOW heads for the current goal, the pickup, then the delivery.
    const std::string& goal = phase_ == Phase::delivering ? setup_.task.deliver : setup_.task.pickup;
    // (Not CROSS: the goal need not be on the far side of every door the plan crosses.)
    for (auto& b : behaviors_)
      if (const auto toward = b->toward(); toward && b->name().rfind("CROSS(", 0) != 0)
        b->set_toward(target_point(descriptors_, goal, *toward));
  }
  const BehaviorInputs in{pose,    &recent_, &descriptors_, setup_.body.radius_m,
                          &paths_, &grid_,   &sectors_,     def_.plan_round_sensed};
  for (auto& b : behaviors_) b->update(in);
  RuleSet& cxt = plan_->context();
  for (std::size_t i = 0; i < cxt.predicates().size(); ++i)
    if (cxt.predicates()[i].input < 0) cxt.set_predicate(static_cast<int>(i), predicate(cxt.predicate_names()[i]));

  des_.clear();
  plan_->desirability(des_);
  const auto turn = defuzzify(space_.var(ControlSpace::kTurn), des_, ControlSpace::kTurn,
                              space_.var(ControlSpace::kTurn).defuzzifier);
  const auto speed = defuzzify(space_.var(ControlSpace::kSpeed), des_, ControlSpace::kSpeed,
                               space_.var(ControlSpace::kSpeed).defuzzifier);

  const auto out = escape(p);
  const Command cmd = out ? *out
                          : velocity_layer(speed.value_or(space_.var(ControlSpace::kSpeed).fallback),
                                           deg_to_rad(turn.value_or(space_.var(ControlSpace::kTurn).fallback)));

  view_.estimate = pose;
  for (std::size_t i = 0; i < plan_->activations().size(); ++i) {
    view_.activations[i].degree = plan_->activations()[i].context;
    behaviors_[i]->set_context(plan_->activations()[i].context);
  }
  return cmd;
}

double SmoothRamp::step(double target, double max_rate, double max_jerk, double dt) {
  // Aim to close the gap in ~0.4 s, within the rate bound, changing the rate smoothly.
  const double want = std::clamp((target - value) / 0.4, -max_rate, max_rate);
  rate += std::clamp(want - rate, -max_jerk * dt, max_jerk * dt);
  // Arrived when this step crosses the target: then at it, and at rest. (A rate still of
  // the other sign, the value turning back toward a target that has jumped past it, is
  // no arrival: snapped to the target, a speed still falling had leapt up to a new one in
  // a cycle, and a full cup spilt. Pinned by "mind: the velocity layer's ramp never leaps
  // to a target that has jumped past it".)
  const double before = value;
  value += rate * dt;
  if ((before <= target && value > target) || (before >= target && value < target)) {
    value = target;
    rate = 0;
  }
  return value;
}

Command FuzzyMind::velocity_layer(double speed, double turn) {
  // Never faster than half the clearance in a lane ahead as wide as the robot (reference:
  // the speed cap), nor than the body allows. Braking for the cap is immediate.
  double ahead = 0.8;
  for (const Vec2& q : recent_.points())
    if (q.x() > 0 && std::abs(q.y()) < setup_.body.radius_m + 0.05)
      ahead = std::min(ahead, q.x() - setup_.body.radius_m);
  // Half the clearance beyond a 5 cm stand-off: it stops short of what is ahead.
  const double cap = std::max(0.0, ahead - 0.05) / 2;
  // No faster backwards than the speed universe reaches (terms.rules), forwards than the body.
  double target = std::clamp(speed, space_.var(ControlSpace::kSpeed).min, setup_.body.max_speed_mps);
  if (target > 0) target = std::min(target, cap);
  constexpr double dt = 0.1;
  Command cmd;
  // With the coffee on board, gentler: the drive takes each cycle's change of speed at its
  // own acceleration limit, in a pulse, and a change of sign every cycle or two (KEEP-OFF's
  // "slow" and FOLLOW's "medium" trading places beside a person) pumps the slosh, whose
  // period is 0.3 s. A low jerk keeps the speed's acceleration from swinging that fast.
  const bool carrying = phase_ == Phase::delivering;
  cmd.speed_mps = speed_ramp_.step(target, carrying ? def_.carry_accel_mps2 : def_.max_accel_mps2,
                                   carrying ? def_.carry_jerk_mps3 : def_.max_jerk_mps3, dt);
  if (cmd.speed_mps > cap) {
    cmd.speed_mps = speed_ramp_.value = cap;
    speed_ramp_.rate = 0;
  }
  cmd.turn_rps = turn_ramp_.step(std::clamp(turn, -setup_.body.max_turn_rps, setup_.body.max_turn_rps),
                                 def_.max_turn_accel_rps2, def_.max_turn_jerk_rps3, dt);
  return cmd;
}

std::string FuzzyMind::rule_for(const std::string& behavior) const {
  // The last of the plan's rules that names it: the one a reader of the plan sees in charge.
  std::string rule;
  const auto& cxt = plan_->context();
  for (const auto& r : cxt.rules())
    if (r.behavior == behavior) rule = "IF " + r.antecedent.to_string(cxt.predicate_names()) + " THEN " + r.behavior;
  return rule;
}

std::vector<SeenCorridor> FuzzyMind::seen_corridors() const {
  std::vector<SeenCorridor> out;
  for (const auto& c : descriptors_.corridors())
    out.push_back({c.point, c.axis_rad, c.width_m, c.area, c.anchor.degree});
  return out;
}

std::vector<SeenDoor> FuzzyMind::seen_doors() const {
  std::vector<SeenDoor> out;
  for (const auto& d : descriptors_.doors()) out.push_back({d.center, d.wall_angle_rad, d.width_m, d.anchor.degree});
  return out;
}

std::vector<Segment> FuzzyMind::seen_walls() const {
  std::vector<Segment> out;
  for (const auto& w : percepts_.walls) out.push_back({w.a, w.b});
  return out;
}

std::optional<GridView> FuzzyMind::occupancy_grid() const {
  return GridView{grid_.def().cells, grid_.def().cell_m, grid_.origin(), grid_.cells().data()};
}

std::optional<double> FuzzyMind::location_possibility(const Pose2& pose) const {
  if (!location_) return std::nullopt;
  return location_->membership(pose);
}

std::unique_ptr<Mind> make_mind(const MindSetup& setup) { return std::make_unique<FuzzyMind>(setup); }

void check_fuzzy_setup(const MindSetup& setup) {
  const TaskSpec& spec = setup.task;
  if (spec.plan_file.empty()) {
    // The planner's plan: a goal the map offers no way to is "no plan", now (a bad rule
    // file of the rules directory is the RuleError the caller reports as it is).
    try {
      (void)make_plan(setup.map, setup.belief.pose, spec);
    } catch (const NoPlan& e) {
      throw MindCheckError(MindCheckError::Kind::no_way, "", 0, 0, e.what());
    }
    return;
  }
  // A hand-written plan: the mind is built once, so that a bad plan is an input error with
  // its line and column, not a failure halfway into a run.
  try {
    (void)FuzzyMind(setup);
  } catch (const RuleError& e) {
    throw MindCheckError(MindCheckError::Kind::bad_file, e.file(), e.line(), e.col(), e.message());
  }
}

}  // namespace edi::behaviors
