// Scene loading: toml++ parses, this file checks. Every check runs on the loader's own arithmetic
// (never a student function), so a scene is refused with the same message in every flavour and
// before any stub can throw.

#include "raylab/scene.h"

#include <cmath>
#include <initializer_list>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "raylab/file_io.h"
#include "raylab/image_error.h"
#include "raylab/toml_reader.h"

namespace raylab {

const char* to_string(Shading shading) {
  switch (shading) {
    case Shading::direction: return "direction";
    case Shading::mask: return "mask";
    case Shading::depth: return "depth";
    case Shading::normal: return "normal";
    case Shading::flat: return "flat";
  }
  return "unknown";
}

namespace {

/// How close to parallel `up` and the view direction may be: |up × view| ≤ this × |up| |view|
/// means the angle between them is below about 1e-9 radians, and the camera's side vector
/// (cross(up, w), normalized) would be all rounding error.
constexpr double parallel_up_tolerance = 1e-9;

/// The shading modes as a scene file spells them.
constexpr std::pair<const char*, Shading> shading_names[] = {
    {"direction", Shading::direction}, {"mask", Shading::mask},   {"depth", Shading::depth},
    {"normal", Shading::normal},       {"flat", Shading::flat}};

// The value shapes only scenes have, on top of the shared reader (raylab/toml_reader.h).

/// A required [x, y, z] point.
Point required_point(const TomlTableReader& table, const char* key) {
  const auto v = table.numbers(table.require(key, "a point [x, y, z]"), key, 3, "[x, y, z]");
  return {v[0], v[1], v[2]};
}

/// A required [x, y, z] vector.
Vector required_vector(const TomlTableReader& table, const char* key) {
  const auto v = table.numbers(table.require(key, "a vector [x, y, z]"), key, 3, "[x, y, z]");
  return {v[0], v[1], v[2]};
}

/// An optional [r, g, b] colour with channels in 0..1; \p fallback when absent.
Color optional_color(const TomlTableReader& table, const char* key, Color fallback) {
  const toml::node* node = table.find(key);
  if (node == nullptr) return fallback;
  const auto v = table.numbers(*node, key, 3, "[r, g, b]");
  for (double channel : v) {
    if (channel < 0.0 || channel > 1.0) {
      table.fail_at(node->source(), fmt::format("{} {} must have channels from 0 to 1, found {}",
                                                table.context(), key, channel));
    }
  }
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

/// An image dimension, 1..max_image_size.
int required_image_size(const TomlTableReader& table, const char* key) {
  return static_cast<int>(table.required_integer(key, 1, max_image_size));
}

// The loader's own vector arithmetic, for checks that must not depend on student code.
double own_dot(const Vector& a, const Vector& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vector own_cross(const Vector& a, const Vector& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double own_length(const Vector& v) { return std::sqrt(own_dot(v, v)); }

bool is_zero(const Vector& v) { return v.x == 0.0 && v.y == 0.0 && v.z == 0.0; }

/// The keys each table may hold.
constexpr std::initializer_list<const char*> root_keys = {"shading", "background", "image",
                                                          "camera",  "depth",      "spheres",
                                                          "planes"};
constexpr std::initializer_list<const char*> image_keys = {"width", "height"};
constexpr std::initializer_list<const char*> camera_keys = {"eye", "look_at", "up", "fov"};
constexpr std::initializer_list<const char*> depth_keys = {"near", "far"};
constexpr std::initializer_list<const char*> sphere_keys = {"center", "radius", "color"};
constexpr std::initializer_list<const char*> plane_keys = {"normal", "point", "abcd", "color"};

/// Turns a parsed TOML document into a checked Scene, one table at a time.
class SceneReader {
 public:
  SceneReader(std::string file, const toml::table& document)
      : file_(std::move(file)), root_(file_, document, "the scene") {}

  Scene read() const {
    root_.allow_only(root_keys);
    Scene scene;
    scene.file = file_;
    scene.shading = read_shading();
    scene.background = optional_color(root_, "background", Color{0.0f, 0.0f, 0.0f});
    scene.image = read_image();
    scene.camera = read_camera();
    read_depth(scene);
    scene.spheres = root_.read_list<SceneSphere>("spheres", "[[spheres]]", read_sphere);
    scene.planes = root_.read_list<ScenePlane>("planes", "[[planes]]", read_plane);
    if (scene.shading == Shading::direction && (!scene.spheres.empty() || !scene.planes.empty())) {
      root_.fail_at_key(!scene.spheres.empty() ? "spheres" : "planes",
                        "shading \"direction\" shows the camera's ray directions only and takes "
                        "no spheres or planes; remove them or choose another shading mode");
    }
    return scene;
  }

 private:
  Shading read_shading() const {
    constexpr const char* expected = "one of \"direction\", \"mask\", \"depth\", \"normal\", \"flat\"";
    const std::string name = root_.required_string("shading", expected);
    for (const auto& [spelling, shading] : shading_names) {
      if (name == spelling) return shading;
    }
    std::string problem = fmt::format("shading must be {}, found \"{}\"", expected, name);
    if (const auto suggestion =
            closest(name, {"direction", "mask", "depth", "normal", "flat"})) {
      problem += fmt::format("; did you mean \"{}\"?", *suggestion);
    }
    root_.fail_at_key("shading", problem);
  }

  ImageSettings read_image() const {
    const TomlTableReader image(
        file_, root_.required_table("image", "a table [image] with width and height"), "[image]");
    image.allow_only(image_keys);
    return {required_image_size(image, "width"), required_image_size(image, "height")};
  }

  CameraSettings read_camera() const {
    const TomlTableReader camera(
        file_, root_.required_table("camera", "a table [camera] with eye, look_at, up and fov"),
        "[camera]");
    camera.allow_only(camera_keys);
    CameraSettings settings;
    settings.eye = required_point(camera, "eye");
    settings.look_at = required_point(camera, "look_at");
    settings.up = required_vector(camera, "up");
    settings.fov_degrees = camera.required_number("fov", "the vertical field of view in degrees");

    if (!(settings.fov_degrees > 0.0 && settings.fov_degrees < 180.0)) {
      camera.fail_at_key("fov", fmt::format("[camera] fov is the vertical field of view in "
                                            "degrees and must be strictly between 0 and 180, "
                                            "found {}",
                                            settings.fov_degrees));
    }
    const Vector view{settings.look_at.x - settings.eye.x, settings.look_at.y - settings.eye.y,
                      settings.look_at.z - settings.eye.z};
    if (is_zero(view)) {
      camera.fail_at_key("look_at", "[camera] look_at is the same point as eye, so the camera "
                                    "looks nowhere; move one of them");
    }
    if (is_zero(settings.up)) {
      camera.fail_at_key("up", "[camera] up must not be the zero vector");
    }
    if (own_length(own_cross(settings.up, view)) <=
        parallel_up_tolerance * own_length(settings.up) * own_length(view)) {
      camera.fail_at_key("up", "[camera] up is parallel to the view direction (look_at - eye), "
                               "so it cannot tell which way is up on the screen; choose an up "
                               "vector that is not along the view direction");
    }
    return settings;
  }

  void read_depth(Scene& scene) const {
    const toml::table* table = root_.optional_table("depth");
    if (scene.shading != Shading::depth) {
      if (table != nullptr) {
        root_.fail_at_key("depth", fmt::format("[depth] is used by shading = \"depth\" only, and "
                                               "this scene's shading is \"{}\"; remove [depth]",
                                               to_string(scene.shading)));
      }
      return;
    }
    if (table == nullptr) {
      root_.fail_at_key("shading", "shading = \"depth\" needs a table [depth] with near and far "
                                   "(the distances shown white and black)");
    }
    const TomlTableReader depth(file_, *table, "[depth]");
    depth.allow_only(depth_keys);
    scene.depth.near_distance = depth.required_number("near", "the distance shown white, >= 0");
    scene.depth.far_distance = depth.required_number("far", "the distance shown black, > near");
    if (scene.depth.near_distance < 0.0) {
      depth.fail_at_key("near", fmt::format("[depth] near must be 0 or more, found {}",
                                            scene.depth.near_distance));
    }
    if (!(scene.depth.far_distance > scene.depth.near_distance)) {
      depth.fail_at_key("far", fmt::format("[depth] far must be greater than near ({}), found {}",
                                           scene.depth.near_distance,
                                           scene.depth.far_distance));
    }
  }

  static SceneSphere read_sphere(const TomlTableReader& sphere) {
    sphere.allow_only(sphere_keys);
    SceneSphere entry;
    entry.where = sphere.where();
    entry.center = required_point(sphere, "center");
    entry.radius = sphere.required_number("radius", "a number > 0");
    if (!(entry.radius > 0.0)) {
      sphere.fail_at_key("radius", fmt::format("a sphere's radius must be greater than 0, found {}",
                                               entry.radius));
    }
    entry.color = optional_color(sphere, "color", entry.color);
    return entry;
  }

  static ScenePlane read_plane(const TomlTableReader& plane) {
    plane.allow_only(plane_keys);
    ScenePlane entry;
    entry.where = plane.where();
    const bool has_abcd = plane.find("abcd") != nullptr;
    const bool has_normal = plane.find("normal") != nullptr;
    const bool has_point = plane.find("point") != nullptr;
    if (has_abcd && (has_normal || has_point)) {
      plane.fail_at_key("abcd", "a plane is given either by normal + point or by abcd, not both; "
                                "remove one form");
    }
    if (!has_abcd && !has_normal && !has_point) {
      plane.fail_at_key("normal", "a plane needs either normal = [x, y, z] and point = [x, y, z], "
                                  "or abcd = [a, b, c, d] for ax + by + cz + d = 0");
    }
    if (has_abcd) {
      entry.form = ScenePlane::Form::coefficients;
      const auto v = plane.numbers(*plane.find("abcd"), "abcd", 4, "[a, b, c, d]");
      entry.a = v[0];
      entry.b = v[1];
      entry.c = v[2];
      entry.d = v[3];
      if (entry.a == 0.0 && entry.b == 0.0 && entry.c == 0.0) {
        plane.fail_at_key("abcd", "a = b = c = 0 is a degenerate plane: ax + by + cz + d = 0 "
                                  "then holds everywhere or nowhere (slide 10); give a non-zero "
                                  "normal (a, b, c)");
      }
    } else {
      entry.form = ScenePlane::Form::normal_and_point;
      entry.normal = required_vector(plane, "normal");
      entry.point = required_point(plane, "point");
      if (is_zero(entry.normal)) {
        plane.fail_at_key("normal", "a plane's normal must not be the zero vector (a degenerate "
                                    "plane, slide 10)");
      }
    }
    entry.color = optional_color(plane, "color", entry.color);
    return entry;
  }

  std::string file_;
  TomlTableReader root_;
};

}  // namespace

Scene load_scene_from_string(std::string_view text, const std::string& name) {
  try {
    const toml::table document = parse_toml(text, name);
    return SceneReader(name, document).read();
  } catch (const SceneError&) {
    throw;
  } catch (const ConfigError& error) {
    // The shared reader's errors become the scene loader's own kind, word for word.
    throw SceneError(error.file(), error.where(), error.problem());
  }
}

Scene load_scene(const std::filesystem::path& path) {
  std::string text;
  try {
    text = read_file(path, max_scene_file_bytes);
  } catch (const ImageFileError& error) {
    throw SceneError(path.string(), SourceLocation{1, 1},
                     fmt::format("cannot read the scene: {}", error.what()));
  }
  return load_scene_from_string(text, path.string());
}

}  // namespace raylab
