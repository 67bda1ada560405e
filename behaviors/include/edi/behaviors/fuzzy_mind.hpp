#pragma once
// Edi's mind: fuzzy behaviors blended by the context rules of a plan (paper §3-4).
// Each cycle: carry the sensing memory along by odometry and add the new echoes, update
// the occupancy grid, extract features, anchor the descriptors, compute each behavior's
// inputs and the plan's predicates, blend (eq. 4), defuzzify once at the top, and pass the
// result through a velocity layer that caps speed by the clearance ahead.

#include "edi/behaviors/defuzzify.hpp"
#include "edi/behaviors/fuzzy_behaviors.hpp"
#include "edi/behaviors/jump_gate.hpp"
#include "edi/behaviors/localization.hpp"
#include "edi/behaviors/planner.hpp"
#include "edi/core/dead_reckoning.hpp"
#include "edi/core/mind.hpp"
#include "edi/core/mind_registry.hpp"

#include <deque>
#include <memory>
#include <optional>

namespace edi::behaviors {

struct FuzzyMindDef {
  ControlSpaceDef resolution;  ///< other resolutions than the rule files' (terms.rules)
  /// KEEP-OFF's sensing memory. Flakey kept its last 50 readings, which at its firing rate
  /// spanned a second or two; a ring of 16 firing at 10 Hz needs ~150 for the same span.
  std::size_t recent_points = 150;
  // The velocity layer: speed is ramped with bounded acceleration and jerk (smooth motion,
  // and a cup that does not slosh), except when braking for what is ahead.
  double max_accel_mps2 = 0.5;
  double max_jerk_mps3 = 2.5;
  double carry_accel_mps2 = 0.35;  ///< the same, with a full cup on board
  double carry_jerk_mps3 = 1.0;
  double max_turn_accel_rps2 = 2.0;
  double max_turn_jerk_rps3 = 20.0;
  std::size_t trail_points = 300;  ///< side echoes, for fitting walls
  std::string rules_dir = default_rules_dir();
  AnchoringDef anchoring;
  /// REACH plans its way round what the sonars found (off the map's walls) as well as what
  /// the map knows. Off, it plans on the map alone (to show what anchoring does by itself).
  bool plan_round_sensed = true;
};

/// A set point that follows its target with bounded rate of change and bounded change of
/// that rate (acceleration and jerk, for a speed): the velocity layer's speed and turn.
struct SmoothRamp {
  double value = 0.0, rate = 0.0;
  double step(double target, double max_rate, double max_jerk, double dt);
};

class FuzzyMind final : public Mind {
public:
  /// Without a plan in the task, the planner makes one (planner.hpp) and the executive
  /// monitors it: a door on the route seen closed, a door not found along its wall, or no
  /// progress for too long marks the map and replans. When the map offers no way to the
  /// goal the mind holds still (the level check reports it as "no plan").
  /// Throws RuleError for a bad rule file, schema or plan.
  explicit FuzzyMind(const MindSetup& setup, FuzzyMindDef def = {});
  Command step(const Perception& perception) override;
  [[nodiscard]] const MindView& view() const override { return view_; }
  [[nodiscard]] std::string name() const override { return "fuzzy"; }

  // MindInspection: what pictures, traces and metrics read.
  [[nodiscard]] std::vector<SeenCorridor> seen_corridors() const override;
  [[nodiscard]] std::vector<SeenDoor> seen_doors() const override;
  [[nodiscard]] std::vector<Segment> seen_walls() const override;
  [[nodiscard]] std::optional<GridView> occupancy_grid() const override;
  [[nodiscard]] std::string rule_for(const std::string& behavior) const override;
  [[nodiscard]] std::optional<double> location_possibility(const Pose2& pose) const override;

  // Read-only state, for tests.
  [[nodiscard]] const Descriptors* descriptors() const { return &descriptors_; }
  [[nodiscard]] const Percepts* percepts() const { return &percepts_; }
  [[nodiscard]] const OccupancyGrid* occupancy() const { return &grid_; }
  [[nodiscard]] const SensingMemory& recent() const { return recent_; }
  /// The side echoes walls are fitted to (extract_features' input).
  [[nodiscard]] const SensingMemory& trail() const { return trail_; }
  [[nodiscard]] const OccupancyGrid& grid() const { return grid_; }
  [[nodiscard]] const Blend& plan() const { return *plan_; }
  [[nodiscard]] const std::string& plan_text() const { return plan_text_; }
  /// The fuzzy location, or nullptr when the level turns localization off.
  [[nodiscard]] const FuzzyLocation* location() const { return location_.get(); }
  /// The planner's plan, by legs (empty for a hand-written plan).
  [[nodiscard]] const TaskPlan& task_plan() const { return task_plan_; }

private:
  [[nodiscard]] Command velocity_layer(double speed, double turn);
  std::unique_ptr<FuzzyBehavior> make_behavior(const std::string& name, int line);
  /// A predicate a plan may use, by name ("near(Door-5)"): predicate_types() is the one
  /// table of them (docs/mind.md lists them).
  [[nodiscard]] double predicate(const std::string& name) const;
  struct PredicateType {
    const char* head;  ///< "near"
    bool takes_id;     ///< head(X) with X an id of the map; else the bare head
    double (*eval)(const FuzzyMind& mind, const std::string& name, const std::string& id);
  };
  [[nodiscard]] static const std::vector<PredicateType>& predicate_types();
  [[nodiscard]] static const PredicateType* predicate_type(const std::string& head);
  /// How far the robot is from a place (its rect) or a door (its descriptor's centre).
  [[nodiscard]] double distance_to(const std::string& id) const;
  /// in(X) or at(X) as the estimate and the doors perceived have it (predicate may take a
  /// leg's start area as given).
  [[nodiscard]] double inside(const std::string& id) const;
  /// Well inside (above 0.5) some room or corridor other than `id`.
  [[nodiscard]] bool inside_other(const std::string& id) const;
  [[nodiscard]] Vec2 place_point(const std::string& id, int line) const;
  void update_task_phase(const Perception& p);
  /// Parses a plan's text, builds the behaviors it names that do not exist yet, and blends
  /// them all (those out of the plan have no rule, so no context).
  void install_plan(const std::string& text);
  void replan(double t);
  void monitor(double t);
  void note(MindEvent event) { view_.events.push_back(std::move(event)); }
  [[nodiscard]] const Plan* current_leg() const;
  [[nodiscard]] bool believed_open(const std::string& door) const;
  /// The normal of a door (as anchored) that points into one of the places it joins.
  [[nodiscard]] std::optional<Vec2> into(const std::string& door, const std::string& place) const;
  /// Where a FOLLOW step heads: its door (or, while a door is searched for, the end of the
  /// sweep), its area or its spot.
  [[nodiscard]] Vec2 step_target(const PlanStep& s, const Vec2& fallback) const;
  /// The step of `leg` most in context this cycle, above `above`; nothing if none is.
  [[nodiscard]] const PlanStep* step_in_charge(const Plan& leg, double above) const;

  MindSetup setup_;
  FuzzyMindDef def_;
  ControlSpace space_;
  DeadReckoning odometry_;  ///< the pose the mind acts on: dead reckoning, corrected by H
  std::unique_ptr<FuzzyLocation> location_;
  LocalizationDef location_def_;                 ///< how H was made, to make it again round dead reckoning
  PathGrid paths_;                               ///< the prior map's free space
  bool localized_ = false;                       ///< H has been reliable at least once (from ignorance: not yet)
  int settled_cycles_ = 0;                       ///< from ignorance: cycles H has been one narrow place
  std::optional<Descriptors::PoseKnown> known_;  ///< how well H knows the pose, once settled
  JumpGate jump_gate_;                           ///< whether H is followed, or has jumped
  bool settled_ = true;                          ///< H may be used (false from ignorance until it settles)
  void localize(const OdometryIncrement& inc);
  SensingMemory recent_, trail_;
  OccupancyGrid grid_;
  Descriptors descriptors_;
  WallVote wall_vote_;  ///< wall fitting (for this robot's sonar cone), its vote kept across cycles
  Percepts percepts_;
  Sectors sectors_;
  std::vector<std::unique_ptr<FuzzyBehavior>> behaviors_;
  std::unique_ptr<Blend> plan_;
  std::string plan_text_;
  // The executive: the planner, the map as now believed, and what it watches.
  std::optional<Planner> planner_;
  TopologicalMap topo_;
  TaskPlan task_plan_;
  double progress_best_m_ = 1e9;           ///< closest the robot has come to the current step's target
  std::optional<double> no_plan_since_s_;  ///< when the planner last found no way (then the robot waits)
  std::string last_area_;                  ///< the room or corridor the robot was last surely in (in() above 0.9)
  double progress_since_s_ = 0.0;
  double covered_since_s_ = 0.0;  ///< when some step of the plan (or KEEP-OFF) was last in context
  struct Search {
    std::string door;
    std::vector<Vec2> sweep;  ///< the ends of the stretch still to visit
  };
  std::optional<Search> search_;
  std::size_t step_reached_ = 0;  ///< the furthest step of the current leg that has been in charge
  Desirability des_;
  MindView view_;
  SmoothRamp speed_ramp_, turn_ramp_;
  // The way out of a stall (fuzzy_mind_escape.cpp): where the robot has been lately, and
  // the escape under way, if any.
  struct Escape {
    Vec2 aim{0, 0};   ///< the first corner of the free way to what the step heads for
    Vec2 from{0, 0};  ///< where the robot was when it set off along it
    double started_s = 0.0;
    bool driving = false;  ///< turned to the way, and now going along it
  };
  struct Track {
    Vec2 position;
    double turned_rad;  ///< the heading's change since the start, unwrapped
  };
  std::deque<Track> recent_track_;  ///< one a cycle, the last 5 s (fuzzy_mind_escape.cpp)
  double turned_rad_ = 0.0;
  std::optional<Escape> escape_;
  /// A stall seen, or an escape under way: the command that takes the robot out of it.
  [[nodiscard]] std::optional<Command> escape(const Perception& p);
  // The fetch sequence: to the pickup, wait for the pour, to the delivery.
  enum class Phase { fetching, waiting, delivering } phase_ = Phase::fetching;
  double wait_started_s_ = 0.0;
  int still_cycles_ = 0;
  // Not served where the map puts the pickup (the cup's load cell stayed light), or the
  // coffee not taken where it puts the delivery (the cell stayed heavy): stand a little
  // further on, then round about, until it is.
  struct SpotSearch {
    int tries = 0;
    Vec2 base{0, 0}, dir{1, 0};  ///< the spot as first believed, and the way it was approached
  };
  SpotSearch pickup_search_, deliver_search_;
  double handing_since_s_ = -1.0;  ///< stood at the delivery since (-1: not standing there)
  /// Starts a search about `place` as now believed, approached from where the robot is.
  void begin_search(SpotSearch& search, const std::string& place);
  /// The spot the robot tries next, about the one first believed; nothing once all are tried.
  [[nodiscard]] std::optional<Vec2> next_spot(SpotSearch& search);
  /// Moves `place` to the search's next spot, saying `why` (not_served), and starts the
  /// watch for progress afresh; false once every spot is tried.
  bool stand_elsewhere(SpotSearch& search, const std::string& place, MindEvent::Kind why, double t);
};

/// The controller Edi runs with: the fuzzy behavior-based mind (FuzzyMind). Throws
/// RuleError when a rule file or the plan is bad.
[[nodiscard]] std::unique_ptr<Mind> make_mind(const MindSetup& setup);

/// The fuzzy mind's MindType::check: the level's plan parses against the map (a bad one is
/// MindCheckError bad_file, with its line and column), or, without one, the planner finds a
/// way for the task (else MindCheckError no_way).
void check_fuzzy_setup(const MindSetup& setup);

}  // namespace edi::behaviors
