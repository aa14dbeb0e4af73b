// Assignment 2: where a ray is at parameter t (lecture "More Geometry for Graphics", slides 6–8).
//
// Replace the `throw raylab::NotImplemented(...)` with the body the comment above it asks for;
// the class and its documentation are in framework/include/raylab/ray.h. Use the Point and
// Vector operations of assignment 1.

#include "raylab/ray.h"

#include "raylab/not_implemented.h"

namespace raylab {

// Start at the origin and move t times along the direction (the parametric ray of slide 8).
Point Ray::at([[maybe_unused]] double t) const {
  throw NotImplemented("Ray::at", "assignments/a2-rays-planes/ray.cpp", more_geometry(6, 8));
}

}  // namespace raylab
