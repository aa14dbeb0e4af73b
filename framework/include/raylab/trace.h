#pragma once
/// \file
/// \brief Tracing one pixel: every step the renderer takes for it, written for a student to read.

#include <iosfwd>
#include <optional>
#include <string>

#include "raylab/color.h"
#include "raylab/not_implemented.h"
#include "raylab/point.h"
#include "raylab/ray.h"
#include "raylab/scene.h"
#include "raylab/vector.h"

namespace raylab {

class Surface;
struct Hit;

/**
 * \brief Writes to \p out every step of rendering pixel (\p x, \p y) of \p scene (raster
 * coordinates: column from the left, row 0 at the top), the way `raylab-render --trace X,Y`
 * shows it:
 *
 *     pixel (80, 0) of scenes/spheres.toml: 160 x 120, shading "normal", 2 objects
 *     camera: eye (0, 0, 5), right (1, 0, 0), up (0, 1, 0), backward (0, 0, 1)
 *     camera ray: origin (0, 0, 5), direction (0.003, 0.26, -0.96)
 *       sphere #1 (center (0, 0, 0), radius 1; line 12): miss
 *       plane #1 (abcd [0, 1, 0, 1]; line 17): hit at t = 4.2
 *     nearest hit: plane #1 (abcd [0, 1, 0, 1]; line 17) at t = 4.2
 *     shading "normal": 0.5 (normal + 1) as RGB
 *     normal at (0.01, -1, 1.1): (0, 1, 0)
 *     colour: (0.5, 1, 0.5)
 *     pixel: (128, 255, 128)
 *
 * A stub met on the way is written as "not implemented: ..." with the function, the file and
 * the slides, and the trace goes on where it can (an object whose intersect is a stub is left
 * out, as a miss).
 *
 * \throws std::out_of_range when the pixel is outside the image.
 */
void trace_pixel(const Scene& scene, int x, int y, std::ostream& out);

/// A number as traces and messages show it: up to 6 significant digits, no trailing zeros.
std::string format_number(double value);
/// "(x, y, z)"
std::string format_point(const Point& p);
/// "(x, y, z)"
std::string format_vector(const Vector& v);
/// "(r, g, b)"
std::string format_color(const Color& c);

/// Trace step: the camera ray.
void trace_camera_ray(std::ostream& out, const Ray& ray);
/// Trace step: one object's intersection result.
void trace_intersection(std::ostream& out, const Surface& surface, const std::optional<double>& t);
/// Trace step: a stub reached while doing \p what.
void trace_not_implemented(std::ostream& out, const std::string& what, const NotImplemented& stub);
/// Trace step: the hit kept (or none).
void trace_nearest(std::ostream& out, const std::optional<Hit>& hit);
/// Trace step: the shading rule applied.
void trace_shading(std::ostream& out, Shading shading);
/// Trace step: the normal at the hit point.
void trace_normal(std::ostream& out, const Point& point, const Vector& normal);

}  // namespace raylab
