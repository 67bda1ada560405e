#pragma once
// Plans as context rules (paper §4, Fig. 9), by goal regression over the behavior schemas
// (schema.hpp) on the topological map. Going backwards from the goal, each step is a
// behavior whose schema achieves the proposition the next step needs: REACH(goal) needs
// in(goal's area), which CROSS(door) achieves from near(door), which FOLLOW(corridor) — or,
// in a room, REACH(door) — achieves from in(that area), and so on back to where the robot
// is. The cheapest such chain wins (Dijkstra on the propositions, by the distance between
// where each is achieved). Each step's context is its preconditions and not its effect (a
// triangle table); `obstacle -> KEEP-OFF` is added on top; for every descriptor the steps
// need anchored, `NOT anchored(X) -> SENSE(X)` or `FIND(X)` (whichever schema achieves
// anchored(X) from nothing) is added below.

#include "edi/behaviors/schema.hpp"
#include "edi/behaviors/topology.hpp"
#include "edi/core/mind_event.hpp"

#include <stdexcept>
#include <string>

namespace edi::behaviors {

/// The goal cannot be reached over the doors believed open.
/// No way to the goal. Its text is its event's sentence (describe), the event what the mind
/// notes when it finds itself without a plan.
class NoPlan : public std::runtime_error {
public:
  explicit NoPlan(MindEvent event) : std::runtime_error(describe(event)), event_(std::move(event)) {}
  [[nodiscard]] const MindEvent& event() const { return event_; }

private:
  MindEvent event_;
};

struct PlanStep {
  std::string context;   ///< a formula in the rule language
  std::string behavior;  ///< e.g. "CROSS(Door-5)"
  std::string target;    ///< what the step heads for: its effect's object (a door, an area, a spot)
  std::string door;      ///< the door this step crosses, if it is a crossing
};

/// One goal's plan: the steps from the start to the goal (start first; the last one holds
/// the goal), and the perceptual rules.
struct Plan {
  std::string goal;   ///< the goal proposition, e.g. "reached(Room-5)"
  std::string start;  ///< where the plan starts from, e.g. "in(Office)" (empty: anywhere)
  std::vector<PlanStep> steps;
  std::vector<PlanStep> perceptual;
  /// The doors the route goes through, in order.
  [[nodiscard]] std::vector<std::string> doors() const;
};

/// A task's plan: one leg for goto; out and back for fetch (only back once delivering).
struct TaskPlan {
  std::string text;
  std::vector<Plan> legs;
};

class Planner {
public:
  /// Checks the schemas: some behavior achieves `stopped` (it holds the goal), and every
  /// variable of a conditional line is bound elsewhere. Throws RuleError.
  explicit Planner(std::vector<Schema> schemas);
  /// The schemas in `dir` (behaviors/rules). Throws RuleError.
  [[nodiscard]] static Planner from_dir(const std::string& dir);

  /// The plan that takes the robot from `start` (a point of its map) to `goal` (a ground
  /// proposition, e.g. in(Room-5) or reached(Desk)). Throws NoPlan.
  [[nodiscard]] Plan plan(const PriorMap& map, const TopologicalMap& topo, const Vec2& start, const Atom& goal) const;

  /// goto and fetch as plans; wander as KEEP-OFF alone. `delivering`: a fetch whose cup is
  /// loaded already needs only the way back. Throws NoPlan.
  [[nodiscard]] TaskPlan plan_task(const PriorMap& map, const TopologicalMap& topo, const Vec2& start,
                                   const TaskSpec& task, bool delivering = false) const;

  [[nodiscard]] const std::vector<Schema>& schemas() const { return schemas_; }

private:
  std::vector<Schema> schemas_;
  const Schema* holder_ = nullptr;
};

/// The goal proposition of a task's target place: reached(P).
[[nodiscard]] Atom goal_of(const std::string& place);

/// A plan's rules: `guard` (e.g. "fetching") is and-ed into every context.
[[nodiscard]] std::string plan_text(const Plan& plan, const std::string& guard = "");

/// The whole plan's text for a task, with the schemas in the default rule directory.
/// Throws NoPlan, RuleError.
[[nodiscard]] std::string make_plan(const PriorMap& map, const Pose2& start, const TaskSpec& task);

}  // namespace edi::behaviors
