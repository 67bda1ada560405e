// summary.png: the whole floor with the trajectory and the events, the legend right of it,
// the activation strips below (Fig. 10), and the events that found no room for a label on
// the map listed last. The picture grows to hold all of it: nothing is cut off.
#include "edi/render/recorder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace edi::render {
namespace {
constexpr Rgb8 kPanel{30, 30, 34}, kPaper{250, 250, 250};

// A text's box for the label list: its ink plus `pad` on every side.
struct Text {
  std::string text;
  int size;
  Font::Extent ext;
  int pad;
  [[nodiscard]] int width() const { return ext.width - ext.left + 2 * pad; }
  [[nodiscard]] int height() const { return ext.ascent + ext.descent + 2 * pad; }
};

Text measure(Font& font, std::string text, int size, int pad = 0) {
  const auto ext = font.extent(text, size);
  return {std::move(text), size, ext, pad};
}
}  // namespace

void Recorder::finish() {
  // The summary is drawn while the encoders finish the last frames, then waited for.
  summary();
  drain();
  if (sweeper_.joinable()) sweeper_.join();
}

void Recorder::summary() {
  if (!have_background_) return;
  summary_labels_.clear();
  const View& v = floor_view_;
  const UiScale px(v.height);
  const int nb = static_cast<int>(behaviors_.size());
  const int text_size = px(12), label_size = px(12);

  // Where each part goes. The legend, right of the map, makes the top part taller when it
  // has more rows than the frame is high.
  const int legend_row = px(20), legend_top = px(30);
  const int top_h = std::max(v.height, legend_top + nb * legend_row);
  int name_w = 0;
  for (const auto& b : behaviors_) name_w = std::max(name_w, font_.extent(b, text_size).width);
  const int strip = px(22), x0 = std::min(px(16) + name_w, v.width / 2), x1 = v.width - px(20);
  const int plot_top = top_h + px(28), plot_h = px(28) + nb * strip + px(12);

  // Events on the map: a ring and a label. The same event again close by is ringed, not
  // labelled twice; labels go where they overlap no other and no ring, with a leader line
  // when away from their ring, and those with no room are listed below the strips.
  const int ring = px(7);
  std::vector<Box> rings;
  std::vector<LabelSpec> specs;
  std::vector<Text> texts;
  std::vector<const Mark*> labelled;
  for (const auto& m : marks_) {
    const Vec2 q = v.to_pixel(m.at);
    rings.push_back({static_cast<int>(q.x()) - ring - 1, static_cast<int>(q.y()) - ring - 1,
                     static_cast<int>(q.x()) + ring + 2, static_cast<int>(q.y()) + ring + 2});
    const bool repeat = std::any_of(labelled.begin(), labelled.end(), [&](const Mark* l) {
      return l->what == m.what && (v.to_pixel(l->at) - q).norm() < px(60);
    });
    if (repeat) continue;
    labelled.push_back(&m);
    texts.push_back(measure(font_, m.what, label_size, px(3)));
    specs.push_back({q, texts.back().width(), texts.back().height()});
  }
  const auto placed = place_labels(specs, {0, 0, v.map_width, top_h}, rings, px(260));
  std::vector<std::size_t> unplaced;
  for (std::size_t k = 0; k < placed.size(); ++k)
    if (!placed[k].placed) unplaced.push_back(k);
  const int list_row = px(17), list_top = plot_top + plot_h + px(10);
  const int list_h = unplaced.empty() ? 0 : px(26) + static_cast<int>(unplaced.size()) * list_row;

  summary_w_ = v.width;
  summary_h_ = plot_top + plot_h + list_h;
  Image img(summary_w_, summary_h_);
  for (int y = 0; y < v.height; ++y)
    std::copy(background_.pixel(0, y), background_.pixel(0, y) + 4 * v.width, img.pixel(0, y));
  const auto& bg = SceneRenderer::kBackground;
  fill_rect(img, 0, v.height, v.map_width, top_h,
            {static_cast<unsigned char>(bg[0] * 255), static_cast<unsigned char>(bg[1] * 255),
             static_cast<unsigned char>(bg[2] * 255)});
  fill_rect(img, v.map_width, 0, v.width, top_h, kPanel);
  fill_rect(img, 0, top_h, v.width, summary_h_, kPaper);
  auto label = [&](int x, int baseline, const Text& t, Rgb8 color) {
    font_.draw(img, x, baseline, t.text, t.size, color);
    summary_labels_.push_back({t.text,
                               {x + t.ext.left - t.pad, baseline - t.ext.ascent - t.pad, x + t.ext.width + t.pad,
                                baseline + t.ext.descent + t.pad}});
  };

  // The trajectory: a dot a second, coloured by the behavior with the highest context.
  for (const auto& [p, b] : dots_) {
    const Vec2 q = v.to_pixel(p);
    fill_disc(img, q.x(), q.y(), px(3), b < 0 ? Rgb8{20, 20, 20} : behavior_color(static_cast<std::size_t>(b)));
  }
  // The legend.
  for (int i = 0; i < nb; ++i) {
    const int y = legend_top + i * legend_row;
    fill_disc(img, v.map_width + px(18), y - px(4), px(5), behavior_color(static_cast<std::size_t>(i)));
    const int x = v.map_width + px(30);
    label(x, y,
          measure(font_, font_.fit(behaviors_[static_cast<std::size_t>(i)], text_size, v.width - x - px(6)), text_size),
          {240, 240, 240});
  }
  for (const auto& m : marks_) {
    const Vec2 q = v.to_pixel(m.at);
    fill_disc(img, q.x(), q.y(), ring, {0, 0, 0}, 0.8);
    fill_disc(img, q.x(), q.y(), ring * 4 / 7.0, {255, 220, 0});
  }
  for (std::size_t k = 0; k < placed.size(); ++k) {
    if (!placed[k].placed) continue;
    const Box& b = placed[k].box;
    const Text& t = texts[k];
    const Vec2 anchor = specs[k].anchor, end = b.nearest(anchor);
    if ((end - anchor).norm() > ring + px(4)) {
      const Vec2 from = anchor + (end - anchor).normalized() * ring;
      draw_line(img, from, end, {40, 40, 40});
    }
    fill_rect(img, b.x0, b.y0, b.x1, b.y1, {255, 255, 255}, 0.85);
    label(b.x0 + t.pad - t.ext.left, b.y0 + t.pad + t.ext.ascent, t, {10, 10, 10});
  }

  // Below the map: each behavior's activation over time (Fig. 10).
  const double t_end = samples_.empty() ? 1.0 : std::max(1.0, samples_.back().t);
  char buf[96];
  std::snprintf(buf, sizeof buf, "activation over time, 0 .. %.0f s", t_end);
  label(x0, plot_top + px(14), measure(font_, buf, px(11)), {80, 80, 80});
  for (int b = 0; b < nb; ++b) {
    const auto ub = static_cast<std::size_t>(b);
    const int base = plot_top + px(28) + (b + 1) * strip;
    label(px(8), base - px(6), measure(font_, font_.fit(behaviors_[ub], text_size, x0 - px(16)), text_size),
          {20, 20, 20});
    fill_rect(img, x0, base - strip + 2, x1, base, {232, 232, 236});
    // Each sample from its time to the next one's, so that the strip has no gaps where a
    // second is wider than a pixel.
    auto x_at = [&](double t) { return x0 + static_cast<int>((x1 - x0) * t / t_end); };
    for (std::size_t k = 0; k < samples_.size(); ++k) {
      const auto& smp = samples_[k];
      if (ub >= smp.activation.size()) continue;
      const int x = x_at(smp.t), next = k + 1 < samples_.size() ? x_at(samples_[k + 1].t) : x + 1;
      const int h = static_cast<int>(std::lround((strip - 4) * smp.activation[ub]));
      fill_rect(img, x, base - h, std::max(x + 1, next), base, behavior_color(ub));
    }
  }
  // The events with no room on the map.
  if (!unplaced.empty()) {
    label(px(8), list_top + px(14), measure(font_, "events not labelled on the map:", px(12)), {80, 80, 80});
    for (std::size_t k = 0; k < unplaced.size(); ++k) {
      const Mark& m = *labelled[unplaced[k]];
      std::snprintf(buf, sizeof buf, "t = %.1f s, at (%.1f, %.1f) m: ", m.t, m.at.x(), m.at.y());
      const int y = list_top + px(26) + static_cast<int>(k + 1) * list_row - px(4);
      label(px(8), y, measure(font_, font_.fit(buf + m.what, text_size, v.width - px(16)), text_size), {20, 20, 20});
    }
  }
  write_png((std::filesystem::path(def_.dir) / "summary.png").string(), img, PngCompression::small);
}

}  // namespace edi::render
