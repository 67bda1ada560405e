#include "edi/render/layout.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace edi::render {

Vec2 Box::nearest(const Vec2& p) const {
  return {std::clamp(p.x(), static_cast<double>(x0), static_cast<double>(x1)),
          std::clamp(p.y(), static_cast<double>(y0), static_cast<double>(y1))};
}

std::vector<PlacedLabel> place_labels(const std::vector<LabelSpec>& labels, const Box& bounds,
                                      const std::vector<Box>& keep_clear, double max_reach_px) {
  std::vector<PlacedLabel> out(labels.size());
  std::vector<Box> taken = keep_clear;
  constexpr int kDirections = 16;
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const LabelSpec& l = labels[k];
    // Right of the point first (where text reads from), then round the ring both ways.
    for (double r = 9; r <= max_reach_px && !out[k].placed; r = r < 30 ? r + 7 : r * 1.3) {
      for (int step = 0; step < kDirections && !out[k].placed; ++step) {
        const int turn = (step + 1) / 2 * (step % 2 ? 1 : -1);
        const double a = 2 * std::numbers::pi * turn / kDirections;
        const double dx = r * std::cos(a), dy = -r * std::sin(a);
        // The box meets the ring's point with the side that faces the anchor: left edge
        // when right of it, right edge when left, centred when above or below.
        const double c = std::cos(a);
        const double left = l.anchor.x() + dx - (c > 0.3 ? 0.0 : c < -0.3 ? l.width : l.width / 2.0);
        const double s = std::sin(a);
        const double top = l.anchor.y() + dy - (s > 0.3 ? l.height : s < -0.3 ? 0.0 : l.height / 2.0);
        const Box b{static_cast<int>(std::lround(left)), static_cast<int>(std::lround(top)),
                    static_cast<int>(std::lround(left)) + l.width, static_cast<int>(std::lround(top)) + l.height};
        if (!b.inside(bounds)) continue;
        if (std::any_of(taken.begin(), taken.end(), [&](const Box& t) { return t.overlaps(b); })) continue;
        out[k] = {true, b};
        taken.push_back(b);
      }
    }
  }
  return out;
}

}  // namespace edi::render
