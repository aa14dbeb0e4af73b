// The camera: its basis, and the one place where raster rows flip against world y (slide 15).

#include "raylab/camera.h"

#include <cmath>

#include <catch2/catch.hpp>

using raylab::Camera;
using raylab::CameraSettings;
using raylab::ImageSettings;
using raylab::Vector;

namespace {

/// Basis vectors come from normalize and cross in double: exact to a few ulps.
constexpr double basis_tolerance = 1e-12;

double dot3(const Vector& a, const Vector& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

void check_orthonormal(const Camera& camera) {
  CHECK(dot3(camera.right(), camera.right()) == Approx(1.0).margin(basis_tolerance));
  CHECK(dot3(camera.up(), camera.up()) == Approx(1.0).margin(basis_tolerance));
  CHECK(dot3(camera.backward(), camera.backward()) == Approx(1.0).margin(basis_tolerance));
  CHECK(dot3(camera.right(), camera.up()) == Approx(0.0).margin(basis_tolerance));
  CHECK(dot3(camera.right(), camera.backward()) == Approx(0.0).margin(basis_tolerance));
  CHECK(dot3(camera.up(), camera.backward()) == Approx(0.0).margin(basis_tolerance));
}

const CameraSettings down_minus_z{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0};

}  // namespace

TEST_CASE("Looking down -z with y up gives the standard basis", "[camera]") {
  const Camera camera(down_minus_z, ImageSettings{4, 4});
  CHECK(camera.right().x == Approx(1.0));
  CHECK(camera.up().y == Approx(1.0));
  CHECK(camera.backward().z == Approx(1.0));
  check_orthonormal(camera);
}

TEST_CASE("A tilted, non-unit up vector still gives an orthonormal right-handed basis", "[camera]") {
  const Camera camera(CameraSettings{{1, 2, 3}, {-4, 0, 1}, {0.3, 5, 1}, 40.0}, ImageSettings{8, 6});
  check_orthonormal(camera);
  // Right-handed: right × up = backward.
  const Vector u = camera.right();
  const Vector v = camera.up();
  const Vector w = camera.backward();
  CHECK(u.y * v.z - u.z * v.y == Approx(w.x).margin(basis_tolerance));
  CHECK(u.z * v.x - u.x * v.z == Approx(w.y).margin(basis_tolerance));
  CHECK(u.x * v.y - u.y * v.x == Approx(w.z).margin(basis_tolerance));
}

TEST_CASE("Row 0 is the top of the image: its rays look up (the flip, slide 15)", "[camera]") {
  const Camera camera(down_minus_z, ImageSettings{3, 3});
  CHECK(camera.ray_through(1, 0).direction().y > 0.0);  // top row looks up
  CHECK(camera.ray_through(1, 2).direction().y < 0.0);  // bottom row looks down
  CHECK(camera.ray_through(0, 1).direction().x < 0.0);  // column 0 looks left
  CHECK(camera.ray_through(2, 1).direction().x > 0.0);
  // The centre pixel of an odd-sized image looks exactly at look_at.
  const Vector centre = camera.ray_through(1, 1).direction();
  CHECK(centre.x == Approx(0.0).margin(basis_tolerance));
  CHECK(centre.y == Approx(0.0).margin(basis_tolerance));
  CHECK(centre.z == Approx(-1.0));
}

TEST_CASE("Rays go through pixel centres and the fov is vertical", "[camera]") {
  // fov 90: the image plane at distance 1 spans y in [-1, 1]. With 2 rows, row 0's centre is at
  // y = 0.5, so its ray is (0, 0.5, -1) normalized (for a 1-column-wide... 2 x 2 image, x = ±0.5).
  const Camera camera(down_minus_z, ImageSettings{2, 2});
  const Vector d = camera.ray_through(1, 0).direction();
  const double length = std::sqrt(0.5 * 0.5 + 0.5 * 0.5 + 1.0);
  CHECK(d.x == Approx(0.5 / length));
  CHECK(d.y == Approx(0.5 / length));
  CHECK(d.z == Approx(-1.0 / length));
  // Square pixels: a 4 x 2 image is twice as wide, so column 3's centre is at x = 1.5.
  const Camera wide(down_minus_z, ImageSettings{4, 2});
  const Vector e = wide.ray_through(3, 0).direction();
  CHECK(e.x / -e.z == Approx(1.5));
  CHECK(e.y / -e.z == Approx(0.5));
}

TEST_CASE("Camera rays start at the eye and have unit length", "[camera]") {
  const Camera camera(CameraSettings{{1, 2, 3}, {0, 0, 0}, {0, 1, 0}, 60.0}, ImageSettings{7, 5});
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      const raylab::Ray ray = camera.ray_through(x, y);
      CHECK(ray.origin().x == 1.0);
      CHECK(ray.origin().z == 3.0);
      CHECK(dot3(ray.direction(), ray.direction()) == Approx(1.0).margin(basis_tolerance));
    }
  }
}
