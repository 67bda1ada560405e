#pragma once
// One episode: build the world from a level, step it until the task is done or time runs
// out, and score it against the level's pass checks.

#include "edi/engine/level.hpp"
#include "edi/engine/world.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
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
  std::function<std::unique_ptr<behaviors::Mind>(const behaviors::MindSetup&)> mind_factory = {};
  /// Asked after every physics step: true stops the episode there (an interrupted run, Ctrl-C).
  std::function<bool()> stop = {};
};

/// When an episode stops at the latest: the task's duration (wander, localize) or the
/// time limit, whichever comes first.
[[nodiscard]] double episode_end_s(const Level& level);

[[nodiscard]] EpisodeResult run_episode(const Level& level, const EpisodeOptions& options);

/// The episode.json document.
[[nodiscard]] nlohmann::ordered_json to_json(const EpisodeResult& r);

}  // namespace edi::engine
