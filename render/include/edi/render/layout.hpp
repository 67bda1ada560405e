#pragma once
// Laying out what a picture says in pixels: boxes, and labels placed beside the points they
// name so that no two overlap and none leaves the picture (the summary's events).

#include "edi/core/geometry.hpp"

#include <string>
#include <vector>

namespace edi::render {

/// Pixels [x0, x1) x [y0, y1), y down.
struct Box {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  [[nodiscard]] bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  [[nodiscard]] bool inside(const Box& o) const { return x0 >= o.x0 && y0 >= o.y0 && x1 <= o.x1 && y1 <= o.y1; }
  [[nodiscard]] int width() const { return x1 - x0; }
  [[nodiscard]] int height() const { return y1 - y0; }
  /// The point of the box nearest to `p`.
  [[nodiscard]] Vec2 nearest(const Vec2& p) const;
};

/// A label to place: the point it names, and its text's size (the box is placed, the text
/// drawn inside it at `pen`).
struct LabelSpec {
  Vec2 anchor;
  int width = 0, height = 0;
};

struct PlacedLabel {
  bool placed = false;
  Box box;  ///< where the label goes, when placed
};

/// Places each label, in order, at the first free spot around its anchor: rings of
/// candidate boxes at growing distances, each touching the ring at the side facing the
/// anchor, nearest first. A spot is free when its box lies in `bounds` and overlaps no box
/// placed before it and no box of `keep_clear` (the markers). A label with no free spot
/// within `max_reach_px` is left unplaced: the caller lists it elsewhere. Pinned by
/// "labels: placed labels stay inside the picture, overlap nothing, and stay near their
/// points" (tests/render/layout_test.cpp).
[[nodiscard]] std::vector<PlacedLabel> place_labels(const std::vector<LabelSpec>& labels, const Box& bounds,
                                                    const std::vector<Box>& keep_clear, double max_reach_px = 220);

}  // namespace edi::render
