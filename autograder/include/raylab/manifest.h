#pragma once
/// \file
/// \brief The assignment manifests (`assignments/<aN>/assignment.toml`) and the grader's hidden
/// scene lists (`autograder/hidden/<aN>/hidden.toml`): what the tools read about the course.
///
/// \section manifest_schema The manifest's schema
///
/// Every key below is required unless marked optional; an unknown key is an error, and every
/// error names the file, line and column. Paths are relative to the manifest's own folder unless
/// said otherwise.
///
/// ```toml
/// schema = 1                        # the version of this schema
/// id = "a3-spheres"                 # must equal the folder name
/// number = 3                        # the order in the course, 1, 2, 3, ...; unique
/// title = "Spheres"                 # shown in reports and the docs
/// lecture = "more-geometry"         # the lecture the assignment follows
/// slides = [23, 35]                 # its first and last slide
///
/// [files]
/// # What students write, relative to assignments/: this assignment's files and the earlier
/// # assignments' (a submission for a3 holds all five). The grader takes exactly these.
/// student = ["a1-vectors/vector.cpp", "a1-vectors/point.cpp", "a2-rays-planes/ray.cpp",
///            "a2-rays-planes/plane.cpp", "a3-spheres/sphere.cpp"]
/// public_tests = ["tests/sphere_test.cpp"]
///
/// [time_limit]
/// # A scene's time limit is max(minimum_seconds, factor × the reference's render time).
/// factor = 10.0
/// minimum_seconds = 10.0
///
/// [submission]
/// max_file_bytes = 262144         # one student file
/// max_archive_bytes = 4194304     # a .zip or .tar(.gz) as handed in
/// max_expanded_bytes = 16777216   # everything an archive expands to
/// max_entries = 1000              # entries in an archive
///
/// [[scenes]]                      # one per public scene; every scenes/*.toml must be listed
/// file = "scenes/origin-flat.toml"
/// points = 1.0
/// ```
///
/// The hidden list, `autograder/hidden/<aN>/hidden.toml`, never in the handout:
///
/// ```toml
/// schema = 1
/// assignment = "a3-spheres"       # must equal the folder name
/// [[scenes]]                      # every *.toml beside it must be listed
/// file = "far-big-depth.toml"
/// points = 2.0
/// ```

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "raylab/config_error.h"

namespace raylab {

/// A manifest or hidden list breaks the schema; the message is `file:line:column: problem`.
class ManifestError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

/// One scene of an assignment, public or hidden.
struct ManifestScene {
  std::filesystem::path file;  ///< the scene file, absolute
  std::string name;            ///< its file name without `.toml`, e.g. "origin-flat"
  double points = 0.0;         ///< what rendering it right is worth
  bool hidden = false;         ///< true for the grader's hidden scenes
};

/// How long a student's render of a scene may take.
struct TimeLimit {
  double factor = 10.0;           ///< times the reference's render time
  double minimum_seconds = 10.0;  ///< never less than this
  /// max(minimum_seconds, factor × \p reference_seconds).
  double seconds_for(double reference_seconds) const;
};

/// What a submission may be; intake refuses anything beyond.
struct SubmissionLimits {
  std::uintmax_t max_file_bytes = 262144;        ///< one student file
  std::uintmax_t max_archive_bytes = 4194304;    ///< an archive as handed in
  std::uintmax_t max_expanded_bytes = 16777216;  ///< all an archive expands to
  std::size_t max_entries = 1000;                ///< entries in an archive
};

/// One assignment, as its manifest (and, for the grader, its hidden list) describes it.
struct Manifest {
  std::filesystem::path file;    ///< the manifest, absolute
  std::filesystem::path folder;  ///< assignments/<id>, absolute
  std::string id;                ///< e.g. "a3-spheres"
  int number = 0;                ///< the order in the course, from 1
  std::string title;             ///< e.g. "Spheres"
  std::string lecture;           ///< the lecture's short name, e.g. "more-geometry"
  int first_slide = 0;           ///< the first slide the assignment covers
  int last_slide = 0;            ///< the last one
  /// What students write, relative to assignments/ (e.g. "a1-vectors/vector.cpp"), this
  /// assignment's and the earlier ones', in the manifest's order.
  std::vector<std::string> student_files;
  std::vector<std::filesystem::path> public_tests;  ///< absolute
  std::vector<ManifestScene> scenes;  ///< the public scenes, then the hidden ones if loaded
  TimeLimit time_limit;               ///< per-scene render time limits
  SubmissionLimits submission;        ///< intake limits

  /// "a3": the short name students type (`raylab check a3`).
  std::string short_id() const;
  /// The public scenes only.
  std::vector<ManifestScene> public_scenes() const;
  /// The hidden scenes only (empty when none were loaded).
  std::vector<ManifestScene> hidden_scenes() const;
};

/**
 * \brief Loads and checks `assignments/<id>/assignment.toml`.
 *
 * Checks, beyond the schema: `id` equals the folder name; every student file, public test and
 * scene exists; every `.toml` file in the folder's `scenes/` is listed (so no scene is forgotten);
 * points are ≥ 0; the slides are ordered.
 * \throws ManifestError naming file, line and column.
 */
Manifest load_manifest(const std::filesystem::path& file);

/**
 * \brief Adds the scenes of a hidden list (`autograder/hidden/<id>/hidden.toml`) to \p manifest.
 * \throws ManifestError when the list names another assignment, a missing file, or leaves out
 *     a scene file that lies beside it.
 */
void add_hidden_scenes(Manifest& manifest, const std::filesystem::path& hidden_list);

/// Every assignment of a tree.
struct Course {
  std::filesystem::path root;        ///< the tree's top folder, absolute
  std::vector<Manifest> assignments;  ///< ordered by number
  bool has_hidden = false;            ///< true when autograder/hidden/ was found and loaded
};

/**
 * \brief Loads every `assignments/<id>/assignment.toml` under \p root, ordered by number, with the
 * hidden lists from `autograder/hidden/<id>/hidden.toml` when that folder exists (it does not
 * in a student's handout).
 * \throws ManifestError for a broken manifest, two assignments with one number, or a hidden
 *     folder without its list.
 */
Course load_course(const std::filesystem::path& root);

/**
 * \brief The assignment called \p name, by its id ("a3-spheres") or short id ("a3").
 * \throws std::invalid_argument naming the assignments there are.
 */
const Manifest& find_assignment(const Course& course, std::string_view name);

}  // namespace raylab
