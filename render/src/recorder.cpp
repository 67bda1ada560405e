#include "edi/render/recorder.hpp"

#include "edi/engine/atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <sstream>

namespace edi::render {
namespace {
constexpr int kStrip = 22;  // px per behavior in the activation plot

std::string frame_name(int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%05d.png", k);
  return buf;
}

const behaviors::MindView* mind_view(const engine::World& w) {
  const auto* m = w.minds.find(w.robot());
  return m ? &m->mind->view() : nullptr;
}
}  // namespace

Rgb8 behavior_color(std::size_t i) {
  // Ten strong colours, then their light twins: a fetch's plan has a dozen and more
  // behaviors, and two sharing a colour cannot be told apart in the summary.
  static const Rgb8 palette[] = {{214, 39, 40},   {31, 119, 180},  {44, 160, 44},   {255, 127, 14},  {148, 103, 189},
                                 {140, 86, 75},   {227, 119, 194}, {127, 127, 127}, {188, 189, 34},  {23, 190, 207},
                                 {255, 152, 150}, {174, 199, 232}, {152, 223, 138}, {255, 187, 120}, {197, 176, 213},
                                 {196, 156, 148}, {247, 182, 210}, {199, 199, 199}, {219, 219, 141}, {158, 218, 229}};
  return palette[i % std::size(palette)];
}

Recorder::Recorder(const engine::Level& level, RecorderDef def)
    : def_(std::move(def)), scene_(fit_view(level.size, def_.map_width)) {
  engine::ensure_directory(def_.dir);
  engine::ensure_directory((std::filesystem::path(def_.dir) / "frames").string());
  // The encoder threads (see kEncoders), each with its own font (FreeType faces are not
  // thread-safe).
  for (int k = 0; k < kEncoders; ++k) hud_fonts_.push_back(std::make_unique<Font>());
  for (int k = 0; k < kEncoders; ++k)
    encoders_.emplace_back([this, k] { encode_loop(*hud_fonts_[static_cast<std::size_t>(k)], k == 0 ? 0 : 4); });
}

Recorder::~Recorder() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  for (auto& e : encoders_)
    if (e.joinable()) e.join();
}

void Recorder::encode_loop(Font& font, std::size_t backlog) {
  std::unique_lock lock(mutex_);
  while (true) {
    cv_.wait(lock, [&] { return stopping_ || queue_.size() > backlog; });
    if (queue_.empty()) return;
    auto job = std::move(queue_.front());
    queue_.pop_front();
    ++in_flight_;
    lock.unlock();
    try {
      job.layer.paint(job.image);
      draw_hud(job.image, job.hud, font);
      write_png(job.path, job.image);
    } catch (...) {
      std::lock_guard error_lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
    lock.lock();
    spare_.push_back(std::move(job.image));
    --in_flight_;  // after writing, so drain() knows when the last one is done
    cv_.notify_all();
  }
}

void Recorder::enqueue(Job job) {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [&] { return queue_.size() + in_flight_ < 8 || error_; });  // bound the memory in flight
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(std::move(job));
  cv_.notify_all();
}

void Recorder::drain() {
  std::unique_lock lock(mutex_);
  cv_.wait(lock, [&] { return queue_.empty() && in_flight_ == 0; });
  if (error_) std::rethrow_exception(error_);
}

Recorder::Hud Recorder::hud_of(const engine::World& world) const {
  Hud h;
  h.t_s = world.time_s();
  if (const auto* view = mind_view(world)) {
    h.activations = view->activations;
    // The strongest context is the rule that is "in charge" now: the plan's rule for that
    // behavior, in the paper's notation.
    std::size_t top = 0;
    for (std::size_t i = 1; i < view->activations.size(); ++i)
      if (view->activations[i].degree > view->activations[top].degree) top = i;
    if (!view->activations.empty()) {
      h.rule = "... THEN " + view->activations[top].name;
      if (const auto* host = world.minds.find(world.robot()))
        if (std::string rule = host->mind->rule_for(view->activations[top].name); !rule.empty())
          h.rule = std::move(rule);
    }
  }
  if (const auto* cup = world.cups.find(world.robot())) {
    h.cup = true;
    h.coffee_c = cup->temperature_c;
    h.filled = cup->filled;
    h.spilled_ml = cup->spilled_ml;
    h.slosh = std::min(1.0, cup->wave_m / cup->def.freeboard_m);
  }
  return h;
}

void Recorder::draw_hud(Image& img, const Hud& h, Font& font) const {
  const View& v = scene_.view();
  const int x = v.map_width + 12;
  fill_rect(img, v.map_width, 0, v.width, v.height, {30, 30, 34});
  char buf[96];
  std::snprintf(buf, sizeof buf, "t = %.1f s", h.t_s);
  font.draw(img, x, 28, buf, 18, {240, 240, 240});
  int y = 60;
  if (!h.activations.empty()) {
    font.draw(img, x, y, "behaviors", 13, {170, 170, 180});
    y += 8;
    for (std::size_t i = 0; i < h.activations.size(); ++i) {
      const auto& a = h.activations[i];
      y += 22;
      fill_rect(img, x, y - 12, x + 150, y + 2, {60, 60, 66});
      fill_rect(img, x, y - 12, x + static_cast<int>(150 * a.degree), y + 2, behavior_color(i));
      font.draw(img, x + 4, y, a.name, 12, {255, 255, 255});
    }
    y += 32;
    font.draw(img, x, y, "active context rule:", 13, {170, 170, 180});
    // Wrapped to the panel.
    std::string line;
    std::istringstream words(h.rule);
    for (std::string w; words >> w;) {
      if (line.size() + w.size() > 26) {
        y += 16;
        font.draw(img, x, y, line, 12, {255, 255, 255});
        line.clear();
      }
      line += (line.empty() ? "" : " ") + w;
    }
    y += 16;
    font.draw(img, x, y, line, 12, {255, 255, 255});
  }
  if (h.cup) {
    y += 40;
    std::snprintf(buf, sizeof buf, "coffee %.1f C%s", h.coffee_c, h.filled ? "" : " (empty)");
    font.draw(img, x, y, buf, 14, {240, 240, 240});
    y += 10;
    fill_rect(img, x, y, x + 150, y + 12, {60, 60, 66});
    fill_rect(img, x, y, x + static_cast<int>(150 * h.slosh), y + 12,
              h.slosh > 0.8 ? Rgb8{214, 39, 40} : Rgb8{44, 160, 44});
    y += 26;
    font.draw(img, x, y, "slosh / freeboard", 11, {170, 170, 180});
    if (h.spilled_ml > 0) {
      std::snprintf(buf, sizeof buf, "spilled %.1f ml", h.spilled_ml);
      font.draw(img, x, y + 18, buf, 13, {255, 120, 120});
    }
  }
}

void Recorder::observe(const engine::World& world) {
  const double t = world.time_s();
  if (!have_background_) {
    Overlay none;
    none.sonar = false;  // the summary draws its own path
    none.mind = false;
    none.robot = false;
    background_ = scene_.draw(world, none);
    have_background_ = true;
  }
  const auto* view = mind_view(world);
  // A replan may build behaviors the first plan did not have: their strips start then.
  if (view)
    for (std::size_t i = behaviors_.size(); i < view->activations.size(); ++i)
      behaviors_.push_back(view->activations[i].name);
  if (view && world.steps() % engine::kStepsPerControl == 0) {
    Sample s{t, {}};
    for (const auto& a : view->activations) s.activation.push_back(a.degree);
    samples_.push_back(std::move(s));
  }
  const Vec2 here = world.robot_pose().position();
  for (; events_seen_ < world.events().size(); ++events_seen_)
    marks_.push_back({here, world.events()[events_seen_].what});
  if (t + 1e-9 >= next_dot_s_) {
    next_dot_s_ += 1.0;
    // The dot's colour is the behavior steering: a perceptual one (SENSE, FIND) only slows
    // the robot or picks where to look, so it colours a dot only when nothing else is active.
    int dominant = -1, steering = -1;
    if (!samples_.empty()) {
      const auto& a = samples_.back().activation;
      for (std::size_t i = 0; i < a.size() && i < behaviors_.size(); ++i) {
        const bool perceptual = behaviors_[i].rfind("SENSE(", 0) == 0 || behaviors_[i].rfind("FIND(", 0) == 0;
        if (dominant < 0 || a[i] > a[static_cast<std::size_t>(dominant)]) dominant = static_cast<int>(i);
        if (!perceptual && (steering < 0 || a[i] > a[static_cast<std::size_t>(steering)]))
          steering = static_cast<int>(i);
      }
      if (steering >= 0 && a[static_cast<std::size_t>(steering)] > 0.05) dominant = steering;
    }
    dots_.emplace_back(here, dominant);
    trail_.push_back(here);
  }
  if (t + 1e-9 >= next_frame_s_) {
    next_frame_s_ += 1.0 / def_.fps;
    Overlay o;
    o.trail = &trail_;
    Image img;
    {
      std::lock_guard lock(mutex_);
      if (!spare_.empty()) img = std::move(spare_.back()), spare_.pop_back();
    }
    CpuLayer layer = scene_.draw_gl(img, world, o);
    // The cones, the trail and the HUD are painted on the encoder's thread, from a
    // snapshot: the simulation goes on.
    enqueue({(std::filesystem::path(def_.dir) / "frames" / frame_name(frames_++)).string(), std::move(img),
             std::move(layer), hud_of(world)});
  }
}

void Recorder::finish() {
  drain();
  if (!have_background_) return;
  const View& v = scene_.view();
  const int plot_h = static_cast<int>(behaviors_.size()) * kStrip + 40;
  Image img(v.width, v.height + plot_h);
  for (int y = 0; y < v.height; ++y)
    std::copy(background_.pixel(0, y), background_.pixel(0, y) + 4 * v.width, img.pixel(0, y));
  fill_rect(img, v.map_width, 0, v.width, v.height, {30, 30, 34});
  fill_rect(img, 0, v.height, v.width, img.height, {250, 250, 250});
  // The trajectory: a dot a second, coloured by the behavior with the highest context.
  for (const auto& [p, b] : dots_) {
    const Vec2 q = v.to_pixel(p);
    fill_disc(img, q.x(), q.y(), 3.0, b < 0 ? Rgb8{20, 20, 20} : behavior_color(static_cast<std::size_t>(b)));
  }
  int legend_y = 30;
  for (std::size_t i = 0; i < behaviors_.size(); ++i, legend_y += 20) {
    fill_disc(img, v.map_width + 18, legend_y - 4, 5, behavior_color(i));
    font_.draw(img, v.map_width + 30, legend_y, behaviors_[i], 12, {240, 240, 240});
  }
  // Events on the map: a ring and a label.
  // The same event again close by is marked, not labelled twice.
  std::vector<std::pair<Vec2, std::string>> labelled;
  for (const auto& m : marks_) {
    const Vec2 q = v.to_pixel(m.at);
    fill_disc(img, q.x(), q.y(), 7, {0, 0, 0}, 0.8);
    fill_disc(img, q.x(), q.y(), 4, {255, 220, 0});
    const bool repeat = std::any_of(labelled.begin(), labelled.end(),
                                    [&](const auto& l) { return l.second == m.what && (l.first - q).norm() < 60; });
    if (repeat) continue;
    // Events at the same place (a door seen closed, the replan it caused) stack downwards.
    const auto stacked =
        std::count_if(labelled.begin(), labelled.end(), [&](const auto& l) { return (l.first - q).norm() < 12; });
    labelled.emplace_back(q, m.what);
    font_.draw(img, static_cast<int>(q.x()) + 9, static_cast<int>(q.y()) - 6 + 13 * static_cast<int>(stacked), m.what,
               11, {10, 10, 10});
  }
  // Below the map: each behavior's activation over time (Fig. 10).
  const double t_end = samples_.empty() ? 1.0 : std::max(1.0, samples_.back().t);
  const int x0 = 150, x1 = v.width - 20;
  for (std::size_t b = 0; b < behaviors_.size(); ++b) {
    const int base = v.height + 20 + static_cast<int>(b + 1) * kStrip;
    font_.draw(img, 8, base - 6, behaviors_[b], 12, {20, 20, 20});
    fill_rect(img, x0, base - kStrip + 2, x1, base, {232, 232, 236});
    for (const auto& s : samples_) {
      if (b >= s.activation.size()) continue;
      const int x = x0 + static_cast<int>((x1 - x0) * s.t / t_end);
      const int h = static_cast<int>(std::lround((kStrip - 4) * s.activation[b]));
      fill_rect(img, x, base - h, x + std::max(1, (x1 - x0) / std::max<int>(1, static_cast<int>(samples_.size()))),
                base, behavior_color(b));
    }
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "0 .. %.0f s", t_end);
  font_.draw(img, x0, v.height + 16, buf, 11, {80, 80, 80});
  write_png((std::filesystem::path(def_.dir) / "summary.png").string(), img, PngCompression::small);
}

}  // namespace edi::render
