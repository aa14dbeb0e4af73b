#include "raylab/surface.h"

#include <fmt/format.h>

#include "raylab/trace.h"

namespace raylab {

namespace {

Plane make_plane(const ScenePlane& entry) {
  if (entry.form == ScenePlane::Form::coefficients) {
    return Plane(entry.a, entry.b, entry.c, entry.d);
  }
  return Plane(entry.normal, entry.point);
}

}  // namespace

SphereSurface::SphereSurface(const SceneSphere& entry, int number)
    : entry_(entry), sphere_(entry.center, entry.radius), number_(number) {}

std::optional<double> SphereSurface::intersect(const Ray& ray, double tmin, double tmax) const {
  return sphere_.intersect(ray, tmin, tmax);
}

Vector SphereSurface::unit_normal(const Point& point) const { return sphere_.normal(point); }

std::string SphereSurface::describe() const {
  return fmt::format("sphere #{} (center {}, radius {}; line {})", number_,
                     format_point(entry_.center), format_number(entry_.radius),
                     entry_.where.line);
}

PlaneSurface::PlaneSurface(const ScenePlane& entry, int number)
    : entry_(entry), plane_(make_plane(entry)), number_(number) {}

std::optional<double> PlaneSurface::intersect(const Ray& ray, double tmin, double tmax) const {
  return plane_.intersect(ray, tmin, tmax);
}

Vector PlaneSurface::unit_normal(const Point&) const { return normalize(plane_.normal()); }

std::string PlaneSurface::describe() const {
  if (entry_.form == ScenePlane::Form::coefficients) {
    return fmt::format("plane #{} (abcd [{}, {}, {}, {}]; line {})", number_,
                       format_number(entry_.a), format_number(entry_.b), format_number(entry_.c),
                       format_number(entry_.d), entry_.where.line);
  }
  return fmt::format("plane #{} (normal {} through {}; line {})", number_,
                     format_vector(entry_.normal), format_point(entry_.point), entry_.where.line);
}

std::vector<std::unique_ptr<Surface>> make_surfaces(const Scene& scene) {
  std::vector<std::unique_ptr<Surface>> surfaces;
  for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
    surfaces.push_back(std::make_unique<SphereSurface>(scene.spheres[i], static_cast<int>(i + 1)));
  }
  for (std::size_t i = 0; i < scene.planes.size(); ++i) {
    surfaces.push_back(std::make_unique<PlaneSurface>(scene.planes[i], static_cast<int>(i + 1)));
  }
  return surfaces;
}

}  // namespace raylab
