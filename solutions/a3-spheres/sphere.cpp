// Assignment 3, the instructors' version: ray-sphere intersection and the sphere's normal
// (lecture "More Geometry for Graphics", slides 23–35). The contracts are in raylab/sphere.h.

#include "raylab/sphere.h"

#include <cmath>
#include <optional>

namespace raylab {

// Slide 35's quadratic a t² + b t + c = 0 with O' = O − C, a = V·V, b = 2 O'·V, c = O'·O' − r²,
// solved in two cheap steps that keep the roots accurate:
//
// 1. The half-b form. With h = b/2 = O'·V the roots are (−h ± √(h² − ac)) / a: the factors 2
//    and 4 cancel, and the discriminant h² − ac has the same sign as slide 31's b² − 4ac.
// 2. No cancellation. One of −h ± √disc subtracts two nearly equal numbers whenever ac is small
//    against h² (a far sphere, a small sphere, an origin near the surface) and loses the digits
//    that matter. q = −(h + sign(h)·√disc) always adds numbers of the same sign, and the two
//    roots are q/a and c/q (their product is c/a, Vieta).
std::optional<double> Sphere::intersect(const Ray& ray, double tmin, double tmax) const {
  const Vector o = ray.origin() - center_;  // O', the origin seen from the centre
  const Vector& v = ray.direction();
  const double a = dot(v, v);
  // A zero (or NaN) direction goes nowhere and hits nothing.
  if (!(a > 0.0)) {
    return std::nullopt;
  }
  const double h = dot(o, v);
  const double c = dot(o, o) - radius_ * radius_;
  const double discriminant = h * h - a * c;
  // Negative: the ray misses (slide 31). Written as !(... >= 0) so NaN misses too.
  if (!(discriminant >= 0.0)) {
    return std::nullopt;
  }
  const double q = -(h + std::copysign(std::sqrt(discriminant), h));
  const double root1 = q / a;
  // q = 0 only when h = 0 and c = 0: the origin on the surface and the ray tangent there; both
  // roots are then 0, and c/q would be 0/0.
  const double root2 = q != 0.0 ? c / q : root1;
  // Ordered by a comparison rather than std::min/std::max, which could drop a good root next
  // to a NaN one; each is tested on its own below.
  const bool in_order = !(root2 < root1);
  const double t_near = in_order ? root1 : root2;
  const double t_far = in_order ? root2 : root1;
  // The nearest root strictly inside (tmin, tmax); a NaN fails both comparisons.
  if (t_near > tmin && t_near < tmax) {
    return t_near;
  }
  if (t_far > tmin && t_far < tmax) {
    return t_far;
  }
  return std::nullopt;
}

// (P − C)/r has length 1 for a point on the sphere and points away from the centre.
Vector Sphere::normal(const Point& p) const { return (p - center_) / radius_; }

}  // namespace raylab
