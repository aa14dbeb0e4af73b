#pragma once
/// \file
/// \brief Image: a width × height grid of Pixels, row 0 at the top.

#include <cstddef>
#include <vector>

#include "raylab/color.h"
#include "raylab/pixel.h"

namespace raylab {

/**
 * \brief A 2D array of \ref Pixel "Pixels" (lecture slides 13–15).
 *
 * Coordinates are raster coordinates: x grows to the right and **row 0 is the top of the
 * image**, as in image files and on screens. World coordinates have y pointing up, so the two
 * are upside down with respect to each other (slide 15). The flip happens in exactly one place,
 * the camera; everything that touches an Image works in raster coordinates.
 *
 * Pixels are stored row by row, top row first, which is the order of a PPM raster.
 */
class Image {
 public:
  /// An empty image, 0 × 0.
  Image() = default;

  /**
   * \brief A \p width × \p height image, every pixel black.
   * \param width
   *     number of columns; must be at least 1.
   * \param height
   *     number of rows; must be at least 1.
   * \throws std::invalid_argument when either size is below 1.
   */
  Image(int width, int height);

  /// Number of columns.
  int width() const { return width_; }
  /// Number of rows.
  int height() const { return height_; }

  /// The pixel in column \p x of row \p y (row 0 is the top); throws std::out_of_range outside.
  Pixel& at(int x, int y);
  /// The pixel in column \p x of row \p y (row 0 is the top); throws std::out_of_range outside.
  const Pixel& at(int x, int y) const;

  /**
   * \brief Sets the pixel at (\p x, \p y) from a Color by \ref to_pixel (scale and clamp).
   *
   * A colour with a NaN channel becomes \ref nan_marker and is counted in \ref nan_count.
   */
  void set(int x, int y, const Color& color);

  /// How many pixels \ref set has turned into \ref nan_marker because their colour had a NaN.
  std::size_t nan_count() const { return nan_count_; }

  /// All pixels, row by row from the top row, each row from left to right.
  const std::vector<Pixel>& pixels() const { return pixels_; }

  /// Two images are equal when they have the same size and the same pixels.
  friend bool operator==(const Image& a, const Image& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && a.pixels_ == b.pixels_;
  }
  /// Two images differ in size or in at least one pixel.
  friend bool operator!=(const Image& a, const Image& b) { return !(a == b); }

 private:
  std::size_t index(int x, int y) const;

  int width_ = 0;
  int height_ = 0;
  std::vector<Pixel> pixels_;
  std::size_t nan_count_ = 0;
};

}  // namespace raylab
