// Soak and reset (issue 8 §4), run by `make soak`:
// - a two-hour simulated wander with people: the real-time factor, RSS at 10 %, 25 % and
//   at the end (from 25 % it must grow less than 2 %), and no NaN in any pose along the way.
//   A leak grows with the time; the mind's structures grow for a while as the robot first
//   goes round the room (vectors reaching the capacity they keep), a step whose time
//   depends on the way it wanders: on the wander of seed 1, heap in use is flat from 20
//   minutes on, and RSS with it. From 25 % (30 minutes) on, growth is a leak's;
// - 1,000 episode resets in one process (a short episode each): RSS after the first 100 and
//   after all of them (the same 2 %).
// Prints a line per measure and exits 1 if a target is missed.
#include "edi/engine/episode.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/world.hpp"
#include "support/test_world.hpp"

#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

using namespace edi;

namespace {
double rss_mb() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  in >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / 1e6;
}
}  // namespace

int main() {
  bool ok = true;
  // Soak.
  engine::Level wander = engine::load_level(test::source_path("levels/wander.json")).level;
  wander.task.spec.duration_s = 7200;
  wander.pass.time_limit_s = 7200;
  double rss_10 = 0, rss_25 = 0, rss_end = 0;
  bool nan = false;
  const auto last_step = static_cast<std::int64_t>(std::ceil(7200 / engine::kPhysicsDt_s - 1e-9));
  engine::EpisodeOptions opt;
  opt.seed = 1;
  opt.observer = [&](const engine::World& w) {
    const Pose2 p = w.robot_pose();
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(p.theta_rad)) nan = true;
    if (w.steps() == static_cast<std::int64_t>(720 / engine::kPhysicsDt_s)) rss_10 = rss_mb();
    if (w.steps() == static_cast<std::int64_t>(1800 / engine::kPhysicsDt_s)) rss_25 = rss_mb();
    if (w.steps() == last_step) rss_end = rss_mb();  // the simulation's, before the result is built
  };
  const auto t0 = std::chrono::steady_clock::now();
  const engine::EpisodeResult r = engine::run_episode(wander, opt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double growth = (rss_end - rss_25) / rss_25;
  const double rtf = r.sim_time_s / wall;
  std::printf("soak: %.0f s simulated (wander, %zu people) in %.1f s: %.0fx real time (target >= 50x)\n", r.sim_time_s,
              wander.people.size(), wall, rtf);
  std::printf(
      "soak: RSS %.2f MB at 10 %%, %.2f MB at 25 %%, %.2f MB at the end: %+.2f %% from 25 %% (target < 2 %%), %+.2f %% "
      "from 10 %%; NaN in a pose: %s\n",
      rss_10, rss_25, rss_end, 100 * growth, 100 * (rss_end - rss_10) / rss_10, nan ? "yes" : "no");
  ok = ok && rtf >= 50 && growth < 0.02 && !nan && r.sim_time_s >= 7199;
  // Resets.
  engine::Level small = engine::load_level(test::source_path("levels/empty_room.json")).level;
  small.pass.time_limit_s = 2.0;
  double rss_100 = 0;
  const auto t1 = std::chrono::steady_clock::now();
  for (int k = 1; k <= 1000; ++k) {
    engine::EpisodeOptions o;
    o.seed = static_cast<std::uint64_t>(k);
    (void)engine::run_episode(small, o);
    if (k == 100) rss_100 = rss_mb();
  }
  const double reset_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const double rss_1000 = rss_mb(), reset_growth = (rss_1000 - rss_100) / rss_100;
  std::printf(
      "reset: 1000 episodes (empty_room, 2 s each) in %.1f s; RSS %.1f MB after 100, %.1f MB after 1000: %+.2f %% "
      "(target < 2 %%)\n",
      reset_wall, rss_100, rss_1000, 100 * reset_growth);
  ok = ok && reset_growth < 0.02;
  std::printf("%s\n", ok ? "soak: all targets met" : "soak: a target was missed");
  return ok ? 0 : 1;
}
