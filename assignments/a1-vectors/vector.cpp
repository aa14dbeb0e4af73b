// Assignment 1: the vector operations (lecture "More Geometry for Graphics", slides 3–5).
//
// Replace each `throw raylab::NotImplemented(...)` with the body the comment above it asks for;
// the declarations and their documentation are in framework/include/raylab/vector.h. Until you
// do, calling the function throws an error that names it, this file and the slides to read.
// `[[maybe_unused]]` only keeps the compiler quiet about a parameter a stub does not use yet;
// you may delete it once the body uses the parameter.

#include "raylab/vector.h"

#include <cmath>

#include "raylab/not_implemented.h"

namespace raylab {

namespace {
constexpr const char* student_file = "assignments/a1-vectors/vector.cpp";
}  // namespace

// Add the two vectors component by component: x with x, y with y, z with z.
Vector operator+([[maybe_unused]] const Vector& a, [[maybe_unused]] const Vector& b) {
  throw NotImplemented("operator+(Vector, Vector)", student_file, more_geometry(3, 5));
}

// Subtract b from a component by component.
Vector operator-([[maybe_unused]] const Vector& a, [[maybe_unused]] const Vector& b) {
  throw NotImplemented("operator-(Vector, Vector)", student_file, more_geometry(3, 5));
}

// Negate every component: the result has the same length and points the other way.
Vector operator-([[maybe_unused]] const Vector& v) {
  throw NotImplemented("operator-(Vector)", student_file, more_geometry(3, 5));
}

// Multiply every component by the scalar.
Vector operator*([[maybe_unused]] const Vector& v, [[maybe_unused]] double s) {
  throw NotImplemented("operator*(Vector, double)", student_file, more_geometry(3, 5));
}

// The same product with the scalar written first; reuse the function above.
Vector operator*([[maybe_unused]] double s, [[maybe_unused]] const Vector& v) {
  throw NotImplemented("operator*(double, Vector)", student_file, more_geometry(3, 5));
}

// Divide every component by the scalar. Do not test for zero: IEEE division already gives
// infinities (or NaN for 0/0), which is what the header promises.
Vector operator/([[maybe_unused]] const Vector& v, [[maybe_unused]] double s) {
  throw NotImplemented("operator/(Vector, double)", student_file, more_geometry(3, 5));
}

// Multiply matching components and add the three products.
double dot([[maybe_unused]] const Vector& a, [[maybe_unused]] const Vector& b) {
  throw NotImplemented("dot(Vector, Vector)", student_file, more_geometry(3, 3));
}

// The vector perpendicular to a and b whose direction follows the right-hand rule: each
// component combines the two *other* components of a and b. Check yourself with x × y = z.
Vector cross([[maybe_unused]] const Vector& a, [[maybe_unused]] const Vector& b) {
  throw NotImplemented("cross(Vector, Vector)", student_file, more_geometry(3, 3));
}

// The vector's dot product with itself: no square root needed.
double length2([[maybe_unused]] const Vector& v) {
  throw NotImplemented("length2(Vector)", student_file, more_geometry(4, 4));
}

// The square root of the squared length, computed so that it neither overflows for very long
// vectors nor underflows for very short ones (see the header; <cmath> has a function for it).
double length([[maybe_unused]] const Vector& v) {
  throw NotImplemented("length(Vector)", student_file, more_geometry(4, 4));
}

// Divide the vector by its length. Do not treat the zero vector specially: the header promises
// NaN components for it.
Vector normalize([[maybe_unused]] const Vector& v) {
  throw NotImplemented("normalize(Vector)", student_file, more_geometry(4, 4));
}

}  // namespace raylab
