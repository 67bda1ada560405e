#pragma once
// Fuzzy sets over the reals: the shapes used for predicates (ramps, triangles) and for the
// consequents of rules (triangles, trapezoids, singletons).

#include <string>

namespace edi::behaviors {

class FuzzySet {
public:
  enum class Shape { triangle, trapezoid, ramp_up, ramp_down, singleton };

  /// 0 at a and c, 1 at b.
  static FuzzySet triangle(double a, double b, double c) { return {Shape::triangle, a, b, c, c}; }
  /// 0 at a, 1 from b to c, 0 at d.
  static FuzzySet trapezoid(double a, double b, double c, double d) { return {Shape::trapezoid, a, b, c, d}; }
  /// 0 below a, 1 above b (a < b), linear between.
  static FuzzySet ramp_up(double a, double b) { return {Shape::ramp_up, a, b, b, b}; }
  /// 1 below a, 0 above b (a < b), linear between.
  static FuzzySet ramp_down(double a, double b) { return {Shape::ramp_down, a, b, b, b}; }
  /// 1 at x only. On a discretized universe it is 1 at the sample nearest x.
  static FuzzySet singleton(double x) { return {Shape::singleton, x, x, x, x}; }

  /// Membership of x, in [0, 1]. NaN maps to 0.
  [[nodiscard]] double operator()(double x) const;

  [[nodiscard]] Shape shape() const { return shape_; }
  [[nodiscard]] double a() const { return a_; }
  [[nodiscard]] double b() const { return b_; }
  [[nodiscard]] double c() const { return c_; }
  [[nodiscard]] double d() const { return d_; }
  [[nodiscard]] std::string to_string() const;

private:
  FuzzySet(Shape s, double a, double b, double c, double d) : shape_(s), a_(a), b_(b), c_(c), d_(d) {}
  Shape shape_;
  double a_, b_, c_, d_;
};

}  // namespace edi::behaviors
