#pragma once
/// \file
/// \brief Vector: a direction and a length in 3D, in `double` (lecture slides 3–5).

namespace raylab {

/**
 * \brief A displacement in 3D: how far and in which direction, with no position.
 *
 * Vectors and \ref Point "Points" are different types on purpose. A point is a place; a vector
 * is the difference between two places. Subtracting two points gives a vector, adding a vector
 * to a point gives a point, and adding two points means nothing (which point is the "sum" of
 * Paris and Rome?), so it does not compile. The compiler then catches mistakes of kind that
 * would otherwise be silent wrong pictures. (They also transform differently: moving a scene
 * moves its points but not its directions.)
 *
 * Every operation below is written by students in `assignments/a1-vectors/vector.cpp`.
 * Dot and cross products are free functions, `dot(a, b)` and `cross(a, b)`, not operators:
 * slide 3 warns that overloading `^` or `*` for them gives surprising precedence and code nobody
 * can read.
 */
struct Vector {
  double x = 0.0;  ///< x component
  double y = 0.0;  ///< y component (world y points up)
  double z = 0.0;  ///< z component
};

/// a + b, component by component (slide 3's review of vector spaces).
Vector operator+(const Vector& a, const Vector& b);
/// a − b, component by component.
Vector operator-(const Vector& a, const Vector& b);
/// −v: the same length, the opposite direction.
Vector operator-(const Vector& v);
/// v scaled by \p s.
Vector operator*(const Vector& v, double s);
/// v scaled by \p s; the same as `v * s`.
Vector operator*(double s, const Vector& v);
/// v divided by \p s (s = 0 gives infinities or NaN, as IEEE division does).
Vector operator/(const Vector& v, double s);

/// The dot product a·b = ax·bx + ay·by + az·bz (slide 3).
double dot(const Vector& a, const Vector& b);
/// The cross product a × b, perpendicular to both, by the right-hand rule (slide 3).
Vector cross(const Vector& a, const Vector& b);
/**
 * \brief The squared length v·v: cheaper than \ref length and often all that is needed (slide 4).
 *
 * It overflows to infinity once a component exceeds about 1.3e154 (its square is beyond the
 * largest double), and underflows to 0 below about 1e-162.
 */
double length2(const Vector& v);
/**
 * \brief The length √(v·v) (slide 4), without overflow or underflow on the way.
 *
 * The result is accurate whenever it is itself a representable double: (1e200, 0, 0) has length
 * 1e200 and (1e-200, 0, 0) has length 1e-200, although their \ref length2 is infinity and 0.
 * Squaring the components first, as √(length2(v)) does, would lose both; `std::hypot(x, y, z)`
 * (C++17, `<cmath>`) scales before it squares.
 */
double length(const Vector& v);
/**
 * \brief v scaled to length 1, pointing the same way (slide 4): v / \ref length "length(v)".
 *
 * Very long and very short vectors normalize as well as ordinary ones, since \ref length does
 * not overflow or underflow. The zero vector has no direction: normalizing it divides 0 by 0
 * and gives NaN components, which the renderer shows as marker-coloured pixels instead of
 * hiding the bug.
 */
Vector normalize(const Vector& v);

}  // namespace raylab
