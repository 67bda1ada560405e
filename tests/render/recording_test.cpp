// What a recording shows: the cameras, the HUD, the label layout of summary.png, and the
// player beside it.
#include "edi/engine/episode.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/render/hud.hpp"
#include "edi/render/layout.hpp"
#include "edi/render/recorder.hpp"
#include "support/test_world.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace edi;
using namespace edi::render;

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A mind with many behaviors whose activations wax and wane, and that says something now
// and then: the summary's and the HUD's worst case.
class Busy final : public edi::Mind {
public:
  explicit Busy(int behaviors) {
    for (int i = 0; i < behaviors; ++i)
      view_.activations.push_back({"BEHAVIOR-" + std::to_string(i) + "(Corridor-" + std::to_string(i % 3) + ")", 0});
  }
  edi::Command step(const edi::Perception&) override {
    ++cycle_;
    // Thirty events, one every 0.4 s: several close together, the rest along its circle.
    if (cycle_ % 4 == 0 && view_.events.size() < 30)
      view_.events.push_back(
          {edi::MindEvent::Kind::door_seen_closed, {"event-number-" + std::to_string(view_.events.size() + 1)}, {}});
    for (std::size_t i = 0; i < view_.activations.size(); ++i)
      view_.activations[i].degree = ((cycle_ / 10 + static_cast<int>(i)) % 7 == 0) ? 0.8 : 0.0;
    edi::Command c;
    c.speed_mps = 0.3;
    c.turn_rps = 0.25;
    return c;
  }
  [[nodiscard]] const edi::MindView& view() const override { return view_; }
  [[nodiscard]] std::string name() const override { return "busy"; }

private:
  edi::MindView view_;
  int cycle_ = 0;
};
}  // namespace

TEST_CASE("camera: automatic draws a small floor whole and follows Edi on a large one", "[render]") {
  const View small = frame_view({8, 6}, 1280, 720, hud_width_for(1280));
  const View large = frame_view({30, 16}, 1280, 720, hud_width_for(1280));
  CHECK(resolve_camera(Camera::automatic, small) == Camera::floor);
  CHECK(resolve_camera(Camera::automatic, large) == Camera::follow);
  CHECK(resolve_camera(Camera::floor, large) == Camera::floor);
  // The floor view holds the whole floor inside the map area.
  const Vec2 corner = large.to_pixel({30, 16}), origin = large.to_pixel({0, 0});
  CHECK(corner.x() <= large.map_width);
  CHECK(corner.y() >= 0);
  CHECK(origin.x() >= 0);
  CHECK(origin.y() <= large.height);
  // The follow camera: Edi in the middle where the floor goes on round it, and the view
  // kept over the floor near its edge.
  const double ppm = follow_px_per_m(large);
  CHECK(ppm >= 2 * large.px_per_m);
  const View mid = follow_view(large, {30, 16}, {15, 8}, ppm);
  CHECK(mid.to_pixel({15, 8}).x() == Approx(large.map_width / 2.0).margin(1));
  CHECK(mid.to_pixel({15, 8}).y() == Approx(large.height / 2.0).margin(1));
  const View edge = follow_view(large, {30, 16}, {0.5, 0.5}, ppm);
  CHECK(edge.x0_m == Approx(-0.5));  // the floor's margin at the left, not the void past it
  CHECK(edge.y0_m == Approx(-0.5));
}

TEST_CASE("camera: the follow camera draws Edi large in the middle, and the whole floor in an inset", "[render]") {
  const engine::Level L = test::level_from_json(test::room_json(30, 16, 15, 8, 0));
  engine::World w(L, {1, false});
  SceneRenderer scene(frame_view(L.size, 1280, 720, hud_width_for(1280)));
  const View floor = scene.view();
  scene.set_view(follow_view(floor, L.size, {15, 8}, follow_px_per_m(floor)));
  Overlay o;
  o.sonar = false;
  o.inset = {10, 10, 250, 140};
  o.inset_view = View{-0.5, -0.5, 240 / 31.0, 240, 130, 240};
  const Image img = scene.draw(w, o);
  REQUIRE(img.width == 1280);
  REQUIRE(img.height == 720);
  // Edi (radius 0.25 m) is many pixels across, at the middle of the map area.
  const Vec2 c = scene.view().to_pixel({15, 8});
  int purple = 0;
  for (int dx = -40; dx <= 40; ++dx) {
    const auto* p = img.pixel(static_cast<int>(c.x()) + dx, static_cast<int>(c.y()) + 5);
    if (p[2] > p[1] + 60 && p[0] > p[1] + 30) ++purple;
  }
  CHECK(purple >= 30);
  // The inset's frame is drawn in its light grey, and inside it the floor is small: the
  // room's right wall, 30 m off in the world, is inside the inset.
  const auto* frame = img.pixel(9, 60);
  CHECK(int(frame[0]) > 230);
  const Vec2 wall = o.inset_view.to_pixel({30, 8});
  const auto* wp = img.pixel(10 + static_cast<int>(wall.x()), 10 + static_cast<int>(wall.y()));
  CHECK(int(wp[0]) < 90);  // the wall colour
  CHECK_THROWS_AS(scene.set_view(View{}), RenderError);
}

TEST_CASE(
    "recording: frames through the follow camera are opaque everywhere, wet floor and inset too, and "
    "reproducible",
    "[render][recording]") {
  // wet_corridor: 32 m long, so the automatic camera follows; its wet floors are blended.
  const auto L = engine::load_level(test::source_path("levels/wet_corridor.json")).level;
  auto record = [&](const std::string& dir) {
    std::filesystem::remove_all(dir);
    Recorder rec(L, {dir, 1.0});
    CHECK(rec.camera() == Camera::follow);
    engine::EpisodeOptions opt;
    opt.observer = [&](const engine::World& w) { rec.observe(w); };
    auto level = L;
    level.pass.time_limit_s = 20;
    (void)engine::run_episode(level, opt);
    rec.finish();
    return rec.frames_written();
  };
  const auto base = std::filesystem::temp_directory_path();
  REQUIRE(record((base / "edi-rec-follow-a").string()) == 21);
  record((base / "edi-rec-follow-b").string());
  for (const char* name : {"frame_00000.png", "frame_00012.png", "frame_00020.png"}) {
    const auto a = slurp(base / "edi-rec-follow-a" / "frames" / name);
    CHECK(a == slurp(base / "edi-rec-follow-b" / "frames" / name));
    const Image img = decode_png(a);
    REQUIRE(img.width == 1280);
    int translucent = 0;
    for (std::size_t i = 3; i < img.rgba.size(); i += 4) translucent += img.rgba[i] != 255;
    CHECK(translucent == 0);
  }
}

TEST_CASE("HUD: time, phase, rule and coffee stay on the panel with any number of behaviors", "[render]") {
  Font font;
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 360}, std::pair{1920, 1080}}) {
    for (int n : {3, 15, 40, 150}) {
      CAPTURE(w, h, n);
      const View v = frame_view({20, 10}, w, h, hud_width_for(w));
      Image img(w, h);
      Hud hud;
      hud.t_s = 123.4;
      hud.phase = "carrying the coffee to Office-with-a-very-long-name-indeed";
      hud.rule =
          "IF (delivering AND NOT anchored(Corridor-1)) AND NOT reached(Desk) AND near(Door-Main) THEN "
          "SENSE(Corridor-1) and more words than four lines can hold at all in a panel this narrow";
      hud.cup = true;
      hud.filled = true;
      hud.coffee_c = 78.3;
      hud.slosh = 0.4;
      hud.spilled_ml = 1.5;
      for (int i = 0; i < n; ++i) hud.activations.push_back({"B" + std::to_string(i), 0.0});
      hud.activations.back().degree = 0.9;  // the last one is in context: it comes first
      const HudLayout out = draw_hud(img, v, hud, font);
      const Box panel{v.map_width, 0, v.width, v.height};
      for (const Box& b : {out.time, out.phase, out.coffee, out.rule, out.behaviors}) {
        CHECK(b.width() > 0);
        CHECK(b.inside(panel));
      }
      CHECK(out.time.y1 <= out.phase.y0 + 2);  // in that order, top to bottom
      CHECK(out.phase.y1 <= out.coffee.y0);
      CHECK(out.coffee.y1 <= out.rule.y0);
      CHECK(out.rule.y1 <= out.behaviors.y0);
      REQUIRE_FALSE(out.shown.empty());
      CHECK(out.shown.front() == static_cast<std::size_t>(n - 1));
      if (n <= 40) CHECK(static_cast<int>(out.shown.size()) == n);  // every bar, in two columns if need be
      if (n == 150) CHECK(out.shown.size() < 150u);
      if (n == 40 && h >= 720) CHECK(out.columns == 2);
    }
  }
}

TEST_CASE("HUD: drawn again only where it changed, the same pixels as drawn whole", "[render]") {
  Font font;
  const View v = frame_view({20, 10}, 1280, 720, hud_width_for(1280));
  Image kept(v.width, v.height), whole(v.width, v.height);
  HudPainter painter;
  Hud hud;
  hud.phase = "going to Bar for the coffee";
  hud.rule = "IF (delivering AND NOT anchored(Corr-1)) THEN SENSE(Corr-1)";
  hud.cup = true;
  for (int i = 0; i < 14; ++i) hud.activations.push_back({"BEHAVIOR-" + std::to_string(i), 0.0});
  for (int k = 0; k < 12; ++k) {
    CAPTURE(k);
    // What changes from one frame to the next: the time always; a bar's length; a behavior
    // coming into context, which reorders the list; the rule's text and its number of
    // lines; the coffee's line; the phase going away; and, last, fewer behaviors.
    hud.t_s = 0.2 * k;
    hud.activations[static_cast<std::size_t>(k % 14)].degree = 0.1 * (k % 10);
    if (k == 3) hud.activations[9].degree = 0.8;
    if (k == 5) hud.rule += " AND a good many more words to wrap onto another line or two of the panel";
    if (k == 6) hud.coffee_c = 71.5, hud.filled = true, hud.slosh = 0.6;
    if (k == 8) hud.phase.clear();
    if (k == 10) hud.activations.resize(6);
    const HudLayout a = painter.draw(kept, v, hud, font);
    if (k == 7 || k == 11) {
      // A frame the same as the last: nothing is drawn again, and nothing changes.
      const auto before = kept.rgba;
      painter.draw(kept, v, hud, font);
      CHECK((kept.rgba == before));
    }
    std::fill(whole.rgba.begin(), whole.rgba.end(), 0);
    const HudLayout b = draw_hud(whole, v, hud, font);
    const bool same = kept.rgba == whole.rgba;
    CHECK(same);
    CHECK(a.shown == b.shown);
  }
  // A painter given another image draws all of it.
  Image other(v.width, v.height);
  painter.draw(other, v, hud, font);
  const bool other_same = other.rgba == whole.rgba;
  CHECK(other_same);
}

TEST_CASE("labels: placed labels stay inside the picture, overlap nothing, and stay near their points", "[render]") {
  const Box bounds{0, 0, 600, 400};
  std::vector<LabelSpec> labels;
  std::vector<Box> rings;
  for (int i = 0; i < 40; ++i) {
    const Vec2 at{300 + 9.0 * (i % 5), 200 + 7.0 * (i / 5)};  // forty events in a crowd
    labels.push_back({at, 90 + 7 * (i % 4), 16});
    rings.push_back({static_cast<int>(at.x()) - 4, static_cast<int>(at.y()) - 4, static_cast<int>(at.x()) + 5,
                     static_cast<int>(at.y()) + 5});
  }
  labels.push_back({{590, 10}, 120, 16});  // at a corner: it must turn inwards
  const auto placed = place_labels(labels, bounds, rings, 220);
  int n = 0;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (!placed[i].placed) continue;
    ++n;
    const Box& b = placed[i].box;
    CHECK(b.inside(bounds));
    CHECK(b.width() == labels[i].width);
    CHECK((b.nearest(labels[i].anchor) - labels[i].anchor).norm() <= 221);
    for (const Box& r : rings) CHECK_FALSE(b.overlaps(r));
    for (std::size_t j = 0; j < i; ++j)
      if (placed[j].placed) CHECK_FALSE(b.overlaps(placed[j].box));
  }
  CHECK(n >= 35);
  CHECK(placed.back().placed);
  // A label alone goes just right of its point, where it reads from.
  const auto alone = place_labels({{{100, 100}, 50, 12}}, bounds, {});
  REQUIRE(alone[0].placed);
  CHECK(alone[0].box.x0 > 100);
  CHECK(alone[0].box.x0 < 120);
  CHECK(alone[0].box.y0 < 100);
  CHECK(alone[0].box.y1 > 100);
}

TEST_CASE("summary: with 24 behaviors and 30 events every label lies inside the picture and overlaps no other",
          "[render][recording]") {
  const engine::Level L = test::level_from_json(test::room_json(8, 6, 4, 3, 0));
  const auto dir = (std::filesystem::temp_directory_path() / "edi-summary-busy").string();
  std::filesystem::remove_all(dir);
  Recorder rec(L, {dir, 1.0});
  engine::EpisodeOptions opt;
  opt.mind_factory = [](const edi::MindSetup&) { return std::make_unique<Busy>(24); };
  opt.observer = [&](const engine::World& w) { rec.observe(w); };
  auto level = L;
  level.pass.time_limit_s = 25;
  (void)engine::run_episode(level, opt);
  rec.finish();
  const Image img = decode_png(slurp(std::filesystem::path(dir) / "summary.png"));
  REQUIRE(img.width == rec.summary_width());
  REQUIRE(img.height == rec.summary_height());
  const Box picture{0, 0, img.width, img.height};
  const auto& labels = rec.summary_labels();
  int events = 0, behaviors = 0;
  for (const auto& l : labels) {
    if (l.text.find("event-number") != std::string::npos) ++events;
    if (l.text.find("BEHAVIOR-") != std::string::npos) ++behaviors;
  }
  CHECK(events == 30);         // on the map or in the list below
  CHECK(behaviors == 2 * 24);  // in the legend and by the strips
  for (std::size_t i = 0; i < labels.size(); ++i) {
    CAPTURE(labels[i].text);
    CHECK(labels[i].box.inside(picture));
    for (std::size_t j = 0; j < i; ++j) {
      CAPTURE(labels[j].text);
      CHECK_FALSE(labels[i].box.overlaps(labels[j].box));
    }
  }
}

TEST_CASE("viewer: episode.html holds the episode, the frames' times and the timeline, and no '<' in its data",
          "[render][recording]") {
  const auto L = engine::load_level(test::source_path("levels/empty_room.json")).level;
  const auto dir = (std::filesystem::temp_directory_path() / "edi-viewer").string();
  std::filesystem::remove_all(dir);
  Recorder rec(L, {dir, 2.0});
  engine::EpisodeOptions opt;
  opt.observer = [&](const engine::World& w) { rec.observe(w); };
  auto level = L;
  level.pass.time_limit_s = 5;
  const auto r = engine::run_episode(level, opt);
  rec.finish();
  auto doc = engine::to_json(r);
  doc["events"].push_back({{"t", 1.0}, {"what", "a </script> in an event"}});
  rec.write_viewer(doc.dump());
  const std::string html = slurp(std::filesystem::path(dir) / "episode.html");
  const auto open = html.find("<script id=\"episode-data\" type=\"application/json\">");
  REQUIRE(open != std::string::npos);
  const auto start = html.find('>', open) + 1, end = html.find("</script>", start);
  const auto data = nlohmann::json::parse(html.substr(start, end - start));
  CHECK(data["episode"]["level"] == "empty_room");
  CHECK(static_cast<int>(data["frames"]["times"].size()) == rec.frames_written());
  CHECK(data["frames"]["times"][1].get<double>() == Approx(0.5).margin(0.02));
  CHECK(data["timeline"]["behaviors"].size() == data["timeline"]["degree"].size());
  CHECK(data["episode"]["events"].back()["what"] == "a </script> in an event");
  CHECK(html.find("/*EDI_VIEWER_DATA*/") == std::string::npos);
}
