// libFuzzer target for the scene loader: any bytes are either a valid scene or a SceneError
// with a location, never a crash, a hang or another exception.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "raylab/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const raylab::Scene scene = raylab::load_scene_from_string(text, "fuzz.toml");
    // Invariants of a scene that loaded: the loader's checks held.
    if (scene.image.width < 1 || scene.image.height < 1) std::abort();
    if (!(scene.camera.fov_degrees > 0.0 && scene.camera.fov_degrees < 180.0)) std::abort();
    for (const raylab::SceneSphere& sphere : scene.spheres) {
      if (!(sphere.radius > 0.0)) std::abort();
    }
  } catch (const raylab::SceneError& error) {
    if (error.where().line < 1 || error.where().column < 1) std::abort();
  }
  return 0;
}
