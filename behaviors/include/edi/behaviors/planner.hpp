#pragma once
// Plans as context rules (paper §4, Fig. 9), by regression along a route of the
// topological map. Going backwards from the goal, each step's behavior achieves the
// precondition of the one after it: REACH(goal) needs in(goal's area), which CROSS(door)
// achieves from near(door), which FOLLOW(corridor) — or, in a room, REACH(door) — achieves
// from in(that area). Each step's context is its precondition and not the next step's
// (a triangle table), and `obstacle -> KEEP-OFF` is added on top.

#include "edi/behaviors/topology.hpp"

#include <stdexcept>
#include <string>

namespace edi::behaviors {

/// The goal cannot be reached over the doors believed open.
class NoPlan : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct PlanStep {
  std::string context;   ///< a formula in the rule language
  std::string behavior;  ///< e.g. "CROSS(Door-5)"
};

/// The steps that take the robot from `start` (a point in its map) to `goal` (a place id),
/// goal first. Throws NoPlan.
[[nodiscard]] std::vector<PlanStep> plan_route(const TopologicalMap& topo, const Vec2& start, const std::string& goal);

/// The steps as context rules: `guard` (e.g. "fetching") is and-ed into every context.
[[nodiscard]] std::string plan_text(const std::vector<PlanStep>& steps, const std::string& guard = "");

/// The whole plan for a task from a start pose: goto and fetch as routes, wander as
/// KEEP-OFF alone. Throws NoPlan.
[[nodiscard]] std::string make_plan(const PriorMap& map, const Pose2& start, const TaskSpec& task);

}  // namespace edi::behaviors
