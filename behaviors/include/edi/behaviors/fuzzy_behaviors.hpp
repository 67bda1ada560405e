#pragma once
// The fuzzy behaviors. Each is a rule file (behaviors/rules/NAME.rules) plus the code that
// computes its inputs each cycle from the sensing memory or from its descriptor.

#include "edi/behaviors/blending.hpp"
#include "edi/behaviors/descriptors.hpp"
#include "edi/behaviors/path_grid.hpp"
#include "edi/behaviors/sensing_memory.hpp"

#include <optional>
#include <string>

namespace edi::behaviors {

/// Clearances (from the robot's edge) in the 40 deg arcs at +20, -20, +60 and -60 deg.
struct Sectors {
  double front_left_m = 5, front_right_m = 5, left_m = 5, right_m = 5;
  [[nodiscard]] double front_m() const { return std::min(front_left_m, front_right_m); }
};
[[nodiscard]] Sectors sectors(const SensingMemory& memory, double radius_m);

/// What a behavior may look at this cycle.
struct BehaviorInputs {
  Pose2 pose;                     ///< the mind's pose estimate (its own frame)
  const SensingMemory* recent;    ///< the last ~50 echoes, robot frame
  Descriptors* descriptors;
  double radius_m = 0.25;
  const PathGrid* paths = nullptr;  ///< the prior map's free space, for REACH's way round what it knows
  const OccupancyGrid* grid = nullptr;  ///< what the sonars have found, hits against misses, over time
  const Sectors* sectors = nullptr;     ///< sectors(*recent, radius_m), when the caller has them already
  bool plan_round_sensed = true;        ///< REACH's way goes round what the grid holds as well as the map
};

/// Where the rule files are: $EDI_RULES_DIR, else behaviors/rules in the source tree.
[[nodiscard]] std::string default_rules_dir();

class FuzzyBehavior : public BlendNode {
public:
  FuzzyBehavior(std::string name, RuleSet rules) : name_(std::move(name)), rules_(std::move(rules)) {}
  /// Sets the rule set's inputs from this cycle's state and computes its predicates.
  virtual void update(const BehaviorInputs& in) = 0;
  void desirability(Desirability& out) override { rules_.desirability(out); }
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] const RuleSet& rules() const { return rules_; }

protected:
  void set(const char* input, double value);
  RuleSet& rules_mut() { return rules_; }

private:
  std::string name_;
  RuleSet rules_;
};

/// KEEP-OFF: reactive obstacle avoidance on the sensing memory.
class KeepOff final : public FuzzyBehavior {
public:
  KeepOff(const std::string& rules_dir, const ControlSpace& space);
  void update(const BehaviorInputs& in) override;
};

/// FOLLOW(corridor): the rules of Fig. 4 on the corridor descriptor, toward `toward`.
class Follow final : public FuzzyBehavior {
public:
  Follow(const std::string& rules_dir, const ControlSpace& space, std::string corridor, Vec2 toward);
  void update(const BehaviorInputs& in) override;
  void set_toward(const Vec2& p) { toward_ = p; }
  [[nodiscard]] const Vec2& toward() const { return toward_; }

private:
  /// Where across the corridor to drive: 0 (the centerline) unless something ahead stands
  /// there; then the middle of the free part beside it.
  double free_lane(const BehaviorInputs& in, const CorridorDescriptor& c, const Vec2& dir, const Vec2& n);
  std::string corridor_;
  Vec2 toward_;
  double lane_ = 0;  ///< the lane chosen last cycle, kept while it stays free
  bool passing_close_ = false;  ///< last cycle's lane had something within kCloseAhead_m ahead
};

/// CROSS(door): through the door descriptor's opening.
class Cross final : public FuzzyBehavior {
public:
  Cross(const std::string& rules_dir, const ControlSpace& space, std::string door);
  void update(const BehaviorInputs& in) override;

private:
  std::string door_;
  int side_ = 0;  ///< which side of the door the robot started on (+1 along the normal)
  /// Where the grid showed the opening, along the door's wall from the descriptor's centre:
  /// kept while the robot turns toward it, past where the jambs are looked for, and through
  /// the doorway.
  std::optional<double> opening_;
  int idle_cycles_ = 0;  ///< control cycles out of context in a row

public:
  /// How much the plan blends it in now. Out of context for a while (3 s), the next
  /// crossing picks its side afresh (a door crossed out and back); not at a blink: in the
  /// doorway, where in() wavers, the side picked afresh was the one the robot had just
  /// come from, and it turned round and went back out.
  void set_context(double c) {
    idle_cycles_ = c < 0.02 ? idle_cycles_ + 1 : 0;
    if (idle_cycles_ >= kForgetCycles) side_ = 0, opening_.reset();
  }
  static constexpr int kForgetCycles = 30;
};

/// SENSE(corridor): perceptual; slows in the corridor while its walls are not anchored.
class Sense final : public FuzzyBehavior {
public:
  Sense(const std::string& rules_dir, const ControlSpace& space, std::string corridor);
  void update(const BehaviorInputs& in) override;

private:
  std::string corridor_;
};

/// FIND(door): perceptual; a search pace alongside the stretch of wall where the door is.
class Find final : public FuzzyBehavior {
public:
  Find(const std::string& rules_dir, const ControlSpace& space, std::string door);
  void update(const BehaviorInputs& in) override;

private:
  std::string door_;
};

/// Where a target named by id is now: a place descriptor's centre, a door descriptor's
/// centre, or else `fallback`. Descriptors move as they are anchored, so targets do too.
[[nodiscard]] Vec2 target_point(const Descriptors& d, const std::string& id, const Vec2& fallback);

/// FACE(target): turn on the spot toward a place or door.
class Face final : public FuzzyBehavior {
public:
  Face(const std::string& rules_dir, const ControlSpace& space, std::string target, Vec2 fallback);
  void update(const BehaviorInputs& in) override;

private:
  std::string target_;
  Vec2 fallback_;
};

/// GO-TO/REACH(place): drive to the place's centre and stop on it.
class Reach final : public FuzzyBehavior {
public:
  Reach(const std::string& rules_dir, const ControlSpace& space, std::string place, Vec2 fallback);
  void update(const BehaviorInputs& in) override;
  [[nodiscard]] double here() const;  ///< TargetHere: the degree of goal achievement
  /// How much the plan blends it in now: it plans its way only when it matters.
  void set_context(double c) { context_ = c; }

private:
  std::string place_;
  Vec2 fallback_;
  double context_ = 0;
  std::vector<Vec2> way_;  ///< corners still to pass, the target last
  std::optional<Vec2> goal_;  ///< where the way to a place ends (the place, or beside it where it is not free)
  int turn_sign_ = 0;      ///< turning round to a target behind: +1 left, -1 right
  Vec2 planned_for_{1e9, 1e9};
  int since_plan_ = 0;
};

/// STILL: stop and hold.
class Still final : public FuzzyBehavior {
public:
  Still(const std::string& rules_dir, const ControlSpace& space);
  void update(const BehaviorInputs&) override { rules_mut().update_predicates(); }
};

}  // namespace edi::behaviors
