#pragma once
// One episode: build the world from a level, step it until the task is done or time runs
// out, and score it against the level's pass checks.

#include "edi/engine/level.hpp"
#include "edi/engine/world.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace edi::engine {

struct Check {
  std::string name;
  std::optional<double> value;  ///< nothing when it could not be measured (counts as failed)
  double limit = 0.0;
  bool passed = false;
};

struct EpisodeResult {
  std::string level;
  std::uint64_t seed = 0;
  std::string mind = "fuzzy";  ///< the name the mind was chosen by (EpisodeOptions::mind_name)
  bool passed = false;
  std::vector<Check> checks;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  std::vector<Event> events;
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  bool interrupted = false;  ///< stopped early by EpisodeOptions::stop (never passed)
};

struct EpisodeOptions {
  std::uint64_t seed = 1;
  /// Called after every physics step (recording, progress). May be empty.
  std::function<void(const World&)> observer;
  /// The mind to run (empty: Edi's own). See WorldDef::mind_factory.
  std::function<std::unique_ptr<edi::Mind>(const edi::MindSetup&)> mind_factory = {};
  /// The name it was chosen by (`--mind`), for episode.json and batch tables.
  std::string mind_name = "fuzzy";
  /// Asked after every physics step: true stops the episode there (an interrupted run, Ctrl-C).
  std::function<bool()> stop = {};
};

/// When an episode stops at the latest: the task's duration (wander, localize) or the
/// time limit, whichever comes first.
[[nodiscard]] double episode_end_s(const Level& level);

/// An episode that can be stepped from outside: run_episode() steps one to its end, and a
/// loop that answers for the mind itself (edi.Env in Python) stops at each control cycle.
/// Scoring is ground truth and never reaches the mind.
class Episode {
public:
  Episode(const Level& level, const EpisodeOptions& options);
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  /// One physics step, the mind answering inside it. False once the episode is over.
  bool step();
  /// Steps until a control cycle is due and stops inside that step, before the mind is
  /// asked: world().perception_of(robot) is then what it will be given. False if the
  /// episode ended first. Then finish_control_step() asks the mind and ends the step.
  /// Pinned by "episode: stepping to each control cycle from outside is run_episode's
  /// episode" (tests/engine/episode_test.cpp).
  bool advance_to_control();
  void finish_control_step();

  /// The task is done, time is up or the episode was stopped.
  [[nodiscard]] bool over() const;
  [[nodiscard]] bool task_done() const;
  /// The place the task wants the robot at now (go_to's place; a fetch's pickup, then its
  /// delivery place), or "" when there is none.
  [[nodiscard]] std::string target_place() const;
  [[nodiscard]] const World& world() const;
  /// The checks and metrics of what has happened so far; without metrics, the checks and
  /// `passed` alone (no events, no metrics: cheap enough for every control cycle).
  [[nodiscard]] EpisodeResult result(bool with_metrics = true) const;

private:
  struct State;
  std::unique_ptr<State> s_;
};

[[nodiscard]] EpisodeResult run_episode(const Level& level, const EpisodeOptions& options);

/// The episode.json document.
[[nodiscard]] nlohmann::ordered_json to_json(const EpisodeResult& r);

}  // namespace edi::engine
