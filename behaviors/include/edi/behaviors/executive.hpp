#pragma once
// The executive of Edi's mind (paper §4): it makes the task's plan and watches it each
// cycle. When the plan cannot succeed (a door on the route seen closed, a door not found
// along its wall, no rule of the plan holding where the robot is, no progress for too long)
// it marks the map as now believed and plans again; with no way at all it waits, then looks
// again. It says what to blend as plan text; the mind installs it. Pinned by the "mind: ..."
// replanning tests of tests/behaviors/fuzzy_mind_test.cpp and "executive: ..."
// (tests/behaviors/executive_test.cpp).

#include "edi/behaviors/descriptors.hpp"
#include "edi/behaviors/plan_blend.hpp"
#include "edi/behaviors/planner.hpp"
#include "edi/behaviors/topology.hpp"
#include "edi/core/mind.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace edi::behaviors {

/// The normal of a door (as anchored) that points into one of the places it joins; nothing
/// when the door or the place is unknown.
[[nodiscard]] std::optional<Vec2> door_normal_into_place(const Descriptors& descriptors, const PriorMap& map,
                                                         const std::string& door, const std::string& place);

class Executive {
public:
  /// `setup` (its map and task) is kept by reference: the mind that owns both outlives it.
  /// `planning`: the planner makes the plan (false: a hand-written one, not watched).
  Executive(const MindSetup& setup, const std::string& rules_dir, bool planning);

  /// The first plan, from the believed start, as text to blend; with no way on the map,
  /// STILL (the robot waits, and plans again later) and the no-plan event in `events`.
  [[nodiscard]] std::string start(std::vector<MindEvent>& events);

  /// What the executive reads of the mind each cycle.
  struct Inputs {
    double t = 0;
    Vec2 here{0, 0};
    const Descriptors& descriptors;
    const PlanBlend& blend;
    bool delivering = false, waiting = false;
    std::function<double(const std::string&)> predicate;  ///< a plan predicate's degree now
  };
  /// One cycle's watch: the text of a new plan when it replans, else nothing.
  [[nodiscard]] std::optional<std::string> monitor(const Inputs& in, std::vector<MindEvent>& events);

  [[nodiscard]] bool planning() const { return planner_.has_value(); }
  /// The leg under way: the first, or the last once delivering; nullptr without a plan.
  [[nodiscard]] const Plan* current_leg(bool delivering) const;
  [[nodiscard]] const TaskPlan& task_plan() const { return task_plan_; }
  [[nodiscard]] const TopologicalMap& topology() const { return topo_; }
  /// The furthest step of the current leg that has been in charge.
  [[nodiscard]] std::size_t step_reached() const { return step_reached_; }
  /// Where a step heads: its door (or, while a door is searched for, the end of the sweep),
  /// its area or its spot.
  [[nodiscard]] Vec2 step_target(const PlanStep& s, const Vec2& fallback, const Descriptors& descriptors) const;
  /// The step of `leg` most in context this cycle, above `above`; nothing if none is.
  [[nodiscard]] const PlanStep* step_in_charge(const Plan& leg, double above, const PlanBlend& blend) const;

  /// The room or corridor the robot is now surely in.
  void surely_in(const std::string& area) { last_area_ = area; }
  /// A spot moved (the fetch stands elsewhere): watch for progress afresh from `t`.
  void restart_progress(double t);
  /// The coffee served: the leg home begins at `t`.
  void restart_leg(double t);

private:
  [[nodiscard]] bool believed_open(const std::string& door) const;
  [[nodiscard]] std::string replan(const Inputs& in, std::vector<MindEvent>& events);

  const MindSetup& setup_;
  std::optional<Planner> planner_;
  TopologicalMap topo_;  ///< the map as now believed: doors seen closed are marked so
  TaskPlan task_plan_;
  std::size_t step_reached_ = 0;
  double progress_best_m_ = 1e9;  ///< closest the robot has come to the current step's target
  double progress_since_s_ = 0.0;
  double covered_since_s_ = 0.0;           ///< when some step of the plan (or KEEP-OFF) was last in context
  std::optional<double> no_plan_since_s_;  ///< when the planner last found no way (then the robot waits)
  std::string last_area_;                  ///< the room or corridor the robot was last surely in
  struct Search {
    std::string door;
    std::vector<Vec2> sweep;  ///< the ends of the stretch still to visit
  };
  std::optional<Search> search_;
};

}  // namespace edi::behaviors
