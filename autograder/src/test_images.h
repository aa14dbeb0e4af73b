#pragma once
/// \file
/// \brief Test images drawn in code, shared by the comparison's tests and `raylab diff`'s.

#include <array>
#include <functional>

#include <OpenImageIO/imagebuf.h>

namespace raylab::test {

/// A colour in levels of 255 (fractions allowed, for antialiased edges).
using Levels = std::array<double, 3>;

/// An image of \p width × \p height whose pixel (x, y) is \p colour(x, y), stored as \p format
/// (8-bit by default, what a PNG or PPM reads as, so levels round to the nearest integer).
inline OIIO::ImageBuf make_image(int width, int height,
                                 const std::function<Levels(int, int)>& colour,
                                 OIIO::TypeDesc format = OIIO::TypeDesc::UINT8) {
  OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 3, format));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Levels value = colour(x, y);
      const std::array<float, 3> sample{static_cast<float>(value[0] / 255.0),
                                        static_cast<float>(value[1] / 255.0),
                                        static_cast<float>(value[2] / 255.0)};
      image.setpixel(x, y, sample.data(), 3);
    }
  }
  return image;
}

/// A picture that no flip, flop or red/blue swap leaves unchanged: red grows downwards, blue
/// to the right, and a bright box sits in the upper left. Meant for 64 × 64 images.
inline Levels asymmetric(int x, int y) {
  const bool in_box = x >= 8 && x < 24 && y >= 6 && y < 18;
  if (in_box) {
    return Levels{250.0, 250.0, 120.0};
  }
  return Levels{20.0 + 3.0 * y, 90.0, 20.0 + 3.0 * x};
}

}  // namespace raylab::test
