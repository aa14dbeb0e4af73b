#include "raylab/image.h"

#include <limits>
#include <stdexcept>

#include <catch2/catch.hpp>

using raylab::Color;
using raylab::Image;
using raylab::Pixel;

TEST_CASE("A new image is black and has the size asked for", "[image]") {
  const Image image(4, 3);
  CHECK(image.width() == 4);
  CHECK(image.height() == 3);
  CHECK(image.pixels().size() == 12);
  for (const Pixel& p : image.pixels()) {
    CHECK(p == Pixel{0, 0, 0});
  }
}

TEST_CASE("Image sizes below 1 are refused", "[image]") {
  CHECK_THROWS_AS(Image(0, 3), std::invalid_argument);
  CHECK_THROWS_AS(Image(3, -1), std::invalid_argument);
}

TEST_CASE("Pixels are stored row by row with row 0 at the top", "[image]") {
  Image image(3, 2);
  image.at(2, 0) = Pixel{1, 2, 3};  // top row, right end
  image.at(0, 1) = Pixel{4, 5, 6};  // bottom row, left end
  CHECK(image.pixels()[2] == Pixel{1, 2, 3});
  CHECK(image.pixels()[3] == Pixel{4, 5, 6});
}

TEST_CASE("Pixels outside the image are refused", "[image]") {
  Image image(3, 2);
  CHECK_THROWS_AS(image.at(3, 0), std::out_of_range);
  CHECK_THROWS_AS(image.at(0, 2), std::out_of_range);
  CHECK_THROWS_AS(image.at(-1, 0), std::out_of_range);
}

TEST_CASE("set converts by scale and clamp and counts NaN colours", "[image]") {
  Image image(2, 1);
  image.set(0, 0, Color{1.0f, 0.5f, -1.0f});
  image.set(1, 0, Color{std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f});
  CHECK(image.at(0, 0) == Pixel{255, 128, 0});
  CHECK(image.at(1, 0) == raylab::nan_marker);
  CHECK(image.nan_count() == 1);
}
