#pragma once
/// \file
/// \brief Point: a position in 3D, in `double` (lecture slides 3–6).

#include "raylab/vector.h"

namespace raylab {

/**
 * \brief A place in 3D space. See \ref Vector for why points and vectors are separate types.
 *
 * The affine rules, checked by the compiler: Point − Point = Vector, Point + Vector = Point,
 * Point − Vector = Point, and Point + Point does not exist. To use a point's coordinates as a
 * vector (as the plane equation N·P + d does), say so: `P - Point{}` is the vector from the
 * origin to P. The operations are written by students in `assignments/a1-vectors/point.cpp`.
 */
struct Point {
  double x = 0.0;  ///< x coordinate
  double y = 0.0;  ///< y coordinate (world y points up)
  double z = 0.0;  ///< z coordinate
};

/// The vector from \p b to \p a: a − b.
Vector operator-(const Point& a, const Point& b);
/// The point reached from \p p by moving along \p v.
Point operator+(const Point& p, const Vector& v);
/// The point reached from \p p by moving against \p v.
Point operator-(const Point& p, const Vector& v);

}  // namespace raylab
