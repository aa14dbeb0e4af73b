#include "raylab/image.h"

#include <stdexcept>
#include <string>

namespace raylab {

Image::Image(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1) {
    throw std::invalid_argument("Image size " + std::to_string(width) + " x " +
                                std::to_string(height) + " is invalid: both must be at least 1");
  }
  pixels_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
}

std::size_t Image::index(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) {
    throw std::out_of_range("pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                            ") is outside the " + std::to_string(width_) + " x " +
                            std::to_string(height_) + " image");
  }
  return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
         static_cast<std::size_t>(x);
}

Pixel& Image::at(int x, int y) { return pixels_[index(x, y)]; }

const Pixel& Image::at(int x, int y) const { return pixels_[index(x, y)]; }

void Image::set(int x, int y, const Color& color) {
  Pixel& pixel = at(x, y);
  if (has_nan(color)) {
    ++nan_count_;
  }
  pixel = to_pixel(color);
}

}  // namespace raylab
