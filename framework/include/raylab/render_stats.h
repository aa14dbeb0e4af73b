#pragma once
/// \file
/// \brief The statistics `raylab-render --stats FILE` writes, as JSON.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "raylab/renderer.h"

namespace raylab {

/**
 * \brief The statistics of a render as a JSON object:
 *
 * \code{.json}
 * {
 *   "scene": "assignments/a3-spheres/scenes/two-spheres.toml",
 *   "width": 320, "height": 240,
 *   "threads": 4,
 *   "render_seconds": 0.0123,
 *   "rays": 76800,
 *   "intersection_tests": 153600,
 *   "hits": 20431,
 *   "nan_pixels": 0
 * }
 * \endcode
 *
 * `render_seconds` covers the camera, the objects and the pixels (not loading or writing);
 * `rays` is one per pixel; `intersection_tests` counts Surface::intersect calls; `hits` the rays
 * whose nearest hit is an object; `nan_pixels` the pixels shown in the NaN marker colour.
 */
nlohmann::json render_stats(const std::string& scene_file, const RenderResult& result);

/// Writes \ref render_stats to \p path atomically (whole or not at all), pretty-printed.
void write_render_stats(const std::filesystem::path& path, const std::string& scene_file,
                        const RenderResult& result);

}  // namespace raylab
