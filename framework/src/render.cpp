// The renderer: nearest hit, shading, and rendering rows on threads.

#include "raylab/renderer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <ostream>
#include <thread>

#include <fmt/format.h>

#include "raylab/not_implemented.h"
#include "raylab/trace.h"

namespace raylab {

void RenderCounters::add(const RenderCounters& other) {
  rays += other.rays;
  intersection_tests += other.intersection_tests;
  hits += other.hits;
}

ShadingSettings shading_settings(const Scene& scene) {
  return {scene.shading, scene.background, scene.depth};
}

Color direction_color(const Vector& unit) {
  return {static_cast<float>(0.5 * (unit.x + 1.0)), static_cast<float>(0.5 * (unit.y + 1.0)),
          static_cast<float>(0.5 * (unit.z + 1.0))};
}

Color depth_color(double t, const DepthRange& range) {
  const double fraction = (t - range.near_distance) / (range.far_distance - range.near_distance);
  // std::clamp keeps a NaN (both comparisons are false), so a NaN t shows as a marker pixel.
  const auto grey = static_cast<float>(1.0 - std::clamp(fraction, 0.0, 1.0));
  return {grey, grey, grey};
}

PixelTracer::PixelTracer(const Camera& camera, std::vector<const Surface*> surfaces,
                         const ShadingSettings& settings)
    : camera_(camera), surfaces_(std::move(surfaces)), settings_(settings) {}

std::optional<Hit> PixelTracer::nearest_hit(const Ray& ray, RenderCounters& counters,
                                            std::ostream* trace) const {
  constexpr double tmax = std::numeric_limits<double>::infinity();
  std::optional<Hit> nearest;
  for (const Surface* surface : surfaces_) {
    ++counters.intersection_tests;
    std::optional<double> t;
    if (trace == nullptr) {
      t = surface->intersect(ray, primary_ray_tmin, tmax);
    } else {
      try {
        t = surface->intersect(ray, primary_ray_tmin, tmax);
        trace_intersection(*trace, *surface, t);
      } catch (const NotImplemented& stub) {
        trace_not_implemented(*trace, surface->describe(), stub);
        continue;
      }
    }
    if (t && (!nearest || *t < nearest->t)) {
      nearest = Hit{surface, *t};
    }
  }
  if (nearest) {
    ++counters.hits;
  }
  return nearest;
}

Color PixelTracer::shade(const Ray& ray, const Hit& hit, std::ostream* trace) const {
  switch (settings_.shading) {
    case Shading::mask:
      return mask_color;
    case Shading::depth:
      return depth_color(hit.t, settings_.depth);
    case Shading::flat:
      return hit.surface->color();
    case Shading::normal: {
      const Point point = ray.at(hit.t);
      const Vector normal = hit.surface->unit_normal(point);
      if (trace != nullptr) {
        trace_normal(*trace, point, normal);
      }
      return direction_color(normal);
    }
    case Shading::direction:
      break;
  }
  return direction_color(ray.direction());
}

Color PixelTracer::color_of(int x, int y, RenderCounters& counters, std::ostream* trace) const {
  const Ray ray = camera_.ray_through(x, y);
  ++counters.rays;
  if (trace != nullptr) {
    trace_camera_ray(*trace, ray);
  }
  if (settings_.shading == Shading::direction) {
    if (trace != nullptr) {
      trace_shading(*trace, settings_.shading);
    }
    return direction_color(ray.direction());
  }
  const std::optional<Hit> hit = nearest_hit(ray, counters, trace);
  if (trace != nullptr) {
    trace_nearest(*trace, hit);
    if (hit) {
      trace_shading(*trace, settings_.shading);
    }
  }
  return hit ? shade(ray, *hit, trace) : settings_.background;
}

int default_thread_count() {
  const unsigned hardware = std::thread::hardware_concurrency();
  return hardware == 0 ? 1 : static_cast<int>(hardware);
}

namespace {

/// What one worker thread did: its counts, and the first exception it met (in its topmost row).
struct WorkerResult {
  RenderCounters counters;
  std::exception_ptr failure;
  int failed_row = std::numeric_limits<int>::max();
};

/// The rows a worker renders, and where they go.
struct RowJob {
  const PixelTracer& tracer;
  Image& image;
  std::mutex& image_mutex;  ///< Image::set counts NaN pixels, so rows are stored one at a time
  std::atomic<int>& first_failed_row;
  int width;
  int height;
  int stride;
};

/// Renders rows first_row, first_row + stride, ... of job. Stops at its first exception, and
/// skips rows below the topmost row that failed anywhere (they cannot change which one that is).
void render_rows(const RowJob& job, int first_row, WorkerResult& result) {
  std::vector<Color> row(static_cast<std::size_t>(job.width));
  for (int y = first_row; y < job.height && y < job.first_failed_row.load(); y += job.stride) {
    try {
      for (int x = 0; x < job.width; ++x) {
        row[static_cast<std::size_t>(x)] = job.tracer.color_of(x, y, result.counters);
      }
    } catch (...) {
      result.failure = std::current_exception();
      result.failed_row = y;
      int seen = job.first_failed_row.load();
      while (y < seen && !job.first_failed_row.compare_exchange_weak(seen, y)) {
      }
      return;
    }
    const std::lock_guard<std::mutex> lock(job.image_mutex);
    for (int x = 0; x < job.width; ++x) {
      job.image.set(x, y, row[static_cast<std::size_t>(x)]);
    }
  }
}

}  // namespace

RenderResult render_pixels(const PixelTracer& tracer, int width, int height, int threads) {
  RenderResult result;
  result.image = Image(width, height);
  result.threads = std::clamp(threads, 1, height);  // more threads than rows would idle

  std::mutex image_mutex;
  std::atomic<int> first_failed_row{std::numeric_limits<int>::max()};
  const RowJob job{tracer, result.image, image_mutex, first_failed_row, width, height,
                   result.threads};
  std::vector<WorkerResult> workers(static_cast<std::size_t>(result.threads));
  if (result.threads == 1) {
    render_rows(job, 0, workers[0]);
  } else {
    std::vector<std::thread> pool;
    for (int k = 0; k < result.threads; ++k) {
      pool.emplace_back(render_rows, std::cref(job), k, std::ref(workers[static_cast<std::size_t>(k)]));
    }
    for (std::thread& thread : pool) {
      thread.join();
    }
  }

  const WorkerResult* topmost_failure = nullptr;
  for (const WorkerResult& worker : workers) {
    result.counters.add(worker.counters);
    if (worker.failure && (topmost_failure == nullptr || worker.failed_row < topmost_failure->failed_row)) {
      topmost_failure = &worker;
    }
  }
  if (topmost_failure != nullptr) {
    std::rethrow_exception(topmost_failure->failure);
  }
  return result;
}

RenderResult render(const Scene& scene, const RenderOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Camera camera(scene.camera, scene.image);
  const std::vector<std::unique_ptr<Surface>> surfaces = make_surfaces(scene);
  std::vector<const Surface*> views;
  for (const auto& surface : surfaces) {
    views.push_back(surface.get());
  }
  const PixelTracer tracer(camera, views, shading_settings(scene));
  const int threads = options.threads > 0 ? options.threads : default_thread_count();
  RenderResult result = render_pixels(tracer, scene.image.width, scene.image.height, threads);
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace raylab
