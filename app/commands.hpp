#pragma once
// The `edi` subcommands, free of CLI parsing so that the heavy CLI11 header stays in
// main.cpp. Each returns the process exit code: 0 pass/valid, 1 failed level, 2 bad input.

#include "edi/core/mind_registry.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace edi::app {

/// The largest seed: the level format's (JSON numbers are exact integers up to 2^53 - 1).
inline constexpr std::uint64_t kMaxSeed = 9007199254740991ULL;

/// A whole number from the command line, in [0, max]: a sign, a fraction, an overflow or
/// anything else is InputError naming the option (`what`), what was found and the range.
[[nodiscard]] std::uint64_t parse_count(const std::string& s, const std::string& what, std::uint64_t max);

struct RunArgs {
  std::string level;
  std::optional<std::uint64_t> seed;
  std::string record_dir;
  std::string trace_file;
  double fps = 5.0;
  int width = 1280, height = 720;  ///< --size WxH
  std::string view = "auto";       ///< --view: auto, floor or follow
  bool quiet = false;
  bool json = false;
  bool video = false;
  bool as_drawn = false;       ///< without the level's per-seed disturbances
  std::string mind = "fuzzy";  ///< a registered mind (edi::resolve_mind)
};
int run_command(const RunArgs& args);
/// `--size WxH` into args' width and height; throws engine::InputError naming what it found.
void parse_frame_size(const std::string& text, RunArgs& args);

struct PlanArgs {
  std::string level;
};
/// Prints the context-rule plan the planner builds for the level's task.
int plan_command(const PlanArgs& args);

struct RenderArgs {
  std::string level;
  std::string output;
};
int render_command(const RenderArgs& args);

struct GenerateArgs {
  std::uint64_t seed = 1;
  std::string kind = "any";  ///< goto, fetch, localize or any
  std::string output;
};
/// Writes the generated office floor of the seed (engine::generate_level).
int generate_command(const GenerateArgs& args);

struct TransformArgs {
  std::string level;
  std::string output;
  bool mirror_x = false, mirror_y = false;
  std::optional<int> rotate;  ///< 90, 180 or 270
};
/// Writes the level mirrored or turned (engine::transform_level).
int transform_command(const TransformArgs& args);

struct CheckArgs {
  std::vector<std::string> levels;
  bool quiet = false;
};
int check_command(const CheckArgs& args);

struct BatchArgs {
  std::vector<std::string> levels;
  std::string seeds;  ///< "A..B" or "N"
  int jobs = 1;
  std::string shard;  ///< "I/N", 1-based
  std::string out;    ///< JSON lines file, each episode appended as it is done; empty: stdout
  bool as_drawn = false;
  bool resume = false;                      ///< keep --out's lines and run only the episodes not in it yet
  std::vector<std::string> minds{"fuzzy"};  ///< each level and seed is run with each
};

/// The mind a --mind name names; InputError naming --mind when there is no such mind.
[[nodiscard]] edi::MindType mind_type(const std::string& name);
int batch_command(const BatchArgs& args);

}  // namespace edi::app
