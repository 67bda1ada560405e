// The `edi` command line. CLI11 lives in this one translation unit (it is slow to compile).
#include "commands.hpp"

#include "edi/behaviors/rule_set.hpp"
#include "edi/engine/errors.hpp"
#include "edi/render/gl_context.hpp"

#include <CLI/CLI.hpp>
#if EDI_PYTHON
#include "edi/python/controller.hpp"
#endif

#include <csignal>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  using namespace edi::app;
  // A file-size limit (ulimit -f) or a full disk makes a write fail with an error, which is
  // reported as such, rather than kill the process.
  std::signal(SIGXFSZ, SIG_IGN);
#if EDI_PYTHON
  edi::python::register_python_minds();
#endif
  CLI::App app{"Edi: a sandbox for robot control under uncertainty (Saffiotti 1997)", "edi"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "edi 0.1.0");

  RunArgs run;
  std::string seed;
  auto* run_cmd = app.add_subcommand("run", "Run one episode headless and print the pass checks");
  run_cmd->add_option("level", run.level, "Level file (edi-level/1 JSON)")->required();
  auto* seed_opt = run_cmd->add_option("--seed", seed, "Seed for every random stream (default: the level's)");
  run_cmd->add_option("--record", run.record_dir, "Write episode.json (and frames) into this directory");
  run_cmd->add_option("--trace", run.trace_file,
                      "Write a CSV row per control cycle: pose, estimate, command, behavior activations");
  run_cmd->add_option("--fps", run.fps, "Frames per simulated second when recording")->check(CLI::Range(0.1, 60.0));
  std::string size;
  auto* size_opt = run_cmd->add_option("--size", size, "Frame size WxH when recording")->default_str("1280x720");
  run_cmd
      ->add_option("--view", run.view,
                   "The frames' camera: floor (the whole floor), follow (Edi, close, with the floor in a corner) or "
                   "auto (floor when the floor draws large enough)")
      ->check(CLI::IsMember({"auto", "floor", "follow"}))
      ->default_str("auto");
  run_cmd->add_flag("--quiet", run.quiet, "Print nothing but errors");
  run_cmd->add_flag("--json", run.json, "Print the episode.json document on stdout");
  run_cmd->add_flag("--video", run.video,
                    "With --record and ffmpeg installed, also write episode.mp4 (H.264, yuv420p, at --fps)");
  run_cmd->add_flag("--as-drawn", run.as_drawn, "Run the level as drawn, without its per-seed disturbances");
  run_cmd->add_option("--mind", run.mind, "The mind to run: " + edi::mind_names_expected())->default_str("fuzzy");

  PlanArgs plan;
  auto* plan_cmd = app.add_subcommand("plan", "Print the context-rule plan the planner builds for the level's task");
  plan_cmd->add_option("level", plan.level, "Level file")->required();

  RenderArgs still;
  auto* render_cmd =
      app.add_subcommand("render", "A still of the level: the true world, the prior map dashed where it differs");
  render_cmd->add_option("level", still.level, "Level file")->required();
  render_cmd->add_option("-o,--output", still.output, "PNG file to write")->required();

  GenerateArgs generate;
  std::string generate_seed;
  auto* generate_cmd = app.add_subcommand("generate", "Write a generated office floor: the same seed, the same file");
  auto* generate_seed_opt =
      generate_cmd->add_option("--seed", generate_seed, "Which floor (a whole number)")->required();
  generate_cmd->add_option("--kind", generate.kind, "The task: goto, fetch, localize or any")->default_str("any");
  generate_cmd->add_option("-o,--output", generate.output, "Level file to write (- for standard output)")->required();

  TransformArgs transform;
  auto* transform_cmd = app.add_subcommand(
      "transform", "Write the level mirrored or turned: every position, rect, heading, path and map offset with it");
  transform_cmd->add_option("level", transform.level, "Level file")->required();
  transform_cmd->add_option("-o,--output", transform.output, "Level file to write (- for standard output)")->required();
  transform_cmd->add_flag("--mirror-x", transform.mirror_x, "Mirror in x: x -> W - x");
  transform_cmd->add_flag("--mirror-y", transform.mirror_y, "Mirror in y: y -> H - y");
  transform_cmd->add_option("--rotate", transform.rotate, "Turn counter-clockwise by 90, 180 or 270 degrees");

  CheckArgs check;
  auto* check_cmd = app.add_subcommand("check", "Validate level files: FILE: /json/pointer: message per error");
  check_cmd->add_option("levels", check.levels, "Level files")->required();
  check_cmd->add_flag("--quiet", check.quiet, "Print only errors and warnings");

  BatchArgs batch;
  auto* batch_cmd = app.add_subcommand("batch", "Run many seeds; one JSON line per episode, then a pass-rate table");
  batch_cmd->add_option("levels", batch.levels, "Level files")->required();
  batch_cmd->add_option("--seeds", batch.seeds, "Seeds, A..B inclusive or one seed")->required();
  batch_cmd->add_option("--jobs", batch.jobs, "Episodes run in parallel")->check(CLI::Range(1, 256));
  batch_cmd->add_option("--shard", batch.shard, "Run only shard I of N (1-based), for array jobs");
  batch_cmd->add_option("--out", batch.out, "Write the JSON lines to this file instead of stdout");
  batch_cmd
      ->add_option(
          "--mind", batch.minds,
          "The minds to run, each on every level and seed (a comma list, or repeated): " + edi::mind_names_expected())
      ->default_str("fuzzy");
  batch_cmd->add_flag("--as-drawn", batch.as_drawn, "Run the levels as drawn, without their per-seed disturbances");
  batch_cmd->add_flag("--resume", batch.resume,
                      "Keep the lines already in --out and run only the episodes missing (same level, seed, build)");

  if (argc > 1 && argv[1][0] != '-') {
    const std::string cmd = argv[1];
    if (cmd != "run" && cmd != "check" && cmd != "batch" && cmd != "render" && cmd != "plan" && cmd != "transform" &&
        cmd != "generate") {
      std::cerr << "edi: unknown command '" << cmd
                << "'; expected run, check, batch, render, plan, transform or generate (see edi --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "edi: " << e.what() << " (see edi --help)\n";
    return 2;
  }

  try {
    if (*seed_opt) run.seed = parse_count(seed, "--seed", kMaxSeed);
    if (*size_opt) parse_frame_size(size, run);
    if (*run_cmd) return run_command(run);
    if (*check_cmd) return check_command(check);
    if (*batch_cmd) return batch_command(batch);
    if (*render_cmd) return render_command(still);
    if (*plan_cmd) return plan_command(plan);
    if (*transform_cmd) return transform_command(transform);
    if (*generate_cmd) {
      if (*generate_seed_opt) generate.seed = parse_count(generate_seed, "--seed", kMaxSeed);
      return generate_command(generate);
    }
  } catch (const edi::engine::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const edi::behaviors::RuleError& e) {  // a bad rule file in the rules directory
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const edi::MindError& e) {  // a controller that failed mid-episode
    std::cerr << "edi: " << e.what() << "\n";
    return 2;
  } catch (const edi::render::RenderError& e) {
    std::cerr << "edi: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "edi: internal error: " << e.what() << "\n";
    return 3;
  }
  return 2;
}
