#pragma once
// Shapes shared by the two fuzzy locations (localization.cpp: the grid;
// localization_triangular.cpp: three triangles). Internal to edi_behaviors.
#include "edi/behaviors/features.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace edi::behaviors::detail {

inline constexpr double kPi = std::numbers::pi;

// 1 within `core`, falling linearly to 0.1 at core + slope, 0 beyond (the caller floors it).
inline double band(double e, double core, double slope) {
  if (e <= core) return 1.0;
  if (e >= core + slope) return 0.0;
  return 1.0 - 0.9 * (e - core) / slope;
}

// Where the surface behind a wall percept may end: each end of its echoes' extent pulled in
// by the cone's half-footprint at that end's distance (an echo is put on the beam's axis,
// and a beam whose cone only grazes the wall's end puts it that far beyond), at most to the
// middle. For telling whether a wall seen lies within a wall of the map.
inline std::pair<Vec2, Vec2> surface_ends(const WallPercept& w, double cone_rad) {
  const Vec2 d = w.b - w.a;
  const double len = d.norm();
  if (len < 1e-9) return {w.a, w.b};
  const Vec2 u = d / len;
  const double t = std::tan(cone_rad / 2);
  return {w.a + u * std::min(len / 2, w.a.norm() * t), w.b - u * std::min(len / 2, w.b.norm() * t)};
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
