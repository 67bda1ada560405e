// Recording costs at 1280 x 720, on room5 20 s in (sonar cones, grid, descriptors and trail
// all on screen), through the floor camera and the follow camera: a frame taken (the
// simulation's thread), composed (an encoder's: the static layer's window and the shapes)
// and encoded (PNG).
#include "edi/engine/level_loader.hpp"
#include "edi/engine/world.hpp"
#include "edi/render/hud.hpp"
#include "edi/render/png.hpp"
#include "edi/render/scene.hpp"
#include "support/test_world.hpp"

#include <benchmark/benchmark.h>

using namespace edi;

namespace {
struct Scene {
  engine::Level level = engine::load_level(test::source_path("levels/room5.json")).level;
  engine::World world{level, {1, true}};
  render::View floor = render::frame_view(level.size, 1280, 720, render::hud_width_for(1280));
  render::SceneRenderer scene{floor};
  std::vector<Vec2> trail;
  explicit Scene(bool follow = false) {
    for (int i = 0; i < 20 * 60; ++i) {
      world.step();
      if (i % 60 == 0) trail.push_back(world.robot_pose().position());
    }
    if (follow)
      scene.set_view(
          render::follow_view(floor, level.size, world.robot_pose().position(), render::follow_px_per_m(floor)));
  }
  [[nodiscard]] render::Overlay overlay(bool sonar = true, bool mind = true) const {
    render::Overlay o;
    o.trail = &trail;
    o.sonar = sonar;
    o.mind = mind;
    return o;
  }
  render::Image draw(bool sonar = true, bool mind = true) { return scene.draw(world, overlay(sonar, mind)); }
};
}  // namespace

static void BM_DrawFrame(benchmark::State& state) {
  Scene s;
  for (auto _ : state) benchmark::DoNotOptimize(s.draw());
}
BENCHMARK(BM_DrawFrame)->Unit(benchmark::kMillisecond);

// The two halves of a recorded frame, {floor, follow}: taking it (the simulation's thread),
// and composing it (an encoder's).
static void BM_TakeFrame(benchmark::State& state) {
  Scene s(state.range(0) != 0);
  for (auto _ : state) benchmark::DoNotOptimize(s.scene.frame(s.world, s.overlay()));
}
BENCHMARK(BM_TakeFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

static void BM_ComposeFrame(benchmark::State& state) {
  Scene s(state.range(0) != 0);
  const render::Frame f = s.scene.frame(s.world, s.overlay());
  render::Image img(1280, 720);
  for (auto _ : state) {
    render::compose(f, img);
    benchmark::DoNotOptimize(img.rgba.data());
  }
}
BENCHMARK(BM_ComposeFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

static void BM_DrawHud(benchmark::State& state) {
  Scene s;
  render::Font font;
  render::Image img(1280, 720);
  render::Hud hud;
  hud.t_s = 123.4;
  hud.phase = "carrying the coffee to Office";
  hud.rule = "IF (delivering AND NOT anchored(Corr-1)) AND NOT reached(Desk) THEN SENSE(Corr-1)";
  hud.cup = hud.filled = true;
  hud.coffee_c = 78.3;
  hud.activations = s.world.minds.find(s.world.robot())->mind->view().activations;
  for (auto _ : state) benchmark::DoNotOptimize(render::draw_hud(img, s.floor, hud, font));
}
BENCHMARK(BM_DrawHud)->Unit(benchmark::kMillisecond);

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
  Scene s(state.range(1) != 0);
  const render::Image img = s.draw();
  const auto how = static_cast<render::PngCompression>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(render::encode_png(img, how));
  state.counters["bytes"] = static_cast<double>(render::encode_png(img, how).size());
}
// {0: a frame's fast runs, 1: a still's libdeflate level 9} x {floor, follow}.
BENCHMARK(BM_EncodeFramePng)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Unit(benchmark::kMillisecond);
