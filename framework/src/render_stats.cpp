#include "raylab/render_stats.h"

#include "raylab/file_io.h"

namespace raylab {

nlohmann::json render_stats(const std::string& scene_file, const RenderResult& result) {
  return {{"scene", scene_file},
          {"width", result.image.width()},
          {"height", result.image.height()},
          {"threads", result.threads},
          {"render_seconds", result.seconds},
          {"rays", result.counters.rays},
          {"intersection_tests", result.counters.intersection_tests},
          {"hits", result.counters.hits},
          {"nan_pixels", result.image.nan_count()}};
}

void write_render_stats(const std::filesystem::path& path, const std::string& scene_file,
                        const RenderResult& result) {
  write_file_atomically(path, render_stats(scene_file, result).dump(2) + "\n");
}

}  // namespace raylab
