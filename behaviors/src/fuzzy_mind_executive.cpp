// The executive of Edi's mind (paper §4): it watches the plan each cycle and, when the plan
// cannot succeed (a door on the route seen closed, a door not found along its wall, no
// progress for too long), marks the map and replans; and the fetch's phases (to the pickup,
// the wait for the pour, the delivery). The control cycle itself is in fuzzy_mind.cpp.
#include "edi/behaviors/fuzzy_mind.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace edi::behaviors {
namespace {

constexpr double kHandoffMargin_s = 1.0;  // wait this much past handoff_s before leaving, or trying elsewhere
constexpr double kTakeWait_s = 2.0;       // stopped at the delivery this long with the coffee on: not there
constexpr double kNoProgress_s = 60.0;    // this long without progress, short of the goal: replan
constexpr double kNoPlanRetry_s = 20.0;   // this long without a way to the goal: look again
constexpr double kUncovered_s = 3.0;      // this long with no rule of the plan holding: plan again
constexpr double kThroughDoor_m = 1.5;    // this near a door and past its line is through it

}  // namespace

const Plan* FuzzyMind::current_leg() const {
  if (task_plan_.legs.empty()) return nullptr;
  if (setup_.task.kind == TaskSpec::Kind::fetch && phase_ == Phase::delivering) return &task_plan_.legs.back();
  return &task_plan_.legs.front();
}

bool FuzzyMind::believed_open(const std::string& door) const {
  for (const auto& e : topo_.edges())
    if (e.door == door) return e.state == DoorState::open;
  return false;
}

Vec2 FuzzyMind::step_target(const PlanStep& s, const Vec2& fallback) const {
  if (search_ && search_->door == s.target && !search_->sweep.empty()) return search_->sweep.front();
  if (const auto c = descriptors_.door_center(s.target)) return *c;
  // A crossing leads into its area just beyond the door: CROSS takes its side of the door
  // from this point. Pinned by "CROSS: told it leads into a long corridor, goes through
  // into it, with the door's line seen a few degrees off". A metre in from the area's edge
  // (or its middle, if nearer): the map may have the door and the room's walls each off by
  // a few tenths, and half a metre in fell short of a door anchored 0.55 m inside the
  // room's edge, so that CROSS led back out, circling in front of the door. Pinned by
  // "mind: a crossing's target is beyond a door the map has a little inside its room".
  if (const auto* area = descriptors_.place(s.target); area && !s.door.empty())
    if (const DoorDescriptor* d = descriptors_.door(s.door)) return just_inside(area->rect, d->center, 1.0);
  return target_point(descriptors_, s.target, fallback);
}

const PlanStep* FuzzyMind::step_in_charge(const Plan& leg, double above) const {
  const PlanStep* best = nullptr;
  for (const auto& s : leg.steps)
    for (std::size_t i = 0; i < behaviors_.size(); ++i)
      if (behaviors_[i]->name() == s.behavior && plan_->activations()[i].context > above) {
        above = plan_->activations()[i].context;
        best = &s;
      }
  return best;
}

void FuzzyMind::replan(double t) {
  Vec2 here = odometry_.pose().position();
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
      const Rect in{n.rect.x0 + 0.3, n.rect.y0 + 0.3, n.rect.x1 - 0.3, n.rect.y1 - 0.3};
      if (in.x0 < in.x1 && in.y0 < in.y1)
        here = {std::clamp(here.x(), in.x0, in.x1), std::clamp(here.y(), in.y0, in.y1)};
    }
  const bool delivering = setup_.task.kind == TaskSpec::Kind::fetch && phase_ == Phase::delivering;
  search_.reset();
  step_reached_ = 0;
  progress_best_m_ = 1e9;
  progress_since_s_ = t;
  covered_since_s_ = t;
  std::string text;
  try {
    task_plan_ = planner_->plan_task(setup_.map, topo_, here, setup_.task, delivering);
    text = task_plan_.text;
  } catch (const NoPlan&) {
    // Every way is believed shut. Doors open and close: forget what was learned, except
    // the doors seen closed right now, and try once more.
    for (const auto& d : setup_.map.doors)
      topo_.set_door_state(d.id, descriptors_.closed(d.id) > 0.5 ? DoorState::closed : d.state);
    try {
      task_plan_ = planner_->plan_task(setup_.map, topo_, here, setup_.task, delivering);
      text = task_plan_.text;
    } catch (const NoPlan& e) {
      task_plan_ = {};
      note(e.event());
      install_plan("IF 1 THEN STILL\n");
      no_plan_since_s_ = t;
      return;
    }
  }
  MindEvent replanned{MindEvent::Kind::replan, {}, {}};
  if (const Plan* leg = current_leg()) replanned.ids = leg->doors();
  note(std::move(replanned));
  install_plan(text);
}

void FuzzyMind::monitor(double t) {
  const Plan* leg = current_leg();
  // No way, as the doors are believed: wait, then try again. Doors open, and a door seen
  // shut may have been a person standing in it; what was seen closed is forgotten unless
  // it is still seen so (replan). Pinned by "mind: with no way to the goal, the robot waits
  // and then plans again".
  if (planner_ && !leg && no_plan_since_s_ && t - *no_plan_since_s_ >= kNoPlanRetry_s) {
    no_plan_since_s_.reset();
    replan(t);
    return;
  }
  if (!planner_ || !leg || phase_ == Phase::waiting) return;
  // How far along the plan the robot has got: the furthest step that has been in charge.
  const std::size_t was = step_reached_;
  // Not the goal-holding STILL: the same behavior held the robot at the pickup while the
  // coffee was poured, and is still in charge the moment the leg home begins.
  for (std::size_t i = 0; i < behaviors_.size(); ++i) {
    if (plan_->activations()[i].context <= 0.5) continue;
    const std::string name = behaviors_[i]->name();
    for (std::size_t k = 0; k < leg->steps.size(); ++k)
      if (name == leg->steps[k].behavior && name != "STILL") step_reached_ = std::max(step_reached_, k);
  }
  if (step_reached_ != was) progress_best_m_ = 1e9;
  // The plan covers where the robot is: some step of it, or KEEP-OFF, in context. A robot
  // pushed out of the plan's areas (through a doorway, by a swerve round someone) has no
  // behavior in charge and stands there; plan again from where it is. Pinned by "mind: a
  // robot that strays through an open door out of its plan's areas plans again from where
  // it is".
  double covered = 0.0;
  for (std::size_t i = 0; i < behaviors_.size(); ++i) {
    const std::string& name = behaviors_[i]->name();
    const bool step = name == "KEEP-OFF" || std::any_of(leg->steps.begin(), leg->steps.end(),
                                                        [&](const PlanStep& s) { return s.behavior == name; });
    if (step) covered = std::max(covered, plan_->activations()[i].context);
  }
  if (covered > 0.1) covered_since_s_ = t;
  if (t - covered_since_s_ > kUncovered_s) {
    note({MindEvent::Kind::uncovered, {}, {}});
    replan(t);
    return;
  }
  // A door ahead on the route that the map believes open is seen closed (anchored as a
  // closed door). Not one being crossed: from inside a doorway its jambs fool the test.
  const Vec2 here = odometry_.pose().position();
  for (std::size_t k = step_reached_; k < leg->steps.size(); ++k) {
    const std::string& d = leg->steps[k].door;
    if (d.empty()) continue;
    // In the doorway or past it (toward the area the crossing leads to), no more.
    const auto at = descriptors_.door_center(d);
    if (const auto n = into(d, leg->steps[k].target); at && n && n->dot(here - *at) > -0.35) continue;
    if (believed_open(d) && descriptors_.closed(d) > 0.5) {
      note({MindEvent::Kind::door_seen_closed, {d}, {}});
      topo_.set_door_state(d, DoorState::closed);
      replan(t);
      return;
    }
  }
  // A door the map does not place: once alongside its stretch of wall, sweep it end to end.
  for (const auto& p : leg->perceptual) {
    const DoorDescriptor* d = descriptors_.door(p.target);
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
        note({MindEvent::Kind::no_opening, {d->id}, {}});
        topo_.set_door_state(d->id, DoorState::closed);
        replan(t);
        return;
      }
    }
  }
  // Progress: a further step in charge, or half a metre closer to what the furthest one
  // heads for. Pacing up and down in front of a closed door is none.
  const PlanStep& cur = leg->steps[std::min(step_reached_, leg->steps.size() - 1)];
  const double to_target = (step_target(cur, here) - here).norm();
  if (to_target < progress_best_m_ - 0.5 || predicate(leg->goal) > 0.5) {
    progress_best_m_ = to_target;
    progress_since_s_ = t;
  }
  if (t - progress_since_s_ > kNoProgress_s) {
    // Blame the door the step in charge heads for or crosses, if any.
    std::string door;
    if (const PlanStep* s = step_in_charge(*leg, 0.0))
      door = !s->door.empty() ? s->door : (descriptors_.door(s->target) ? s->target : "");
    // ... but only when stuck at it: a robot stuck elsewhere has learned nothing of doors.
    const auto at = door.empty() ? std::nullopt : descriptors_.door_center(door);
    if (!at || (*at - here).norm() > 2.0) door.clear();
    note(
        {MindEvent::Kind::no_progress, door.empty() ? std::vector<std::string>{} : std::vector{door}, {kNoProgress_s}});
    if (!door.empty()) topo_.set_door_state(door, DoorState::closed);
    replan(t);
  }
}

void FuzzyMind::update_task_phase(const Perception& p) {
  if (setup_.task.kind != TaskSpec::Kind::fetch) return;
  const double moved = std::hypot(p.odometry.dx_m, p.odometry.dy_m);
  // On the spot and below 0.1 m/s is stopped enough to wait: a robot braking to a dead stop
  // facing a counter is turned off the spot by KEEP-OFF first (which is off while waiting).
  still_cycles_ = (moved < 0.01 && std::abs(p.odometry.dtheta_rad) < 0.02) ? still_cycles_ + 1 : 0;
  const std::string& pickup = setup_.task.pickup;
  if (phase_ == Phase::fetching && predicate("reached(" + pickup + ")") > 0.5 && still_cycles_ >= 3) {
    phase_ = Phase::waiting;
    wait_started_s_ = p.time_s;
    if (pickup_search_.tries == 0) begin_search(pickup_search_, pickup);
    return;
  }
  if (phase_ == Phase::delivering) {
    // At the delivery, stopped, the coffee is taken: the load cell goes light. Still heavy a
    // while on, the robot is not where it believes: the map's spot may be out by the map's
    // uncertainty, and the estimate too, as at the pickup. Without a load cell nothing says,
    // and it stays. Pinned by "mind: at the delivery, the load cell says whether the coffee
    // was taken, and not taken the robot stands elsewhere".
    const std::string& deliver = setup_.task.deliver;
    if (!p.cup_full || !*p.cup_full || predicate("reached(" + deliver + ")") <= 0.5 || still_cycles_ < 3) {
      handing_since_s_ = -1.0;
      return;
    }
    if (handing_since_s_ < 0) {
      handing_since_s_ = p.time_s;
      if (deliver_search_.tries == 0) begin_search(deliver_search_, deliver);
    }
    if (p.time_s - handing_since_s_ < kTakeWait_s) return;
    handing_since_s_ = -1.0;
    stand_elsewhere(deliver_search_, deliver, MindEvent::Kind::not_taken,
                    p.time_s);  // (all tried: stay, it may yet be taken)
    return;
  }
  if (phase_ != Phase::waiting) return;
  const double waited = p.time_s - wait_started_s_;
  // With a load cell, the coffee is there when the cup says so; without, after the pour's time.
  const bool served = p.cup_full ? *p.cup_full : waited >= setup_.task.handoff_s + kHandoffMargin_s;
  if (!served && waited >= setup_.task.handoff_s + kHandoffMargin_s) {
    // The pour should have come by now: not served here. The map's spot may be out by the
    // map's uncertainty, and the estimate too; stand elsewhere about it and wait again.
    // Pinned by "mind: at the pickup, the load cell says whether the pour came, and not
    // served the robot stands elsewhere".
    // (Every spot about it tried: wait on here, the pour may yet come.)
    if (stand_elsewhere(pickup_search_, pickup, MindEvent::Kind::not_served, p.time_s)) phase_ = Phase::fetching;
    return;
  }
  if (served) {
    phase_ = Phase::delivering;
    step_reached_ = 0;
    progress_best_m_ = 1e9;
    progress_since_s_ = p.time_s;
  }
}

void FuzzyMind::begin_search(SpotSearch& search, const std::string& place) {
  const auto* spot = descriptors_.place(place);
  if (!spot) return;
  search.base = spot->rect.center();
  // REACH stops short of the centre, on the side it came from: that way, further on.
  const Vec2 d = search.base - odometry_.pose().position();
  search.dir = d.norm() > 0.03 ? Vec2(d.normalized())
                               : Vec2(std::cos(odometry_.pose().theta_rad), std::sin(odometry_.pose().theta_rad));
}

bool FuzzyMind::stand_elsewhere(SpotSearch& search, const std::string& place, MindEvent::Kind why, double t) {
  const auto next = next_spot(search);
  if (!next) return false;
  descriptors_.recenter_spot(place, *next);
  note({why, {place}, {100 * (*next - search.base).norm()}});
  progress_best_m_ = 1e9;
  progress_since_s_ = t;
  return true;
}

std::optional<Vec2> FuzzyMind::next_spot(SpotSearch& search) {
  // Two rings about the spot as believed, a third of a metre and twice that out (the map's
  // error, and the estimate's), each from the way it was approached and then alternately
  // to either side of it. Points the map fills (the bar's counter) are skipped.
  constexpr int kPerRing = 8;
  constexpr double kRings[] = {0.35, 0.7};
  while (search.tries < kPerRing * 2) {
    const int k = search.tries++;
    const int i = k % kPerRing;
    const double side = (i + 1) / 2 * (i % 2 ? 1.0 : -1.0);  // 0, +1, -1, +2, -2, ...
    const Vec2 q = search.base + rotate(search.dir * kRings[k / kPerRing], side * std::numbers::pi / 4);
    if (paths_.free(q)) return q;
  }
  return std::nullopt;
}

}  // namespace edi::behaviors
