#pragma once
/// \file
/// \brief Ray: an origin and a direction, P(t) = O + tV (lecture slides 6–8).

#include "raylab/point.h"
#include "raylab/vector.h"

namespace raylab {

/**
 * \brief A half-line: a Point where it starts and a Vector along which it goes (slide 7).
 *
 * The points of the ray are P(t) = O + tV for t ≥ 0 (slide 8): t = 0 is the origin, t = 1 is
 * one direction-length away. The direction need not have length 1; the intersection routines
 * work with any non-zero length, and t then counts in units of that length. Students write
 * \ref at in `assignments/a2-rays-planes/ray.cpp`.
 */
class Ray {
 public:
  /// A ray from \p origin along \p direction.
  Ray(const Point& origin, const Vector& direction) : origin_(origin), direction_(direction) {}

  /// O, where the ray starts.
  const Point& origin() const { return origin_; }
  /// V, the direction (not necessarily of length 1).
  const Vector& direction() const { return direction_; }

  /// The point O + tV at ray parameter \p t (slide 8).
  Point at(double t) const;

 private:
  Point origin_;
  Vector direction_;
};

}  // namespace raylab
