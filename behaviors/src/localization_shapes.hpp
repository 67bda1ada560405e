#pragma once
// Shapes shared by the two fuzzy locations (localization.cpp: the grid;
// localization_triangular.cpp: three triangles). Internal to edi_behaviors.
#include "edi/behaviors/features.hpp"

#include <cmath>
#include <numbers>

namespace edi::behaviors::detail {

inline constexpr double kPi = std::numbers::pi;

// 1 within `core`, falling linearly to 0.1 at core + slope, 0 beyond (the caller floors it).
inline double band(double e, double core, double slope) {
  if (e <= core) return 1.0;
  if (e >= core + slope) return 0.0;
  return 1.0 - 0.9 * (e - core) / slope;
}

// How long the surface behind a wall percept is: its echoes' extent, less half the cone's
// footprint at the wall's distance. See LocalizationDef::sonar_cone_rad.
inline double surface_length(const WallPercept& w, double cone_rad) {
  return (w.b - w.a).norm() - std::abs(w.rho_m) * std::tan(cone_rad / 2);
}

// Heading compatibility: 1 within the core, down to 0 over the support.
inline double heading_fit(double diff, double core, double support) {
  diff = std::abs(diff);
  if (diff <= core) return 1.0;
  if (diff >= core + support) return 0.0;
  return 1.0 - (diff - core) / support;
}

}  // namespace edi::behaviors::detail
