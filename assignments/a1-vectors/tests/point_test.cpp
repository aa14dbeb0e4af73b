// Public tests of assignment 1: the Point operations and the affine rules (raylab/point.h,
// slides 3–6).
//
// The [types] cases are decided by the compiler: they pass as soon as this file compiles, and a
// broken rule stops the build with the static assertion's text. All inputs are small integers,
// whose sums and differences are exact in double, so results are compared exactly.

#include "raylab/point.h"

#include <catch2/catch.hpp>
#include <type_traits>
#include <utility>

#include "raylab/vector.h"
#include "testing/unit_test_support.h"

using raylab::Point;
using raylab::Vector;
using raylab::testing::point_near;
using raylab::testing::vector_near;

namespace {

/// can_add<A, B>::value: whether `a + b` compiles for an A a and a B b. The detection idiom:
/// the partial specialization is chosen only when the expression in void_t is well-formed.
template <typename A, typename B, typename = void>
struct can_add : std::false_type {};

template <typename A, typename B>
struct can_add<A, B, std::void_t<decltype(std::declval<A>() + std::declval<B>())>>
    : std::true_type {};

}  // namespace

TEST_CASE("Subtracting two points gives a vector", "[a1][point][types]") {
  STATIC_REQUIRE(std::is_same_v<decltype(Point{} - Point{}), Vector>);
}

TEST_CASE("Moving a point by a vector gives a point", "[a1][point][types]") {
  STATIC_REQUIRE(std::is_same_v<decltype(Point{} + Vector{}), Point>);
  STATIC_REQUIRE(std::is_same_v<decltype(Point{} - Vector{}), Point>);
}

TEST_CASE("Two points cannot be added", "[a1][point][types]") {
  // The detector itself works: it sees the operators that exist...
  STATIC_REQUIRE(can_add<Point, Vector>::value);
  STATIC_REQUIRE(can_add<Vector, Vector>::value);
  // ...and Point + Point is not one of them (what would the sum of two places be?).
  STATIC_REQUIRE_FALSE(can_add<Point, Point>::value);
}

TEST_CASE("The difference of two points is the vector from the second to the first",
          "[a1][point]") {
  const Point from{1, 2, 3};
  const Point to{5, 7, 9};
  // (5 − 1, 7 − 2, 9 − 3)
  CHECK_THAT(to - from, vector_near({4, 5, 6}));
  CHECK_THAT(from - to, vector_near({-4, -5, -6}));
  CHECK_THAT(from - from, vector_near({0, 0, 0}));
}

TEST_CASE("A point minus the origin is its position vector", "[a1][point]") {
  CHECK_THAT((Point{1, -2, 3} - Point{}), vector_near({1, -2, 3}));
}

TEST_CASE("Adding a vector to a point moves the point along it", "[a1][point]") {
  // (1 + 4, 2 + 5, 3 + 6)
  CHECK_THAT((Point{1, 2, 3} + Vector{4, 5, 6}), point_near({5, 7, 9}));
  CHECK_THAT((Point{1, 2, 3} + Vector{0, 0, 0}), point_near({1, 2, 3}));
}

TEST_CASE("Subtracting a vector from a point moves the point against it", "[a1][point]") {
  // (5 − 4, 7 − 5, 9 − 6)
  CHECK_THAT((Point{5, 7, 9} - Vector{4, 5, 6}), point_near({1, 2, 3}));
}

TEST_CASE("A point plus the vector to another point arrives at that point", "[a1][point]") {
  // P + (Q − P) = Q: the affine rules fit together.
  const Point p{1, -2, 3};
  const Point q{-4, 8, 0.5};
  CHECK_THAT(p + (q - p), point_near(q));
  CHECK_THAT(q - (q - p), point_near(p));
}
