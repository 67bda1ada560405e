#pragma once
#include "edi/engine/world.hpp"

namespace edi::engine {
/// First slosh mode of a cylindrical cup: omega^2 = (1.841 g / R) tanh(1.841 h / R), rad/s.
[[nodiscard]] double slosh_omega(const CoffeeDef& coffee);
}  // namespace edi::engine
