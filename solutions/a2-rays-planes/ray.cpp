// Assignment 2, the instructors' version: the parametric ray (lecture "More Geometry for
// Graphics", slides 6–8).

#include "raylab/ray.h"

namespace raylab {

// P(t) = O + tV (slide 8).
Point Ray::at(double t) const { return origin_ + t * direction_; }

}  // namespace raylab
