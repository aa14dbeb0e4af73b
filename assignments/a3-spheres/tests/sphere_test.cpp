// Public tests of assignment 3: ray-sphere intersection and the sphere's normal
// (raylab/sphere.h, slides 23–35).
//
// Every expected t is worked out beside its case with the quadratic of slide 35:
// O' = O − C, a = V·V, b = 2 O'·V, c = O'·O' − r², t = (−b ± √(b² − 4ac)) / 2a.
// Where the inputs are small integers every step is exact in double and t is compared exactly.
// Cases marked "slide 30" are those that a copy of slides 27–30 gets wrong: those slides leave O
// out of the linear term (b = 2(Vx + Vy + Vz)), which only works for a ray from the centre.

#include "raylab/sphere.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "raylab/point.h"
#include "raylab/ray.h"
#include "raylab/vector.h"
#include "testing/unit_test_support.h"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using raylab::Point;
using raylab::Ray;
using raylab::Sphere;
using raylab::Vector;
using raylab::testing::infinity;
using raylab::testing::not_a_number;
using raylab::testing::rounding;
using raylab::testing::vector_near;

namespace {

/// The unit sphere around the origin.
Sphere unit_sphere() { return Sphere{Point{0, 0, 0}, 1.0}; }

}  // namespace

TEST_CASE("A ray from outside hits the near side of a sphere", "[a3][sphere]") {
  // Slide 30: O = (0, 0, −5), V = (0, 0, 1), C = 0, r = 1. O' = O, a = 1, b = 2·(−5) = −10,
  // c = 25 − 1 = 24, b² − 4ac = 100 − 96 = 4, t = (10 ∓ 2)/2 = 4 or 6: the near one, 4.
  // (With slide 30's b = 2(0 + 0 + 1) = 2 the discriminant is 4 − 96 < 0: a miss.)
  CHECK(unit_sphere().intersect(Ray{Point{0, 0, -5}, Vector{0, 0, 1}}, 0.0, infinity) == 4.0);
}

TEST_CASE("A ray from inside a sphere hits where it leaves", "[a3][sphere]") {
  // O = C = 0, r = 2: a = 1, b = 0, c = −4, t = ±√16/2 = ±2. −2 is behind the origin: t = 2.
  const Sphere sphere{Point{0, 0, 0}, 2.0};
  CHECK(sphere.intersect(Ray{Point{0, 0, 0}, Vector{0, 0, 1}}, 0.0, infinity) == 2.0);
  CHECK(sphere.intersect(Ray{Point{0, 0, 0}, Vector{0, -1, 0}}, 0.0, infinity) == 2.0);
}

TEST_CASE("A sphere behind the ray is missed", "[a3][sphere]") {
  // O = (0, 0, 5) going +z: b = 10, c = 24, t = (−10 ∓ 2)/2 = −6 or −4, both behind.
  const Ray ray{Point{0, 0, 5}, Vector{0, 0, 1}};
  CHECK_FALSE(unit_sphere().intersect(ray, 0.0, infinity));
  // Without the lower limit the nearer root, −6, is found.
  CHECK(unit_sphere().intersect(ray, -infinity, infinity) == -6.0);
}

TEST_CASE("A ray passing beside a sphere misses it", "[a3][sphere]") {
  // O = (0, 2, −5): c = 4 + 25 − 1 = 28, b = −10, b² − 4ac = 100 − 112 < 0 (slide 31).
  CHECK_FALSE(unit_sphere().intersect(Ray{Point{0, 2, -5}, Vector{0, 0, 1}}, 0.0, infinity));
}

TEST_CASE("A tangent ray touches a sphere at one point", "[a3][sphere]") {
  // O = (0, 1, −5) grazes the unit sphere at (0, 1, 0): c = 1 + 25 − 1 = 25, b = −10,
  // b² − 4ac = 100 − 100 = 0, a double root t = 10/2 = 5.
  // (Slide 30: b = 2, 4 − 100 < 0, a miss.)
  CHECK(unit_sphere().intersect(Ray{Point{0, 1, -5}, Vector{0, 0, 1}}, 0.0, infinity) == 5.0);
}

TEST_CASE("A sphere away from the origin is hit where its centre says", "[a3][sphere]") {
  // C = (3, 0, 0), r = 1, O = (3, 0, −5): O' = (0, 0, −5), the first case again: t = 4.
  // (Using O instead of O' gives c = 9 + 25 − 1 = 33 and 100 − 132 < 0: a miss.)
  const Sphere sphere{Point{3, 0, 0}, 1.0};
  CHECK(sphere.intersect(Ray{Point{3, 0, -5}, Vector{0, 0, 1}}, 0.0, infinity) == 4.0);
  // From the origin along +x: O' = (−3, 0, 0), b = −6, c = 8, 36 − 32 = 4, t = (6 ∓ 2)/2 = 2.
  // (Slide 30: b = 2, 4 − 32 < 0, a miss.)
  CHECK(sphere.intersect(Ray{Point{0, 0, 0}, Vector{1, 0, 0}}, 0.0, infinity) == 2.0);
}

TEST_CASE("A sphere off every axis is hit at the right distance", "[a3][sphere]") {
  // C = (1, 2, 3), r = 2, O = (1, 2, −7): O' = (0, 0, −10), b = −20, c = 100 − 4 = 96,
  // 400 − 384 = 16, t = (20 ∓ 4)/2 = 8 or 12: t = 8.
  const Sphere sphere{Point{1, 2, 3}, 2.0};
  CHECK(sphere.intersect(Ray{Point{1, 2, -7}, Vector{0, 0, 1}}, 0.0, infinity) == 8.0);
}

TEST_CASE("A longer ray direction divides the sphere's t by its length", "[a3][sphere]") {
  // The first case's hit is 4 units away; t counts in lengths of V, so t = 4/|V|.
  // V = (0, 0, 2): a = 4, b = −20, c = 24, 400 − 384 = 16, t = (20 ∓ 4)/8 = 2 or 3: t = 2.
  const Sphere sphere = unit_sphere();
  CHECK(sphere.intersect(Ray{Point{0, 0, -5}, Vector{0, 0, 2}}, 0.0, infinity) == 2.0);
  // V = (0, 0, 0.5): a = 0.25, b = −5, c = 24, 25 − 24 = 1, t = (5 ∓ 1)/0.5 = 8 or 12: t = 8.
  CHECK(sphere.intersect(Ray{Point{0, 0, -5}, Vector{0, 0, 0.5}}, 0.0, infinity) == 8.0);
  // V = (0, 0, 1e-3): t = 4/1e-3 = 4000 (1e-3 is not exact in binary, hence the tolerance).
  const auto t = sphere.intersect(Ray{Point{0, 0, -5}, Vector{0, 0, 1e-3}}, 0.0, infinity);
  REQUIRE(t);
  CHECK_THAT(*t, WithinRel(4000.0, rounding));
}

TEST_CASE("A sphere hit must lie strictly between tmin and tmax", "[a3][sphere]") {
  // The roots are 4 and 6 (see "A ray from outside hits the near side of a sphere").
  const Ray ray{Point{0, 0, -5}, Vector{0, 0, 1}};
  const Sphere sphere = unit_sphere();
  CHECK(sphere.intersect(ray, 0.0, 5.0) == 4.0);
  CHECK_FALSE(sphere.intersect(ray, 0.0, 4.0));        // 4 is not inside (0, 4), 6 neither
  CHECK(sphere.intersect(ray, 4.0, infinity) == 6.0);  // 4 is not inside (4, inf): the far side
  CHECK(sphere.intersect(ray, 4.5, infinity) == 6.0);
  CHECK_FALSE(sphere.intersect(ray, 6.0, infinity));
}

TEST_CASE("A ray starting on a sphere does not hit it again where it starts", "[a3][sphere]") {
  // O = (0, 0, −1) on the unit sphere: c = 1 − 1 = 0, so t = 0 is a root.
  // Going in (+z): b = −2, roots 0 and 2; t = 0 is not inside (0, inf): t = 2.
  CHECK(unit_sphere().intersect(Ray{Point{0, 0, -1}, Vector{0, 0, 1}}, 0.0, infinity) == 2.0);
  // Going out (−z): b = 2, roots 0 and −2: no hit.
  CHECK_FALSE(unit_sphere().intersect(Ray{Point{0, 0, -1}, Vector{0, 0, -1}}, 0.0, infinity));
}

TEST_CASE("A small sphere a million units away is hit accurately", "[a3][sphere]") {
  // C = (0, 0, 1e6), r = 1, from the origin: b = −2e6, c = 1e12 − 1 (exact: below 2^53),
  // b² − 4ac = 4e12 − 4e12 + 4 = 4, t = (2e6 ∓ 2)/2 = 1e6 − 1 = 999999.
  const Sphere sphere{Point{0, 0, 1e6}, 1.0};
  const auto t = sphere.intersect(Ray{Point{0, 0, 0}, Vector{0, 0, 1}}, 0.0, infinity);
  REQUIRE(t);
  CHECK_THAT(*t, WithinRel(999999.0, rounding));
}

TEST_CASE("A tiny sphere far away is hit accurately", "[a3][sphere]") {
  // C = (0, 0, 10), r = 1e-4, from the origin: the hit is at t = 10 − r.
  // Error bound: c = 100 − r² rounds to a multiple of 2^-46 (half an ulp of 100 ≈ 7.1e-15), so
  // the discriminant b²/4 − ac = 100 − c (exact) equals r² within 7.1e-15, a relative 7.1e-7;
  // its square root, r, is off by half that, 3.6e-7 · 1e-4 = 3.6e-11, and so is t. 1e-10 leaves a
  // margin of three, and an error in the formula is at least of the size of r, 1e-4.
  constexpr double tiny_radius_error = 1e-10;
  const double radius = 1e-4;
  const Sphere sphere{Point{0, 0, 10}, radius};
  const auto t = sphere.intersect(Ray{Point{0, 0, 0}, Vector{0, 0, 1}}, 0.0, infinity);
  REQUIRE(t);
  CHECK_THAT(*t, WithinAbs(10.0 - radius, tiny_radius_error));
}

TEST_CASE("A huge sphere seen from just above its surface is hit just below the eye",
          "[a3][sphere]") {
  // r = 1e6 around the origin, the eye 1e-3 above the top, looking straight down: t ≈ 1e-3.
  // Error bound: the eye's y = 1e6 + 1e-3 rounds to a double at most 2^-34 ≈ 5.8e-11 away (half
  // an ulp at 1e6), which moves the true t by as much. c = y² − r² ≈ 2e3 is computed from y²
  // rounded to half an ulp of 1e12 (2^-14 ≈ 6.1e-5, a relative 3.1e-8 of c), and a stable
  // formula's t = c/q inherits that relative error: 3.1e-8 · 1e-3 ≈ 3.1e-11. Together at most
  // about 9e-11; 2e-10 allows about twice that, while a wrong formula misses 1e-3 entirely.
  constexpr double near_surface_error = 2e-10;
  const Sphere sphere{Point{0, 0, 0}, 1e6};
  const auto t = sphere.intersect(Ray{Point{0, 1e6 + 1e-3, 0}, Vector{0, -1, 0}}, 0.0, infinity);
  REQUIRE(t);
  CHECK_THAT(*t, WithinAbs(1e-3, near_surface_error));
}

TEST_CASE("NaN in a ray never gives a sphere hit", "[a3][sphere]") {
  // Every comparison with NaN is false, so only a test written as tmin < t && t < tmax rejects
  // a NaN t; t <= tmin || t >= tmax would let it through.
  const Sphere sphere = unit_sphere();
  CHECK_FALSE(sphere.intersect(Ray{Point{not_a_number, 0, -5}, Vector{0, 0, 1}}, 0.0, infinity));
  CHECK_FALSE(sphere.intersect(Ray{Point{0, 0, -5}, Vector{0, not_a_number, 1}}, 0.0, infinity));
  CHECK_FALSE(sphere.intersect(Ray{Point{0, 0, -5}, Vector{0, 0, 1}}, not_a_number, infinity));
  CHECK_FALSE(sphere.intersect(Ray{Point{0, 0, -5}, Vector{0, 0, 1}}, 0.0, not_a_number));
}

TEST_CASE("A ray from infinitely far away never gives a sphere hit", "[a3][sphere]") {
  // O' has an infinite component: b and c are infinite or NaN, and so is any t.
  const Sphere sphere = unit_sphere();
  CHECK_FALSE(sphere.intersect(Ray{Point{0, 0, -infinity}, Vector{0, 0, 1}}, 0.0, infinity));
  CHECK_FALSE(sphere.intersect(Ray{Point{infinity, 0, -5}, Vector{0, 0, 1}}, 0.0, infinity));
}

TEST_CASE("A ray with a zero direction never hits a sphere", "[a3][sphere]") {
  // a = V·V = 0: the quadratic has no t to solve for (0/0 in the formula), even from inside.
  const Sphere sphere = unit_sphere();
  CHECK_FALSE(sphere.intersect(Ray{Point{0, 0, -5}, Vector{0, 0, 0}}, 0.0, infinity));
  CHECK_FALSE(sphere.intersect(Ray{Point{0, 0, 0}, Vector{0, 0, 0}}, 0.0, infinity));
}

TEST_CASE("A sphere's normal points outward with length 1", "[a3][sphere]") {
  // C = (1, 2, 3), r = 2: (P − C)/r at three points of the surface, each 2 from C.
  const Sphere sphere{Point{1, 2, 3}, 2.0};
  CHECK_THAT(sphere.normal(Point{1, 2, 5}), vector_near({0, 0, 1}));
  CHECK_THAT(sphere.normal(Point{3, 2, 3}), vector_near({1, 0, 0}));
  CHECK_THAT(sphere.normal(Point{1, 0, 3}), vector_near({0, -1, 0}));
  // (1 + 1.2, 2 + 1.6, 3) is 2·(0.6, 0.8, 0) from C; 2.2 and 3.6 are not exact in binary.
  const Vector n = sphere.normal(Point{2.2, 3.6, 3});
  CHECK_THAT(n, vector_near({0.6, 0.8, 0}, rounding));
  CHECK_THAT(length(n), WithinRel(1.0, rounding));
}

TEST_CASE("Huge and tiny spheres have unit normals", "[a3][sphere]") {
  // Dividing by r, not by 1, is what makes these unit vectors.
  CHECK_THAT(Sphere(Point{0, 0, 0}, 1e6).normal(Point{0, 1e6, 0}), vector_near({0, 1, 0}));
  CHECK_THAT(Sphere(Point{0, 0, 0}, 1e-4).normal(Point{-1e-4, 0, 0}), vector_near({-1, 0, 0}));
}

TEST_CASE("The normal where a ray enters a sphere faces back along the ray", "[a3][sphere]") {
  // The first case's hit: t = 4 from (0, 0, −5), at (0, 0, −1), where the normal is (0, 0, −1).
  const Ray ray{Point{0, 0, -5}, Vector{0, 0, 1}};
  const Sphere sphere = unit_sphere();
  const auto t = sphere.intersect(ray, 0.0, infinity);
  REQUIRE(t == 4.0);
  const Vector n = sphere.normal(ray.at(*t));
  CHECK_THAT(n, vector_near({0, 0, -1}));
  CHECK(dot(n, ray.direction()) < 0.0);
}
