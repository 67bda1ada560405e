#include "edi/render/hud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <sstream>

namespace edi::render {
namespace {
constexpr Rgb8 kPanel{30, 30, 34}, kText{240, 240, 240}, kDim{170, 170, 180}, kTrack{60, 60, 66};
constexpr double kInContext = 0.05;  // below this a behavior is drawn as out of context
}  // namespace

// One step of drawing the HUD: a filled box, or a line of text (its pen at x0, its baseline
// at y0, its size in x1).
struct HudOp {
  bool is_text = false;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::string s;
  Rgb8 color{};
  bool operator==(const HudOp&) const = default;
};

namespace {
void box(std::vector<HudOp>& ops, int x0, int y0, int x1, int y1, Rgb8 color) {
  ops.push_back({false, x0, y0, x1, y1, {}, color});
}
void label(std::vector<HudOp>& ops, int x, int y, std::string s, int size, Rgb8 color) {
  ops.push_back({true, x, y, size, 0, std::move(s), color});
}

// Words wrapped to `width`: at most `max_lines`, the last cut with "..." if more remain.
std::vector<std::string> wrap(Font& font, const std::string& text, int size, int width, int max_lines) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string line;
  for (std::string w; words >> w;) {
    const std::string longer = line.empty() ? w : line + " " + w;
    if (line.empty() || font.extent(longer, size).width <= width) {
      line = longer;
      continue;
    }
    lines.push_back(line);
    line = w;
  }
  if (!line.empty()) lines.push_back(line);
  if (static_cast<int>(lines.size()) > max_lines) {
    lines.resize(static_cast<std::size_t>(max_lines));
    lines.back() = font.fit(lines.back() + " ...", size, width);
  }
  for (auto& l : lines) l = font.fit(l, size, width);
  return lines;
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

int hud_width_for(int width) { return std::clamp(width / 4, 200, 400); }

namespace {
// The HUD as a list of steps: where each part goes, and nothing drawn yet.
HudLayout layout_hud(std::vector<HudOp>& ops, const View& v, const Hud& h, Font& font) {
  ops.clear();
  HudLayout out;
  const UiScale px(v.height);
  const int x = v.map_width + px(14), right = v.width - px(12), width = right - x;
  box(ops, v.map_width, 0, v.width, v.height, kPanel);
  char buf[128];
  int y = px(30);
  std::snprintf(buf, sizeof buf, "t = %.1f s", h.t_s);
  label(ops, x, y, buf, px(20), kText);
  out.time = {x, y - px(20), right, y + px(5)};
  if (!h.phase.empty()) {
    y += px(22);
    label(ops, x, y, font.fit(h.phase, px(13), width), px(13), {255, 214, 120});
    out.phase = {x, y - px(13), right, y + px(4)};
  }
  if (h.cup) {
    const int top = y + px(14);
    y += px(36);
    std::snprintf(buf, sizeof buf, "coffee %.1f C%s", h.coffee_c, h.filled ? "" : " (cup empty)");
    label(ops, x, y, buf, px(14), kText);
    y += px(8);
    box(ops, x, y, right, y + px(10), kTrack);
    box(ops, x, y, x + static_cast<int>(width * h.slosh), y + px(10),
        h.slosh > 0.8 ? Rgb8{214, 39, 40} : Rgb8{44, 160, 44});
    y += px(24);
    if (h.spilled_ml > 0) {
      std::snprintf(buf, sizeof buf, "slosh / freeboard   spilled %.1f ml", h.spilled_ml);
      label(ops, x, y, font.fit(buf, px(11), width), px(11), {255, 120, 120});
    } else {
      label(ops, x, y, "slosh / freeboard   nothing spilled", px(11), kDim);
    }
    out.coffee = {x, top, right, y + px(4)};
  }
  if (!h.rule.empty()) {
    const int top = y + px(14);
    y += px(30);
    label(ops, x, y, "active context rule", px(12), kDim);
    for (const auto& line : wrap(font, h.rule, px(12), width, 4)) {
      y += px(16);
      label(ops, x, y, line, px(12), kText);
    }
    out.rule = {x, top, right, y + px(5)};
  }
  if (h.activations.empty()) return out;

  // Behaviors: those in context first, each group in the plan's order (a bar keeps its
  // place while its degree changes, and keeps its colour by its index in the plan).
  std::vector<std::size_t> order;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < h.activations.size(); ++i)
      if ((h.activations[i].degree >= kInContext) == (pass == 0)) order.push_back(i);
  const auto in_context = static_cast<int>(
      std::count_if(h.activations.begin(), h.activations.end(), [](const auto& a) { return a.degree >= kInContext; }));
  const int n = static_cast<int>(order.size());
  y += px(30);
  std::snprintf(buf, sizeof buf, "behaviors: %d of %d in context", in_context, n);
  label(ops, x, y, buf, px(12), kDim);
  const int list_top = y + px(6), bottom = v.height - px(8);
  // Rows from 20 px down to 12 (at 720): one column while it fits, then two; what still
  // does not fit is the tail, out of context, counted in a last line.
  const int max_row = px(20), min_row = px(12), avail = std::max(0, bottom - list_top);
  int columns = 1, row = max_row;
  if (n * max_row > avail) {
    columns = 2;
    const int rows = (n + 1) / 2;
    row = std::clamp(rows > 0 ? avail / rows : max_row, min_row, max_row);
  }
  const int rows_fit = std::max(1, avail / row);
  int shown = std::min(n, rows_fit * columns);
  if (shown < n) shown = std::max(0, shown - 1);  // room for the line that counts the rest
  const int gap = px(8), col_w = (width - (columns - 1) * gap) / columns;
  const int text = std::clamp(row - px(7), std::max(8, px(9)), px(12));
  for (int k = 0; k < shown; ++k) {
    const std::size_t i = order[static_cast<std::size_t>(k)];
    const auto& a = h.activations[i];
    const int cx = x + (k / rows_fit) * (col_w + gap), cy = list_top + (k % rows_fit) * row;
    const int bar_top = cy + 1, bar_bottom = cy + row - 2;
    box(ops, cx, bar_top, cx + col_w, bar_bottom, kTrack);
    box(ops, cx, bar_top, cx + static_cast<int>(col_w * std::clamp(a.degree, 0.0, 1.0)), bar_bottom, behavior_color(i));
    label(ops, cx + px(4), bar_bottom - std::max(1, (bar_bottom - bar_top - text) / 2) - 1,
          font.fit(a.name, text, col_w - px(6)), text, a.degree >= kInContext ? Rgb8{255, 255, 255} : kDim);
  }
  if (shown < n) {
    std::snprintf(buf, sizeof buf, "+ %d more%s", n - shown, shown >= in_context ? ", not in context" : "");
    const int cy = list_top + (shown % rows_fit) * row + row - px(4);
    label(ops, x + (shown / rows_fit) * (col_w + gap), cy, font.fit(buf, text, col_w), text, kDim);
  }
  out.behaviors = {x, list_top, right, list_top + std::min(shown + (shown < n ? 1 : 0), rows_fit) * row};
  out.shown.assign(order.begin(), order.begin() + shown);
  out.columns = columns;
  return out;
}

// Steps on rows [r0, r1) only, in order.
void paint(Image& img, const std::vector<HudOp>& ops, Font& font, int r0, int r1) {
  for (const HudOp& op : ops) {
    if (op.is_text)
      font.draw(img, op.x0, op.y0, op.s, op.x1, op.color, r0, r1);
    else
      fill_rect(img, op.x0, std::max(op.y0, r0), op.x1, std::min(op.y1, r1), op.color);
  }
}
}  // namespace

HudLayout draw_hud(Image& img, const View& v, const Hud& h, Font& font) {
  std::vector<HudOp> ops;
  HudLayout out = layout_hud(ops, v, h, font);
  paint(img, ops, font, 0, img.height);
  return out;
}

// Each row's steps, in order, from the steps' rows: a row whose steps are the same as last
// time has the same pixels, whatever else changed.
struct HudPainter::State {
  const std::uint8_t* pixels = nullptr;
  int width = 0, height = 0, map_width = 0;
  std::vector<HudOp> ops;
  std::vector<int> start, index;  // row r's steps: index[start[r] .. start[r + 1])
  void rows_of(Font& font) {
    std::vector<std::pair<int, int>> span(ops.size());
    start.assign(static_cast<std::size_t>(height) + 1, 0);
    for (std::size_t i = 0; i < ops.size(); ++i) {
      const HudOp& op = ops[i];
      int a = op.y0, b = op.y1;
      if (op.is_text) {
        const Font::Extent e = font.extent(op.s, op.x1);
        a = op.y0 - e.ascent;
        b = op.y0 + e.descent;
      }
      a = std::clamp(a, 0, height);
      b = std::clamp(b, a, height);
      span[i] = {a, b};
      for (int r = a; r < b; ++r) ++start[static_cast<std::size_t>(r) + 1];
    }
    for (int r = 0; r < height; ++r) start[static_cast<std::size_t>(r) + 1] += start[static_cast<std::size_t>(r)];
    index.assign(static_cast<std::size_t>(start.back()), 0);
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < ops.size(); ++i)
      for (int r = span[i].first; r < span[i].second; ++r)
        index[static_cast<std::size_t>(fill[static_cast<std::size_t>(r)]++)] = static_cast<int>(i);
  }
};

HudPainter::HudPainter() : last_(std::make_unique<State>()), next_(std::make_unique<State>()) {}
HudPainter::~HudPainter() = default;

HudLayout HudPainter::draw(Image& img, const View& v, const Hud& h, Font& font) {
  State& now = *next_;
  const HudLayout out = layout_hud(now.ops, v, h, font);
  now.pixels = img.rgba.data();
  now.width = img.width;
  now.height = img.height;
  now.map_width = v.map_width;
  now.rows_of(font);
  const State& was = *last_;
  if (was.pixels != now.pixels || was.width != now.width || was.height != now.height ||
      was.map_width != now.map_width) {
    paint(img, now.ops, font, 0, img.height);
  } else {
    auto same_row = [&](int r) {
      const auto ru = static_cast<std::size_t>(r);
      const int n = now.start[ru + 1] - now.start[ru];
      if (n != was.start[ru + 1] - was.start[ru]) return false;
      for (int k = 0; k < n; ++k)
        if (!(now.ops[static_cast<std::size_t>(now.index[static_cast<std::size_t>(now.start[ru] + k)])] ==
              was.ops[static_cast<std::size_t>(was.index[static_cast<std::size_t>(was.start[ru] + k)])]))
          return false;
      return true;
    };
    for (int r = 0; r < img.height;) {
      if (same_row(r)) {
        ++r;
        continue;
      }
      int end = r + 1;
      while (end < img.height && !same_row(end)) ++end;
      paint(img, now.ops, font, r, end);
      r = end;
    }
  }
  std::swap(last_, next_);
  return out;
}

}  // namespace edi::render
