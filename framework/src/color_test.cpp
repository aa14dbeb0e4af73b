#include "raylab/color.h"

#include <type_traits>
#include <utility>

#include <catch2/catch.hpp>

namespace {

using raylab::Color;

// Detection idiom: true when `a OP b` compiles. Used to prove the operators slide 12 advises
// against are really missing, so nobody adds them by accident.
template <typename A, typename B, typename = void>
struct can_divide : std::false_type {};
template <typename A, typename B>
struct can_divide<A, B, std::void_t<decltype(std::declval<A>() / std::declval<B>())>> : std::true_type {};

template <typename A, typename B, typename = void>
struct can_add : std::false_type {};
template <typename A, typename B>
struct can_add<A, B, std::void_t<decltype(std::declval<A>() + std::declval<B>())>> : std::true_type {};

template <typename A, typename B, typename = void>
struct can_compare : std::false_type {};
template <typename A, typename B>
struct can_compare<A, B, std::void_t<decltype(std::declval<A>() == std::declval<B>())>> : std::true_type {};

template <typename A, typename = void>
struct can_negate : std::false_type {};
template <typename A>
struct can_negate<A, std::void_t<decltype(-std::declval<A>())>> : std::true_type {};

template <typename A, typename B, typename = void>
struct can_add_assign : std::false_type {};
template <typename A, typename B>
struct can_add_assign<A, B, std::void_t<decltype(std::declval<A&>() += std::declval<B>())>> : std::true_type {};

bool same(const Color& a, const Color& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

}  // namespace

TEST_CASE("Color has the four operators of slide 12", "[color]") {
  const Color a{0.25f, 0.5f, 1.0f};
  const Color b{0.5f, 0.25f, 0.125f};
  // Every value is a power of two or a small sum of them, so the results are exact in float.
  CHECK(same(a + b, Color{0.75f, 0.75f, 1.125f}));
  CHECK(same(a - b, Color{-0.25f, 0.25f, 0.875f}));
  CHECK(same(a * b, Color{0.125f, 0.125f, 0.125f}));
  CHECK(same(a * 2.0f, Color{0.5f, 1.0f, 2.0f}));
  CHECK(same(2.0f * a, a * 2.0f));
}

TEST_CASE("Color has no operators beyond those of slide 12", "[color]") {
  STATIC_REQUIRE_FALSE(can_divide<Color, float>::value);
  STATIC_REQUIRE_FALSE(can_divide<Color, Color>::value);
  STATIC_REQUIRE_FALSE(can_add<Color, float>::value);
  STATIC_REQUIRE_FALSE(can_add<float, Color>::value);
  STATIC_REQUIRE_FALSE(can_negate<Color>::value);
  STATIC_REQUIRE_FALSE(can_compare<Color, Color>::value);
  STATIC_REQUIRE_FALSE(can_add_assign<Color, Color>::value);
  // The allowed ones are detected, so the detectors themselves work.
  STATIC_REQUIRE(can_add<Color, Color>::value);
}

TEST_CASE("Color is float RGB, defaulting to black", "[color]") {
  STATIC_REQUIRE(std::is_same_v<decltype(Color{}.r), float>);
  CHECK(same(Color{}, Color{0.0f, 0.0f, 0.0f}));
}
