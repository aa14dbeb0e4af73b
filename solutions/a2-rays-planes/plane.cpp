// Assignment 2, the instructors' version: planes (lecture "More Geometry for Graphics",
// slides 9–10 and 17–22). The contracts are in raylab/plane.h.

#include "raylab/plane.h"

#include <cmath>
#include <optional>
#include <stdexcept>

namespace raylab {

namespace {

/// The plane equation needs the point's coordinates as a vector: the vector from the origin.
Vector position(const Point& p) { return p - Point{}; }

/// Refuses a = b = c = 0 (slide 10's degenerate plane); -0.0 counts as zero too.
void require_normal(const Vector& normal) {
  if (normal.x == 0.0 && normal.y == 0.0 && normal.z == 0.0) {
    throw std::invalid_argument(
        "a plane needs a non-zero normal: a = b = c = 0 is a degenerate plane (slide 10)");
  }
}

}  // namespace

// N·P + d = 0 at the given point, so d = −N·P (slide 9). The check runs before d is computed,
// so a degenerate plane never exists, not even half-built.
Plane::Plane(const Vector& normal, const Point& point) : normal_(normal) {
  require_normal(normal_);
  d_ = -dot(normal_, position(point));
}

Plane::Plane(double a, double b, double c, double d) : normal_{a, b, c}, d_(d) {
  require_normal(normal_);
}

double Plane::evaluate(const Point& p) const { return dot(normal_, position(p)) + d_; }

// Substituting P = O + tV into N·P + d = 0 gives N·O + t N·V + d = 0, so
// t = −(d + N·O) / (N·V) (slides 17–21).
std::optional<double> Plane::intersect(const Ray& ray, double tmin, double tmax) const {
  const double denominator = dot(normal_, ray.direction());
  // Parallel, or close to it (slide 22): |N·V| ≤ tolerance·|N|·|V| is |cos| of the angle between
  // N and V below the tolerance, whatever the lengths of N and V. Written as !(... > ...) so a
  // NaN direction counts as parallel; a ray lying in the plane (0/0) ends here too.
  const double scale = length(normal_) * length(ray.direction());
  if (!(std::abs(denominator) > parallel_tolerance * scale)) {
    return std::nullopt;
  }
  const double t = -(d_ + dot(normal_, position(ray.origin()))) / denominator;
  // NaN fails both comparisons, so a NaN origin never gives a hit.
  if (t > tmin && t < tmax) {
    return t;
  }
  return std::nullopt;
}

}  // namespace raylab
