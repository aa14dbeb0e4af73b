#pragma once
/// \file
/// \brief Scene: what a scene file describes, and the loader that reads and checks it (TOML).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "raylab/color.h"
#include "raylab/config_error.h"
#include "raylab/point.h"
#include "raylab/vector.h"

namespace raylab {

/**
 * \page scene_files Scene files
 *
 * A scene is a TOML file. The loader (\ref load_scene) reads it with toml++ and checks every
 * value before any student code runs; each error names the file, the line and the column and
 * says what was expected there, e.g.
 *
 *     scenes/two-spheres.toml:14:10: a sphere's radius must be greater than 0, found -1
 *     scenes/two-spheres.toml:9:1: unknown key 'look_ta' in [camera]; did you mean 'look_at'?
 *     scenes/two-spheres.toml:4:9: [image] width must be an integer from 1 to 8192, found 0
 *
 * \section scene_example An example
 *
 * \code{.toml}
 * # Two spheres on a ground plane, coloured by their normals.
 * shading = "normal"              # direction | mask | depth | normal | flat
 * background = [0.1, 0.1, 0.2]    # optional, default [0, 0, 0]
 *
 * [image]
 * width = 320                     # integers, 1..8192
 * height = 240
 *
 * [camera]
 * eye = [0, 1, 5]                 # a point
 * look_at = [0, 0, 0]             # a point, not equal to eye
 * up = [0, 1, 0]                  # a vector, not parallel to look_at - eye
 * fov = 60                        # vertical field of view in degrees, in (0, 180)
 *
 * [depth]                         # only with shading = "depth" (required there)
 * near = 1                        # distance shown white, >= 0
 * far = 10                        # distance shown black, > near
 *
 * [[spheres]]
 * center = [0, 0, 0]
 * radius = 1                      # > 0
 * color = [1, 0.2, 0.2]           # optional, default [1, 1, 1]; channels in 0..1
 *
 * [[planes]]                      # either normal + point ...
 * normal = [0, 1, 0]              # not the zero vector; need not have length 1
 * point = [0, -1, 0]
 * color = [0.5, 0.5, 0.5]
 *
 * [[planes]]                      # ... or abcd = [a, b, c, d] for ax + by + cz + d = 0
 * abcd = [0, 0, 1, 20]            # a = b = c = 0 is refused (slide 10)
 * \endcode
 *
 * \section scene_keys The keys
 *
 * | key | type | required | checked |
 * |---|---|---|---|
 * | `shading` | string | yes | one of `direction`, `mask`, `depth`, `normal`, `flat` |
 * | `background` | [r, g, b] | no (black) | channels in 0..1 |
 * | `[image] width`, `height` | integer | yes | 1..8192 (\ref max_image_size) |
 * | `[camera] eye`, `look_at` | [x, y, z] | yes | finite; `eye` ≠ `look_at` |
 * | `[camera] up` | [x, y, z] | yes | not zero, not parallel to the view direction |
 * | `[camera] fov` | number | yes | degrees, strictly between 0 and 180 |
 * | `[depth] near`, `far` | number | with `depth` | 0 ≤ near < far |
 * | `[[spheres]] center` | [x, y, z] | yes | finite |
 * | `[[spheres]] radius` | number | yes | > 0, finite |
 * | `[[spheres]] color` | [r, g, b] | no (white) | channels in 0..1 |
 * | `[[planes]] normal` + `point` | [x, y, z] each | one form | normal not zero |
 * | `[[planes]] abcd` | [a, b, c, d] | one form | not a = b = c = 0 |
 * | `[[planes]] color` | [r, g, b] | no (white) | channels in 0..1 |
 *
 * Numbers may be written as integers or floats (`1` and `1.0` are the same); `inf` and `nan`
 * are refused. Any key not in this table is an error naming it, with the closest known key as a
 * suggestion. A `direction` scene may have no spheres or planes (it shows the camera's ray
 * directions only, see \ref Shading). A `[depth]` table is refused unless shading is `depth`,
 * so that no value in a file is silently ignored.
 *
 * \section scene_shading What each shading mode shows
 *
 * See \ref Shading. Every mode but `direction` shows `background` where a ray hits nothing.
 */

/// The largest width or height a scene may ask for: 8192 pixels (a 200 MB image at most).
inline constexpr int max_image_size = 8192;

/**
 * \brief What the renderer computes for a pixel (see \ref scene_files).
 *
 * Each mode needs a different set of student functions (\ref required_units): a scene only calls
 * what its mode and its objects need.
 */
enum class Shading {
  /// 0.5 · (d̂ + 1) as RGB, d̂ the unit direction of the camera ray. Scenes of this mode have no
  /// objects: the image tests vectors and the camera's basis only (assignment a1).
  direction,
  /// White where the ray hits any object, the background elsewhere. Needs no normals.
  mask,
  /// Grey by the distance to the nearest hit: white at `near`, black at `far` and beyond,
  /// linear between. Needs no normals.
  depth,
  /// 0.5 · (n̂ + 1) as RGB, n̂ the unit normal at the nearest hit (for a plane, its normal
  /// (a, b, c) as given, normalized and never flipped toward the viewer, so a plane written with
  /// a negative scale (slide 10) looks different from the same plane with a positive one).
  normal,
  /// The colour of the nearest object hit. Needs no normals.
  flat,
};

/// The name a scene file uses for \p shading, e.g. "normal".
const char* to_string(Shading shading);

/// The image to render: its size in pixels.
struct ImageSettings {
  int width = 0;   ///< columns, 1..\ref max_image_size
  int height = 0;  ///< rows, 1..\ref max_image_size
};

/// Where the camera is and where it looks (the `[camera]` table).
struct CameraSettings {
  Point eye;                  ///< the centre of projection, where every camera ray starts
  Point look_at;              ///< a point the camera looks at: the image's centre shows it
  Vector up;                  ///< roughly "up" on the screen; need not be perpendicular or unit
  double fov_degrees = 60.0;  ///< vertical field of view, in degrees, in (0, 180)
};

/// The distances a `depth` image maps to white and black (the `[depth]` table).
struct DepthRange {
  double near_distance = 0.0;  ///< distance shown white (0 ≤ near < far)
  double far_distance = 1.0;   ///< distance shown black, and everything beyond it
};

/// One `[[spheres]]` entry, checked (radius > 0, finite centre).
struct SceneSphere {
  Point center;                       ///< C
  double radius = 1.0;                ///< r > 0
  Color color{1.0f, 1.0f, 1.0f};      ///< shown by `flat`
  SourceLocation where;               ///< where the entry starts in the file
};

/// One `[[planes]]` entry, in the form the file used. Checked: the plane is not degenerate.
struct ScenePlane {
  /// How the file gave the plane.
  enum class Form {
    normal_and_point,  ///< `normal` + `point`: the plane through point with that normal
    coefficients,      ///< `abcd`: the plane ax + by + cz + d = 0
  };
  Form form = Form::normal_and_point;  ///< which of the two forms the file used
  Vector normal;                       ///< `normal` (Form::normal_and_point)
  Point point;                         ///< `point` (Form::normal_and_point)
  double a = 0.0;                      ///< a of `abcd` (Form::coefficients)
  double b = 0.0;                      ///< b of `abcd`
  double c = 0.0;                      ///< c of `abcd`
  double d = 0.0;                      ///< d of `abcd`
  Color color{1.0f, 1.0f, 1.0f};       ///< shown by `flat`
  SourceLocation where;                ///< where the entry starts in the file
};

/// A loaded and checked scene: everything the renderer needs, nothing it must still check.
struct Scene {
  std::string file;                  ///< the name it was loaded from (a path or a label)
  ImageSettings image;               ///< image size
  Color background;                  ///< shown where a ray hits nothing (not in `direction`)
  CameraSettings camera;             ///< the camera
  Shading shading = Shading::direction;  ///< what each pixel shows
  DepthRange depth;                  ///< used by Shading::depth only
  std::vector<SceneSphere> spheres;  ///< the spheres, in file order
  std::vector<ScenePlane> planes;    ///< the planes, in file order
};

/**
 * \brief A scene file is malformed or asks for something impossible.
 *
 * `what()` reads `FILE:LINE:COLUMN: PROBLEM`, the form compilers use, so editors jump to it
 * (see \ref ConfigError, which it is, for the constructor and the accessors).
 */
class SceneError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

/// The largest scene file the loader reads: 1 MiB (scenes are a few hundred bytes).
inline constexpr std::uintmax_t max_scene_file_bytes = 1u << 20;

/**
 * \brief Reads and checks a scene file.
 * \throws SceneError for anything wrong with the file, including when it cannot be read.
 */
Scene load_scene(const std::filesystem::path& path);

/**
 * \brief Parses and checks a scene from \p text; \p name is used as the file name in messages.
 *
 * The whole loader without the file system: fuzzers and tests call this. It never calls a
 * student function, so it works the same with stubs and with solutions.
 *
 * \throws SceneError for anything wrong with the text.
 */
Scene load_scene_from_string(std::string_view text, const std::string& name);

}  // namespace raylab
