// Edi and Enki side by side (issue 8 §6): the same square arena, N robots of the e-puck's
// size wandering in it, each with 8 range sensors at the e-puck's angles, both simulators
// stepped at 60 Hz in one process, and their steps per second.
//
// - Enki (Debian's libenki-dev, GPL, linked into this benchmark only): its own e-puck, whose
//   eight infrared sensors cast 3 rays each every step (and no scanner turret, see below).
// - Edi: robots as a level defines them (Box2D body, drive with slip, odometry), with eight
//   sonar transducers of 3 rays each (a 10 deg cone), fired every step too.
// Both run the same Braitenberg controller at 10 Hz on the 8 proximities, so the work
// compared is the simulators'. Each line also gives the distance the robots drove, to show
// that both did move (a simulator whose robots sit against a wall steps cheaply).
//
// Usage: edi_vs_enki [--robots 1,10,100,1000] [--seconds 60] [--repeat 3] [--check]
// --seconds: simulated time of each run; beyond 100 robots, shortened to as many robot-steps.
// --repeat: runs of each simulator, in turns, of which the fastest counts.
// --check (the ctest): exits 1 unless every robot of both simulators moved.
#include "edi/core/mind.hpp"
#include "edi/engine/level_loader.hpp"
#include "edi/engine/world.hpp"

#include <box2d/box2d.h>

#include <enki/PhysicalEngine.h>
#include <enki/robots/e-puck/EPuck.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace edi;

namespace {

constexpr double kArena_m = 2.0;  // the side of the square arena up to 100 robots
// Beyond 100 robots the arena grows to keep their density, 100 robots in 4 m^2.
double arena_m(int robots) { return kArena_m * std::max(1.0, std::sqrt(robots / 100.0)); }
constexpr double kRadius_m = 0.037, kRange_m = 0.12, kMaxSpeed_mps = 0.128, kWheelBase_m = 0.051;
// The e-puck's infrared sensors (Enki's EPuck.cpp), counter-clockwise from the front right.
constexpr std::array<double, 8> kSensorDeg = {-17, -50, -90, -150, 150, 90, 50, 17};
constexpr int kControlEvery = 6;  // 10 Hz at 60 Hz

struct Twist {
  double v_mps, w_rps;
};

// The shared controller: slow down for what is ahead, turn away from the nearer side.
// `prox` is 1 touching, 0 at range or beyond.
Twist braitenberg(const std::array<double, 8>& prox) {
  const double front = std::max({prox[0], prox[7], 0.7 * prox[1], 0.7 * prox[6]});
  const double right = prox[0] + prox[1] + 0.5 * prox[2], left = prox[7] + prox[6] + 0.5 * prox[5];
  double turn = right - left;
  if (front > 0.4 && std::abs(turn) < 0.1) turn = 1.0;  // head-on: break the tie to the left
  return {kMaxSpeed_mps * std::clamp(1.0 - 1.5 * front, -0.2, 1.0), std::clamp(4.0 * turn, -4.0, 4.0)};
}

// ---- Edi ----

class BraitenbergMind final : public edi::Mind {
public:
  edi::Command step(const edi::Perception& p) override {
    // The latest reading of each transducer since the last cycle. A ring's readings come in
    // the layout's order (fire_sonar_ring), so reading k is transducer k % 8: as cheap as
    // Enki's controller reading its eight sensors, so that what is compared is the worlds.
    for (std::size_t k = 0; k < p.sonar.size(); ++k) {
      const auto& r = p.sonar[k];
      prox_[k % 8] = std::clamp(1.0 - r.range_m / r.max_range_m, 0.0, 1.0);
    }
    const Twist t = braitenberg(prox_);
    return {t.v_mps, t.w_rps};
  }
  [[nodiscard]] const edi::MindView& view() const override { return view_; }
  [[nodiscard]] std::string name() const override { return "braitenberg"; }

private:
  std::array<double, 8> prox_{};
  edi::MindView view_;
};

std::vector<std::array<double, 3>> placements(int n) {
  const int g = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double s = arena_m(n) / g;
  std::uint64_t seed = 7;
  std::vector<std::array<double, 3>> out;
  for (int k = 0; k < n; ++k) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    const double heading = 2 * std::numbers::pi * static_cast<double>(seed >> 11) / 9007199254740992.0;
    out.push_back({(k % g + 0.5) * s, (k / g + 0.5) * s, heading});
  }
  return out;
}

engine::Level arena_level(double side_m, const std::array<double, 3>& first) {
  nlohmann::json j;
  j["format"] = "edi-level/1";
  j["name"] = "arena";
  j["size"] = {side_m, side_m};
  j["walls"] = nlohmann::json::array(
      {{{"points", {{0, 0}, {side_m, 0}, {side_m, side_m}, {0, side_m}}}, {"closed", true}, {"thickness", 0.02}}});
  nlohmann::json layout = nlohmann::json::array();
  for (double a : kSensorDeg) layout.push_back({{"angle_deg", a}});
  j["robot"] = {
      {"at", {first[0], first[1]}},
      {"radius", 0.05},
      {"heading_deg", first[2] * 180 / std::numbers::pi},
      {"sonar", {{"layout", layout}, {"range_m", kRange_m}, {"min_range_m", 0.0}, {"cone_deg", 10}, {"rate_hz", 60}}},
      {"localization", "none"}};
  j["task"] = {{"kind", "wander"}, {"duration_s", 100000}};
  engine::Level L = engine::load_level_text(j.dump(), "arena.json").level;
  // The e-puck is smaller than the level format's smallest robot (0.05 m).
  L.robot.radius_m = kRadius_m;
  L.robot.max_speed_mps = kMaxSpeed_mps;
  L.robot.max_turn_rps = 2 * kMaxSpeed_mps / kWheelBase_m;
  return L;
}

struct Result {
  double steps_per_s = 0, mean_m = 0, least_m = 0;
};

Result run_edi(int n, int steps) {
  const auto at = placements(n);
  const engine::Level L = arena_level(arena_m(n), at[0]);
  engine::WorldDef def;
  def.mind_factory = [](const edi::MindSetup&) { return std::make_unique<BraitenbergMind>(); };
  engine::World w(L, def);
  std::vector<engine::Entity> robots{w.robot()};
  for (int k = 1; k < n; ++k)
    robots.push_back(w.add_robot({at[k][0], at[k][1]}, at[k][2], std::make_unique<BraitenbergMind>()));
  std::vector<double> driven(robots.size(), 0.0);
  std::vector<b2Vec2> last;
  for (auto e : robots) last.push_back(w.bodies.get(e).body->GetPosition());
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 1; s <= steps; ++s) {
    w.step();
    if (s % kControlEvery) continue;
    for (std::size_t k = 0; k < robots.size(); ++k) {
      const b2Vec2 p = w.bodies.get(robots[k]).body->GetPosition();
      driven[k] += std::hypot(p.x - last[k].x, p.y - last[k].y);
      last[k] = p;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Result r{steps / wall, 0, *std::min_element(driven.begin(), driven.end())};
  for (double d : driven) r.mean_m += d / static_cast<double>(n);
  return r;
}

// ---- Enki (centimetres) ----

Result run_enki(int n, int steps) {
  const auto at = placements(n);
  Enki::World world(arena_m(n) * 100, arena_m(n) * 100);
  std::vector<Enki::EPuck*> pucks;
  for (const auto& a : at) {
    // The e-puck's own eight infrared sensors and nothing else. (EPuck's "basic sensors"
    // flag, 0x1, also matches CAPABILITY_SCANNER_TURRET, 0x3, so the stock basic e-puck
    // runs a 32-pixel scanner turret besides: a third of Enki's time here.)
    auto* e = new Enki::EPuck(Enki::EPuck::CAPABILITY_NONE);  // the world owns it
    for (Enki::IRSensor* ir : {&e->infraredSensor0, &e->infraredSensor1, &e->infraredSensor2, &e->infraredSensor3,
                               &e->infraredSensor4, &e->infraredSensor5, &e->infraredSensor6, &e->infraredSensor7})
      e->addLocalInteraction(ir);
    e->pos = Enki::Point(a[0] * 100, a[1] * 100);
    e->angle = a[2];
    world.addObject(e);
    pucks.push_back(e);
  }
  std::vector<double> driven(pucks.size(), 0.0);
  std::vector<Enki::Point> last;
  for (auto* e : pucks) last.push_back(e->pos);
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 1; s <= steps; ++s) {
    world.step(1.0 / 60, 1);
    if (s % kControlEvery) continue;
    for (std::size_t k = 0; k < pucks.size(); ++k) {
      Enki::EPuck& e = *pucks[k];
      const std::array<const Enki::IRSensor*, 8> ir = {&e.infraredSensor0, &e.infraredSensor1, &e.infraredSensor2,
                                                       &e.infraredSensor3, &e.infraredSensor4, &e.infraredSensor5,
                                                       &e.infraredSensor6, &e.infraredSensor7};
      std::array<double, 8> prox{};
      for (std::size_t i = 0; i < 8; ++i) {
        const double d = ir[i]->getDist();  // cm; huge when nothing is in range
        prox[i] = std::isfinite(d) ? std::clamp(1.0 - d / (kRange_m * 100), 0.0, 1.0) : 0.0;
      }
      const Twist t = braitenberg(prox);
      e.leftSpeed = (t.v_mps - t.w_rps * kWheelBase_m / 2) * 100;
      e.rightSpeed = (t.v_mps + t.w_rps * kWheelBase_m / 2) * 100;
      driven[k] += std::hypot(e.pos.x - last[k].x, e.pos.y - last[k].y) / 100;
      last[k] = e.pos;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Result r{steps / wall, 0, *std::min_element(driven.begin(), driven.end())};
  for (double d : driven) r.mean_m += d / static_cast<double>(n);
  return r;
}

[[noreturn]] void usage(const std::string& what) {
  std::fprintf(stderr, "edi_vs_enki: %s; usage: edi_vs_enki [--robots N,N,...] [--seconds S] [--repeat R] [--check]\n",
               what.c_str());
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> counts = {1, 10, 100, 1000};
  double seconds = 60;
  int repeat = 3;
  bool check = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--check") {
      check = true;
    } else if ((a == "--robots" || a == "--seconds" || a == "--repeat") && i + 1 < argc) {
      const std::string v = argv[++i];
      try {
        if (a == "--repeat") {
          std::size_t used = 0;
          repeat = std::stoi(v, &used);
          if (used != v.size()) throw std::invalid_argument(v);
          if (repeat < 1 || repeat > 100) usage("--repeat " + v + ": expected a count from 1 to 100");
        } else if (a == "--seconds") {
          std::size_t used = 0;
          seconds = std::stod(v, &used);
          if (used != v.size()) throw std::invalid_argument(v);
          if (!(seconds > 0 && seconds <= 86400))
            usage("--seconds " + v + ": expected a number of seconds in (0, 86400]");
        } else {
          counts.clear();
          std::stringstream in(v);
          for (std::string item; std::getline(in, item, ',');) {
            std::size_t used = 0;
            const int c = std::stoi(item, &used);
            if (used != item.size()) throw std::invalid_argument(item);
            if (c < 1 || c > 1000) usage("--robots " + v + ": expected counts from 1 to 1000");
            counts.push_back(c);
          }
        }
      } catch (const std::exception&) {
        usage(a + " " + v + ": expected a number");
      }
    } else {
      usage("unknown argument " + a);
    }
  }
  std::printf(
      "e-puck-sized robots with 8 range sensors in a square arena (%.0f m a side, grown beyond 100 robots to keep "
      "their density), stepped at 60 Hz for %.0f s (beyond 100 robots, as many robot-steps as 100 robots), each "
      "simulator's best of %d runs\n",
      kArena_m, seconds, repeat);
  std::printf(
      "| robots | arena m | simulated s | Edi steps/s | Enki steps/s | Edi / Enki | Edi m per robot | Enki m per robot "
      "|\n|---|---|---|---|---|---|---|---|\n");
  bool moved = true;
  for (int n : counts) {
    const double s = seconds * std::min(1.0, 100.0 / n);
    const int steps = std::max(1, static_cast<int>(std::lround(s * 60)));
    // Each simulator's best of `repeat` runs, taken in turns: a run slowed by the machine
    // (another process, a clock change) does not stand for either.
    Result e, k;
    for (int r = 0; r < repeat; ++r) {
      const Result er = run_edi(n, steps), kr = run_enki(n, steps);
      if (er.steps_per_s > e.steps_per_s) e = er;
      if (kr.steps_per_s > k.steps_per_s) k = kr;
    }
    std::printf("| %d | %.2f | %.1f | %.0f | %.0f | %.2f | %.2f | %.2f |\n", n, arena_m(n), s, e.steps_per_s,
                k.steps_per_s, e.steps_per_s / k.steps_per_s, e.mean_m, k.mean_m);
    std::fflush(stdout);
    // Each robot of both drove at least a tenth of what it could have, wall-following aside.
    const double could = kMaxSpeed_mps * s;
    if (e.least_m < 0.1 * could || k.least_m < 0.1 * could) {
      std::printf("robots stuck: least driven %.2f m (Edi), %.2f m (Enki) of %.2f m possible\n", e.least_m, k.least_m,
                  could);
      moved = false;
    }
  }
  return check && !moved ? 1 : 0;
}
