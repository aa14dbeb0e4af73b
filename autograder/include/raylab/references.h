#pragma once
/// \file
/// \brief Reference images: rendering every scene of the course with the solution renderer
/// (`raylab refs`) and checking that they are still what it renders (`raylab refs --check`).
///
/// Layout, per assignment:
///
///     reference_images/<aN>/<scene>.png           the public scenes' references (in the handout)
///     reference_images/<aN>/references.json       their manifest
///     reference_images/<aN>/hidden/<scene>.png    the hidden scenes' references (never in the handout)
///     reference_images/<aN>/hidden/references.json
///
/// A manifest records, for each image, the scene file (relative to the tree's top), a hash of the
/// scene file's bytes, the image's size and the reference render time; and, once, the renderer's
/// `--version` line (version, units flavour, compiler). The grader scales its time limits from
/// the render times, and `--check` refuses references whose scene has changed since.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "raylab/manifest.h"

namespace raylab {

/// One reference image, as a references.json lists it.
struct ReferenceImage {
  std::string scene;           ///< the scene file, relative to the tree's top
  std::string scene_hash;      ///< "fnv1a64:<16 hex digits>" of the scene file's bytes
  std::string image;           ///< the PNG's file name, beside the references.json
  int width = 0;               ///< image width
  int height = 0;              ///< image height
  double render_seconds = 0;   ///< the reference renderer's time for it (its --stats)
};

/// The contents of one references.json.
struct ReferenceList {
  std::string assignment;               ///< e.g. "a3-spheres"
  bool hidden = false;                  ///< the hidden scenes' list
  std::string renderer;                 ///< the renderer's --version line
  std::vector<ReferenceImage> images;   ///< one per scene
};

/// How to make or check references.
struct ReferenceOptions {
  std::filesystem::path renderer;         ///< a raylab-render built with the solutions
  std::filesystem::path output;           ///< the reference_images folder
  std::vector<std::string> assignments;   ///< ids or short ids; empty means all
  double timeout_seconds = 120.0;         ///< per scene
  /// Called with one line of progress per scene ("a3-spheres/origin-flat: 0.01 s").
  std::function<void(const std::string&)> progress;
};

/// What `--check` found for one scene.
struct ReferenceCheck {
  std::string assignment;  ///< the assignment's id
  std::string scene;       ///< the scene's name
  bool ok = false;         ///< the reference is up to date and still matches
  std::string problem;     ///< why not, when not ok
};

/// "fnv1a64:<16 hex digits>": a fingerprint of \p bytes (to notice a changed scene; not secure).
std::string fingerprint(std::string_view bytes);

/// The renderer's `--version` line; throws std::runtime_error unless its units are the solutions.
std::string solution_renderer_version(const std::filesystem::path& renderer);

/**
 * \brief Renders every scene of the chosen assignments with the solution renderer and writes
 * the references and their manifests (each file atomically). Stale images of scenes that no
 * longer exist are removed.
 * \throws std::runtime_error naming the scene when a render fails.
 */
void make_references(const Course& course, const ReferenceOptions& options);

/**
 * \brief Renders every scene again, into a scratch folder, and checks each against its
 * reference: the reference exists, its scene is unchanged (same fingerprint), the renderer's
 * image matches it by the grading comparison (\ref compare_image_files), and no reference is
 * left over from a scene that is gone.
 */
std::vector<ReferenceCheck> check_references(const Course& course, const ReferenceOptions& options,
                                             const std::filesystem::path& scratch);

/// Reads a references.json. \throws std::runtime_error naming the file when it is not valid.
ReferenceList read_reference_list(const std::filesystem::path& file);

/// The folder of an assignment's references: `<output>/<id>`, or `<output>/<id>/hidden`.
std::filesystem::path reference_folder(const std::filesystem::path& output, const std::string& id,
                                       bool hidden);

}  // namespace raylab
