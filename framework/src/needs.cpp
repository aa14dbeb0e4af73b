#include "raylab/needs.h"

#include <algorithm>

namespace raylab {

namespace {

/// Adds \p unit unless it is listed already (the order of first mention is kept).
void add(std::vector<std::string>& units, const char* unit) {
  if (std::find(units.begin(), units.end(), unit) == units.end()) {
    units.emplace_back(unit);
  }
}

}  // namespace

std::vector<std::string> required_units(const Scene& scene) {
  std::vector<std::string> units;
  // Camera (camera.cpp): the basis and one normalized direction per pixel.
  for (const char* unit : {"operator-(Point, Point)", "cross(Vector, Vector)", "normalize(Vector)",
                           "operator*(Vector, double)", "operator+(Vector, Vector)",
                           "operator-(Vector, Vector)"}) {
    add(units, unit);
  }
  const bool normals = scene.shading == Shading::normal;
  if (!scene.spheres.empty()) {
    add(units, "Sphere::intersect");
    if (normals) {
      add(units, "Ray::at");        // the hit point, where the normal is taken
      add(units, "Sphere::normal");
    }
  }
  if (!scene.planes.empty()) {
    for (const ScenePlane& plane : scene.planes) {
      add(units, plane.form == ScenePlane::Form::coefficients ? "Plane::Plane(a, b, c, d)"
                                                              : "Plane::Plane(Vector, Point)");
    }
    add(units, "Plane::intersect");
    if (normals) {
      add(units, "Ray::at");  // the plane's normal is normalize(N), already listed
    }
  }
  return units;
}

}  // namespace raylab
