#pragma once
/// \file
/// \brief Plane: N·P + d = 0, its signed value, and where a ray meets it (lecture slides 9–10, 17–22).

#include <optional>

#include "raylab/point.h"
#include "raylab/ray.h"
#include "raylab/vector.h"

namespace raylab {

/**
 * \brief How close to parallel a ray may be before \ref Plane::intersect reports no hit.
 *
 * The ray is taken as parallel when |N·V| ≤ parallel_tolerance × |N| × |V|, that is when the
 * angle between the ray and the plane is below about 1e-12 radians. The test is relative, so
 * scaling N or V by any factor does not change the answer (an absolute `|N·V| < 1e-6` would call
 * a ray parallel just because its direction is short). Below this angle t = −(d + N·O)/(N·V)
 * is a division by (almost) zero: the hit point is either at infinity or so far that its
 * rounding error exceeds any scene (slide 22: "or close to it").
 */
inline constexpr double parallel_tolerance = 1e-12;

/**
 * \brief An infinite plane, the points P with N·P + d = 0 (slide 9).
 *
 * N = (a, b, c) is kept as given, not normalized: multiplying a, b, c, d by a positive number
 * gives the same plane and the same side signs, by a negative number the same plane with the
 * normal flipped (slide 10). a = b = c = 0 is no plane at all and is refused at construction.
 * Students write the constructors, \ref evaluate and \ref intersect in
 * `assignments/a2-rays-planes/plane.cpp`.
 */
class Plane {
 public:
  /**
   * \brief The plane through \p point with normal \p normal: N = normal, d = −N·P (slide 9).
   * \throws std::invalid_argument when \p normal is the zero vector.
   */
  Plane(const Vector& normal, const Point& point);

  /**
   * \brief The plane ax + by + cz + d = 0 (slide 9's alternative form).
   * \throws std::invalid_argument when a = b = c = 0 (a degenerate plane, slide 10).
   */
  Plane(double a, double b, double c, double d);

  /// N = (a, b, c), as given (not normalized).
  const Vector& normal() const { return normal_; }
  /// d in N·P + d = 0.
  double d() const { return d_; }

  /**
   * \brief N·P + d: 0 on the plane, positive on the side N points to, negative on the other
   * (slide 10). Its size is the distance from the plane times |N|.
   */
  double evaluate(const Point& p) const;

  /**
   * \brief Where \p ray meets the plane: t = −(d + N·O) / (N·V) (slides 17–22).
   *
   * \return t when it lies strictly between \p tmin and \p tmax; no value when the ray is
   *     parallel to the plane (see \ref parallel_tolerance), when it lies in the plane, or when t
   *     is outside (tmin, tmax) — for example a plane behind the ray, with tmin = 0. A NaN in
   *     the ray, \p tmin or \p tmax never gives a hit.
   */
  std::optional<double> intersect(const Ray& ray, double tmin, double tmax) const;

 private:
  Vector normal_;
  double d_ = 0.0;
};

}  // namespace raylab
