#pragma once
/// \file
/// \brief The renderer: one ray per pixel centre, the nearest hit, shading, on many threads.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <vector>

#include "raylab/camera.h"
#include "raylab/color.h"
#include "raylab/image.h"
#include "raylab/ray.h"
#include "raylab/scene.h"
#include "raylab/surface.h"

namespace raylab {

/**
 * \brief The start of the interval (tmin, +∞) in which primary rays look for hits: 0, exactly.
 *
 * The interval is open: a hit at t = 0 (the eye itself lying on a surface) does not count.
 * Camera rays start at the eye, which is on no surface in general, so nothing needs to be
 * skipped past (an epsilon matters for secondary rays leaving a surface, which this course does
 * not shoot yet). A camera inside a sphere sees the far side: the near root is negative.
 */
inline constexpr double primary_ray_tmin = 0.0;

/// What a render counted. Summed over threads; the same for every thread count.
struct RenderCounters {
  std::uint64_t rays = 0;                ///< camera rays shot (one per pixel)
  std::uint64_t intersection_tests = 0;  ///< Surface::intersect calls
  std::uint64_t hits = 0;                ///< rays whose nearest hit is some surface

  /// Adds \p other's counts to these.
  void add(const RenderCounters& other);
};

/// The nearest surface a ray meets, and where.
struct Hit {
  const Surface* surface = nullptr;  ///< what was hit
  double t = 0.0;                    ///< the ray parameter; the distance, for a unit direction
};

/// What \ref Shading needs besides the hit: the mode and its parameters.
struct ShadingSettings {
  Shading shading = Shading::direction;  ///< the mode
  Color background;                      ///< where nothing is hit
  DepthRange depth;                      ///< for Shading::depth
};

/// The shading settings of \p scene.
ShadingSettings shading_settings(const Scene& scene);

/**
 * \brief Computes the colour of one pixel: camera ray, nearest hit, shading.
 *
 * It calls a surface's \ref Surface::unit_normal only for \ref Shading::normal, and no surface
 * at all for \ref Shading::direction. It holds no state that changes, so one PixelTracer is
 * shared by all threads.
 */
class PixelTracer {
 public:
  /// A tracer for \p camera over \p surfaces (not owned; must outlive it).
  PixelTracer(const Camera& camera, std::vector<const Surface*> surfaces,
              const ShadingSettings& settings);

  /**
   * \brief The colour of pixel (\p x, \p y) (raster coordinates, row 0 at the top).
   * \param counters
   *     counts rays, intersection tests and hits.
   * \param trace
   *     when not null, every step is written there (see \ref trace_pixel); a stub reached while
   *     tracing is written as "not implemented" and the trace goes on where it can.
   * \throws NotImplemented (when not tracing) when a student function it needs is a stub.
   */
  Color color_of(int x, int y, RenderCounters& counters, std::ostream* trace = nullptr) const;

  /// The nearest hit of \p ray in (\ref primary_ray_tmin, +∞); a tie keeps the earlier surface.
  std::optional<Hit> nearest_hit(const Ray& ray, RenderCounters& counters,
                                 std::ostream* trace = nullptr) const;

 private:
  Color shade(const Ray& ray, const Hit& hit, std::ostream* trace) const;

  const Camera& camera_;
  std::vector<const Surface*> surfaces_;
  ShadingSettings settings_;
};

/// 0.5 · (v + 1) per component, as RGB: the colour of a unit direction or normal.
Color direction_color(const Vector& unit);

/// The grey of distance \p t in \p range: 1 at near, 0 at far and beyond, linear between.
Color depth_color(double t, const DepthRange& range);

/// The mask colour, white.
inline constexpr Color mask_color{1.0f, 1.0f, 1.0f};

/// What a render made, and how.
struct RenderResult {
  Image image;              ///< the picture; its nan_count() is the NaN pixels
  RenderCounters counters;  ///< what was counted
  int threads = 1;          ///< threads used
  double seconds = 0.0;     ///< wall time of the render (camera, objects and pixels)
};

/// How to render.
struct RenderOptions {
  int threads = 0;  ///< worker threads; 0 picks \ref default_thread_count
};

/// The threads a render uses by default: the hardware's, at least 1.
int default_thread_count();

/**
 * \brief Renders \p width × \p height pixels of \p tracer on \p threads threads.
 *
 * Rows are interleaved: thread k renders rows k, k + n, k + 2n, ... Every pixel's colour depends
 * on its coordinates only, so the image is bit-identical for any number of threads. An
 * exception in a worker (a stub's NotImplemented, say) is caught there and rethrown here after
 * every thread has stopped, never std::terminate; with several, the one of the topmost row is
 * rethrown, so the message is the same for every thread count.
 */
RenderResult render_pixels(const PixelTracer& tracer, int width, int height, int threads);

/**
 * \brief Renders \p scene: its camera, its objects, every pixel.
 * \throws NotImplemented when a student function the scene needs is a stub; no image is made.
 */
RenderResult render(const Scene& scene, const RenderOptions& options = {});

}  // namespace raylab
