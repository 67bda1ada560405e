// Bring your own mind, in C++: a controller written against the public Mind interface
// (core/include/edi/core/mind.hpp), registered by name and run on a level as
// `edi run --mind` runs a built-in one. See docs/minds.md.
//
//   build/examples/own_mind levels/wander.json [seed]
//
// The mind is a right-hand wall follower: it keeps the nearest echo on its right at
// 0.6 m, and turns left on the spot when the way ahead closes.
#include "edi/core/mind_registry.hpp"
#include "edi/engine/episode.hpp"
#include "edi/engine/errors.hpp"
#include "edi/engine/level_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace edi;

class WallFollower final : public edi::Mind {
public:
  explicit WallFollower(const edi::MindSetup& setup) : body_(setup.body) {}

  edi::Command step(const edi::Perception& p) override {
    // Only what the sonars say now: each reading carries its transducer's beam axis.
    double front = body_.sonar_range_m, right = body_.sonar_range_m;
    for (const auto& r : p.sonar) {
      const double a = std::remainder(r.angle_rad, 2 * M_PI);
      if (std::abs(a) < 0.4) front = std::min(front, r.range_m);
      if (a < -0.8 && a > -2.3) right = std::min(right, r.range_m);
    }
    edi::Command c;
    if (front < 0.6) {
      c.turn_rps = 0.6 * body_.max_turn_rps;  // blocked: turn left on the spot
      return c;
    }
    c.speed_mps = 0.5 * body_.max_speed_mps * std::min(1.0, (front - 0.4) / 1.0);
    c.turn_rps = std::clamp(1.5 * (0.6 - right), -0.5, 0.5) * body_.max_turn_rps;
    return c;
  }
  [[nodiscard]] const edi::MindView& view() const override { return view_; }
  [[nodiscard]] std::string name() const override { return "wall-follower"; }

private:
  edi::BodySpec body_;
  edi::MindView view_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: own_mind LEVEL.json [SEED]\n");
    return 2;
  }
  edi::add_mind_type({"wall-follower", "keeps a wall on its right",
                      [](const edi::MindSetup& s) { return std::make_unique<WallFollower>(s); }});
  try {
    const engine::Level level = engine::load_level(argv[1]).level;
    engine::EpisodeOptions opt;
    opt.seed = argc > 2 ? std::stoull(argv[2]) : level.seed;
    opt.mind_name = "wall-follower";
    opt.mind_factory = edi::resolve_mind(opt.mind_name);
    const engine::EpisodeResult r = engine::run_episode(level, opt);
    std::printf("%s seed %llu, mind %s: %s, %.1f m driven, %d collisions\n", r.level.c_str(),
                static_cast<unsigned long long>(r.seed), r.mind.c_str(), r.passed ? "PASSED" : "FAILED",
                r.metrics["path_length_m"].get<double>(), r.metrics["collisions"].get<int>());
    for (const auto& c : r.checks) std::printf("  [%s] %s\n", c.passed ? " ok " : "FAIL", c.name.c_str());
    return r.passed ? 0 : 1;
  } catch (const engine::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
