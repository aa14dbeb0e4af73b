#include "raylab/camera.h"

#include <cmath>

namespace raylab {

namespace {
/// π, for degrees to radians (std::numbers::pi is C++20).
constexpr double pi = 3.14159265358979323846;
}  // namespace

Camera::Camera(const CameraSettings& settings, const ImageSettings& image)
    : eye_(settings.eye),
      w_(normalize(settings.eye - settings.look_at)),
      half_height_(std::tan(settings.fov_degrees * pi / 360.0)),  // tan(fov / 2), fov in degrees
      width_(image.width),
      height_(image.height) {
  u_ = normalize(cross(settings.up, w_));
  v_ = cross(w_, u_);
  half_width_ = half_height_ * static_cast<double>(width_) / static_cast<double>(height_);
}

Ray Camera::ray_through(int x, int y) const {
  // Pixel centres: (x + 0.5, y + 0.5) in raster units, mapped to [-1, 1] across the image.
  const double across = (2.0 * (static_cast<double>(x) + 0.5) / static_cast<double>(width_)) - 1.0;
  // THE flip (slide 15): raster row 0 is the top of the image, but world y (and v) point up.
  // So row 0 maps to +1 (the top edge, along +v) and the last row to −1. Nowhere else in raylab
  // turns the image upside down; the renderer and Image work in raster coordinates throughout.
  const double upward = 1.0 - (2.0 * (static_cast<double>(y) + 0.5) / static_cast<double>(height_));
  const Vector direction = u_ * (across * half_width_) + v_ * (upward * half_height_) - w_;
  return Ray(eye_, normalize(direction));
}

}  // namespace raylab
