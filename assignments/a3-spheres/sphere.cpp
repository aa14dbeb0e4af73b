// Assignment 3: where a ray meets a sphere, and the sphere's normal (lecture "More Geometry for
// Graphics", slides 23–35).
//
// Replace each `throw raylab::NotImplemented(...)` with the body the comment above it asks for;
// the class and its documentation are in framework/include/raylab/sphere.h (the constructor is
// the framework's, in framework/src/sphere.cpp). `[[maybe_unused]]` only keeps the compiler
// quiet about a parameter a stub does not use yet.

#include "raylab/sphere.h"

#include <cmath>
#include <optional>

#include "raylab/not_implemented.h"

namespace raylab {

namespace {
constexpr const char* student_file = "assignments/a3-spheres/sphere.cpp";
}  // namespace

// Move the ray so that the sphere's centre is the origin (O' = O − C, slide 35), set up the
// quadratic in t and look at its discriminant: negative means a miss (slide 31). Otherwise
// return the smaller root that lies strictly between tmin and tmax, else the larger one, else
// nothing. Beware the slides' errata (see README.md): the linear term contains O'.
std::optional<double> Sphere::intersect([[maybe_unused]] const Ray& ray,
                                        [[maybe_unused]] double tmin,
                                        [[maybe_unused]] double tmax) const {
  throw NotImplemented("Sphere::intersect", student_file, more_geometry(23, 35));
}

// The unit vector from the centre towards the point, for a point on the sphere.
Vector Sphere::normal([[maybe_unused]] const Point& p) const {
  throw NotImplemented("Sphere::normal", student_file, more_geometry(33, 33));
}

}  // namespace raylab
