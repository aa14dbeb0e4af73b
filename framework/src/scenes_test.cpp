// Every public and hidden scene of the course loads and renders with the solutions, with no NaN
// pixel; together they cover every shading mode.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "raylab/renderer.h"
#include "raylab/scene.h"

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> assignments = {"a1-vectors", "a2-rays-planes", "a3-spheres"};

/// The scene files in \p folder: its *.toml files but the hidden list, hidden.toml (a manifest,
/// see autograder/include/raylab/manifest.h, not a scene).
std::vector<fs::path> scenes_in(const fs::path& folder) {
  std::vector<fs::path> scenes;
  if (fs::is_directory(folder)) {
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (entry.path().extension() == ".toml" && entry.path().filename() != "hidden.toml") {
        scenes.push_back(entry.path());
      }
    }
  }
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

fs::path public_scenes(const std::string& assignment) {
  return fs::path(RAYLAB_SOURCE_DIR) / "assignments" / assignment / "scenes";
}

fs::path hidden_scenes(const std::string& assignment) {
  return fs::path(RAYLAB_SOURCE_DIR) / "autograder" / "hidden" / assignment;
}

/// The smallest and largest scene sizes the course uses, so that every scene renders in seconds.
constexpr int min_scene_pixels = 160 * 100;
constexpr int max_scene_pixels = 320 * 240;

}  // namespace

TEST_CASE("Every assignment has at least 4 public and 3 hidden scenes", "[render][scenes]") {
  for (const std::string& assignment : assignments) {
    INFO(assignment);
    CHECK(scenes_in(public_scenes(assignment)).size() >= 4);
    CHECK(scenes_in(hidden_scenes(assignment)).size() >= 3);
  }
}

TEST_CASE("Every course scene renders with the solutions, with no NaN pixel", "[render][scenes]") {
  std::set<raylab::Shading> modes;
  for (const std::string& assignment : assignments) {
    std::vector<fs::path> scenes = scenes_in(public_scenes(assignment));
    const std::vector<fs::path> hidden = scenes_in(hidden_scenes(assignment));
    scenes.insert(scenes.end(), hidden.begin(), hidden.end());
    for (const fs::path& file : scenes) {
      INFO(file.string());
      const raylab::Scene scene = raylab::load_scene(file);
      const int pixels = scene.image.width * scene.image.height;
      CHECK(pixels >= min_scene_pixels);
      CHECK(pixels <= max_scene_pixels);
      if (assignment == "a1-vectors") {
        CHECK(scene.shading == raylab::Shading::direction);  // a1 tests vectors and the camera only
      }
      if (assignment == "a2-rays-planes") {
        CHECK(scene.spheres.empty());  // a2 comes before spheres
      }
      modes.insert(scene.shading);
      const raylab::RenderResult result = raylab::render(scene, raylab::RenderOptions{2});
      CHECK(result.image.nan_count() == 0);
    }
  }
  CHECK(modes.size() == 5);  // direction, mask, depth, normal, flat
}
