#include "edi/render/recorder.hpp"

#include "edi/engine/atomic_file.hpp"
#include "edi/engine/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <sstream>

namespace edi::render {
namespace {
const edi::MindView* mind_view(const engine::World& w) {
  const auto* m = w.minds.find(w.robot());
  return m ? &m->mind->view() : nullptr;
}
}  // namespace

std::string frame_file_name(int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%05d.png", k);
  return buf;
}

namespace {
// The follow camera's inset: the whole floor, a quarter of the map's width (at most a third
// of its height), in the top-left corner.
std::pair<Box, View> inset_for(const View& frame, const Vec2& floor_m) {
  const double margin_m = kFloorMargin_m, fw = floor_m.x() + 2 * margin_m, fh = floor_m.y() + 2 * margin_m;
  const double ppm = std::min(0.24 * frame.map_width / fw, 0.3 * frame.height / fh);
  const int pad = std::max(6, frame.height / 72);
  const Box box{pad, pad, pad + static_cast<int>(std::lround(fw * ppm)), pad + static_cast<int>(std::lround(fh * ppm))};
  View v;
  v.x0_m = -margin_m;
  v.y0_m = -margin_m;
  v.px_per_m = ppm;
  v.width = v.map_width = box.width();
  v.height = box.height();
  return {box, v};
}
}  // namespace

namespace {
RecorderDef checked(RecorderDef def) {
  if (def.width < kMinFrameWidth || def.width > kMaxFrameWidth || def.height < kMinFrameHeight ||
      def.height > kMaxFrameHeight)
    throw engine::InputError("edi", "frame size",
                             "found " + std::to_string(def.width) + "x" + std::to_string(def.height) + ", expected " +
                                 std::to_string(kMinFrameWidth) + "x" + std::to_string(kMinFrameHeight) + " to " +
                                 std::to_string(kMaxFrameWidth) + "x" + std::to_string(kMaxFrameHeight));
  return def;
}
}  // namespace

Recorder::Recorder(const engine::Level& level, RecorderDef def)
    : def_(checked(std::move(def))),
      floor_m_(level.size),
      floor_view_(frame_view(level.size, def_.width, def_.height, hud_width_for(def_.width))),
      camera_(resolve_camera(def_.camera, floor_view_)),
      scene_(floor_view_) {
  if (camera_ == Camera::follow) std::tie(inset_, inset_view_) = inset_for(floor_view_, floor_m_);
  engine::ensure_directory(def_.dir);
  engine::ensure_directory((std::filesystem::path(def_.dir) / "frames").string());
  // The frames of a recording made here before are not this one's. They are moved aside
  // (a rename is cheap) and removed on a thread of their own: removing two thousand files
  // waits a third of a second on the journal, and writing a frame over an old one makes
  // ext4 write the file's data out at once (a rename that replaces a file), in the encoder's
  // time. Nothing but frame files is touched. Pinned by "cli: --record writes episode.json
  // and an unwritable directory exits 2" (recording again, shorter).
  const std::filesystem::path frames = std::filesystem::path(def_.dir) / "frames";
  const std::filesystem::path aside = std::filesystem::path(def_.dir) / ".frames-replaced";
  std::error_code ec;
  std::filesystem::remove_all(aside, ec);  // what a run killed before its sweeper was done left
  bool moved = false;
  for (int k = 0;; ++k) {
    const auto old = frames / frame_file_name(k);
    if (!std::filesystem::is_regular_file(old, ec)) break;
    if (!moved) std::filesystem::create_directory(aside, ec);
    std::filesystem::rename(old, aside / old.filename(), ec);
    if (ec) throw engine::InputError(old.string(), "", "cannot replace the frame: " + ec.message());
    moved = true;
  }
  if (moved)
    sweeper_ = std::thread([aside] {
      std::error_code e;
      std::filesystem::remove_all(aside, e);
    });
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
  if (sweeper_.joinable()) sweeper_.join();
}

void Recorder::encode_loop(Font& font, std::size_t backlog) {
  Image img(def_.width, def_.height);            // this encoder's frame, reused: no allocation, no page faults
  PngFrameMemory memory(floor_view_.map_width);  // and its HUD panel's stream, for the next frame
  HudPainter hud;                                // which draws again only what changed in the panel
  std::unique_lock lock(mutex_);
  while (true) {
    cv_.wait(lock, [&] { return stopping_ || queue_.size() > backlog; });
    if (queue_.empty()) return;
    auto job = std::move(queue_.front());
    queue_.pop_front();
    ++in_flight_;
    lock.unlock();
    try {
      // The HUD's panel first, then the map a band of rows at a time, each encoded while it
      // is still in the cache: the frame is megabytes, the band a few hundred kilobytes.
      hud.draw(img, floor_view_, job.hud, font);
      PngFrameWriter png(img, &memory);
      constexpr int kBand = 32;
      for (int y = 0; y < img.height; y += kBand) {
        compose(job.frame, img, y, y + kBand);
        png.rows(y, std::min(img.height, y + kBand));
      }
      engine::write_file_atomic(job.path, png.finish());
    } catch (...) {
      std::lock_guard error_lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
    job = {};  // lets go of its static layer before waiting for the next
    lock.lock();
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

Hud Recorder::hud_of(const engine::World& world) const {
  Hud h;
  h.t_s = world.time_s();
  h.phase = world.task_phase;
  if (const auto* view = mind_view(world)) {
    h.activations = view->activations;
    // The strongest context is the rule that is "in charge" now: the plan's rule for that
    // behavior, in the paper's notation.
    std::size_t top = 0;
    for (std::size_t i = 1; i < view->activations.size(); ++i)
      if (view->activations[i].degree > view->activations[top].degree) top = i;
    if (!view->activations.empty() && view->activations[top].degree > 0) {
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

Overlay Recorder::frame_overlay(const engine::World& world) {
  Overlay o;
  o.trail = &trail_;
  if (camera_ == Camera::follow) {
    scene_.set_view(follow_view(floor_view_, floor_m_, world.robot_pose().position(), follow_px_per_m(floor_view_)));
    o.inset = inset_;
    o.inset_view = inset_view_;
  }
  return o;
}

void Recorder::observe(const engine::World& world) {
  const double t = world.time_s();
  if (!have_background_) {
    Overlay none;
    none.sonar = false;  // the summary draws its own path
    none.mind = false;
    none.robot = false;
    scene_.set_view(floor_view_);
    background_ = scene_.draw(world, none);
    have_background_ = true;
  }
  const auto* view = mind_view(world);
  // A replan may build behaviors the first plan did not have: their strips start then.
  if (view)
    for (std::size_t i = behaviors_.size(); i < view->activations.size(); ++i) {
      behaviors_.push_back(view->activations[i].name);
      perceptual_.push_back(view->activations[i].perceptual);
    }
  if (view && world.steps() % engine::kStepsPerControl == 0) {
    Sample s{t, {}};
    for (const auto& a : view->activations) s.activation.push_back(a.degree);
    samples_.push_back(std::move(s));
  }
  const Vec2 here = world.robot_pose().position();
  for (; events_seen_ < world.events().size(); ++events_seen_)
    marks_.push_back({here, world.events()[events_seen_].t_s, world.events()[events_seen_].what});
  if (t + 1e-9 >= next_dot_s_) {
    next_dot_s_ += 1.0;
    // The dot's colour is the behavior steering: a perceptual one (Activation::perceptual)
    // only slows the robot or picks where to look, so it colours a dot only when nothing
    // else is active.
    int dominant = -1, steering = -1;
    if (!samples_.empty()) {
      const auto& a = samples_.back().activation;
      for (std::size_t i = 0; i < a.size() && i < perceptual_.size(); ++i) {
        const bool perceptual = perceptual_[i];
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
    const Overlay o = frame_overlay(world);
    frame_times_.push_back(t);
    // The frame's shapes, the HUD and the PNG are painted and encoded on an encoder's
    // thread, from this snapshot: the simulation goes on.
    Frame f = scene_.frame(world, o);
    enqueue({(std::filesystem::path(def_.dir) / "frames" / frame_file_name(frames_++)).string(), std::move(f),
             hud_of(world)});
  }
}

}  // namespace edi::render
