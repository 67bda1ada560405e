// The scaling curves of issue 8 §6 as a picture drawn by Edi's own canvas: the cost of a
// physics step (with Edi's mind) against the number of people on a 60 x 40 m floor, and
// against the floor's area with 100 people. Whole-run timings (600 steps, 10 s simulated,
// after 60 steps of warm-up, one core). Prints a table; writes the PNG named on the
// command line (make bench: build/scale.png).
#include "edi/engine/world.hpp"
#include "edi/render/canvas.hpp"
#include "edi/render/png.hpp"
#include "support/scale_level.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace edi;

namespace {
struct Point {
  double x, us_per_step;
};

double us_per_step(const engine::Level& L) {
  engine::World w(L, {1, true});
  for (int i = 0; i < 60; ++i) w.step();
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 600; ++i) w.step();
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / 600;
}

// One panel: log-log axes, the points joined, labels.
void panel(render::Image& img, render::Font& font, int x0, int y0, int w, int h, const std::vector<Point>& pts,
           const std::string& title, const std::string& xlabel) {
  render::fill_rect(img, x0, y0, x0 + w, y0 + h, {255, 255, 255});
  const double lx0 = std::log10(pts.front().x) - 0.1, lx1 = std::log10(pts.back().x) + 0.1;
  double ly0 = 1e9, ly1 = -1e9;
  for (const auto& p : pts) {
    ly0 = std::min(ly0, std::log10(p.us_per_step));
    ly1 = std::max(ly1, std::log10(p.us_per_step));
  }
  ly0 = std::floor(ly0);
  ly1 = std::ceil(ly1 + 1e-9);
  const int px0 = x0 + 60, px1 = x0 + w - 20, py0 = y0 + h - 50, py1 = y0 + 40;
  auto X = [&](double v) { return px0 + (px1 - px0) * (std::log10(v) - lx0) / (lx1 - lx0); };
  auto Y = [&](double v) { return py0 - (py0 - py1) * (std::log10(v) - ly0) / (ly1 - ly0); };
  render::fill_rect(img, px0, py1, px0 + 1, py0, {40, 40, 40});
  render::fill_rect(img, px0, py0, px1, py0 + 1, {40, 40, 40});
  for (double e = ly0; e <= ly1 + 1e-9; e += 1) {
    const int y = static_cast<int>(Y(std::pow(10, e)));
    render::fill_rect(img, px0, y, px1, y + 1, {225, 225, 225});
    font.draw(img, x0 + 8, y + 4, std::to_string(static_cast<int>(std::lround(std::pow(10, e)))), 11, {60, 60, 60});
  }
  for (const auto& p : pts) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", p.x);
    font.draw(img, static_cast<int>(X(p.x)) - 10, py0 + 16, buf, 11, {60, 60, 60});
  }
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double ax = X(pts[i].x), ay = Y(pts[i].us_per_step), bx = X(pts[i + 1].x), by = Y(pts[i + 1].us_per_step);
    for (int k = 0; k <= 60; ++k)
      render::fill_disc(img, ax + (bx - ax) * k / 60, ay + (by - ay) * k / 60, 1.2, {31, 119, 180});
  }
  for (const auto& p : pts) render::fill_disc(img, X(p.x), Y(p.us_per_step), 4, {214, 39, 40});
  font.draw(img, x0 + 10, y0 + 22, title, 14, {20, 20, 20});
  font.draw(img, px0, y0 + h - 12, xlabel + "   (y: microseconds per physics step, log scale)", 11, {60, 60, 60});
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<Point> by_people, by_area;
  std::printf("%-34s %12s %14s\n", "floor", "us/step", "x real time");
  for (int n : {10, 30, 100, 300, 1000}) {
    const double us = us_per_step(test::scale_floor(60, 40, n, 20));
    by_people.push_back({static_cast<double>(n), us});
    std::printf("60 x 40 m, %4d people, 20 carts   %12.1f %14.0f\n", n, us, 1e6 / 60 / us);
  }
  for (double w : {21.0, 42.0, 60.0, 90.0, 120.0}) {
    const double h = w * 2 / 3;
    const double us = us_per_step(test::scale_floor(w, h, 100, 20));
    by_area.push_back({w * h, us});
    std::printf("%3.0f x %3.0f m, 100 people, 20 carts  %12.1f %14.0f\n", w, h, us, 1e6 / 60 / us);
  }
  if (argc > 1) {
    render::Image img(1000, 380);
    render::fill_rect(img, 0, 0, img.width, img.height, {245, 245, 245});
    render::Font font;
    panel(img, font, 10, 10, 485, 360, by_people, "people on a 60 x 40 m floor", "people");
    panel(img, font, 505, 10, 485, 360, by_area, "floor area, 100 people", "square metres");
    render::write_png(argv[1], img, render::PngCompression::small);
    std::printf("plot: %s\n", argv[1]);
  }
  return 0;
}
