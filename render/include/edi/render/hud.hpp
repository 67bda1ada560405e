#pragma once
// The HUD: the panel right of a frame's map. It shows, always and first, the time, the
// task's phase, the coffee and the active context rule; below them every behavior's
// activation, those in context first, in as many columns and as small rows as the panel
// needs, so that no number of behaviors pushes anything off it.

#include "edi/core/mind.hpp"
#include "edi/render/canvas.hpp"
#include "edi/render/layout.hpp"
#include "edi/render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace edi::render {

/// What the HUD shows, taken from the world on the simulation's thread.
struct Hud {
  double t_s = 0;
  std::string phase;  ///< the task's phase
  std::vector<edi::Activation> activations;
  std::string rule;  ///< the active context rule
  bool cup = false, filled = false;
  double coffee_c = 0, slosh = 0, spilled_ml = 0;
};

/// Where the HUD put each part, for tests: every box lies in the panel.
struct HudLayout {
  Box time, phase, coffee, rule, behaviors;
  std::vector<std::size_t> shown;  ///< the behaviors given a bar, in order; the rest are counted in a line
  int columns = 0;
};

/// Sizes in pixels as drawn on a frame 720 px high, scaled to one `height` high (at most
/// halved or doubled): the HUD and summary.png keep their proportions at any --size.
class UiScale {
public:
  explicit UiScale(int height) : s_(std::clamp(height / 720.0, 0.5, 2.0)) {}
  [[nodiscard]] int operator()(double px) const { return std::max(1, static_cast<int>(std::lround(px * s_))); }

private:
  double s_;
};

/// The panel width a frame `width` wide gives the HUD.
[[nodiscard]] int hud_width_for(int width);
/// Draws the HUD into `img` right of `v.map_width`. Pinned by "HUD: time, phase, rule and
/// coffee stay on the panel with any number of behaviors" (tests/render/hud_test.cpp).
HudLayout draw_hud(Image& img, const View& v, const Hud& hud, Font& font);

struct HudOp;
/// draw_hud into the same image frame after frame, drawing again only the rows whose
/// boxes and lines of text changed since the last call (a HUD's time, a bar or two): the
/// image must hold what the last call left in the panel. The same pixels as draw_hud, pinned
/// by "HUD: drawn again only where it changed, the same pixels as drawn whole".
class HudPainter {
public:
  HudPainter();
  ~HudPainter();
  HudPainter(const HudPainter&) = delete;
  HudPainter& operator=(const HudPainter&) = delete;
  HudLayout draw(Image& img, const View& v, const Hud& hud, Font& font);

private:
  struct State;
  std::unique_ptr<State> last_, next_;
};

/// A colour per behavior index, distinct for the first twenty.
[[nodiscard]] Rgb8 behavior_color(std::size_t index);

}  // namespace edi::render
