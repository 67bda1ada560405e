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
    out.push_back({0.2 + 2.5 * t, 2.7 - 2.4 * t, 0.3 + (i % 5) * 0.4, 2.0 - (i % 7) * 0.25, -60 + 120 * t, 0.1 + (i % 9) * 0.2});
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
  fl::InputVariable *fl_in = fl.inputs.at("front_left_m"), *fr_in = fl.inputs.at("front_right_m"), *l_in = fl.inputs.at("left_m"),
                    *r_in = fl.inputs.at("right_m"), *bal_in = fl.inputs.at("balance_m"), *aim_in = fl.inputs.at("aim_bearing_deg"),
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
