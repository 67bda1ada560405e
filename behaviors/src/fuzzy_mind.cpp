#include "edi/behaviors/fuzzy_mind.hpp"

#include "edi/behaviors/fuzzy_localizer.hpp"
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
  def.door.leaf_offset_m += setup.localization.map_uncertainty_m;
  def.door.sonar_cone_rad = setup.body.sonar_cone_rad;
  return def;
}

}  // namespace

FuzzyMind::FuzzyMind(const MindSetup& setup, FuzzyMindDef def)
    : setup_(setup),
      def_(std::move(def)),
      space_(ControlSpace::from_file(def_.rules_dir + "/terms.rules", def_.resolution)),
      odometry_(setup.belief.pose),
      localizer_(std::make_unique<FuzzyLocalizer>(setup)),
      paths_(setup.map, setup.body.radius_m, 0.1, kFurnitureMargin * setup.localization.map_uncertainty_m),
      senses_(setup.body, def_.recent_points, def_.trail_points),
      descriptors_(setup.map, anchoring_for(def_.anchoring, setup)),
      plan_(space_),
      // A hand-written plan, even an empty one, is the plan: no planner, no executive's watch.
      executive_(setup_, def_.rules_dir, setup.task.plan_file.empty() && setup.task.plan_text.empty()),
      fetch_(setup.task),
      velocity_(def_.velocity, setup.body, space_.var(ControlSpace::kSpeed).min) {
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
  view_.has_estimate = localizer_->has_estimate();
  view_.estimate = odometry_.pose();
  install_plan(executive_.planning() ? executive_.start(view_.events) : setup.task.plan_text);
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
  for (const auto& r : context.rules())
    if (!plan_.has(r.behavior)) plan_.add(make_behavior(r.behavior, r.line));
  plan_.install(std::move(context), space_, text);
  for (std::size_t i = view_.activations.size(); i < plan_.size(); ++i) {
    const FuzzyBehavior& b = plan_.behavior(i);
    view_.activations.push_back({b.name(), 0.0, b.role() == BehaviorRole::perceptual});
  }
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
  auto behavior = type->make(args);
  behavior->bind(type->role, type->heads_for_goal, arg);
  return behavior;
}

bool FuzzyMind::inside_other(const std::string& id) const {
  for (const auto& n : executive_.topology().nodes())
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
  const TopologicalMap& topo = executive_.topology();
  const int self = topo.node(id);
  for (const auto& e : topo.edges()) {
    if (!e.shared_edge || (e.a != self && e.b != self)) continue;
    // Past the edge into this area (positive), beside the edge's extent.
    const Segment& edge = *e.shared_edge;
    const Vec2 along = (edge.b - edge.a).normalized();
    Vec2 into{-along.y(), along.x()};
    if (into.dot(topo.nodes()[static_cast<std::size_t>(self)].rect.center() - edge.a) < 0) into = -into;
    const double past = into.dot(here - edge.a), t = along.dot(here - edge.a);
    if (t > 0 && t < (edge.b - edge.a).norm() && std::abs(past) < 1.0) v = std::max(v, through(past + 0.35));
  }
  // In a doorway, the door as perceived says better than the drifting estimate how far
  // through the robot is: past its line, on the place's side.
  for (const auto& md : setup_.map.doors) {
    if (std::find(md.connects.begin(), md.connects.end(), id) == md.connects.end()) continue;
    const auto at = descriptors_.door_center(md.id);
    const auto n = door_normal_into_place(descriptors_, setup_.map, md.id, id);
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
      {"obstacle", false, [](M m, S, S) { return ramp_down(m.senses_.sectors().front_m(), 0.25, 0.7); }},
      // The fetch's phases.
      {"fetching", false, [](M m, S, S) { return m.fetch_.phase() == FetchPhase::fetching ? 1.0 : 0.0; }},
      {"waiting", false, [](M m, S, S) { return m.fetch_.phase() == FetchPhase::waiting ? 1.0 : 0.0; }},
      {"delivering", false, [](M m, S, S) { return m.fetch_.phase() == FetchPhase::delivering ? 1.0 : 0.0; }},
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
         if (m.executive_.planning() && m.executive_.step_reached() == 0)
           if (const Plan* leg = m.current_leg(); leg && leg->start == name && !m.inside_other(id)) return 1.0;
         return m.inside(id);
       }},
      // Abreast of a door in a 2.4 m corridor is near it.
      {"near", true, [](M m, S, S id) { return ramp_down(m.distance_to(id), 1.0, 2.0); }},
      // The degree of achievement of a behavior built for it that knows one (REACH); else on it.
      {"reached", true,
       [](M m, S, S id) {
         for (std::size_t i = 0; i < m.plan_.size(); ++i)
           if (const FuzzyBehavior& b = m.plan_.behavior(i); b.id() == id)
             if (const auto achieved = b.achieved()) return *achieved;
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

Command FuzzyMind::step(const Perception& p) {
  odometry_.apply(p.odometry);
  senses_.take(p, odometry_.pose().theta_rad);
  localizer_->update(p.odometry, senses_.percepts(), odometry_);
  view_.location = localizer_->location();
  view_.has_estimate = localizer_->has_estimate();
  const Pose2 pose = odometry_.pose();
  senses_.place(pose, p.sonar);
  descriptors_.anchor(senses_.percepts(), pose, localizer_->known());
  sequence_fetch(p);
  for (const auto& n : executive_.topology().nodes())
    if (n.kind != PlaceKind::spot && inside(n.id) > 0.9) executive_.surely_in(n.id);

  if (auto text = executive_.monitor(executive_inputs(p.time_s), view_.events)) install_plan(*text);

  if (const Plan* leg = current_leg()) {
    // FOLLOW goes along its corridor toward what its step achieves: a door, an area.
    for (std::size_t i = 0; i < plan_.size(); ++i)
      if (FuzzyBehavior& b = plan_.behavior(i); b.toward())
        for (const auto& s : leg->steps)
          if (s.behavior == b.name()) b.set_toward(executive_.step_target(s, *b.toward(), descriptors_));
  } else if (setup_.task.kind == TaskSpec::Kind::fetch) {
    // A hand-written plan: what heads for the goal (BehaviorType::heads_for_goal) heads for
    // the current one, the pickup, then the delivery.
    const std::string& goal = fetch_.delivering() ? setup_.task.deliver : setup_.task.pickup;
    for (std::size_t i = 0; i < plan_.size(); ++i)
      if (FuzzyBehavior& b = plan_.behavior(i); b.heads_for_goal())
        if (const auto toward = b.toward()) b.set_toward(target_point(descriptors_, goal, *toward));
  }
  const BehaviorInputs in{pose,    &senses_.recent(), &descriptors_,      setup_.body.radius_m,
                          &paths_, &senses_.grid(),   &senses_.sectors(), def_.plan_round_sensed};
  for (std::size_t i = 0; i < plan_.size(); ++i) plan_.behavior(i).update(in);
  RuleSet& cxt = plan_.blend().context();
  for (std::size_t i = 0; i < cxt.predicates().size(); ++i)
    if (cxt.predicates()[i].input < 0) cxt.set_predicate(static_cast<int>(i), predicate(cxt.predicate_names()[i]));

  const Desirability& des = plan_.desirability();
  const auto turn =
      defuzzify(space_.var(ControlSpace::kTurn), des, ControlSpace::kTurn, space_.var(ControlSpace::kTurn).defuzzifier);
  const auto speed = defuzzify(space_.var(ControlSpace::kSpeed), des, ControlSpace::kSpeed,
                               space_.var(ControlSpace::kSpeed).defuzzifier);

  const auto out = escape(p);
  const Command cmd = out ? *out
                          : velocity_.command(speed.value_or(space_.var(ControlSpace::kSpeed).fallback),
                                              deg_to_rad(turn.value_or(space_.var(ControlSpace::kTurn).fallback)),
                                              senses_.recent(), fetch_.delivering());

  view_.estimate = pose;
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    view_.activations[i].degree = plan_.context(i);
    plan_.behavior(i).set_context(plan_.context(i));
  }
  return cmd;
}

Executive::Inputs FuzzyMind::executive_inputs(double t) const {
  return {t,
          odometry_.pose().position(),
          descriptors_,
          plan_,
          fetch_.delivering(),
          fetch_.phase() == FetchPhase::waiting,
          [this](const std::string& name) { return predicate(name); }};
}

void FuzzyMind::sequence_fetch(const Perception& p) {
  const FetchSequencer::Inputs in{p,
                                  odometry_.pose(),
                                  [this](const std::string& place) { return predicate("reached(" + place + ")"); },
                                  descriptors_,
                                  paths_,
                                  view_.events};
  switch (fetch_.update(in)) {
    case FetchSequencer::Change::none: break;
    case FetchSequencer::Change::spot_moved: executive_.restart_progress(p.time_s); break;
    case FetchSequencer::Change::served: executive_.restart_leg(p.time_s); break;
  }
}

std::optional<Command> FuzzyMind::escape(const Perception& p) {
  const Plan* leg = current_leg();
  const Vec2 here = odometry_.pose().position();
  escape_.turned(p.odometry.dtheta_rad);
  if (!executive_.planning() || !leg || fetch_.phase() == FetchPhase::waiting || predicate(leg->goal) > 0.5) {
    escape_.idle();
    return std::nullopt;
  }
  if (!escape_.active()) {
    if (!escape_.stalled(here)) return std::nullopt;
    // The step in charge (with KEEP-OFF alone in context, the furthest step reached); at
    // the goal's hold (BehaviorRole::holding), no escape.
    const PlanStep* step = executive_.step_in_charge(*leg, 0.1, plan_);
    if (!step) step = &leg->steps[std::min(executive_.step_reached(), leg->steps.size() - 1)];
    if (plan_.role_of(step->behavior) == BehaviorRole::holding) return std::nullopt;
    const Vec2 target = executive_.step_target(*step, here, descriptors_);
    Vec2 aim = target;
    for (const Vec2& c : paths_.path(here, target)) {
      aim = c;
      if ((c - here).norm() >= StallEscape::kAimAtLeast_m) break;
    }
    if ((aim - here).norm() < 0.05) return std::nullopt;
    escape_.start(aim, here, p.time_s);
    view_.events.push_back({MindEvent::Kind::stalled, {}, {}});
  }
  const auto drive = escape_.drive(odometry_.pose(), p.time_s, setup_.body.max_turn_rps);
  if (!drive) return std::nullopt;
  return velocity_.command(drive->first, drive->second, senses_.recent(), fetch_.delivering());
}

std::string FuzzyMind::rule_for(const std::string& behavior) const {
  // The last of the plan's rules that names it: the one a reader of the plan sees in charge.
  std::string rule;
  const auto& cxt = plan_.blend().context();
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
  for (const auto& w : senses_.percepts().walls) out.push_back({w.a, w.b});
  return out;
}

std::optional<GridView> FuzzyMind::occupancy_grid() const {
  const OccupancyGrid& g = senses_.grid();
  return GridView{g.def().cells, g.def().cell_m, g.origin(), g.cells().data()};
}

std::optional<double> FuzzyMind::location_possibility(const Pose2& pose) const { return localizer_->possibility(pose); }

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
