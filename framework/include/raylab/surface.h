#pragma once
/// \file
/// \brief Surface: what the renderer asks of an object (hit, normal, colour), over the student's
/// Sphere and Plane.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "raylab/color.h"
#include "raylab/plane.h"
#include "raylab/ray.h"
#include "raylab/scene.h"
#include "raylab/sphere.h"

namespace raylab {

/**
 * \brief One object of a scene as the renderer sees it.
 *
 * The renderer asks for the normal only when the shading needs one (\ref Shading::normal), and
 * a Surface computes nothing it is not asked for: so a mask or depth image never calls
 * Sphere::normal. Tests put counting surfaces in front of the renderer to prove it.
 */
class Surface {
 public:
  virtual ~Surface() = default;

  /// The nearest ray parameter t in (tmin, tmax) where \p ray meets the surface, if any.
  virtual std::optional<double> intersect(const Ray& ray, double tmin, double tmax) const = 0;

  /// The unit normal at \p point, a point on the surface.
  virtual Vector unit_normal(const Point& point) const = 0;

  /// The colour `flat` shading shows.
  virtual Color color() const = 0;

  /// What the surface is, for traces: e.g. "sphere #1 (center (0, 0, 0), radius 1; line 12)".
  virtual std::string describe() const = 0;
};

/// A scene's sphere over the student's \ref Sphere.
class SphereSurface : public Surface {
 public:
  /// The sphere of \p entry, the \p number-th of its scene (from 1).
  SphereSurface(const SceneSphere& entry, int number);

  std::optional<double> intersect(const Ray& ray, double tmin, double tmax) const override;
  /// Sphere::normal (unit by its contract; not normalized again, so a student's bug shows).
  Vector unit_normal(const Point& point) const override;
  Color color() const override { return entry_.color; }
  std::string describe() const override;

 private:
  SceneSphere entry_;
  Sphere sphere_;
  int number_;
};

/// A scene's plane over the student's \ref Plane.
class PlaneSurface : public Surface {
 public:
  /**
   * \brief The plane of \p entry, the \p number-th of its scene (from 1), built with the
   * student's constructor for the form the file used.
   * \throws NotImplemented when that constructor is still a stub.
   */
  PlaneSurface(const ScenePlane& entry, int number);

  std::optional<double> intersect(const Ray& ray, double tmin, double tmax) const override;
  /// normalize(N), N = (a, b, c) as the plane holds it: never flipped toward the viewer.
  Vector unit_normal(const Point& point) const override;
  Color color() const override { return entry_.color; }
  std::string describe() const override;

 private:
  ScenePlane entry_;
  Plane plane_;
  int number_;
};

/**
 * \brief Every object of \p scene as a Surface, spheres first, then planes, in file order.
 *
 * Only planes call student code here (their constructors); a scene without planes runs no
 * plane code at all.
 * \throws NotImplemented when a plane constructor is still a stub.
 */
std::vector<std::unique_ptr<Surface>> make_surfaces(const Scene& scene);

}  // namespace raylab
