#pragma once
// Recording an episode as pictures: frames at `fps` per simulated second
// (DIR/frames/frame_NNNNN.png), and at the end DIR/summary.png — the map with the whole
// trajectory (a dot a second, coloured by the dominant behavior) and the events, over the
// behaviors' activation as stacked strips (Fig. 10, bottom). Every file is written to a
// temporary name and renamed.

#include "edi/engine/world.hpp"
#include "edi/render/canvas.hpp"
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
  int map_width = 520;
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
  [[nodiscard]] int frames_written() const { return frames_; }

private:
  /// What the HUD shows, taken from the world on the simulation's thread.
  struct Hud {
    double t_s = 0;
    std::vector<behaviors::Activation> activations;
    std::string rule;  ///< the active context rule
    bool cup = false, filled = false;
    double coffee_c = 0, slosh = 0, spilled_ml = 0;
  };
  [[nodiscard]] Hud hud_of(const engine::World& world) const;
  /// The HUD: time, activation bars, the active context rule, the coffee.
  void draw_hud(Image& img, const Hud& hud, Font& font) const;
  struct Sample {
    double t;
    std::vector<double> activation;
  };
  struct Mark {
    Vec2 at;
    std::string what;
  };
  RecorderDef def_;
  SceneRenderer scene_;
  Font font_;
  Image background_;  ///< the map at t = 0, for the summary
  bool have_background_ = false;
  std::vector<std::string> behaviors_;
  std::vector<Sample> samples_;
  std::vector<std::pair<Vec2, int>> dots_;  ///< a dot a second, with its dominant behavior
  std::vector<Mark> marks_;
  std::vector<Vec2> trail_;
  std::size_t events_seen_ = 0;
  int frames_ = 0;
  double next_frame_s_ = 0.0, next_dot_s_ = 0.0;

  // The HUD and the PNG encoding run on a thread of their own, so that they do not hold up
  // the simulation. The font is used there only (and in finish(), once that thread idles).
  /// Two encoders; the second works only on a backlog. Where the simulation is the slower
  /// side it sleeps (two busy encoders and the simulation on two cores thrash), and where
  /// encoding is, it takes the core the blocked simulation leaves.
  static constexpr int kEncoders = 2;
  void encode_loop(Font& font, std::size_t backlog);
  struct Job {
    std::string path;
    Image image;
    CpuLayer layer;  ///< painted on the encoder's thread, under the HUD
    Hud hud;
  };
  void enqueue(Job job);
  void drain();
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Job> queue_;
  int in_flight_ = 0;         ///< jobs taken off the queue and not yet written
  std::vector<Image> spare_;  ///< frames written, handed back for the next ones
  bool stopping_ = false;
  std::exception_ptr error_;
  std::vector<std::unique_ptr<Font>> hud_fonts_;
  std::vector<std::thread> encoders_;
};

/// A colour per behavior index, distinct for the first ten.
[[nodiscard]] Rgb8 behavior_color(std::size_t index);

}  // namespace edi::render
