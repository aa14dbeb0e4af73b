// Assignment 1: the point operations (lecture "More Geometry for Graphics", slides 3–6).
//
// Replace each `throw raylab::NotImplemented(...)` with the body the comment above it asks for;
// the declarations and the affine rules they follow are in framework/include/raylab/point.h.
// `[[maybe_unused]]` only keeps the compiler quiet about a parameter a stub does not use yet.

#include "raylab/point.h"

#include "raylab/not_implemented.h"
#include "raylab/vector.h"

namespace raylab {

namespace {
constexpr const char* student_file = "assignments/a1-vectors/point.cpp";
}  // namespace

// The displacement that takes you from b to a, as a Vector: subtract coordinate by coordinate.
Vector operator-([[maybe_unused]] const Point& a, [[maybe_unused]] const Point& b) {
  throw NotImplemented("operator-(Point, Point)", student_file, more_geometry(3, 6));
}

// Move the point along the vector: add each component of v to the matching coordinate of p.
Point operator+([[maybe_unused]] const Point& p, [[maybe_unused]] const Vector& v) {
  throw NotImplemented("operator+(Point, Vector)", student_file, more_geometry(3, 6));
}

// Move the point against the vector.
Point operator-([[maybe_unused]] const Point& p, [[maybe_unused]] const Vector& v) {
  throw NotImplemented("operator-(Point, Vector)", student_file, more_geometry(3, 6));
}

}  // namespace raylab
