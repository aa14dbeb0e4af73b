// Public tests of assignment 2: planes, their signed value and ray-plane intersection
// (raylab/plane.h, slides 9–10 and 17–22).
//
// Most planes and rays below have small integer coefficients, for which N·O, N·V and the
// quotient t = −(d + N·O)/(N·V) are exact in double; those are compared exactly. Each expected
// t is worked out in the comment beside it.

#include "raylab/plane.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "raylab/point.h"
#include "raylab/ray.h"
#include "raylab/vector.h"
#include "testing/unit_test_support.h"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using raylab::Plane;
using raylab::Point;
using raylab::Ray;
using raylab::Vector;
using raylab::testing::infinity;
using raylab::testing::not_a_number;
using raylab::testing::rounding;
using raylab::testing::vector_near;

namespace {

/// The plane z = 2 with unit normal (0, 0, 1): 0x + 0y + 1z − 2 = 0. A function, not a global
/// constant: a global would be built before main and, with a stub constructor, throw there.
Plane z_equals_2() { return Plane{0, 0, 1, -2}; }

/// The sign of x: −1, 0 or +1.
int sign(double x) { return (x > 0.0) - (x < 0.0); }

}  // namespace

TEST_CASE("A plane through a point keeps its normal and gets d = -N.P", "[a2][plane]") {
  // N = (0, 0, 2), P = (1, 2, 3): d = −(0·1 + 0·2 + 2·3) = −6. The normal is not normalized.
  const Plane plane{Vector{0, 0, 2}, Point{1, 2, 3}};
  CHECK_THAT(plane.normal(), vector_near({0, 0, 2}));
  CHECK(plane.d() == -6.0);
}

TEST_CASE("A plane from a, b, c, d keeps them as given", "[a2][plane]") {
  const Plane plane{1, -2, 3, 4};
  CHECK_THAT(plane.normal(), vector_near({1, -2, 3}));
  CHECK(plane.d() == 4.0);
}

TEST_CASE("Both ways of making a plane give the same plane", "[a2][plane]") {
  // Normal (1, 2, 2) through (1, 0, 1): d = −(1 + 0 + 2) = −3, the plane x + 2y + 2z − 3 = 0.
  const Plane plane{Vector{1, 2, 2}, Point{1, 0, 1}};
  CHECK_THAT(plane.normal(), vector_near({1, 2, 2}));
  CHECK(plane.d() == -3.0);
}

TEST_CASE("A plane with a zero normal is refused", "[a2][plane]") {
  // a = b = c = 0 is no plane (slide 10); -0.0 is zero too.
  CHECK_THROWS_AS(Plane(0, 0, 0, 1), std::invalid_argument);
  CHECK_THROWS_AS(Plane(0, 0, 0, 0), std::invalid_argument);
  CHECK_THROWS_AS(Plane(-0.0, 0, -0.0, 5), std::invalid_argument);
  CHECK_THROWS_AS(Plane(Vector{0, 0, 0}, Point{1, 2, 3}), std::invalid_argument);
}

TEST_CASE("evaluate is zero on the plane, positive on the normal's side, negative behind",
          "[a2][plane]") {
  // z = 2: evaluate(P) = Pz − 2.
  CHECK(z_equals_2().evaluate(Point{5, -3, 2}) == 0.0);
  CHECK(z_equals_2().evaluate(Point{0, 0, 3}) == 1.0);
  CHECK(z_equals_2().evaluate(Point{0, 0, 0}) == -2.0);
}

TEST_CASE("evaluate is the distance from the plane times the normal's length", "[a2][plane]") {
  // 2z − 4 = 0 is the plane z = 2 with |N| = 2; (0, 0, 5) is 3 above it: 2·5 − 4 = 6 = 3·2.
  const Plane plane{0, 0, 2, -4};
  CHECK(plane.evaluate(Point{0, 0, 5}) == 6.0);
  CHECK(plane.evaluate(Point{7, 7, 1}) == -2.0);
}

TEST_CASE("Scaling a, b, c, d by a positive number gives the same plane", "[a2][plane]") {
  // x + 2y + 2z − 3 = 0 and 2.5 times it (slide 10).
  const Plane plane{1, 2, 2, -3};
  const Plane scaled{2.5, 5, 5, -7.5};
  // Below (−3 and −7.5), above (1 + 2 + 2 − 3 = 2 and 5) and on the plane (1 + 2 − 3 = 0).
  for (const Point& p : {Point{0, 0, 0}, Point{1, 1, 1}, Point{1, 0, 1}}) {
    CAPTURE(p);
    CHECK(sign(scaled.evaluate(p)) == sign(plane.evaluate(p)));
  }
  // Along +z from the origin: t = −(−3 + 0)/2 = 1.5 and −(−7.5 + 0)/5 = 1.5.
  const Ray ray{Point{0, 0, 0}, Vector{0, 0, 1}};
  CHECK(plane.intersect(ray, 0.0, infinity) == 1.5);
  CHECK(scaled.intersect(ray, 0.0, infinity) == 1.5);
}

TEST_CASE("Scaling a, b, c, d by a negative number flips the normal, not the plane",
          "[a2][plane]") {
  const Plane plane{1, 2, 2, -3};
  const Plane flipped{-2, -4, -4, 6};
  CHECK_THAT(flipped.normal(), vector_near({-2, -4, -4}));
  // The sides swap (−3 becomes 6, 2 becomes −4); the plane itself stays (0 stays 0).
  for (const Point& p : {Point{0, 0, 0}, Point{1, 1, 1}, Point{1, 0, 1}}) {
    CAPTURE(p);
    CHECK(sign(flipped.evaluate(p)) == -sign(plane.evaluate(p)));
  }
  // The same hit: t = −(6 + 0)/(−4) = 1.5.
  const Ray ray{Point{0, 0, 0}, Vector{0, 0, 1}};
  CHECK(flipped.intersect(ray, 0.0, infinity) == 1.5);
}

TEST_CASE("A ray straight at a plane hits it", "[a2][plane]") {
  // From the origin along +z to z = 2: t = −(−2 + 0)/1 = 2.
  CHECK(z_equals_2().intersect(Ray{Point{0, 0, 0}, Vector{0, 0, 1}}, 0.0, infinity) == 2.0);
  // From below along −z (against the normal) works the same: O = (0, 0, 7), t = −(−2 + 7)/(−1) = 5.
  CHECK(z_equals_2().intersect(Ray{Point{0, 0, 7}, Vector{0, 0, -1}}, 0.0, infinity) == 5.0);
}

TEST_CASE("An oblique ray hits a plane where its point satisfies the plane equation",
          "[a2][plane]") {
  // O = (1, 1, 0), V = (1, 0, 1): t = −(−2 + 0)/1 = 2, at (3, 1, 2).
  const Ray ray{Point{1, 1, 0}, Vector{1, 0, 1}};
  const auto t = z_equals_2().intersect(ray, 0.0, infinity);
  REQUIRE(t == 2.0);
  CHECK(z_equals_2().evaluate(ray.at(*t)) == 0.0);
}

TEST_CASE("A plane from non-normalized a, b, c, d gives the same t", "[a2][plane]") {
  // 10z − 20 = 0 is z = 2: t = −(−20 + 0)/10 = 2.
  const Plane plane{0, 0, 10, -20};
  CHECK(plane.intersect(Ray{Point{0, 0, 0}, Vector{0, 0, 1}}, 0.0, infinity) == 2.0);
}

TEST_CASE("A longer ray direction gives a proportionally smaller t", "[a2][plane]") {
  // V = (0, 0, 4): t = −(−2 + 0)/4 = 0.5, the same point (0, 0, 2).
  CHECK(z_equals_2().intersect(Ray{Point{0, 0, 0}, Vector{0, 0, 4}}, 0.0, infinity) == 0.5);
}

TEST_CASE("A plane behind the ray is not hit", "[a2][plane]") {
  // O = (0, 0, 5) going up: t = −(−2 + 5)/1 = −3 < 0, behind the origin.
  const Ray ray{Point{0, 0, 5}, Vector{0, 0, 1}};
  CHECK_FALSE(z_equals_2().intersect(ray, 0.0, infinity));
  // With no lower limit the same plane is found at t = −3.
  CHECK(z_equals_2().intersect(ray, -infinity, infinity) == -3.0);
}

TEST_CASE("A ray parallel to a plane misses it", "[a2][plane]") {
  // N·V = 0: the ray at height 0 never reaches z = 2.
  CHECK_FALSE(z_equals_2().intersect(Ray{Point{0, 0, 0}, Vector{1, 1, 0}}, 0.0, infinity));
}

TEST_CASE("A ray lying inside a plane reports no hit", "[a2][plane]") {
  // N·V = 0 and d + N·O = 0: every t solves the equation, and t = 0/0 means nothing.
  CHECK_FALSE(z_equals_2().intersect(Ray{Point{0, 0, 2}, Vector{1, 0, 0}}, 0.0, infinity));
}

TEST_CASE("A ray starting on a plane does not hit it again at t = 0", "[a2][plane]") {
  // O = (0, 0, 2) on the plane: t = −(−2 + 2)/1 = 0, which (tmin, tmax) = (0, inf) leaves out,
  // so a ray leaving a surface does not hit that surface where it starts.
  const Ray ray{Point{0, 0, 2}, Vector{0, 0, 1}};
  CHECK_FALSE(z_equals_2().intersect(ray, 0.0, infinity));
  // t = 0 is found once the interval contains it.
  CHECK(z_equals_2().intersect(ray, -1.0, infinity) == 0.0);
}

TEST_CASE("A plane hit must lie strictly between tmin and tmax", "[a2][plane]") {
  // The hit is at t = 2 (see "A ray straight at a plane hits it").
  const Ray ray{Point{0, 0, 0}, Vector{0, 0, 1}};
  CHECK_FALSE(z_equals_2().intersect(ray, 0.0, 1.5));
  CHECK_FALSE(z_equals_2().intersect(ray, 0.0, 2.0));
  CHECK_FALSE(z_equals_2().intersect(ray, 2.0, infinity));
  CHECK(z_equals_2().intersect(ray, 0.0, 2.5) == 2.0);
}

TEST_CASE("A nearly parallel ray still hits, whatever the length of its direction", "[a2][plane]") {
  // V at an angle of about 1e-9 radians to the plane, well above parallel_tolerance (1e-12):
  // t = −(−2 + 0)/1e-9 = 2e9. The parallel test is relative, so a direction a million times
  // shorter (N·V = 1e-15, which an absolute test like |N·V| < 1e-12 would call parallel) still
  // hits, at a t a million times larger.
  const auto t = z_equals_2().intersect(Ray{Point{0, 0, 0}, Vector{1, 0, 1e-9}}, 0.0, infinity);
  REQUIRE(t);
  CHECK_THAT(*t, WithinRel(2e9, rounding));
  const auto t_short =
      z_equals_2().intersect(Ray{Point{0, 0, 0}, Vector{1e-6, 0, 1e-15}}, 0.0, infinity);
  REQUIRE(t_short);
  CHECK_THAT(*t_short, WithinRel(2e15, rounding));
  // The same with a plane whose a, b, c, d are a million times smaller: 1e-6 z − 2e-6 = 0.
  const Plane tiny_plane{0, 0, 1e-6, -2e-6};
  const auto t_small = tiny_plane.intersect(Ray{Point{0, 0, 0}, Vector{1, 0, 1e-9}}, 0.0, infinity);
  REQUIRE(t_small);
  CHECK_THAT(*t_small, WithinRel(2e9, rounding));
}

TEST_CASE("A ray closer to parallel than parallel_tolerance counts as parallel", "[a2][plane]") {
  // An angle of 1e-14 radians is below raylab::parallel_tolerance = 1e-12: no hit, although
  // t = 2e14 would solve the equation, and whatever the lengths of V and N.
  CHECK_FALSE(z_equals_2().intersect(Ray{Point{0, 0, 0}, Vector{1, 0, 1e-14}}, 0.0, infinity));
  CHECK_FALSE(z_equals_2().intersect(Ray{Point{0, 0, 0}, Vector{1e6, 0, 1e-8}}, 0.0, infinity));
  const Plane large_plane{0, 0, 1e6, -2e6};
  CHECK_FALSE(large_plane.intersect(Ray{Point{0, 0, 0}, Vector{1, 0, 1e-14}}, 0.0, infinity));
}

TEST_CASE("NaN in a ray never gives a plane hit", "[a2][plane]") {
  CHECK_FALSE(
      z_equals_2().intersect(Ray{Point{not_a_number, 0, 0}, Vector{0, 0, 1}}, 0.0, infinity));
  CHECK_FALSE(
      z_equals_2().intersect(Ray{Point{0, 0, 0}, Vector{0, not_a_number, 1}}, 0.0, infinity));
  CHECK_FALSE(z_equals_2().intersect(Ray{Point{0, 0, 0}, Vector{0, 0, 1}}, not_a_number, infinity));
}

TEST_CASE("Planes far from the origin are hit accurately", "[a2][plane]") {
  // z = 1e6 from the origin: t = −(−1e6 + 0)/1 = 1e6, exact in double.
  const Plane far_plane{0, 0, 1, -1e6};
  CHECK(far_plane.intersect(Ray{Point{0, 0, 0}, Vector{0, 0, 1}}, 0.0, infinity) == 1e6);
  // From 1e-3 above it, looking down: t = −(−1e6 + (1e6 + 1e-3))/(−1) ≈ 1e-3. 1e6 + 1e-3 rounds
  // to the nearest double, at most 2^-34 ≈ 5.8e-11 away, and the subtraction is then exact, so
  // |t − 1e-3| ≤ 5.8e-11; the tolerance allows twice that.
  constexpr double near_surface = 1.2e-10;
  const auto t = far_plane.intersect(Ray{Point{0, 0, 1e6 + 1e-3}, Vector{0, 0, -1}}, 0.0, infinity);
  REQUIRE(t);
  CHECK_THAT(*t, WithinAbs(1e-3, near_surface));
}
