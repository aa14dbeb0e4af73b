#pragma once
/// \file
/// \brief Pixel: three bytes, and the one rule that turns a Color into a Pixel.

#include <cstdint>

#include "raylab/color.h"

namespace raylab {

/**
 * \brief One pixel of an 8-bit RGB image: three bytes, red, green, blue (lecture slide 13).
 *
 * A Pixel is not a Color: it is what an image file stores, 0..255 per channel, and it is three
 * bytes so that a megapixel image is 3 MB. Make one from a Color with \ref to_pixel.
 */
struct Pixel {
  std::uint8_t r = 0;  ///< red, 0..255
  std::uint8_t g = 0;  ///< green, 0..255
  std::uint8_t b = 0;  ///< blue, 0..255

  /// Two pixels are equal when all three channels are.
  friend constexpr bool operator==(const Pixel& x, const Pixel& y) {
    return x.r == y.r && x.g == y.g && x.b == y.b;
  }
  /// Two pixels differ when any channel does.
  friend constexpr bool operator!=(const Pixel& x, const Pixel& y) { return !(x == y); }
};
static_assert(sizeof(Pixel) == 3, "a Pixel is exactly three bytes");

/// The colour a pixel gets when its Color has a NaN channel: bright magenta, which no ordinary
/// shading produces, so a NaN shows up in the picture instead of hiding as black.
inline constexpr Pixel nan_marker{255, 0, 255};

/**
 * \brief Converts one colour channel to a byte by scale and clamp (slide 13).
 *
 * The rule: clamp \p value to 0..1, multiply by 255, and round to the nearest integer, halves
 * upward: `byte = floor(clamp(value, 0, 1) * 255 + 0.5)`. So 0 → 0, 1 → 255, 0.5 → 128,
 * −3 → 0, 7 → 255, +Inf → 255, −Inf → 0. The arithmetic is done in `double`, so the result does
 * not depend on how the compiler rounds `float` intermediates.
 *
 * \param value
 *     a channel of a Color; must not be NaN (\ref to_pixel handles NaN before calling this).
 */
std::uint8_t to_byte(float value);

/// True when any channel of \p c is NaN.
bool has_nan(const Color& c);

/**
 * \brief Converts a Color to a Pixel: each channel by \ref to_byte, or \ref nan_marker when any
 * channel is NaN (a NaN is never cast to an integer: that would be undefined behaviour).
 *
 * \ref Image::set counts the NaN pixels it writes, so a renderer can report them.
 */
Pixel to_pixel(const Color& c);

}  // namespace raylab
