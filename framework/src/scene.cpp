// Scene loading: toml++ parses, this file checks. Every check runs on the loader's own arithmetic
// (never a student function), so a scene is refused with the same message in every flavour and
// before any stub can throw.

#include "raylab/scene.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <utility>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "raylab/file_io.h"
#include "raylab/image_error.h"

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

SceneError::SceneError(std::string file, SourceLocation where, std::string problem)
    : std::runtime_error(fmt::format("{}:{}:{}: {}", file, where.line, where.column, problem)),
      file_(std::move(file)),
      where_(where),
      problem_(std::move(problem)) {}

namespace {

/// How close to parallel `up` and the view direction may be: |up × view| ≤ this × |up| |view|
/// means the angle between them is below about 1e-9 radians, and the camera's side vector
/// (cross(up, w), normalized) would be all rounding error.
constexpr double parallel_up_tolerance = 1e-9;

/// The largest edit distance at which an unknown key is taken for a typo of a known one.
constexpr std::size_t max_suggestion_distance = 2;

/// The shading modes as a scene file spells them.
constexpr std::pair<const char*, Shading> shading_names[] = {
    {"direction", Shading::direction}, {"mask", Shading::mask},   {"depth", Shading::depth},
    {"normal", Shading::normal},       {"flat", Shading::flat}};

SourceLocation location_of(const toml::source_region& region) {
  SourceLocation where{static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
  if (where.line < 1 || where.column < 1) {
    where = {1, 1};  // the root table has no region of its own: point at the file's start
  }
  return where;
}

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The known name closest to \p name, if one is close enough to be a typo.
std::optional<std::string> closest(std::string_view name, std::initializer_list<const char*> known) {
  std::optional<std::string> best;
  std::size_t best_distance = max_suggestion_distance + 1;
  for (const char* candidate : known) {
    const std::size_t distance = edit_distance(name, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

/// "a string", "an integer", ...: what a node is, for "expected X, found Y".
std::string describe_type(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return fmt::format("the string \"{}\"", *node.value<std::string>());
    case toml::node_type::integer: return fmt::format("the integer {}", *node.value<std::int64_t>());
    case toml::node_type::floating_point: return fmt::format("the number {}", *node.value<double>());
    case toml::node_type::boolean: return *node.value<bool>() ? "true" : "false";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

/// Reads one TOML table of a scene: its known keys, typed values, and errors that point at the
/// offending text. \p context names the table in messages, e.g. "[camera]" or "[[spheres]] #2".
class TableReader {
 public:
  TableReader(const std::string& file, const toml::table& table, std::string context)
      : file_(file), table_(table), context_(std::move(context)) {}

  /// Refuses any key that is not in \p known, suggesting the closest known one.
  void allow_only(std::initializer_list<const char*> known) const {
    for (auto&& [key, node] : table_) {
      const bool is_known = std::any_of(known.begin(), known.end(),
                                        [&](const char* k) { return key.str() == k; });
      if (is_known) continue;
      std::string problem = fmt::format("unknown key '{}' in {}", key.str(), context_);
      if (const auto suggestion = closest(key.str(), known)) {
        problem += fmt::format("; did you mean '{}'?", *suggestion);
      } else {
        problem += "; the keys allowed here are";
        const char* separator = " ";
        for (const char* k : known) {
          problem += fmt::format("{}'{}'", separator, k);
          separator = ", ";
        }
      }
      fail_at(key.source(), problem);
    }
  }

  /// The node at \p key, or nullptr.
  const toml::node* find(const char* key) const { return table_.get(key); }

  /// The node at \p key; a missing key is an error saying what it should hold.
  const toml::node& require(const char* key, const char* expected) const {
    const toml::node* node = find(key);
    if (node == nullptr) {
      fail_at(table_.source(), fmt::format("{} is missing '{}' ({})", context_, key, expected));
    }
    return *node;
  }

  /// A finite number (integer or float) at \p node.
  double number(const toml::node& node, const char* key) const {
    if (const auto* integer = node.as_integer()) {
      return static_cast<double>(integer->get());
    }
    if (const auto* floating = node.as_floating_point()) {
      if (!std::isfinite(floating->get())) {
        fail_at(node.source(), fmt::format("{} {} must be a finite number, found {}", context_,
                                           key, describe_type(node)));
      }
      return floating->get();
    }
    fail_at(node.source(),
            fmt::format("{} {} must be a number, found {}", context_, key, describe_type(node)));
  }

  /// A required finite number.
  double required_number(const char* key, const char* expected) const {
    return number(require(key, expected), key);
  }

  /// A required integer in [low, high].
  int required_integer(const char* key, std::int64_t low, std::int64_t high) const {
    const std::string expected = fmt::format("an integer from {} to {}", low, high);
    const toml::node& node = require(key, expected.c_str());
    const auto* integer = node.as_integer();
    if (integer == nullptr) {
      fail_at(node.source(), fmt::format("{} {} must be {}, found {}", context_, key, expected,
                                         describe_type(node)));
    }
    if (integer->get() < low || integer->get() > high) {
      fail_at(node.source(), fmt::format("{} {} must be {}, found {}", context_, key, expected,
                                         integer->get()));
    }
    return static_cast<int>(integer->get());
  }

  /// A required string.
  std::string required_string(const char* key, const char* expected) const {
    const toml::node& node = require(key, expected);
    const auto* text = node.as_string();
    if (text == nullptr) {
      fail_at(node.source(), fmt::format("{} {} must be {}, found {}", context_, key, expected,
                                         describe_type(node)));
    }
    return text->get();
  }

  /// An array of exactly \p count finite numbers at \p node; \p shape describes it, "[x, y, z]".
  std::vector<double> numbers(const toml::node& node, const char* key, std::size_t count,
                              const char* shape) const {
    const auto* array = node.as_array();
    if (array == nullptr || array->size() != count) {
      const std::string found = array == nullptr
                                    ? describe_type(node)
                                    : fmt::format("an array of {} values", array->size());
      fail_at(node.source(), fmt::format("{} {} must be an array of {} numbers {}, found {}",
                                         context_, key, count, shape, found));
    }
    std::vector<double> values;
    for (const toml::node& element : *array) {
      values.push_back(number(element, key));
    }
    return values;
  }

  /// A required [x, y, z] point.
  Point required_point(const char* key) const {
    const auto v = numbers(require(key, "a point [x, y, z]"), key, 3, "[x, y, z]");
    return {v[0], v[1], v[2]};
  }

  /// A required [x, y, z] vector.
  Vector required_vector(const char* key) const {
    const auto v = numbers(require(key, "a vector [x, y, z]"), key, 3, "[x, y, z]");
    return {v[0], v[1], v[2]};
  }

  /// An optional [r, g, b] colour with channels in 0..1; \p fallback when absent.
  Color optional_color(const char* key, Color fallback) const {
    const toml::node* node = find(key);
    if (node == nullptr) return fallback;
    const auto v = numbers(*node, key, 3, "[r, g, b]");
    for (double channel : v) {
      if (channel < 0.0 || channel > 1.0) {
        fail_at(node->source(), fmt::format("{} {} must have channels from 0 to 1, found {}",
                                            context_, key, channel));
      }
    }
    return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
  }

  /// The optional sub-table at \p key, or nullptr; anything else there is an error.
  const toml::table* optional_table(const char* key) const {
    const toml::node* node = find(key);
    if (node == nullptr) return nullptr;
    const auto* table = node->as_table();
    if (table == nullptr) {
      fail_at(node->source(), fmt::format("'{}' must be a table ([{}]), found {}", key, key,
                                          describe_type(*node)));
    }
    return table;
  }

  /// The required sub-table at \p key.
  const toml::table& required_table(const char* key, const char* expected) const {
    require(key, expected);
    return *optional_table(key);
  }

  /// Where this table starts.
  SourceLocation where() const { return location_of(table_.source()); }

  /// Throws a SceneError at \p region.
  [[noreturn]] void fail_at(const toml::source_region& region, const std::string& problem) const {
    throw SceneError(file_, location_of(region), problem);
  }

  /// Throws a SceneError at the node of \p key (or the table when the key is absent).
  [[noreturn]] void fail_at_key(const char* key, const std::string& problem) const {
    const toml::node* node = find(key);
    fail_at(node != nullptr ? node->source() : table_.source(), problem);
  }

 private:
  const std::string& file_;
  const toml::table& table_;
  std::string context_;
};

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
    scene.background = root_.optional_color("background", Color{0.0f, 0.0f, 0.0f});
    scene.image = read_image();
    scene.camera = read_camera();
    read_depth(scene);
    scene.spheres = read_list<SceneSphere>("spheres", "[[spheres]]", [&](const TableReader& t) {
      return read_sphere(t);
    });
    scene.planes = read_list<ScenePlane>("planes", "[[planes]]", [&](const TableReader& t) {
      return read_plane(t);
    });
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
    const TableReader image(file_, root_.required_table("image", "a table [image] with width and height"),
                            "[image]");
    image.allow_only(image_keys);
    return {image.required_integer("width", 1, max_image_size),
            image.required_integer("height", 1, max_image_size)};
  }

  CameraSettings read_camera() const {
    const TableReader camera(
        file_, root_.required_table("camera", "a table [camera] with eye, look_at, up and fov"),
        "[camera]");
    camera.allow_only(camera_keys);
    CameraSettings settings;
    settings.eye = camera.required_point("eye");
    settings.look_at = camera.required_point("look_at");
    settings.up = camera.required_vector("up");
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
    const TableReader depth(file_, *table, "[depth]");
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

  /// An array of tables (`[[key]]`), each read by \p read_entry.
  template <typename Entry, typename ReadEntry>
  std::vector<Entry> read_list(const char* key, const char* header, ReadEntry read_entry) const {
    std::vector<Entry> entries;
    const toml::node* node = root_.find(key);
    if (node == nullptr) return entries;
    const auto* array = node->as_array();
    if (array == nullptr) {
      root_.fail_at_key(key, fmt::format("'{}' must be a list of tables, written {} (one per "
                                         "object), found {}",
                                         key, header, describe_type(*node)));
    }
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& element = *array->get(i);
      const auto* table = element.as_table();
      if (table == nullptr) {
        root_.fail_at(element.source(), fmt::format("each entry of '{}' must be a table, found {}",
                                                    key, describe_type(element)));
      }
      entries.push_back(read_entry(TableReader(file_, *table, fmt::format("{} #{}", header, i + 1))));
    }
    return entries;
  }

  static SceneSphere read_sphere(const TableReader& sphere) {
    sphere.allow_only(sphere_keys);
    SceneSphere entry;
    entry.where = sphere.where();
    entry.center = sphere.required_point("center");
    entry.radius = sphere.required_number("radius", "a number > 0");
    if (!(entry.radius > 0.0)) {
      sphere.fail_at_key("radius", fmt::format("a sphere's radius must be greater than 0, found {}",
                                               entry.radius));
    }
    entry.color = sphere.optional_color("color", entry.color);
    return entry;
  }

  static ScenePlane read_plane(const TableReader& plane) {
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
      entry.normal = plane.required_vector("normal");
      entry.point = plane.required_point("point");
      if (is_zero(entry.normal)) {
        plane.fail_at_key("normal", "a plane's normal must not be the zero vector (a degenerate "
                                    "plane, slide 10)");
      }
    }
    entry.color = plane.optional_color("color", entry.color);
    return entry;
  }

  std::string file_;
  TableReader root_;
};

}  // namespace

Scene load_scene_from_string(std::string_view text, const std::string& name) {
  toml::table document;
  try {
    document = toml::parse(text, name);
  } catch (const toml::parse_error& error) {
    throw SceneError(name, location_of(error.source()),
                     fmt::format("not valid TOML: {}", error.description()));
  }
  return SceneReader(name, document).read();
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
