// Pictures: what a frame shows where, and that recordings are valid and reproducible.
#include "edi/engine/episode.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/prior_map.hpp"
#include "edi/render/canvas.hpp"
#include "edi/render/recorder.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace edi;
using namespace edi::render;

namespace {
// The colour at a world point, sampled over a 3 x 3 block (filled regions, not edges).
std::array<int, 3> color_at(const Image& img, const View& v, const Vec2& p) {
  const Vec2 q = v.to_pixel(p);
  int sum[3] = {0, 0, 0};
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const auto* px = img.pixel(static_cast<int>(q.x()) + dx, static_cast<int>(q.y()) + dy);
      for (int k = 0; k < 3; ++k) sum[k] += px[k];
    }
  return {sum[0] / 9, sum[1] / 9, sum[2] / 9};
}
bool near_color(const std::array<int, 3>& got, const Rgba& want, int tol = 12) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(got[static_cast<std::size_t>(k)] -
                 static_cast<int>(std::lround(want[static_cast<std::size_t>(k)] * 255))) > tol)
      return false;
  return true;
}
engine::Level split_room(const std::string& state) {
  std::string j = test::room_json(10, 6, 2, 3, 0, "",
                                  R"("doors": [{"id": "D", "at": [5, 3], "width": 1.2, "state": ")" + state + "\"}]");
  j.insert(j.find("\"closed\": true}") + 15, R"(, {"points": [[5, 0], [5, 6]]})");
  return test::level_from_json(j);
}
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST_CASE("render: Edi is purple where it stands, and walls have the wall colour", "[render]") {
  const engine::Level L = split_room("open");
  engine::World w(L, {1, false});
  SceneRenderer scene(fit_view(L.size));
  Overlay o;
  o.sonar = false;
  const Image img = scene.draw(w, o);
  CHECK(img.width == scene.view().width);
  CHECK(near_color(color_at(img, scene.view(), {1.9, 3.1}), SceneRenderer::kEdi));  // beside the white heading line
  CHECK(near_color(color_at(img, scene.view(), {5, 1}), SceneRenderer::kWall));
  CHECK(near_color(color_at(img, scene.view(), {8, 5}), SceneRenderer::kFloor));
}

TEST_CASE("render: a sonar cone with an echo tints the floor it covers, on the CPU layer", "[render]") {
  const engine::Level L = split_room("open");
  engine::World w(L, {1, true});
  for (int i = 0; i < 12; ++i) w.step();  // a sonar scan
  SceneRenderer scene(fit_view(L.size));
  Overlay o;
  o.mind = false;
  const Frame f = scene.frame(w, o);
  // A point on the axis of a cone with an echo, half-way to it.
  const auto& sonar = w.sonars.get(w.robot());
  const Pose2 p = w.robot_pose();
  Vec2 mid{0, 0};
  bool found = false;
  for (const auto& r : sonar.latest)
    if (!found && r.has_echo() && r.range_m > 1.0) {
      const Vec2 mount = p.position() + rotate({r.mount_x_m, r.mount_y_m}, p.theta_rad);
      const double a = p.theta_rad + r.angle_rad;
      mid = mount + 0.5 * r.range_m * Vec2(std::cos(a), std::sin(a));
      found = true;
    }
  REQUIRE(found);
  // The static layer alone (the frame without its shapes) shows the floor there; with the
  // shapes painted, it is yellower (the cone colour has more red than blue).
  Frame bare = f;
  bare.layer.clear();
  Image plain(scene.view().width, scene.view().height), img(scene.view().width, scene.view().height);
  compose(bare, plain);
  compose(f, img);
  const View& v = scene.view();
  CHECK(near_color(color_at(plain, v, mid), SceneRenderer::kFloor));
  const auto tinted = color_at(img, v, mid);
  CHECK_FALSE(near_color(tinted, SceneRenderer::kFloor, 4));
  CHECK(tinted[0] - tinted[2] > color_at(plain, v, mid)[0] - color_at(plain, v, mid)[2]);
}

TEST_CASE("render: a convex fill covers the pixels whose centres are inside it, each blended once", "[render]") {
  Image img(12, 12);
  const Vec2 tri[3] = {{0, 0}, {10, 0}, {0, 10}};
  fill_convex(img, tri, 3, {255, 0, 0});
  CHECK(img.pixel(1, 1)[0] == 255);
  CHECK(img.pixel(4, 4)[0] == 255);  // centre (4.5, 4.5): on the x + y = 9 side, inside
  CHECK(img.pixel(5, 5)[0] == 0);    // centre (5.5, 5.5): outside
  CHECK(img.pixel(9, 9)[0] == 0);
  CHECK(img.pixel(11, 0)[0] == 0);
  // Half-transparent: half-way to the colour; corners off the image are clipped.
  Image half(4, 4);
  const Vec2 big[3] = {{-10, -10}, {30, -10}, {-10, 30}};
  fill_convex(half, big, 3, {200, 100, 0}, 0.5);
  CHECK(half.pixel(0, 0)[0] == 100);
  CHECK(half.pixel(0, 0)[1] == 50);
  // A quad is one shape, not two triangles: the pixels on its diagonal are blended once,
  // like the rest; and nothing is painted outside the clip box.
  Image quad(8, 8);
  const Vec2 corners[4] = {{0, 0}, {8, 0}, {8, 8}, {0, 8}};
  fill_convex(quad, corners, 4, {200, 0, 0}, 0.5, {0, 0, 8, 4});
  for (int k = 0; k < 4; ++k) CHECK(quad.pixel(k, k)[0] == 100);
  CHECK(quad.pixel(3, 1)[0] == 100);
  CHECK(quad.pixel(5, 5)[0] == 0);
}

TEST_CASE("render: a closed door looks different from an open one", "[render]") {
  Overlay o;
  o.sonar = false;
  const engine::Level open_level = split_room("open"), closed_level = split_room("closed");
  engine::World open_world(open_level, {1, false}), closed_world(closed_level, {1, false});
  SceneRenderer scene(fit_view(open_level.size));
  const auto open_px = color_at(scene.draw(open_world, o), scene.view(), {5, 3});
  const auto closed_px = color_at(scene.draw(closed_world, o), scene.view(), {5, 3});
  CHECK(near_color(closed_px, SceneRenderer::kDoorClosed));
  CHECK_FALSE(near_color(open_px, SceneRenderer::kDoorClosed, 40));
}

TEST_CASE("render: a recording's frames are PNGs of the frame size, and a recording is reproducible",
          "[render][recording]") {
  const auto L = engine::load_level(test::source_path("levels/door_offset.json")).level;
  auto record = [&](const std::string& dir) {
    std::filesystem::remove_all(dir);
    Recorder rec(L, {dir, 2.0});
    engine::EpisodeOptions opt;
    opt.seed = 3;
    opt.observer = [&](const engine::World& w) { rec.observe(w); };
    auto level = L;
    level.pass.time_limit_s = 6;  // a few seconds are enough
    (void)engine::run_episode(level, opt);
    rec.finish();
    return rec.frames_written();
  };
  const auto base = std::filesystem::temp_directory_path();
  const int n = record((base / "edi-rec-a").string());
  record((base / "edi-rec-b").string());
  CHECK(n == 13);  // at the first step, then every 0.5 s up to and including 6 s
  for (const auto& entry : std::filesystem::directory_iterator(base / "edi-rec-a" / "frames")) {
    const Image img = decode_png(slurp(entry.path()));
    CHECK(img.width == RecorderDef{}.width);
    CHECK(img.height == RecorderDef{}.height);
    CHECK(slurp(entry.path()) == slurp(base / "edi-rec-b" / "frames" / entry.path().filename()));
  }
  const Image summary = decode_png(slurp(base / "edi-rec-a" / "summary.png"));
  CHECK(summary.height > RecorderDef{}.height);  // the activation strips hang below the map
  CHECK(slurp(base / "edi-rec-a" / "summary.png") == slurp(base / "edi-rec-b" / "summary.png"));
}

TEST_CASE("render: an unknown GALLIUM_DRIVER is refused before OSMesa sees it", "[render]") {
  ::setenv("GALLIUM_DRIVER", "warp9", 1);
  CHECK_THROWS_AS(check_gallium_driver(), RenderError);
  CHECK_THROWS_WITH(GlContext(8, 8), Catch::Contains("GALLIUM_DRIVER=warp9"));
  ::setenv("GALLIUM_DRIVER", "softpipe", 1);
  CHECK_NOTHROW(check_gallium_driver());
  ::unsetenv("GALLIUM_DRIVER");
}

TEST_CASE("render: the level still draws the prior map where it differs", "[render]") {
  const auto L = engine::load_level(test::source_path("levels/door_offset.json")).level;
  engine::World w(L, {1, false});
  SceneRenderer scene(fit_view(L.size, 800, 0));
  const Image still = scene.draw_level(w, engine::build_prior_map(L, 1));
  // The map's door is 0.4 m up: its dashed marks stand where the true wall is solid.
  const View& v = scene.view();
  int blue = 0;
  for (double y = 4.45; y <= 4.85; y += 0.02) {
    const auto c = color_at(still, v, {6.15, y});
    if (c[2] > c[0] + 60) ++blue;
  }
  CHECK(blue > 2);
}
