// Assignment 1, the instructors' version: the vector operations (lecture "More Geometry for
// Graphics", slides 3–5). The declarations and their contracts are in raylab/vector.h.

#include "raylab/vector.h"

#include <cmath>

namespace raylab {

Vector operator+(const Vector& a, const Vector& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

Vector operator-(const Vector& a, const Vector& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

Vector operator-(const Vector& v) { return {-v.x, -v.y, -v.z}; }

Vector operator*(const Vector& v, double s) { return {v.x * s, v.y * s, v.z * s}; }

Vector operator*(double s, const Vector& v) { return v * s; }

// Divide each component rather than multiply by 1/s: one rounding per component instead of two,
// and s = 0 gives exactly the IEEE results the header promises (±inf, or NaN for 0/0).
Vector operator/(const Vector& v, double s) { return {v.x / s, v.y / s, v.z / s}; }

double dot(const Vector& a, const Vector& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Each component is the 2×2 determinant of the other two components; the order makes
// x × y = z (right-handed).
Vector cross(const Vector& a, const Vector& b) {
  return {a.y * b.z - a.z * b.y,  //
          a.z * b.x - a.x * b.z,  //
          a.x * b.y - a.y * b.x};
}

double length2(const Vector& v) { return dot(v, v); }

// std::hypot scales before it squares, so the length of (1e200, 0, 0) is 1e200 and that of
// (1e-200, 0, 0) is 1e-200, where √(v·v) would give infinity and 0.
double length(const Vector& v) { return std::hypot(v.x, v.y, v.z); }

// The zero vector gives 0/0 = NaN in every component, as the header documents.
Vector normalize(const Vector& v) { return v / length(v); }

}  // namespace raylab
