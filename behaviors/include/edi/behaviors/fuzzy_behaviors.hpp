#pragma once
// The fuzzy behaviors' interface and registry. Each behavior is a rule file
// (behaviors/rules/NAME.rules), a schema for the planner (NAME.schema, for those a plan
// chains), and a class (behaviors/src/behaviors/NAME.{hpp,cpp}) that computes its inputs
// each cycle from the sensing memory or from its descriptor. The mind asks of a behavior
// only what this interface offers; behavior_types() builds them by name.

#include "edi/behaviors/blending.hpp"
#include "edi/behaviors/descriptors.hpp"
#include "edi/behaviors/path_grid.hpp"
#include "edi/behaviors/sensing_memory.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace edi::behaviors {

/// Clearances (from the robot's edge) in the 40 deg arcs at +20, -20, +60 and -60 deg.
struct Sectors {
  double front_left_m = 5, front_right_m = 5, left_m = 5, right_m = 5;
  [[nodiscard]] double front_m() const { return std::min(front_left_m, front_right_m); }
};
[[nodiscard]] Sectors sectors(const SensingMemory& memory, double radius_m);

/// What a behavior may look at this cycle.
struct BehaviorInputs {
  Pose2 pose;                   ///< the mind's pose estimate (its own frame)
  const SensingMemory* recent;  ///< the last ~50 echoes, robot frame
  Descriptors* descriptors;
  double radius_m = 0.25;
  const PathGrid* paths = nullptr;      ///< the prior map's free space, for REACH's way round what it knows
  const OccupancyGrid* grid = nullptr;  ///< what the sonars have found, hits against misses, over time
  const Sectors* sectors = nullptr;     ///< sectors(*recent, radius_m), when the caller has them already
  bool plan_round_sensed = true;        ///< REACH's way goes round what the grid holds as well as the map
};

/// What a behavior is for, as its type declares it (BehaviorType::role). The mind's parts
/// read the role, never the name: what counts as progress along a plan, what covers where
/// the robot is, what a stall may be escaped from, how the summary colours it.
enum class BehaviorRole {
  goal_directed,  ///< takes the robot somewhere: FOLLOW, CROSS, REACH, FACE
  perceptual,     ///< moves so as to see what it anchors: SENSE (a corridor), FIND (a door)
  reactive,       ///< answers what is near, wherever the robot is: KEEP-OFF
  holding,        ///< holds the robot at its goal: STILL (no progress, nothing to escape)
};

class FuzzyBehavior : public BlendNode {
public:
  FuzzyBehavior(std::string name, RuleSet rules) : name_(std::move(name)), rules_(std::move(rules)) {}
  /// Sets the rule set's inputs from this cycle's state and computes its predicates.
  virtual void update(const BehaviorInputs& in) = 0;
  void desirability(Desirability& out) override { rules_.desirability(out); }
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] const RuleSet& rules() const { return rules_; }

  /// The plan's context degree for it this cycle, once blended (eq. 4). A behavior that
  /// keeps state across cycles (a side of a door, a way planned) keys it on this.
  virtual void set_context(double /*degree*/) {}
  /// Where it heads when the executive chooses that (FOLLOW: toward what its plan step
  /// achieves); nothing for a behavior that finds its own way.
  [[nodiscard]] virtual std::optional<Vec2> toward() const { return std::nullopt; }
  virtual void set_toward(const Vec2& /*p*/) {}
  /// How far it has achieved its goal, in [0, 1], when it knows (REACH: its target_here);
  /// the plan's reached(X) reads it.
  [[nodiscard]] virtual std::optional<double> achieved() const { return std::nullopt; }
  /// Its debug view: each input and predicate of its rules with this cycle's value.
  [[nodiscard]] std::vector<std::pair<std::string, double>> debug() const;

  /// What its type says it is for, and whether, in a hand-written plan, it heads for the
  /// task's goal (BehaviorType); the id it was built for (NAME(id)). Set once, as it is built.
  void bind(BehaviorRole role, bool heads_for_goal, std::string id) {
    role_ = role;
    heads_for_goal_ = heads_for_goal;
    id_ = std::move(id);
  }
  [[nodiscard]] BehaviorRole role() const { return role_; }
  [[nodiscard]] bool heads_for_goal() const { return heads_for_goal_; }
  [[nodiscard]] const std::string& id() const { return id_; }

protected:
  void set(const char* input, double value);
  RuleSet& rules_mut() { return rules_; }

private:
  std::string name_;
  RuleSet rules_;
  BehaviorRole role_ = BehaviorRole::goal_directed;
  bool heads_for_goal_ = true;
  std::string id_;
};

/// Where a target named by id is now: a place descriptor's centre, a door descriptor's
/// centre, or else `fallback`. Descriptors move as they are anchored, so targets do too.
[[nodiscard]] Vec2 target_point(const Descriptors& d, const std::string& id, const Vec2& fallback);

/// Where a crossing of the door at `door` into `area` leads: `depth_m` inside the area from
/// the edge of it the door is on (or nearest to), abreast of the door. Not the area's centre:
/// a corridor's is metres along the door's wall, and a door's line seen a few degrees off
/// then puts that centre on the wrong side of it.
[[nodiscard]] Vec2 just_inside(const Rect& area, const Vec2& door, double depth_m = 0.5);

// ---- The registry: a behavior's name in a plan ("FOLLOW(Corr-1)") to the code that builds it.

/// What the id in NAME(id) must name for a behavior to be built.
enum class BehaviorArg {
  none,      ///< no id: KEEP-OFF
  corridor,  ///< a corridor of the map: FOLLOW(Corr-1)
  door,      ///< a door of the map: CROSS(Door-5)
  target,    ///< a place or a door of the map: REACH(Desk)
};

/// What a factory is given to build a behavior.
struct BehaviorArgs {
  const std::string& rules_dir;
  const ControlSpace& space;
  std::string id;     ///< the id in NAME(id); empty for BehaviorArg::none
  Vec2 target{0, 0};  ///< for BehaviorArg::target: where the map has the place or door
  /// Where the task's goal is (the goto place, the fetch's pickup), or a point far ahead
  /// when the task has none: what a behavior that heads somewhere starts out toward.
  std::function<Vec2()> task_goal;
};

struct BehaviorType {
  const char* name;  ///< as plans write it: "FOLLOW"
  BehaviorArg arg;
  std::unique_ptr<FuzzyBehavior> (*make)(const BehaviorArgs&);
  bool alias = false;  ///< another spelling of one listed before it ("GOTO" for "REACH"); not offered in errors
  BehaviorRole role = BehaviorRole::goal_directed;
  /// In a hand-written fetch plan, it is led toward the task's current goal (the pickup, then
  /// the delivery). Not CROSS: the goal need not be on the far side of every door it crosses.
  bool heads_for_goal = true;
};

/// Every behavior a plan may name, in the order errors list them
/// (behaviors/src/behavior_registry.cpp; docs/mind.md says how to add one).
[[nodiscard]] const std::vector<BehaviorType>& behavior_types();
/// Adds a behavior type from outside the library (a test, an example, a user's plugin),
/// or replaces the one of that name. Call it before minds are built: the registry is read,
/// unlocked, by every mind of a batch.
void add_behavior_type(const BehaviorType& type);
/// Takes a behavior type out again (a test's, once done).
void remove_behavior_type(const std::string& name);
/// The type with this name, or nullptr.
[[nodiscard]] const BehaviorType* find_behavior_type(const std::string& name);
/// "KEEP-OFF, STILL, FOLLOW(corridor), ..., or REACH(place)": what a plan may name.
[[nodiscard]] std::string behavior_names_expected();

}  // namespace edi::behaviors
