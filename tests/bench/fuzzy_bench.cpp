// One control cycle of the blended fuzzy controller (KEEP-OFF blended with CROSS: set the
// inputs, compute the predicates, blend by eq. 4, defuzzify turn and speed), against the
// same rule base flattened into fuzzylite 6, at equal resolution. Run: make bench.
#include "edi/behaviors/blending.hpp"
#include "edi/behaviors/defuzzify.hpp"
#include "support/fuzzylite_bridge.hpp"
#include "support/test_world.hpp"

#include <benchmark/benchmark.h>

using namespace edi;
using namespace edi::behaviors;

namespace {

struct Inputs {
  double fl, fr, l, r, aim, front_min;
};

// A fixed, varied sequence of sensor situations, so neither engine can cache a result.
std::vector<Inputs> situations() {
  std::vector<Inputs> out;
  for (int i = 0; i < 64; ++i) {
    const double t = i / 64.0;
    out.push_back(
        {0.2 + 2.5 * t, 2.7 - 2.4 * t, 0.3 + (i % 5) * 0.4, 2.0 - (i % 7) * 0.25, -60 + 120 * t, 0.1 + (i % 9) * 0.2});
  }
  return out;
}

ControlSpace space_at(int resolution) { return ControlSpace(ControlSpaceDef{resolution, resolution}); }

}  // namespace

static void BM_Edi_KeepOffCross(benchmark::State& state) {
  const ControlSpace space = space_at(static_cast<int>(state.range(0)));
  RuleSet keep_off = load_rules(test::source_path("behaviors/rules/keep_off.rules"), space);
  RuleSet cross = load_rules(test::source_path("behaviors/rules/cross.rules"), space);
  RuleNode a("KEEP-OFF", keep_off), b("CROSS", cross);
  Blend top("top", load_rules(test::source_path("tests/data/rules/keep_off_cross.blend"), space), {&a, &b}, space);
  const int fl = keep_off.input("front_left_m"), fr = keep_off.input("front_right_m"), l = keep_off.input("left_m"),
            r = keep_off.input("right_m"), bal = keep_off.input("balance_m"), aim = cross.input("aim_bearing_deg"),
            fmin = top.context().input("front_min_m");
  const auto in = situations();
  Desirability d(space);
  std::size_t k = 0;
  for (auto _ : state) {
    const Inputs& x = in[k++ % in.size()];
    keep_off.set_input(fl, x.fl);
    keep_off.set_input(fr, x.fr);
    keep_off.set_input(l, x.l);
    keep_off.set_input(r, x.r);
    keep_off.set_input(bal, x.fl + x.l - x.fr - x.r);
    cross.set_input(aim, x.aim);
    top.context().set_input(fmin, x.front_min);
    keep_off.update_predicates();
    cross.update_predicates();
    top.context().update_predicates();
    d.clear();
    top.desirability(d);
    benchmark::DoNotOptimize(defuzzify(space.var(0), d, 0, Defuzzifier::centroid));
    benchmark::DoNotOptimize(defuzzify(space.var(1), d, 1, Defuzzifier::centroid));
  }
}
BENCHMARK(BM_Edi_KeepOffCross)->Arg(100)->Arg(1000);

static void BM_Fuzzylite_KeepOffCross(benchmark::State& state) {
  const ControlSpace space = space_at(static_cast<int>(state.range(0)));
  RuleSet keep_off = load_rules(test::source_path("behaviors/rules/keep_off.rules"), space);
  RuleSet cross = load_rules(test::source_path("behaviors/rules/cross.rules"), space);
  RuleSet context = load_rules(test::source_path("tests/data/rules/keep_off_cross.blend"), space);
  auto fl = test::to_fuzzylite(space, &context, {{&keep_off, "KEEP-OFF"}, {&cross, "CROSS"}});
  fl::InputVariable *fl_in = fl.inputs.at("front_left_m"), *fr_in = fl.inputs.at("front_right_m"),
                    *l_in = fl.inputs.at("left_m"), *r_in = fl.inputs.at("right_m"),
                    *bal_in = fl.inputs.at("balance_m"), *aim_in = fl.inputs.at("aim_bearing_deg"),
                    *min_in = fl.inputs.at("front_min_m");
  const auto in = situations();
  std::size_t k = 0;
  for (auto _ : state) {
    const Inputs& x = in[k++ % in.size()];
    fl_in->setValue(x.fl);
    fr_in->setValue(x.fr);
    l_in->setValue(x.l);
    r_in->setValue(x.r);
    bal_in->setValue(x.fl + x.l - x.fr - x.r);
    aim_in->setValue(x.aim);
    min_in->setValue(x.front_min);
    fl.engine->process();
    benchmark::DoNotOptimize(fl.outputs[0]->getValue());
    benchmark::DoNotOptimize(fl.outputs[1]->getValue());
  }
}
BENCHMARK(BM_Fuzzylite_KeepOffCross)->Arg(100)->Arg(1000);

// One fuzzy self-localization update, grid variant, on a 40 x 25 m office with 0.1 m cells:
// dead reckoning, then three wall percepts and a door matched against the map and fused.
#include "edi/behaviors/localization.hpp"

namespace {
edi::PriorMap office_40x25() {
  using namespace edi::behaviors;
  PriorMap m;
  m.size = {40, 25};
  m.walls.push_back({{0, 0}, {40, 0}, 0.15});
  m.walls.push_back({{0, 25}, {40, 25}, 0.15});
  m.walls.push_back({{0, 0}, {0, 25}, 0.15});
  m.walls.push_back({{40, 0}, {40, 25}, 0.15});
  for (int k = 1; k < 5; ++k) {  // corridors every 5 m, rooms between
    m.walls.push_back({{0, 5.0 * k}, {40, 5.0 * k}, 0.15});
    m.walls.push_back({{0, 5.0 * k + 2.4}, {40, 5.0 * k + 2.4}, 0.15});
  }
  for (int k = 1; k < 8; ++k) m.walls.push_back({{5.0 * k, 0}, {5.0 * k, 25}, 0.15});
  for (int k = 0; k < 8; ++k) {
    MapDoor d;
    d.id = "D" + std::to_string(k);
    d.at = {5.0 * k + 2.5, 7.4};
    d.wall_angle_rad = 0;
    m.doors.push_back(d);
  }
  return m;
}
// What the robot at (x, 6.2) heading +x in the corridor y 5..7.4 perceives: both walls, and
// the door D2 (at x = 12.5) when it is within 2 m.
edi::behaviors::Percepts corridor_percepts(double x) {
  using namespace edi::behaviors;
  Percepts p;
  WallPercept right;
  right.angle_rad = 0;
  right.rho_m = -1.2;
  right.a = {-2, -1.2};
  right.b = {2, -1.2};
  WallPercept left = right;
  left.rho_m = 1.2;
  left.a = {-2, 1.2};
  left.b = {2, 1.2};
  p.walls = {right, left};
  if (std::abs(12.5 - x) < 2) p.doors.push_back({{12.5 - x, 1.2}, 0.0, 0.9});
  return p;
}
}  // namespace

// A cycle of a robot driving up and down the corridor past a door: dead reckoning, two wall
// percepts and (near the door) a door percept, matched and fused.
static void BM_GridLocalizationUpdate(benchmark::State& state) {
  using namespace edi::behaviors;
  LocalizationDef def;
  def.cell_m = 0.1;
  Belief b;
  b.kind = Belief::Kind::uncertain;
  b.pose = {11, 6.2, 0};
  b.sigma_x_m = 1.0;
  b.sigma_y_m = 0.3;
  b.sigma_theta_rad = 0.1;
  GridLocation g(ApproximateMap::from(office_40x25(), 0.1), b, def);
  double x = 11, v = 0.03;
  for (auto _ : state) {
    if (x > 14 || x < 10) v = -v;  // turn round (the robot reverses; heading kept)
    x += v;
    g.predict({v, 0, 0});
    g.observe(corridor_percepts(x));
    benchmark::DoNotOptimize(g.estimate());
  }
  state.counters["cells"] = g.nx() * g.ny();
  state.counters["active"] = g.active_cells();
}
BENCHMARK(BM_GridLocalizationUpdate)->Unit(benchmark::kMicrosecond);

// The worst case: the first update from total ignorance, over the whole floor.
static void BM_GridLocalizationFromIgnorance(benchmark::State& state) {
  using namespace edi::behaviors;
  LocalizationDef def;
  def.cell_m = 0.1;
  Belief b;
  b.kind = Belief::Kind::ignorance;
  const ApproximateMap map = ApproximateMap::from(office_40x25(), 0.1);
  const Percepts p = corridor_percepts(12);
  for (auto _ : state) {
    state.PauseTiming();
    GridLocation g(map, b, def);
    state.ResumeTiming();
    g.predict({0.03, 0, 0});
    g.observe(p);
    benchmark::DoNotOptimize(g.estimate());
  }
}
BENCHMARK(BM_GridLocalizationFromIgnorance)->Unit(benchmark::kMillisecond);
