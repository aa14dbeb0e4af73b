#include "raylab/pixel.h"

#include <algorithm>
#include <cmath>

namespace raylab {

std::uint8_t to_byte(float value) {
  const double clamped = std::clamp(static_cast<double>(value), 0.0, 1.0);
  return static_cast<std::uint8_t>(std::floor(clamped * 255.0 + 0.5));
}

bool has_nan(const Color& c) { return std::isnan(c.r) || std::isnan(c.g) || std::isnan(c.b); }

Pixel to_pixel(const Color& c) {
  if (has_nan(c)) {
    return nan_marker;
  }
  return {to_byte(c.r), to_byte(c.g), to_byte(c.b)};
}

}  // namespace raylab
