// Recording costs: one frame drawn (OSMesa, llvmpipe) and one frame encoded (PNG), on
// room5 20 s in (sonar cones, grid, descriptors and trail all on screen).
#include "edi/engine/level_loader.hpp"
#include "edi/engine/world.hpp"
#include "edi/render/png.hpp"
#include "edi/render/scene.hpp"
#include "support/test_world.hpp"

#include <benchmark/benchmark.h>

using namespace edi;

namespace {
struct Scene {
  engine::Level level = engine::load_level(test::source_path("levels/room5.json")).level;
  engine::World world{level, {1, true}};
  render::SceneRenderer scene{render::fit_view(level.size, 520)};
  std::vector<Vec2> trail;
  Scene() {
    for (int i = 0; i < 20 * 60; ++i) {
      world.step();
      if (i % 60 == 0) trail.push_back(world.robot_pose().position());
    }
  }
  render::Image draw(bool sonar = true, bool mind = true) {
    render::Overlay o;
    o.trail = &trail;
    o.sonar = sonar;
    o.mind = mind;
    return scene.draw(world, o);
  }
};
}  // namespace

static void BM_DrawFrame(benchmark::State& state) {
  Scene s;
  for (auto _ : state) benchmark::DoNotOptimize(s.draw());
}
BENCHMARK(BM_DrawFrame)->Unit(benchmark::kMillisecond);

static void BM_DrawFrameLayers(benchmark::State& state) {
  Scene s;
  for (auto _ : state) benchmark::DoNotOptimize(s.draw(state.range(0) != 0, state.range(1) != 0));
}
BENCHMARK(BM_DrawFrameLayers)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Unit(benchmark::kMillisecond);

// Late in a long episode: 900 trail dots (a dot a second of the coffee run's 15 minutes).
static void BM_DrawFrameLongTrail(benchmark::State& state) {
  Scene s;
  while (s.trail.size() < 900) s.trail.push_back(s.trail[s.trail.size() % 20]);
  for (auto _ : state) benchmark::DoNotOptimize(s.draw());
}
BENCHMARK(BM_DrawFrameLongTrail)->Unit(benchmark::kMillisecond);

static void BM_EncodeFramePng(benchmark::State& state) {
  Scene s;
  const render::Image img = s.draw();
  const auto how = static_cast<render::PngCompression>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(render::encode_png(img, how));
  state.counters["bytes"] = static_cast<double>(render::encode_png(img, how).size());
}
// 0: a frame's fast runs; 1: a still's libdeflate level 9.
BENCHMARK(BM_EncodeFramePng)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
