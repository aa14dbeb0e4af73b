#include "raylab/pixel.h"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

using raylab::Color;
using raylab::Pixel;
using raylab::to_byte;
using raylab::to_pixel;

TEST_CASE("A Pixel is three bytes", "[pixel]") { STATIC_REQUIRE(sizeof(Pixel) == 3); }

TEST_CASE("to_byte scales by 255, clamps to 0..255 and rounds halves upward", "[pixel]") {
  CHECK(to_byte(0.0f) == 0);
  CHECK(to_byte(1.0f) == 255);
  CHECK(to_byte(0.5f) == 128);            // 127.5 rounds up
  CHECK(to_byte(127.0f / 255.0f) == 127);  // exact levels stay where they are
  CHECK(to_byte(1.0f / 255.0f) == 1);
  CHECK(to_byte(0.4f / 255.0f) == 0);     // 0.4 rounds down
  CHECK(to_byte(0.6f / 255.0f) == 1);     // 0.6 rounds up
  CHECK(to_byte(-3.0f) == 0);
  CHECK(to_byte(7.0f) == 255);
  CHECK(to_byte(std::numeric_limits<float>::infinity()) == 255);
  CHECK(to_byte(-std::numeric_limits<float>::infinity()) == 0);
}

TEST_CASE("Every byte survives the trip to a float level and back", "[pixel]") {
  for (int level = 0; level <= 255; ++level) {
    CHECK(to_byte(static_cast<float>(level) / 255.0f) == level);
  }
}

TEST_CASE("A colour with a NaN channel becomes the marker colour", "[pixel]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK(to_pixel(Color{nan, 0.0f, 0.0f}) == raylab::nan_marker);
  CHECK(to_pixel(Color{0.0f, 0.0f, nan}) == raylab::nan_marker);
  CHECK(to_pixel(Color{0.0f, 0.5f, 1.0f}) == Pixel{0, 128, 255});
  CHECK(raylab::has_nan(Color{0.0f, nan, 0.0f}));
  CHECK_FALSE(raylab::has_nan(Color{0.0f, std::numeric_limits<float>::infinity(), 0.0f}));
}
