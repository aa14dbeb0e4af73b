// Public tests of assignment 2: the parametric ray P(t) = O + tV (raylab/ray.h, slides 6–8).
// The inputs are small integers and binary fractions, so O + tV is exact and compared exactly,
// except in the last case.

#include "raylab/ray.h"

#include <catch2/catch.hpp>

#include "raylab/point.h"
#include "raylab/vector.h"
#include "testing/unit_test_support.h"

using raylab::Point;
using raylab::Ray;
using raylab::Vector;
using raylab::testing::point_near;

TEST_CASE("A ray is at its origin at t = 0", "[a2][ray]") {
  const Ray ray{Point{1, 2, 3}, Vector{0, 0, 2}};
  CHECK_THAT(ray.at(0.0), point_near({1, 2, 3}));
}

TEST_CASE("A ray moves one direction vector per unit of t", "[a2][ray]") {
  const Ray ray{Point{1, 2, 3}, Vector{0, 0, 2}};
  // (1, 2, 3 + 1·2) and (1, 2, 3 + 2.5·2)
  CHECK_THAT(ray.at(1.0), point_near({1, 2, 5}));
  CHECK_THAT(ray.at(2.5), point_near({1, 2, 8}));
}

TEST_CASE("Negative t lies behind the ray's origin", "[a2][ray]") {
  const Ray ray{Point{1, 2, 3}, Vector{0, 0, 2}};
  // 3 + (−1)·2 = 1
  CHECK_THAT(ray.at(-1.0), point_near({1, 2, 1}));
}

TEST_CASE("With a direction of length 5, t = 1 is 5 units from the origin", "[a2][ray]") {
  // |(3, 4, 0)| = 5
  const Ray ray{Point{0, 0, 0}, Vector{3, 4, 0}};
  CHECK_THAT(ray.at(1.0), point_near({3, 4, 0}));
  CHECK_THAT(ray.at(0.5), point_near({1.5, 2, 0}));
}

TEST_CASE("A very long direction with a very small t gives an ordinary point", "[a2][ray]") {
  // 1e200 and 1e-200 are not exact doubles: their product is 1 within a few units in the last
  // place (2.2e-16 each), so 1e-15 is a generous bound that no wrong formula meets.
  constexpr double rounding = 1e-15;
  const Ray ray{Point{1, 0, 0}, Vector{1e200, 0, 0}};
  CHECK_THAT(ray.at(1e-200), point_near({2, 0, 0}, rounding));
}
