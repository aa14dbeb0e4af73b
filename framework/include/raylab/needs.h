#pragma once
/// \file
/// \brief required_units: which student functions rendering a scene calls ("leave out what a
/// scene does not need").

#include <string>
#include <vector>

#include "raylab/scene.h"

namespace raylab {

/**
 * \brief The student functions the renderer calls for \p scene, named exactly as their stubs'
 * \ref NotImplemented names them (e.g. "Sphere::intersect", "normalize(Vector)").
 *
 * Derived from the scene's content alone, in a fixed order (the camera's first, then spheres',
 * then planes'):
 *
 * | what the scene has | the functions |
 * |---|---|
 * | always (the camera) | operator-(Point, Point), cross(Vector, Vector), normalize(Vector), operator*(Vector, double), operator+(Vector, Vector), operator-(Vector, Vector) |
 * | spheres | Sphere::intersect |
 * | spheres, shading `normal` | Ray::at, Sphere::normal |
 * | planes given by normal + point | Plane::Plane(Vector, Point) |
 * | planes given by abcd | Plane::Plane(a, b, c, d) |
 * | planes | Plane::intersect |
 * | planes, shading `normal` | Ray::at |
 *
 * These are the functions the renderer calls directly. A student's function may call others
 * (normalize may call length); a stub reached that way is reported by its own NotImplemented
 * when the scene renders. The grader uses this list to report "needs Plane::intersect, still a
 * stub" without rendering, and the renderer's tests check it against what rendering calls.
 */
std::vector<std::string> required_units(const Scene& scene);

}  // namespace raylab
