// The renderer: the nearest hit, shading that calls only what it needs, threads that do not
// change the picture, NaN pixels counted, and stubs reported instead of crashing.

#include "raylab/renderer.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "raylab/needs.h"
#include "raylab/not_implemented.h"
#include "raylab/scene.h"

using namespace raylab;

namespace {

/// A surface that answers with fixed values and counts what it is asked.
class CountingSurface : public Surface {
 public:
  /// Hits every ray at \p t (no value: misses every ray); colour \p color.
  CountingSurface(std::optional<double> t, Color color) : t_(t), color_(color) {}

  std::optional<double> intersect(const Ray&, double, double) const override {
    ++intersect_calls;
    return t_;
  }
  Vector unit_normal(const Point&) const override {
    ++normal_calls;
    return {0, 0, 1};
  }
  Color color() const override { return color_; }
  std::string describe() const override { return "counting surface"; }

  mutable std::atomic<int> intersect_calls{0};  ///< intersect was called this often
  mutable std::atomic<int> normal_calls{0};     ///< unit_normal was called this often

 private:
  std::optional<double> t_;
  Color color_;
};

/// A surface whose intersect is a stub on the rows at and below \p first_stub_row.
class StubBelowRow : public Surface {
 public:
  explicit StubBelowRow(double first_stub_row_y) : limit_(first_stub_row_y) {}
  std::optional<double> intersect(const Ray& ray, double, double) const override {
    if (ray.direction().y < limit_) {
      throw NotImplemented("Sphere::intersect", "assignments/a3-spheres/sphere.cpp",
                           more_geometry(23, 35));
    }
    return std::nullopt;
  }
  Vector unit_normal(const Point&) const override { return {}; }
  Color color() const override { return {}; }
  std::string describe() const override { return "stub below a row"; }

 private:
  double limit_;
};

const CameraSettings camera_settings{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60.0};
const ImageSettings small_image{8, 6};
constexpr int small_pixels = 8 * 6;

ShadingSettings settings_for(Shading shading) {
  ShadingSettings settings;
  settings.shading = shading;
  settings.background = Color{0.0f, 0.0f, 1.0f};
  settings.depth = DepthRange{1.0, 3.0};
  return settings;
}

Scene scene_from(const std::string& text) { return load_scene_from_string(text, "inline.toml"); }

const std::string spheres_and_planes_header =
    "[image]\nwidth = 40\nheight = 30\n"
    "[camera]\neye = [0, 1, 6]\nlook_at = [0, 0, 0]\nup = [0, 1, 0]\nfov = 60\n"
    "[[spheres]]\ncenter = [0, 0, 0]\nradius = 1\ncolor = [1, 0, 0]\n"
    "[[spheres]]\ncenter = [1, 0.5, -1]\nradius = 1\ncolor = [0, 1, 0]\n"
    "[[planes]]\nabcd = [0, 1, 0, 1]\ncolor = [0.5, 0.5, 0.5]\n";

}  // namespace

TEST_CASE("mask, depth and flat shading never ask for a normal; normal shading does", "[render]") {
  const Camera camera(camera_settings, small_image);
  for (const Shading shading : {Shading::mask, Shading::depth, Shading::flat, Shading::normal}) {
    CountingSurface surface(2.0, Color{1.0f, 0.0f, 0.0f});
    const PixelTracer tracer(camera, {&surface}, settings_for(shading));
    const RenderResult result = render_pixels(tracer, small_image.width, small_image.height, 3);
    INFO(to_string(shading));
    CHECK(surface.intersect_calls == small_pixels);
    CHECK(surface.normal_calls == (shading == Shading::normal ? small_pixels : 0));
    CHECK(result.counters.hits == static_cast<std::uint64_t>(small_pixels));
  }
}

TEST_CASE("direction shading asks no object anything", "[render]") {
  const Camera camera(camera_settings, small_image);
  CountingSurface surface(2.0, Color{});
  const PixelTracer tracer(camera, {&surface}, settings_for(Shading::direction));
  const RenderResult result = render_pixels(tracer, small_image.width, small_image.height, 2);
  CHECK(surface.intersect_calls == 0);
  CHECK(result.counters.rays == static_cast<std::uint64_t>(small_pixels));
  CHECK(result.counters.intersection_tests == 0);
}

TEST_CASE("The nearest hit is kept; a tie keeps the earlier object; misses show the background",
          "[render]") {
  const Camera camera(camera_settings, small_image);
  CountingSurface far(5.0, Color{1.0f, 0.0f, 0.0f});
  CountingSurface near(2.0, Color{0.0f, 1.0f, 0.0f});
  CountingSurface also_near(2.0, Color{1.0f, 1.0f, 1.0f});
  CountingSurface nothing(std::nullopt, Color{1.0f, 1.0f, 0.0f});
  RenderCounters counters;
  const PixelTracer tracer(camera, {&far, &near, &also_near, &nothing}, settings_for(Shading::flat));
  const Color c = tracer.color_of(0, 0, counters);
  CHECK(c.g == 1.0f);
  CHECK(c.r == 0.0f);
  const PixelTracer misses(camera, {&nothing}, settings_for(Shading::flat));
  const Color background = misses.color_of(0, 0, counters);
  CHECK(background.b == 1.0f);
  CHECK(counters.intersection_tests == 5);
  CHECK(counters.hits == 1);
}

TEST_CASE("depth is white at near, black at far and beyond, linear between", "[render]") {
  const DepthRange range{1.0, 3.0};
  CHECK(depth_color(1.0, range).r == 1.0f);
  CHECK(depth_color(2.0, range).g == 0.5f);
  CHECK(depth_color(3.0, range).b == 0.0f);
  CHECK(depth_color(30.0, range).r == 0.0f);
  CHECK(depth_color(0.5, range).r == 1.0f);
  CHECK(std::isnan(depth_color(std::nan(""), range).r));
}

TEST_CASE("A NaN colour becomes the marker and is counted", "[render]") {
  const Camera camera(camera_settings, small_image);
  CountingSurface nan_surface(std::numeric_limits<double>::quiet_NaN(), Color{});
  const PixelTracer tracer(camera, {&nan_surface}, settings_for(Shading::depth));
  const RenderResult result = render_pixels(tracer, small_image.width, small_image.height, 4);
  CHECK(result.image.nan_count() == static_cast<std::size_t>(small_pixels));
  CHECK(result.image.at(3, 3) == nan_marker);
}

TEST_CASE("The image is bit-identical for 1, 2 and 7 threads", "[render]") {
  const Scene scene = scene_from("shading = \"normal\"\n" + spheres_and_planes_header);
  const RenderResult one = render(scene, RenderOptions{1});
  const RenderResult two = render(scene, RenderOptions{2});
  const RenderResult seven = render(scene, RenderOptions{7});
  CHECK(one.image == two.image);
  CHECK(one.image == seven.image);
  CHECK(one.threads == 1);
  CHECK(seven.threads == 7);
  CHECK(one.counters.rays == seven.counters.rays);
  CHECK(one.counters.intersection_tests == seven.counters.intersection_tests);
  CHECK(one.counters.hits == seven.counters.hits);
  CHECK(one.counters.rays == 40u * 30u);
  CHECK(one.counters.intersection_tests == 3u * 40u * 30u);
}

TEST_CASE("More threads than rows use one thread per row", "[render]") {
  const Scene scene = scene_from("shading = \"mask\"\n" + spheres_and_planes_header);
  Scene tiny = scene;
  tiny.image = ImageSettings{5, 3};
  CHECK(render(tiny, RenderOptions{16}).threads == 3);
}

TEST_CASE("A stub thrown in a worker thread is rethrown after all threads stop, never a crash",
          "[render]") {
  const Camera camera(camera_settings, ImageSettings{8, 40});
  StubBelowRow stub(-0.2);  // throws for rows in the lower part of the image only
  const PixelTracer tracer(camera, {&stub}, settings_for(Shading::mask));
  for (const int threads : {1, 2, 7}) {
    INFO(threads << " threads");
    try {
      render_pixels(tracer, 8, 40, threads);
      FAIL("no exception");
    } catch (const NotImplemented& error) {
      CHECK(error.function() == "Sphere::intersect");
    }
  }
}

TEST_CASE("required_units lists exactly what the scene's content needs", "[render]") {
  const std::vector<std::string> camera_units = {
      "operator-(Point, Point)",   "cross(Vector, Vector)",    "normalize(Vector)",
      "operator*(Vector, double)", "operator+(Vector, Vector)", "operator-(Vector, Vector)"};
  const auto has = [](const std::vector<std::string>& units, const std::string& unit) {
    return std::find(units.begin(), units.end(), unit) != units.end();
  };
  const auto has_prefix = [](const std::vector<std::string>& units, const std::string& prefix) {
    return std::any_of(units.begin(), units.end(),
                       [&](const std::string& u) { return u.rfind(prefix, 0) == 0; });
  };

  SECTION("a direction scene needs the camera only") {
    const Scene scene = scene_from(
        "shading = \"direction\"\n[image]\nwidth = 4\nheight = 4\n"
        "[camera]\neye = [0, 0, 0]\nlook_at = [0, 0, -1]\nup = [0, 1, 0]\nfov = 60\n");
    CHECK(required_units(scene) == camera_units);
  }
  SECTION("spheres in a mask need intersect only: no normal, no Ray::at, no plane code") {
    Scene scene = scene_from("shading = \"mask\"\n" + spheres_and_planes_header);
    scene.planes.clear();
    const auto units = required_units(scene);
    CHECK(has(units, "Sphere::intersect"));
    CHECK_FALSE(has(units, "Sphere::normal"));
    CHECK_FALSE(has(units, "Ray::at"));
    CHECK_FALSE(has_prefix(units, "Plane::"));
    CHECK(make_surfaces(scene).size() == 2);  // spheres only: no Plane is ever built
  }
  SECTION("depth needs no normals either") {
    const Scene scene = scene_from(
        "shading = \"depth\"\n" + spheres_and_planes_header + "[depth]\nnear = 1\nfar = 9\n");
    const auto units = required_units(scene);
    CHECK_FALSE(has(units, "Sphere::normal"));
    CHECK(has(units, "Plane::Plane(a, b, c, d)"));
    CHECK_FALSE(has(units, "Plane::Plane(Vector, Point)"));
    CHECK(has(units, "Plane::intersect"));
  }
  SECTION("normal shading adds the hit point and the sphere's normal") {
    const Scene scene = scene_from("shading = \"normal\"\n" + spheres_and_planes_header);
    const auto units = required_units(scene);
    CHECK(has(units, "Ray::at"));
    CHECK(has(units, "Sphere::normal"));
  }
}
