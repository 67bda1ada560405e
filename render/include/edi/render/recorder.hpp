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

  /// The HUD: time, activation bars, the active context rule, the coffee.
  void draw_hud(Image& img, const engine::World& world);

private:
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

  // PNG encoding runs on its own thread, so that zlib does not hold up the simulation.
  void encode_loop();
  void enqueue(std::string path, Image img);
  void drain();
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::pair<std::string, Image>> queue_;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread encoder_;
};

/// A colour per behavior index, distinct for the first ten.
[[nodiscard]] Rgb8 behavior_color(std::size_t index);

}  // namespace edi::render
