// The framework's part of Sphere: construction. Students write intersect and normal in
// assignments/a3-spheres/sphere.cpp.

#include <cmath>
#include <stdexcept>
#include <string>

#include "raylab/sphere.h"

namespace raylab {

Sphere::Sphere(const Point& center, double radius) : center_(center), radius_(radius) {
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("a sphere's radius must be a positive finite number, not " +
                                std::to_string(radius));
  }
  if (!std::isfinite(center.x) || !std::isfinite(center.y) || !std::isfinite(center.z)) {
    throw std::invalid_argument("a sphere's centre must have finite coordinates");
  }
}

}  // namespace raylab
