#pragma once
/// \file
/// \brief Sphere: centre and radius, where a ray meets it, and its normal (lecture slides 23–35).

#include <optional>

#include "raylab/point.h"
#include "raylab/ray.h"
#include "raylab/vector.h"

namespace raylab {

/**
 * \brief A sphere, the points P with (P − C)·(P − C) − r² = 0 (slide 33).
 *
 * Students write \ref intersect and \ref normal in `assignments/a3-spheres/sphere.cpp`. The
 * normal is a separate call so that a scene that needs no normals (a mask or a depth image)
 * never computes one.
 */
class Sphere {
 public:
  /**
   * \brief The sphere around \p center with radius \p radius.
   * \throws std::invalid_argument when the radius is not a positive finite number.
   */
  Sphere(const Point& center, double radius);

  /// C, the centre.
  const Point& center() const { return center_; }
  /// r, the radius (positive).
  double radius() const { return radius_; }

  /**
   * \brief The nearest t in (tmin, tmax) where \p ray meets the sphere (slides 23–35).
   *
   * With O' = O − C (slide 35), t solves a t² + b t + c = 0 for a = V·V, b = 2 O'·V and
   * c = O'·O' − r². A negative discriminant b² − 4ac means a miss (slide 31). Of the two roots
   * the smaller one that lies strictly inside (tmin, tmax) is returned; so a ray starting inside
   * the sphere gets the far root, where it leaves.
   *
   * Mind the slides' errata: slides 27–30 drop O from the linear term (b is 2(OxVx + OyVy +
   * OzVz), not 2(Vx + Vy + Vz)), which only looks right for a sphere at the origin seen from
   * the origin; and slide 34 writes O = tV − C where it means O + tV − C.
   *
   * A ray with a zero direction, or with a NaN or infinite component, and a NaN \p tmin or
   * \p tmax never give a hit: write the interval test as `tmin < t && t < tmax`, which is false
   * for a NaN t.
   *
   * \return t, or no value for a miss.
   */
  std::optional<double> intersect(const Ray& ray, double tmin, double tmax) const;

  /// The outward unit normal (P − C) / r at a point \p p on the sphere.
  Vector normal(const Point& p) const;

 private:
  Point center_;
  double radius_;
};

}  // namespace raylab
