#pragma once
/// \file
/// \brief The students' handout: the tree without the instructors' secrets, checked by content.
///
/// What goes in is an allow-list, so a new secret folder stays out unless someone lets it in:
/// the top-level build files, `cmake/`, `framework/`, `assignments/` (stubs, public tests,
/// scenes, manifests, READMEs), `docs/`, `autograder/` without `hidden/` and `examples/` (so
/// students can build `raylab diff` and `raylab check`), and `reference_images/<aN>/` without
/// `hidden/`. `CMakePresets.json` keeps only the student preset, and the README is the
/// students' (`docs/handout/README.md`). Never in it: `solutions/`, `autograder/hidden/`,
/// `autograder/examples/`, hidden references, `.ci/`, `build/`, `.git/`.
///
/// After writing, \ref find_leaks checks the handout by content, not only by name: no file may
/// equal a secret file byte for byte, no text file may contain a distinctive line of a secret
/// file, and no file name may be a hidden scene's name.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace raylab {

/// A secret found in a handout.
struct Leak {
  std::filesystem::path file;  ///< the handout file, relative to the handout's top
  std::string what;            ///< what it leaks, e.g. "the same bytes as solutions/a3-spheres/sphere.cpp"
};

/// What \ref make_handout wrote.
struct HandoutSummary {
  std::size_t files = 0;       ///< files written
  std::uintmax_t bytes = 0;    ///< their total size
};

/// True when the file at \p relative (from the tree's top, generic separators) belongs in the
/// handout by the allow-list above.
bool belongs_in_handout(const std::string& relative);

/**
 * \brief The secrets of the tree at \p root that no handout may hold: every file under
 * `solutions/`, `autograder/hidden/`, `autograder/examples/` and `reference_images/<aN>/hidden/`,
 * relative to \p root.
 */
std::vector<std::filesystem::path> secret_files(const std::filesystem::path& root);

/**
 * \brief Checks the handout at \p handout against the secrets of the tree at \p root.
 *
 * Line by line: a line of a secret source (code or scene, at least 24 characters trimmed) in a
 * handout file is a leak unless the same line stands in the tree's public code outside
 * assignments/ (the framework, the grader's own code, the docs), which makes it common code
 * such as `#include "raylab/plane.h"`. So a line of solution code pasted into a stub, a public
 * test, a scene or a README is caught. (A line pasted into the framework's own code is not:
 * there it counts as common; a whole secret file is caught anywhere by its bytes.)
 */
std::vector<Leak> find_leaks(const std::filesystem::path& handout, const std::filesystem::path& root);

/**
 * \brief Writes the handout of the tree at \p root into \p output (which must not exist or be
 * empty), then runs \ref find_leaks on it. When anything leaks, the handout is removed again
 * and std::runtime_error lists every leak.
 */
HandoutSummary make_handout(const std::filesystem::path& root, const std::filesystem::path& output);

}  // namespace raylab
