#pragma once
// Generated floors for the scaling benchmarks (issue 8 §6): rooms of about 10 x 10 m with
// doorways, people walking loops, carts, Edi wandering. Built as a level, through the loader.
#include "edi/engine/level.hpp"

namespace edi::test {

/// A w x h m floor with `people` walkers and `carts` carts.
[[nodiscard]] engine::Level scale_floor(double w, double h, int people, int carts);

}  // namespace edi::test
