#pragma once
/// \file
/// \brief Camera: an orthonormal basis from eye, look_at and up, and one ray per pixel centre.

#include "raylab/point.h"
#include "raylab/ray.h"
#include "raylab/scene.h"
#include "raylab/vector.h"

namespace raylab {

/**
 * \brief A pinhole camera: turns raster pixel coordinates into rays from the eye.
 *
 * The basis is built with the student's own \ref cross and \ref normalize (assignment a1), so a
 * `direction` image with no objects tests exactly those and the Point/Vector operators:
 *
 *     w = normalize(eye − look_at)     points backwards, out of the screen
 *     u = normalize(cross(up, w))      points right
 *     v = cross(w, u)                  points up on the screen (unit: w ⟂ u, both unit)
 *
 * It is right-handed (u × v = w), and the camera looks along −w. The image plane sits at
 * distance 1 in front of the eye; its half-height is tan(fov / 2) and its half-width that times
 * width / height, so pixels are square.
 *
 * **World y is up, raster row 0 is the top** (slide 15). \ref ray_through is the one place in
 * raylab where the two meet and the vertical axis flips; nothing else knows about it.
 */
class Camera {
 public:
  /**
   * \brief The camera of \p settings for an image of \p image's size.
   *
   * The settings must be checked (as \ref load_scene checks them): eye ≠ look_at, up not
   * parallel to the view direction, 0 < fov < 180.
   * \throws NotImplemented when a student function it uses is still a stub.
   */
  Camera(const CameraSettings& settings, const ImageSettings& image);

  /**
   * \brief The ray from the eye through the centre of pixel (\p x, \p y), in raster coordinates
   * (column \p x from the left, row \p y from the **top**). The direction has length 1.
   */
  Ray ray_through(int x, int y) const;

  /// The eye, where every ray starts.
  const Point& eye() const { return eye_; }
  /// u: unit, to the right on the screen.
  const Vector& right() const { return u_; }
  /// v: unit, up on the screen.
  const Vector& up() const { return v_; }
  /// w: unit, from look_at toward the eye (the camera looks along −w).
  const Vector& backward() const { return w_; }

 private:
  Point eye_;
  Vector u_;
  Vector v_;
  Vector w_;
  double half_width_;
  double half_height_;
  int width_;
  int height_;
};

}  // namespace raylab
