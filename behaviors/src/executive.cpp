#include "edi/behaviors/executive.hpp"

#include <algorithm>
#include <cmath>

namespace edi::behaviors {
namespace {

constexpr double kNoProgress_s = 60.0;          // this long without progress, short of the goal: replan
constexpr double kNoPlanRetry_s = 20.0;         // this long without a way to the goal: look again
constexpr double kUncovered_s = 3.0;            // this long with no rule of the plan holding: plan again
constexpr double kThroughDoor_m = 1.5;          // this near a door and past its line is through it
const char* const kWait = "IF 1 THEN STILL\n";  // no way on the map: wait rather than wander

}  // namespace

std::optional<Vec2> door_normal_into_place(const Descriptors& descriptors, const PriorMap& map, const std::string& door,
                                           const std::string& place) {
  const DoorDescriptor* dd = descriptors.door(door);
  const auto* p = descriptors.place(place);
  const MapDoor* md = nullptr;
  for (const auto& m : map.doors)
    if (m.id == door) md = &m;
  if (!dd || !p || !md) return std::nullopt;
  return door_normal_into(*dd, *md, p->rect);
}

Executive::Executive(const MindSetup& setup, const std::string& rules_dir, bool planning)
    : setup_(setup), topo_(setup.map) {
  if (planning) planner_.emplace(Planner::from_dir(rules_dir));
}

std::string Executive::start(std::vector<MindEvent>& events) {
  try {
    task_plan_ = planner_->plan_task(setup_.map, topo_, setup_.belief.pose.position(), setup_.task);
    return task_plan_.text;
  } catch (const NoPlan& e) {
    events.push_back(e.event());
    no_plan_since_s_ = 0.0;
    return kWait;
  }
}

const Plan* Executive::current_leg(bool delivering) const {
  if (task_plan_.legs.empty()) return nullptr;
  if (setup_.task.kind == TaskSpec::Kind::fetch && delivering) return &task_plan_.legs.back();
  return &task_plan_.legs.front();
}

bool Executive::believed_open(const std::string& door) const {
  for (const auto& e : topo_.edges())
    if (e.door == door) return e.state == DoorState::open;
  return false;
}

Vec2 Executive::step_target(const PlanStep& s, const Vec2& fallback, const Descriptors& descriptors) const {
  if (search_ && search_->door == s.target && !search_->sweep.empty()) return search_->sweep.front();
  if (const auto c = descriptors.door_center(s.target)) return *c;
  // A crossing leads into its area just beyond the door: CROSS takes its side of the door
  // from this point. Pinned by "CROSS: told it leads into a long corridor, goes through
  // into it, with the door's line seen a few degrees off". A metre in from the area's edge
  // (or its middle, if nearer): the map may have the door and the room's walls each off by
  // a few tenths, and half a metre in fell short of a door anchored 0.55 m inside the
  // room's edge, so that CROSS led back out, circling in front of the door. Pinned by
  // "mind: a crossing's target is beyond a door the map has a little inside its room".
  if (const auto* area = descriptors.place(s.target); area && !s.door.empty())
    if (const DoorDescriptor* d = descriptors.door(s.door)) return just_inside(area->rect, d->center, 1.0);
  return target_point(descriptors, s.target, fallback);
}

const PlanStep* Executive::step_in_charge(const Plan& leg, double above, const PlanBlend& blend) const {
  const PlanStep* best = nullptr;
  for (const auto& s : leg.steps)
    for (std::size_t i = 0; i < blend.size(); ++i)
      if (blend.behavior(i).name() == s.behavior && blend.context(i) > above) {
        above = blend.context(i);
        best = &s;
      }
  return best;
}

void Executive::restart_progress(double t) {
  progress_best_m_ = 1e9;
  progress_since_s_ = t;
}

void Executive::restart_leg(double t) {
  step_reached_ = 0;
  restart_progress(t);
}

std::string Executive::replan(const Inputs& in, std::vector<MindEvent>& events) {
  Vec2 here = in.here;
  const double t = in.t;
  // From inside the area the robot was last surely in, when the estimate is near its edge
  // or just past it: an estimate that drifts on into the overlap of two areas (pressed
  // against a closed door) plans from the wrong one, and that plan has no door in it.
  // Pinned by "mind: a replan starts from the area the robot was last surely in, not one
  // the estimate has drifted into".
  // Not when the estimate is inside an area that a door believed open, close by, joins to
  // that one: then the robot went through (a swerve round a walker ends in a doorway), and
  // a plan from the area it left has no step for where it is. Pinned by "mind: a robot
  // that strays through an open door out of its plan's areas plans again from where it is".
  bool went_through = false;
  for (const auto& e : topo_.edges()) {
    if (e.door.empty() || e.state != DoorState::open) continue;
    const TopoNode& a = topo_.nodes()[static_cast<std::size_t>(e.a)];
    const TopoNode& b = topo_.nodes()[static_cast<std::size_t>(e.b)];
    const TopoNode* other = a.id == last_area_ ? &b : b.id == last_area_ ? &a : nullptr;
    if (other && other->rect.contains(here) && (e.at - here).norm() < kThroughDoor_m) went_through = true;
  }
  for (const auto& n : topo_.nodes())
    if (!went_through && n.id == last_area_ && n.rect.distance(here) < 1.0) {
      const Rect inner{n.rect.x0 + 0.3, n.rect.y0 + 0.3, n.rect.x1 - 0.3, n.rect.y1 - 0.3};
      if (inner.x0 < inner.x1 && inner.y0 < inner.y1)
        here = {std::clamp(here.x(), inner.x0, inner.x1), std::clamp(here.y(), inner.y0, inner.y1)};
    }
  search_.reset();
  restart_leg(t);
  covered_since_s_ = t;
  try {
    task_plan_ = planner_->plan_task(setup_.map, topo_, here, setup_.task, in.delivering);
  } catch (const NoPlan&) {
    // Every way is believed shut. Doors open and close: forget what was learned, except
    // the doors seen closed right now, and try once more.
    for (const auto& d : setup_.map.doors)
      topo_.set_door_state(d.id, in.descriptors.closed(d.id) > 0.5 ? DoorState::closed : d.state);
    try {
      task_plan_ = planner_->plan_task(setup_.map, topo_, here, setup_.task, in.delivering);
    } catch (const NoPlan& e) {
      task_plan_ = {};
      events.push_back(e.event());
      no_plan_since_s_ = t;
      return kWait;
    }
  }
  MindEvent replanned{MindEvent::Kind::replan, {}, {}};
  if (const Plan* leg = current_leg(in.delivering)) replanned.ids = leg->doors();
  events.push_back(std::move(replanned));
  return task_plan_.text;
}

std::optional<std::string> Executive::monitor(const Inputs& in, std::vector<MindEvent>& events) {
  const double t = in.t;
  const Plan* leg = current_leg(in.delivering);
  // No way, as the doors are believed: wait, then try again. Doors open, and a door seen
  // shut may have been a person standing in it; what was seen closed is forgotten unless
  // it is still seen so (replan). Pinned by "mind: with no way to the goal, the robot waits
  // and then plans again".
  if (planner_ && !leg && no_plan_since_s_ && t - *no_plan_since_s_ >= kNoPlanRetry_s) {
    no_plan_since_s_.reset();
    return replan(in, events);
  }
  if (!planner_ || !leg || in.waiting) return std::nullopt;
  const PlanBlend& blend = in.blend;
  // How far along the plan the robot has got: the furthest step that has been in charge.
  const std::size_t was = step_reached_;
  // Not the goal-holding behavior (BehaviorRole::holding): the same STILL held the robot at
  // the pickup while the coffee was poured, and is still in charge the moment the leg home
  // begins.
  for (std::size_t i = 0; i < blend.size(); ++i) {
    if (blend.context(i) <= 0.5) continue;
    const FuzzyBehavior& b = blend.behavior(i);
    for (std::size_t k = 0; k < leg->steps.size(); ++k)
      if (b.name() == leg->steps[k].behavior && b.role() != BehaviorRole::holding)
        step_reached_ = std::max(step_reached_, k);
  }
  if (step_reached_ != was) progress_best_m_ = 1e9;
  // The plan covers where the robot is: some step of it, or a reactive behavior (KEEP-OFF),
  // in context. A robot pushed out of the plan's areas (through a doorway, by a swerve round
  // someone) has no behavior in charge and stands there; plan again from where it is.
  // Pinned by "mind: a robot that strays through an open door out of its plan's areas plans
  // again from where it is".
  double covered = 0.0;
  for (std::size_t i = 0; i < blend.size(); ++i) {
    const FuzzyBehavior& b = blend.behavior(i);
    const bool step =
        b.role() == BehaviorRole::reactive ||
        std::any_of(leg->steps.begin(), leg->steps.end(), [&](const PlanStep& s) { return s.behavior == b.name(); });
    if (step) covered = std::max(covered, blend.context(i));
  }
  if (covered > 0.1) covered_since_s_ = t;
  if (t - covered_since_s_ > kUncovered_s) {
    events.push_back({MindEvent::Kind::uncovered, {}, {}});
    return replan(in, events);
  }
  // A door ahead on the route that the map believes open is seen closed (anchored as a
  // closed door). Not one being crossed: from inside a doorway its jambs fool the test.
  const Vec2 here = in.here;
  for (std::size_t k = step_reached_; k < leg->steps.size(); ++k) {
    const std::string& d = leg->steps[k].door;
    if (d.empty()) continue;
    // In the doorway or past it (toward the area the crossing leads to), no more.
    const auto at = in.descriptors.door_center(d);
    if (const auto n = door_normal_into_place(in.descriptors, setup_.map, d, leg->steps[k].target);
        at && n && n->dot(here - *at) > -0.35)
      continue;
    if (believed_open(d) && in.descriptors.closed(d) > 0.5) {
      events.push_back({MindEvent::Kind::door_seen_closed, {d}, {}});
      topo_.set_door_state(d, DoorState::closed);
      return replan(in, events);
    }
  }
  // A door the map does not place: once alongside its stretch of wall, sweep it end to end.
  for (const auto& p : leg->perceptual) {
    const DoorDescriptor* d = in.descriptors.door(p.target);
    if (!d || d->position_known) continue;
    if (d->found) {
      if (search_ && search_->door == d->id) search_.reset();
      continue;
    }
    if (!search_ && distance_to_segment(here, d->span_a, d->span_b) < 2.0) {
      const bool a_nearer = (here - d->span_a).norm() < (here - d->span_b).norm();
      const Vec2 near_end = a_nearer ? d->span_a : d->span_b, far_end = a_nearer ? d->span_b : d->span_a;
      search_ = Search{d->id, {far_end}};
      // Starting well inside the stretch: the part behind is swept on the way back.
      const Vec2 u = (far_end - near_end).normalized();
      if (u.dot(here - near_end) > 1.0) search_->sweep.push_back(near_end);
    }
    if (search_ && search_->door == d->id) {
      const Vec2 u = (d->span_b - d->span_a).norm() > 1e-6 ? Vec2((d->span_b - d->span_a).normalized()) : Vec2(1, 0);
      if (std::abs(u.dot(here - search_->sweep.front())) < 0.3) search_->sweep.erase(search_->sweep.begin());
      if (search_->sweep.empty()) {
        events.push_back({MindEvent::Kind::no_opening, {d->id}, {}});
        topo_.set_door_state(d->id, DoorState::closed);
        return replan(in, events);
      }
    }
  }
  // Progress: a further step in charge, or half a metre closer to what the furthest one
  // heads for. Pacing up and down in front of a closed door is none.
  const PlanStep& cur = leg->steps[std::min(step_reached_, leg->steps.size() - 1)];
  const double to_target = (step_target(cur, here, in.descriptors) - here).norm();
  if (to_target < progress_best_m_ - 0.5 || in.predicate(leg->goal) > 0.5) {
    progress_best_m_ = to_target;
    progress_since_s_ = t;
  }
  if (t - progress_since_s_ <= kNoProgress_s) return std::nullopt;
  // Blame the door the step in charge heads for or crosses, if any ...
  std::string door;
  if (const PlanStep* s = step_in_charge(*leg, 0.0, blend))
    door = !s->door.empty() ? s->door : (in.descriptors.door(s->target) ? s->target : "");
  // ... but only when stuck at it: a robot stuck elsewhere has learned nothing of doors.
  const auto at = door.empty() ? std::nullopt : in.descriptors.door_center(door);
  if (!at || (*at - here).norm() > 2.0) door.clear();
  events.push_back(
      {MindEvent::Kind::no_progress, door.empty() ? std::vector<std::string>{} : std::vector{door}, {kNoProgress_s}});
  if (!door.empty()) topo_.set_door_state(door, DoorState::closed);
  return replan(in, events);
}

}  // namespace edi::behaviors
