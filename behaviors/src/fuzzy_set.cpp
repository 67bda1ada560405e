#include "edi/behaviors/fuzzy_set.hpp"

#include <cmath>
#include <sstream>

namespace edi::behaviors {

double FuzzySet::operator()(double x) const {
  if (std::isnan(x)) return 0.0;
  switch (shape_) {
    case Shape::triangle:
      if (x <= a_ || x >= c_) return x == b_ ? 1.0 : 0.0;
      return x <= b_ ? (x - a_) / (b_ - a_) : (c_ - x) / (c_ - b_);
    case Shape::trapezoid:
      if (x <= a_ || x >= d_) return (x >= b_ && x <= c_) ? 1.0 : 0.0;
      if (x < b_) return (x - a_) / (b_ - a_);
      if (x <= c_) return 1.0;
      return (d_ - x) / (d_ - c_);
    case Shape::ramp_up:
      if (x <= a_) return 0.0;
      if (x >= b_) return 1.0;
      return (x - a_) / (b_ - a_);
    case Shape::ramp_down:
      if (x <= a_) return 1.0;
      if (x >= b_) return 0.0;
      return (b_ - x) / (b_ - a_);
    case Shape::singleton: return x == a_ ? 1.0 : 0.0;
  }
  return 0.0;
}

std::string FuzzySet::to_string() const {
  std::ostringstream s;
  switch (shape_) {
    case Shape::triangle: s << "triangle(" << a_ << ", " << b_ << ", " << c_ << ")"; break;
    case Shape::trapezoid: s << "trapezoid(" << a_ << ", " << b_ << ", " << c_ << ", " << d_ << ")"; break;
    case Shape::ramp_up: s << "ramp_up(" << a_ << ", " << b_ << ")"; break;
    case Shape::ramp_down: s << "ramp_down(" << a_ << ", " << b_ << ")"; break;
    case Shape::singleton: s << "singleton(" << a_ << ")"; break;
  }
  return s.str();
}

}  // namespace edi::behaviors
