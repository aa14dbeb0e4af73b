#pragma once
/// \file
/// \brief What the public tests share: Catch2 printers and matchers for Vector, Point and hits.
///
/// With these, a failing check prints the values, e.g.
/// `(5, -3, 9) is within 0 of (5, -3, 9.5) in every component`, instead of an opaque struct.

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "raylab/point.h"
#include "raylab/vector.h"

namespace raylab::testing {

/// +∞, for rays and intervals that never end.
inline constexpr double infinity = std::numeric_limits<double>::infinity();
/// A quiet NaN, for the inputs that must never produce a hit.
inline constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

/// Relative tolerance for a result of a few inexact roundings (a division by an inexact number,
/// a square root of an inexact value): each rounding is at most 1.1e-16 relative, so 1e-14
/// leaves a wide margin and still rejects any wrong formula.
inline constexpr double rounding = 1e-14;

/// "(x, y, z)" with enough digits that two different doubles never print alike.
inline std::string describe_components(double x, double y, double z) {
  std::ostringstream out;
  out.precision(17);
  out << '(' << x << ", " << y << ", " << z << ')';
  return out.str();
}

/// |a − b| ≤ tolerance; false when either is NaN (so NaN never counts as "near").
inline bool near(double a, double b, double tolerance) {
  return a == b || std::abs(a - b) <= tolerance;
}

/**
 * \brief Matches a Vector or a Point whose components are each within an absolute tolerance of
 * the expected ones (tolerance 0: exactly equal, where the expected values are exact doubles).
 */
template <typename T>
class ComponentsNear : public Catch::MatcherBase<T> {
 public:
  /// Matches values within \p tolerance of \p expected in each component.
  ComponentsNear(const T& expected, double tolerance)
      : expected_(expected), tolerance_(tolerance) {}

  /// Whether every component of \p actual is within the tolerance.
  bool match(const T& actual) const override {
    return near(actual.x, expected_.x, tolerance_) && near(actual.y, expected_.y, tolerance_) &&
           near(actual.z, expected_.z, tolerance_);
  }

  /// What a failure message says after the actual value.
  std::string describe() const override {
    std::ostringstream out;
    out << "is within " << tolerance_ << " of "
        << describe_components(expected_.x, expected_.y, expected_.z) << " in every component";
    return out.str();
  }

 private:
  T expected_;
  double tolerance_;
};

/// `CHECK_THAT(v, vector_near({1, 2, 3}, tolerance))`.
inline ComponentsNear<Vector> vector_near(const Vector& expected, double tolerance = 0.0) {
  return {expected, tolerance};
}

/// `CHECK_THAT(p, point_near({1, 2, 3}, tolerance))`.
inline ComponentsNear<Point> point_near(const Point& expected, double tolerance = 0.0) {
  return {expected, tolerance};
}

}  // namespace raylab::testing

namespace Catch {

/// Prints a Vector in failure messages as "(x, y, z)".
template <>
struct StringMaker<raylab::Vector> {
  /// The printed form.
  static std::string convert(const raylab::Vector& v) {
    return raylab::testing::describe_components(v.x, v.y, v.z);
  }
};

/// Prints an intersection result as "a hit at t = 4" or "no hit".
template <>
struct StringMaker<std::optional<double>> {
  /// The printed form.
  static std::string convert(const std::optional<double>& t) {
    if (!t) {
      return "no hit";
    }
    std::ostringstream out;
    out.precision(17);
    out << "a hit at t = " << *t;
    return out.str();
  }
};

/// Prints a Point in failure messages as "(x, y, z)".
template <>
struct StringMaker<raylab::Point> {
  /// The printed form.
  static std::string convert(const raylab::Point& p) {
    return raylab::testing::describe_components(p.x, p.y, p.z);
  }
};

}  // namespace Catch
