#pragma once
// Recording an episode as pictures: frames at `fps` per simulated second
// (DIR/frames/frame_NNNNN.png, 1280 x 720 unless told, through a camera on the floor or on
// Edi, with the HUD), and at the end DIR/summary.png — the map with the whole trajectory (a
// dot a second, coloured by the dominant behavior) and the events, labelled where no label
// overlaps another, over the behaviors' activation as stacked strips (Fig. 10, bottom) —
// and DIR/episode.html, the episode's player (viewer.hpp). Every file is written to a
// temporary name and renamed.

#include "edi/engine/world.hpp"
#include "edi/render/canvas.hpp"
#include "edi/render/hud.hpp"
#include "edi/render/scene.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace edi::render {

struct RecorderDef {
  std::string dir;
  double fps = 5.0;
  int width = 1280, height = 720;  ///< the frames' size (16:9: what players and slides expect)
  Camera camera = Camera::automatic;
};

/// The frame sizes a recording takes: what `--size` checks.
inline constexpr int kMinFrameWidth = 480, kMinFrameHeight = 270, kMaxFrameWidth = 3840, kMaxFrameHeight = 2160;

/// frame_NNNNN.png: the k-th frame's file in DIR/frames.
[[nodiscard]] std::string frame_file_name(int k);

/// One text label of summary.png and the box its ink lies in (tests check the layout).
struct SummaryLabel {
  std::string text;
  Box box;
};

class Recorder {
public:
  /// Creates DIR/frames. Throws edi::engine::InputError if it cannot, RenderError if
  /// rendering cannot start.
  Recorder(const engine::Level& level, RecorderDef def);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;
  /// Call after every physics step.
  void observe(const engine::World& world);
  /// Waits for the frames still being encoded, then writes summary.png. Rethrows an
  /// error met while writing a frame.
  void finish();
  /// After finish(): writes the episode's document as DIR/episode.json, and DIR/episode.html,
  /// the player, around it.
  void write_episode(const std::string& episode_json) const;
  /// DIR/episode.html alone.
  void write_viewer(const std::string& episode_json) const;
  [[nodiscard]] int frames_written() const { return frames_; }
  /// The camera the frames are drawn through (automatic resolved).
  [[nodiscard]] Camera camera() const { return camera_; }
  /// summary.png's size and every label on it, after finish().
  [[nodiscard]] int summary_width() const { return summary_w_; }
  [[nodiscard]] int summary_height() const { return summary_h_; }
  [[nodiscard]] const std::vector<SummaryLabel>& summary_labels() const { return summary_labels_; }

private:
  [[nodiscard]] Hud hud_of(const engine::World& world) const;
  /// The camera for this frame, and the overlay that goes with it.
  [[nodiscard]] Overlay frame_overlay(const engine::World& world);
  struct Sample {
    double t;
    std::vector<double> activation;
  };
  struct Mark {
    Vec2 at;
    double t;
    std::string what;
  };
  RecorderDef def_;
  Vec2 floor_m_;
  View floor_view_;  ///< the whole floor in a frame: the floor camera, and the summary's map
  Camera camera_;
  Box inset_;  ///< the whole floor in a corner of a follow camera's frame
  View inset_view_;
  SceneRenderer scene_;
  Font font_;
  std::vector<double> frame_times_;
  int summary_w_ = 0, summary_h_ = 0;
  std::vector<SummaryLabel> summary_labels_;
  Image background_;  ///< the map at t = 0, for the summary
  bool have_background_ = false;
  std::vector<std::string> behaviors_;
  std::vector<bool> perceptual_;  ///< by behavior: Activation::perceptual
  std::vector<Sample> samples_;
  std::vector<std::pair<Vec2, int>> dots_;  ///< a dot a second, with its dominant behavior
  std::vector<Mark> marks_;
  std::vector<Vec2> trail_;
  std::size_t events_seen_ = 0;
  int frames_ = 0;
  double next_frame_s_ = 0.0, next_dot_s_ = 0.0;

  // Composing a frame (the static layer's window and the shapes), the HUD and the PNG
  // encoding run on threads of their own, so that they do not hold up the simulation. Each
  // has its own font (FreeType faces are not thread-safe); font_ is finish()'s.
  /// Two encoders; the second works only on a backlog. Where the simulation is the slower
  /// side it sleeps (two busy encoders and the simulation on two cores thrash), and where
  /// encoding is, it takes the core the blocked simulation leaves.
  static constexpr int kEncoders = 2;
  void encode_loop(Font& font, std::size_t backlog);
  void summary();  ///< draws and writes summary.png
  struct Job {
    std::string path;
    Frame frame;  ///< composed on the encoder's thread, under the HUD
    Hud hud;
  };
  void enqueue(Job job);
  void drain();
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Job> queue_;
  int in_flight_ = 0;  ///< jobs taken off the queue and not yet written
  bool stopping_ = false;
  std::exception_ptr error_;
  std::vector<std::unique_ptr<Font>> hud_fonts_;
  std::vector<std::thread> encoders_;
  /// Removes, in the background, the frames of the recording made here before (see the
  /// constructor); joined by finish() and the destructor.
  std::thread sweeper_;
};

}  // namespace edi::render
