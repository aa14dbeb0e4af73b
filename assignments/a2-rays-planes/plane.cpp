// Assignment 2: planes (lecture "More Geometry for Graphics", slides 9–10 and 17–22).
//
// Replace each `throw raylab::NotImplemented(...)` with the body the comment above it asks for;
// the class and its documentation are in framework/include/raylab/plane.h. `[[maybe_unused]]`
// only keeps the compiler quiet about a parameter a stub does not use yet.

#include "raylab/plane.h"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "raylab/not_implemented.h"

namespace raylab {

namespace {
constexpr const char* student_file = "assignments/a2-rays-planes/plane.cpp";
}  // namespace

// Keep the normal as given and choose d so that the given point satisfies the plane equation
// (slide 9). A zero normal describes no plane: throw std::invalid_argument with a message that
// says so. (A point's coordinates become a vector with `point - Point{}`.)
Plane::Plane([[maybe_unused]] const Vector& normal, [[maybe_unused]] const Point& point) {
  throw NotImplemented("Plane::Plane(Vector, Point)", student_file, more_geometry(9, 10));
}

// Store a, b, c as the normal and d as it is. a = b = c = 0 is the degenerate plane of
// slide 10: throw std::invalid_argument.
Plane::Plane([[maybe_unused]] double a, [[maybe_unused]] double b, [[maybe_unused]] double c,
             [[maybe_unused]] double d) {
  throw NotImplemented("Plane::Plane(a, b, c, d)", student_file, more_geometry(9, 10));
}

// Plug the point into the plane equation (slide 10) and return the value: its sign says
// on which side the point lies.
double Plane::evaluate([[maybe_unused]] const Point& p) const {
  throw NotImplemented("Plane::evaluate", student_file, more_geometry(10, 10));
}

// Put the ray's points into the plane equation and solve for t (slides 17–22). First decide
// whether the ray is parallel to the plane, with the *relative* test that the documentation of
// raylab::parallel_tolerance gives; then return t only when tmin < t < tmax (write the test so
// that a NaN t fails it).
std::optional<double> Plane::intersect([[maybe_unused]] const Ray& ray,
                                       [[maybe_unused]] double tmin,
                                       [[maybe_unused]] double tmax) const {
  throw NotImplemented("Plane::intersect", student_file, more_geometry(17, 22));
}

}  // namespace raylab
