// Public tests of assignment 1: the Vector operations (raylab/vector.h, slides 3–5).
//
// Most inputs are small integers, whose sums, products and differences are exact in double, so
// those results are compared exactly. Square roots and divisions round; they are compared with
// the tolerance below.

#include "raylab/vector.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "testing/unit_test_support.h"

using Catch::Matchers::WithinRel;
using raylab::Vector;
using raylab::testing::infinity;
using raylab::testing::not_a_number;
using raylab::testing::rounding;
using raylab::testing::vector_near;


TEST_CASE("Adding and subtracting vectors works component by component", "[a1][vector]") {
  const Vector a{1, 2, 3};
  const Vector b{4, -5, 6};
  // (1 + 4, 2 − 5, 3 + 6) and (1 − 4, 2 + 5, 3 − 6)
  CHECK_THAT(a + b, vector_near({5, -3, 9}));
  CHECK_THAT(a - b, vector_near({-3, 7, -3}));
  CHECK_THAT(b + a, vector_near({5, -3, 9}));
}

TEST_CASE("Negating a vector reverses it", "[a1][vector]") {
  const Vector v{1, -2, 3};
  CHECK_THAT(-v, vector_near({-1, 2, -3}));
  CHECK_THAT(v + (-v), vector_near({0, 0, 0}));
}

TEST_CASE("Scaling a vector works with the number on either side", "[a1][vector]") {
  const Vector v{1, 2, -3};
  CHECK_THAT(v * 2.0, vector_near({2, 4, -6}));
  CHECK_THAT(2.0 * v, vector_near({2, 4, -6}));
  CHECK_THAT(v * -1.0, vector_near(-v));
  CHECK_THAT(0.0 * v, vector_near({0, 0, 0}));
}

TEST_CASE("Dividing a vector by a number divides every component", "[a1][vector]") {
  CHECK_THAT((Vector{2, 4, -6} / 2.0), vector_near({1, 2, -3}));
  // 1/4 = 0.25 is exact in binary.
  CHECK_THAT((Vector{1, 1, 1} / 4.0), vector_near({0.25, 0.25, 0.25}));
}

TEST_CASE("Dividing a vector by zero gives infinities and NaN, as IEEE division does",
          "[a1][vector]") {
  const Vector v = Vector{1, -1, 0} / 0.0;
  CHECK(v.x == infinity);   //  1/0 = +inf
  CHECK(v.y == -infinity);  // -1/0 = -inf
  CHECK(std::isnan(v.z));   //  0/0 = NaN
}

TEST_CASE("The dot product multiplies matching components and adds them", "[a1][vector]") {
  // 1·4 + 2·(−5) + 3·6 = 4 − 10 + 18 = 12
  CHECK(dot(Vector{1, 2, 3}, Vector{4, -5, 6}) == 12.0);
  CHECK(dot(Vector{4, -5, 6}, Vector{1, 2, 3}) == 12.0);
  // Perpendicular vectors have dot product 0.
  CHECK(dot(Vector{1, 0, 0}, Vector{0, 1, 0}) == 0.0);
  CHECK(dot(Vector{2, 1, 0}, Vector{-1, 2, 7}) == 0.0);
}

TEST_CASE("The cross product is right-handed: x times y is z", "[a1][vector]") {
  const Vector x{1, 0, 0};
  const Vector y{0, 1, 0};
  const Vector z{0, 0, 1};
  CHECK_THAT(cross(x, y), vector_near(z));
  CHECK_THAT(cross(y, z), vector_near(x));
  CHECK_THAT(cross(z, x), vector_near(y));
  // Swapping the factors flips the result.
  CHECK_THAT(cross(y, x), vector_near(-z));
}

TEST_CASE("The cross product is perpendicular to both factors", "[a1][vector]") {
  const Vector a{1, 2, 3};
  const Vector b{4, -5, 6};
  // (2·6 − 3·(−5), 3·4 − 1·6, 1·(−5) − 2·4) = (27, 6, −13)
  const Vector c = cross(a, b);
  CHECK_THAT(c, vector_near({27, 6, -13}));
  // a·c = 27 + 12 − 39 = 0 and b·c = 108 − 30 − 78 = 0
  CHECK(dot(a, c) == 0.0);
  CHECK(dot(b, c) == 0.0);
}

TEST_CASE("The cross product of parallel vectors is zero", "[a1][vector]") {
  const Vector a{1, 2, 3};
  CHECK_THAT(cross(a, a), vector_near({0, 0, 0}));
  CHECK_THAT(cross(a, Vector{-2, -4, -6}), vector_near({0, 0, 0}));
}

TEST_CASE("length2 is the squared length and length its square root", "[a1][vector]") {
  // 3² + 4² + 12² = 9 + 16 + 144 = 169 = 13²
  const Vector v{3, 4, 12};
  CHECK(length2(v) == 169.0);
  CHECK_THAT(length(v), WithinRel(13.0, rounding));
  CHECK_THAT(length(-v), WithinRel(13.0, rounding));
}

TEST_CASE("The zero vector has length 0", "[a1][vector]") {
  CHECK(length2(Vector{0, 0, 0}) == 0.0);
  CHECK(length(Vector{0, 0, 0}) == 0.0);
}

TEST_CASE("The length of a very long vector does not overflow", "[a1][vector]") {
  // (1e200)² = 1e400 is beyond the largest double (about 1.8e308), so the squared length is
  // infinite; the length itself, √2·1e200, is an ordinary double and must come out right.
  const Vector v{1e200, -1e200, 0};
  CHECK(length2(v) == infinity);
  CHECK_THAT(length(v), WithinRel(std::sqrt(2.0) * 1e200, rounding));
}

TEST_CASE("The length of a very short vector does not underflow to zero", "[a1][vector]") {
  // (1e-200)² = 1e-400 is below the smallest double, so the squared length underflows to 0;
  // the length √2·1e-200 is an ordinary double and must come out right.
  const Vector v{1e-200, 0, 1e-200};
  CHECK(length2(v) == 0.0);
  CHECK_THAT(length(v), WithinRel(std::sqrt(2.0) * 1e-200, rounding));
}

TEST_CASE("normalize keeps the direction and makes the length 1", "[a1][vector]") {
  // (3, 4, 12) has length 13.
  const Vector n = normalize(Vector{3, 4, 12});
  CHECK_THAT(n, vector_near({3.0 / 13.0, 4.0 / 13.0, 12.0 / 13.0}, rounding));
  CHECK_THAT(length(n), WithinRel(1.0, rounding));
  CHECK_THAT(normalize(Vector{0, -5, 0}), vector_near({0, -1, 0}, rounding));
}

TEST_CASE("normalize works for very long and very short vectors", "[a1][vector]") {
  CHECK_THAT(normalize(Vector{1e200, 0, 0}), vector_near({1, 0, 0}, rounding));
  CHECK_THAT(normalize(Vector{0, -1e-200, 0}), vector_near({0, -1, 0}, rounding));
  // √2/2 in x and z
  const double half_root2 = std::sqrt(0.5);
  CHECK_THAT(normalize(Vector{1e-200, 0, 1e-200}),
             vector_near({half_root2, 0, half_root2}, rounding));
}

TEST_CASE("Normalizing the zero vector gives NaN components", "[a1][vector]") {
  // The zero vector has no direction: 0/0 is NaN in every component (see raylab/vector.h).
  const Vector n = normalize(Vector{0, 0, 0});
  CHECK(std::isnan(n.x));
  CHECK(std::isnan(n.y));
  CHECK(std::isnan(n.z));
}
