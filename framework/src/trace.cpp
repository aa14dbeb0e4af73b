#include "raylab/trace.h"

#include <memory>
#include <ostream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "raylab/camera.h"
#include "raylab/pixel.h"
#include "raylab/renderer.h"
#include "raylab/surface.h"

namespace raylab {

std::string format_number(double value) { return fmt::format("{:.6g}", value); }

std::string format_point(const Point& p) {
  return fmt::format("({}, {}, {})", format_number(p.x), format_number(p.y), format_number(p.z));
}

std::string format_vector(const Vector& v) {
  return fmt::format("({}, {}, {})", format_number(v.x), format_number(v.y), format_number(v.z));
}

std::string format_color(const Color& c) {
  return fmt::format("({}, {}, {})", format_number(static_cast<double>(c.r)),
                     format_number(static_cast<double>(c.g)),
                     format_number(static_cast<double>(c.b)));
}

void trace_camera_ray(std::ostream& out, const Ray& ray) {
  out << fmt::format("camera ray: origin {}, direction {}\n", format_point(ray.origin()),
                     format_vector(ray.direction()));
}

void trace_intersection(std::ostream& out, const Surface& surface, const std::optional<double>& t) {
  out << "  " << surface.describe() << ": "
      << (t ? fmt::format("hit at t = {}", format_number(*t)) : std::string("miss")) << "\n";
}

void trace_not_implemented(std::ostream& out, const std::string& what, const NotImplemented& stub) {
  out << "  " << what << ": not implemented: " << stub.what() << "\n";
}

void trace_nearest(std::ostream& out, const std::optional<Hit>& hit) {
  if (hit) {
    out << fmt::format("nearest hit: {} at t = {}\n", hit->surface->describe(),
                       format_number(hit->t));
  } else {
    out << "nearest hit: none, so the pixel shows the background\n";
  }
}

void trace_shading(std::ostream& out, Shading shading) {
  const char* rule = "";
  switch (shading) {
    case Shading::direction: rule = "0.5 (direction + 1) as RGB"; break;
    case Shading::mask: rule = "white on a hit, the background elsewhere"; break;
    case Shading::depth: rule = "grey from white at near to black at far, by t"; break;
    case Shading::normal: rule = "0.5 (normal + 1) as RGB"; break;
    case Shading::flat: rule = "the colour of the object hit"; break;
  }
  out << fmt::format("shading \"{}\": {}\n", to_string(shading), rule);
}

void trace_normal(std::ostream& out, const Point& point, const Vector& normal) {
  out << fmt::format("normal at {}: {}\n", format_point(point), format_vector(normal));
}

namespace {

/// The scene's surfaces, each built on its own so that one stub constructor leaves out one plane.
std::vector<std::unique_ptr<Surface>> traced_surfaces(const Scene& scene, std::ostream& out) {
  std::vector<std::unique_ptr<Surface>> surfaces;
  for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
    surfaces.push_back(std::make_unique<SphereSurface>(scene.spheres[i], static_cast<int>(i + 1)));
  }
  for (std::size_t i = 0; i < scene.planes.size(); ++i) {
    try {
      surfaces.push_back(std::make_unique<PlaneSurface>(scene.planes[i], static_cast<int>(i + 1)));
    } catch (const NotImplemented& stub) {
      trace_not_implemented(out, fmt::format("building plane #{} (line {})", i + 1,
                                             scene.planes[i].where.line),
                            stub);
    }
  }
  return surfaces;
}

}  // namespace

void trace_pixel(const Scene& scene, int x, int y, std::ostream& out) {
  if (x < 0 || y < 0 || x >= scene.image.width || y >= scene.image.height) {
    throw std::out_of_range(fmt::format("pixel ({}, {}) is outside the {} x {} image (columns "
                                        "0..{}, rows 0..{}, row 0 at the top)",
                                        x, y, scene.image.width, scene.image.height,
                                        scene.image.width - 1, scene.image.height - 1));
  }
  out << fmt::format("pixel ({}, {}) of {}: {} x {}, shading \"{}\", {} objects\n", x, y,
                     scene.file, scene.image.width, scene.image.height, to_string(scene.shading),
                     scene.spheres.size() + scene.planes.size());
  std::optional<Camera> camera;
  try {
    camera.emplace(scene.camera, scene.image);
  } catch (const NotImplemented& stub) {
    trace_not_implemented(out, "building the camera's basis", stub);
    out << "(the trace stops here: every ray comes from the camera)\n";
    return;
  }
  out << fmt::format("camera: eye {}, right {}, up {}, backward {}\n", format_point(camera->eye()),
                     format_vector(camera->right()), format_vector(camera->up()),
                     format_vector(camera->backward()));

  const std::vector<std::unique_ptr<Surface>> surfaces = traced_surfaces(scene, out);
  std::vector<const Surface*> views;
  for (const auto& surface : surfaces) views.push_back(surface.get());
  const PixelTracer tracer(*camera, views, shading_settings(scene));
  RenderCounters counters;
  Color color;
  try {
    color = tracer.color_of(x, y, counters, &out);
  } catch (const NotImplemented& stub) {
    trace_not_implemented(out, "tracing the pixel", stub);
    out << "(the trace stops here)\n";
    return;
  }
  out << "colour: " << format_color(color) << "\n";
  const Pixel pixel = to_pixel(color);
  out << fmt::format("pixel: ({}, {}, {}){}\n", pixel.r, pixel.g, pixel.b,
                     has_nan(color) ? " -- the NaN marker: the colour has a NaN channel" : "");
}

}  // namespace raylab
