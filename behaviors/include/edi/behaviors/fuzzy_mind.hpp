#pragma once
// Edi's mind: fuzzy behaviors blended by the context rules of a plan (paper §3-4).
// Each cycle: carry the sensing memory along by odometry and add the new echoes, update
// the occupancy grid, extract features, anchor the descriptors, compute each behavior's
// inputs and the plan's predicates, blend (eq. 4), defuzzify once at the top, and pass the
// result through a velocity layer that caps speed by the clearance ahead.

#include "edi/behaviors/defuzzify.hpp"
#include "edi/behaviors/executive.hpp"
#include "edi/behaviors/fetch_sequencer.hpp"
#include "edi/behaviors/fuzzy_behaviors.hpp"
#include "edi/behaviors/localizer.hpp"
#include "edi/behaviors/plan_blend.hpp"
#include "edi/behaviors/planner.hpp"
#include "edi/behaviors/senses.hpp"
#include "edi/behaviors/stall_escape.hpp"
#include "edi/behaviors/velocity_layer.hpp"
#include "edi/core/dead_reckoning.hpp"
#include "edi/core/mind.hpp"
#include "edi/core/mind_registry.hpp"

#include <memory>
#include <optional>

namespace edi::behaviors {

struct FuzzyMindDef {
  ControlSpaceDef resolution;  ///< other resolutions than the rule files' (terms.rules)
  /// KEEP-OFF's sensing memory. Flakey kept its last 50 readings, which at its firing rate
  /// spanned a second or two; a ring of 16 firing at 10 Hz needs ~150 for the same span.
  std::size_t recent_points = 150;
  std::size_t trail_points = 300;  ///< side echoes, for fitting walls
  /// The velocity layer: speed is ramped with bounded acceleration and jerk (smooth motion,
  /// and a cup that does not slosh), except when braking for what is ahead.
  VelocityLayerDef velocity;
  std::string rules_dir = default_rules_dir();
  AnchoringDef anchoring;
  /// REACH plans its way round what the sonars found (off the map's walls) as well as what
  /// the map knows. Off, it plans on the map alone (to show what anchoring does by itself).
  bool plan_round_sensed = true;
};

/// The fuzzy mind wires its parts, each in its own file: what it senses (senses.hpp), where
/// it is (a Localizer: fuzzy_localizer.hpp), what it believes of the map (descriptors.hpp),
/// the plan's behaviors and their blend (plan_blend.hpp), the executive that makes and
/// watches the plan (executive.hpp), the fetch's phases (fetch_sequencer.hpp), the way out
/// of a stall (stall_escape.hpp) and the velocity layer (velocity_layer.hpp). No part reads
/// another's state but through what the mind hands it.
class FuzzyMind final : public Mind {
public:
  /// Without a plan in the task, the planner makes one (planner.hpp) and the executive
  /// monitors it: a door on the route seen closed, a door not found along its wall, or no
  /// progress for too long marks the map and replans. When the map offers no way to the
  /// goal the mind holds still (the level check reports it as "no plan").
  /// Throws RuleError for a bad rule file, schema or plan.
  explicit FuzzyMind(const MindSetup& setup, FuzzyMindDef def = {});
  FuzzyMind(const FuzzyMind&) = delete;  // its parts keep references to its setup
  FuzzyMind& operator=(const FuzzyMind&) = delete;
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
  [[nodiscard]] const Percepts* percepts() const { return &senses_.percepts(); }
  [[nodiscard]] const OccupancyGrid* occupancy() const { return &senses_.grid(); }
  [[nodiscard]] const SensingMemory& recent() const { return senses_.recent(); }
  /// The side echoes walls are fitted to (extract_features' input).
  [[nodiscard]] const SensingMemory& trail() const { return senses_.trail(); }
  [[nodiscard]] const OccupancyGrid& grid() const { return senses_.grid(); }
  [[nodiscard]] const Blend& plan() const { return plan_.blend(); }
  [[nodiscard]] const std::string& plan_text() const { return plan_.text(); }
  /// The planner's plan, by legs (empty for a hand-written plan).
  [[nodiscard]] const TaskPlan& task_plan() const { return executive_.task_plan(); }

private:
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
  /// Parses a plan's text, builds the behaviors it names that do not exist yet, and blends
  /// them all (those out of the plan have no rule, so no context).
  void install_plan(const std::string& text);
  [[nodiscard]] const Plan* current_leg() const { return executive_.current_leg(fetch_.delivering()); }
  [[nodiscard]] Executive::Inputs executive_inputs(double t) const;
  /// The fetch's phase this cycle, and what it changes for the executive.
  void sequence_fetch(const Perception& p);
  /// A stall seen, or an escape under way: the command that takes the robot out of it.
  [[nodiscard]] std::optional<Command> escape(const Perception& p);

  MindSetup setup_;
  FuzzyMindDef def_;
  ControlSpace space_;
  DeadReckoning odometry_;  ///< the pose the mind acts on: dead reckoning, corrected by the localizer
  std::unique_ptr<Localizer> localizer_;
  PathGrid paths_;  ///< the prior map's free space
  Senses senses_;
  Descriptors descriptors_;
  PlanBlend plan_;
  Executive executive_;
  FetchSequencer fetch_;
  StallEscape escape_;
  VelocityLayer velocity_;
  MindView view_;
};

/// The controller Edi runs with: the fuzzy behavior-based mind (FuzzyMind). Throws
/// RuleError when a rule file or the plan is bad.
[[nodiscard]] std::unique_ptr<Mind> make_mind(const MindSetup& setup);

/// The fuzzy mind's MindType::check: the level's plan parses against the map (a bad one is
/// MindCheckError bad_file, with its line and column), or, without one, the planner finds a
/// way for the task (else MindCheckError no_way).
void check_fuzzy_setup(const MindSetup& setup);

}  // namespace edi::behaviors
