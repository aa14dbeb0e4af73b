// The manifests and hidden lists: every check load_manifest, add_hidden_scenes and load_course
// promise (raylab/manifest.h), on small trees written here, and the real course's manifests.

#include "raylab/manifest.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "raylab/file_io.h"

namespace fs = std::filesystem;
using raylab::Course;
using raylab::load_course;
using raylab::load_manifest;
using raylab::Manifest;
using raylab::ManifestError;
using raylab::ManifestScene;

namespace {

void put(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

/// The manifest of a miniature assignment, one key per line so tests can point at lines.
std::string manifest_text(const std::string& id, int number, const std::string& student,
                          const std::string& test, const std::string& scene) {
  std::ostringstream text;
  text << "schema = 1\n"                                   // line 1
       << "id = \"" << id << "\"\n"                        // line 2
       << "number = " << number << "\n"                    // line 3
       << "title = \"Title of " << id << "\"\n"            // line 4
       << "lecture = \"more-geometry\"\n"                  // line 5
       << "slides = [3, 6]\n"                              // line 6
       << "[files]\n"                                      // line 7
       << "student = [" << student << "]\n"                // line 8
       << "public_tests = [\"tests/" << test << "\"]\n"    // line 9
       << "[time_limit]\n"                                 // line 10
       << "factor = 2.5\n"                                 // line 11
       << "minimum_seconds = 4\n"                          // line 12
       << "[submission]\n"                                 // line 13
       << "max_file_bytes = 1000\n"                        // line 14
       << "max_archive_bytes = 2000\n"                     // line 15
       << "max_expanded_bytes = 3000\n"                    // line 16
       << "max_entries = 10\n"                             // line 17
       << "[[scenes]]\n"                                   // line 18
       << "file = \"scenes/" << scene << ".toml\"\n"       // line 19
       << "points = 2\n";                                  // line 20
  return text.str();
}

/// A miniature course: a2-second (number 2) and a10-tenth (number 10, which sorts first by
/// name), each with a student file, a public test, a scene and a hidden scene.
fs::path miniature_course(const std::string& name) {
  const fs::path root = fs::current_path() / "manifest-trees" / name;
  fs::remove_all(root);
  put(root / "assignments/a2-second/assignment.toml",
      manifest_text("a2-second", 2, "\"a2-second/second.cpp\"", "second_test.cpp", "one"));
  put(root / "assignments/a2-second/second.cpp", "// stub\n");
  put(root / "assignments/a2-second/tests/second_test.cpp", "// test\n");
  put(root / "assignments/a2-second/scenes/one.toml", "# a scene\n");
  put(root / "assignments/a10-tenth/assignment.toml",
      manifest_text("a10-tenth", 10, "\"a2-second/second.cpp\", \"a10-tenth/tenth.cpp\"",
                    "tenth_test.cpp", "ten"));
  put(root / "assignments/a10-tenth/tenth.cpp", "// stub\n");
  put(root / "assignments/a10-tenth/tests/tenth_test.cpp", "// test\n");
  put(root / "assignments/a10-tenth/scenes/ten.toml", "# a scene\n");
  put(root / "assignments/testing/support.h", "// not an assignment: no manifest\n");
  put(root / "autograder/hidden/a2-second/hidden.toml",
      "schema = 1\nassignment = \"a2-second\"\n[[scenes]]\nfile = \"secret.toml\"\npoints = 3\n");
  put(root / "autograder/hidden/a2-second/secret.toml", "# a hidden scene\n");
  return root;
}

/// The text of \p file with \p from replaced by \p to (which must be there).
void replace_in(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = raylab::read_file(file, 1u << 20);
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  put(file, text.replace(at, from.size(), to));
}

/// Runs \p load, which must throw a ManifestError in \p file at \p line:\p column (0: any
/// column) whose problem contains \p expected.
template <typename Load>
void check_error(Load load, const fs::path& file, int line, int column,
                 const std::string& expected) {
  try {
    load();
    FAIL("it loaded, but should have been refused");
  } catch (const ManifestError& error) {
    INFO(error.what());
    CHECK(fs::path(error.file()).lexically_normal() == file.lexically_normal());
    CHECK(error.where().line == line);
    if (column != 0) CHECK(error.where().column == column);
    CHECK(error.where().column >= 1);
    CHECK_THAT(error.problem(), Catch::Contains(expected));
    CHECK_THAT(error.what(), Catch::StartsWith(error.file() + ":" +
                                               std::to_string(error.where().line) + ":"));
  }
}

std::vector<std::string> names_of(const std::vector<ManifestScene>& scenes) {
  std::vector<std::string> names;
  for (const ManifestScene& scene : scenes) names.push_back(scene.name);
  return names;
}

/// Splits RAYLAB_UNIT_FILES ("a1-vectors/vector.cpp,a1-vectors/point.cpp,...").
std::vector<std::string> unit_files() {
  std::vector<std::string> files;
  std::istringstream list(RAYLAB_UNIT_FILES);
  for (std::string file; std::getline(list, file, ',');) files.push_back(file);
  return files;
}

}  // namespace

TEST_CASE("A miniature course loads in number order with its hidden scenes", "[manifest]") {
  const fs::path root = miniature_course("valid");
  const Course course = load_course(root);
  CHECK(course.has_hidden);
  CHECK(course.root == fs::absolute(root).lexically_normal());
  REQUIRE(course.assignments.size() == 2);

  const Manifest& second = course.assignments[0];
  CHECK(second.id == "a2-second");
  CHECK(second.short_id() == "a2");
  CHECK(second.number == 2);
  CHECK(second.title == "Title of a2-second");
  CHECK(second.lecture == "more-geometry");
  CHECK(second.first_slide == 3);
  CHECK(second.last_slide == 6);
  CHECK(second.file == root / "assignments/a2-second/assignment.toml");
  CHECK(second.folder == root / "assignments/a2-second");
  CHECK(second.student_files == std::vector<std::string>{"a2-second/second.cpp"});
  CHECK(second.public_tests ==
        std::vector<fs::path>{root / "assignments/a2-second/tests/second_test.cpp"});
  CHECK(second.time_limit.factor == 2.5);
  CHECK(second.time_limit.minimum_seconds == 4.0);
  CHECK(second.submission.max_file_bytes == 1000);
  CHECK(second.submission.max_archive_bytes == 2000);
  CHECK(second.submission.max_expanded_bytes == 3000);
  CHECK(second.submission.max_entries == 10);
  REQUIRE(second.scenes.size() == 2);
  CHECK(second.scenes[0].file == root / "assignments/a2-second/scenes/one.toml");
  CHECK(second.scenes[0].name == "one");
  CHECK(second.scenes[0].points == 2.0);
  CHECK_FALSE(second.scenes[0].hidden);
  CHECK(second.scenes[1].file == root / "autograder/hidden/a2-second/secret.toml");
  CHECK(second.scenes[1].points == 3.0);
  CHECK(second.scenes[1].hidden);
  CHECK(names_of(second.public_scenes()) == std::vector<std::string>{"one"});
  CHECK(names_of(second.hidden_scenes()) == std::vector<std::string>{"secret"});

  const Manifest& tenth = course.assignments[1];
  CHECK(tenth.id == "a10-tenth");
  CHECK(tenth.student_files ==
        std::vector<std::string>{"a2-second/second.cpp", "a10-tenth/tenth.cpp"});
  CHECK(tenth.hidden_scenes().empty());
}

TEST_CASE("Without autograder/hidden (a handout) the course has public scenes only",
          "[manifest]") {
  const fs::path root = miniature_course("no-hidden");
  fs::remove_all(root / "autograder");
  const Course course = load_course(root);
  CHECK_FALSE(course.has_hidden);
  CHECK(course.assignments[0].hidden_scenes().empty());
}

TEST_CASE("An unknown key is refused at its line and column, with a suggestion", "[manifest]") {
  const fs::path root = miniature_course("unknown-key");
  const fs::path file = root / "assignments/a2-second/assignment.toml";
  replace_in(file, "title =", "titel =");
  check_error([&] { load_manifest(file); }, file, 4, 1,
              "unknown key 'titel' in the manifest; did you mean 'title'?");
  replace_in(file, "titel =", "title =");
  replace_in(file, "factor =", "factr =");
  check_error([&] { load_manifest(file); }, file, 11, 1,
              "unknown key 'factr' in [time_limit]; did you mean 'factor'?");
}

TEST_CASE("A missing key is refused, saying what it should hold", "[manifest]") {
  const fs::path root = miniature_course("missing-key");
  const fs::path file = root / "assignments/a2-second/assignment.toml";
  replace_in(file, "lecture = \"more-geometry\"\n", "");
  check_error([&] { load_manifest(file); }, file, 1, 1, "the manifest is missing 'lecture'");
}

TEST_CASE("Broken TOML, a wrong type or a reversed slide range is refused", "[manifest]") {
  const fs::path root = miniature_course("broken");
  const fs::path file = root / "assignments/a2-second/assignment.toml";
  replace_in(file, "number = 2", "number = \"two\"");
  check_error([&] { load_manifest(file); }, file, 3, 10, "found the string \"two\"");
  replace_in(file, "number = \"two\"", "number = = 2");
  check_error([&] { load_manifest(file); }, file, 3, 0, "not valid TOML");
  replace_in(file, "number = = 2", "number = 2");
  replace_in(file, "slides = [3, 6]", "slides = [6, 3]");
  check_error([&] { load_manifest(file); }, file, 6, 10, "first <= last");
  replace_in(file, "slides = [6, 3]", "slides = [3, 6]");
  replace_in(file, "points = 2", "points = -1");
  check_error([&] { load_manifest(file); }, file, 20, 10, "points must be 0 or more, found -1");
}

TEST_CASE("An id that is not the folder's name is refused", "[manifest]") {
  const fs::path root = miniature_course("wrong-id");
  const fs::path file = root / "assignments/a2-second/assignment.toml";
  replace_in(file, "id = \"a2-second\"", "id = \"a2-secnd\"");
  check_error([&] { load_manifest(file); }, file, 2, 6,
              "id \"a2-secnd\" must equal the name of the manifest's folder, \"a2-second\"");
}

TEST_CASE("A student file, public test or scene that does not exist is refused", "[manifest]") {
  const fs::path root = miniature_course("missing-files");
  const fs::path file = root / "assignments/a10-tenth/assignment.toml";
  replace_in(file, "\"a10-tenth/tenth.cpp\"", "\"a10-tenth/tneth.cpp\"");
  check_error([&] { load_manifest(file); }, file, 8, 36,
              "the student file \"a10-tenth/tneth.cpp\" does not exist");
  replace_in(file, "\"a10-tenth/tneth.cpp\"", "\"../a10-tenth/tenth.cpp\"");
  check_error([&] { load_manifest(file); }, file, 8, 36, "without '..'");
  replace_in(file, "\"../a10-tenth/tenth.cpp\"", "\"a2-second/second.cpp\"");
  check_error([&] { load_manifest(file); }, file, 8, 36, "is listed twice");
  replace_in(file, "\", \"a2-second/second.cpp\"", "\", \"a10-tenth/tenth.cpp\"");
  CHECK_NOTHROW(load_manifest(file));

  replace_in(file, "tests/tenth_test.cpp", "tests/gone_test.cpp");
  check_error([&] { load_manifest(file); }, file, 9, 17,
              "the public test \"tests/gone_test.cpp\" does not exist");
  replace_in(file, "tests/gone_test.cpp", "tests/tenth_test.cpp");

  replace_in(file, "scenes/ten.toml", "scenes/gone.toml");
  check_error([&] { load_manifest(file); }, file, 19, 8,
              "[[scenes]] #1 file \"scenes/gone.toml\" does not exist");
}

TEST_CASE("A scene file in scenes/ that the manifest does not list is refused", "[manifest]") {
  const fs::path root = miniature_course("unlisted");
  const fs::path file = root / "assignments/a2-second/assignment.toml";
  put(root / "assignments/a2-second/scenes/forgotten.toml", "# a scene\n");
  check_error([&] { load_manifest(file); }, file, 18, 0,
              "the scene scenes/forgotten.toml is not listed");
}

TEST_CASE("Two assignments with one number are refused", "[manifest]") {
  const fs::path root = miniature_course("same-number");
  replace_in(root / "assignments/a10-tenth/assignment.toml", "number = 10", "number = 2");
  // a10-tenth is read first (by name), so the second of the two numbers is a2-second's.
  check_error([&] { load_course(root); }, root / "assignments/a2-second/assignment.toml", 3, 10,
              "number 2 is also the number of a10-tenth");
}

TEST_CASE("A hidden list for another assignment is refused", "[manifest]") {
  const fs::path root = miniature_course("hidden-wrong");
  const fs::path list = root / "autograder/hidden/a2-second/hidden.toml";
  replace_in(list, "assignment = \"a2-second\"", "assignment = \"a10-tenth\"");
  check_error([&] { load_course(root); }, list, 2, 14,
              "assignment \"a10-tenth\" must equal the name of the hidden list's folder");

  // Given to the wrong manifest directly, a correct list is refused as well.
  replace_in(list, "assignment = \"a10-tenth\"", "assignment = \"a2-second\"");
  Manifest tenth = load_manifest(root / "assignments/a10-tenth/assignment.toml");
  check_error([&] { raylab::add_hidden_scenes(tenth, list); }, list, 2, 14,
              "this hidden list is for \"a2-second\", not for \"a10-tenth\"");
}

TEST_CASE("A hidden scene that its list leaves out is refused", "[manifest]") {
  const fs::path root = miniature_course("hidden-unlisted");
  put(root / "autograder/hidden/a2-second/also-secret.toml", "# a hidden scene\n");
  check_error([&] { load_course(root); }, root / "autograder/hidden/a2-second/hidden.toml", 3,
              0, "the scene also-secret.toml is not listed");
}

TEST_CASE("A hidden folder without its list, or for no assignment, is refused", "[manifest]") {
  const fs::path root = miniature_course("hidden-no-list");
  put(root / "autograder/hidden/a10-tenth/secret.toml", "# a hidden scene\n");
  check_error([&] { load_course(root); }, root / "autograder/hidden/a10-tenth/hidden.toml", 1, 1,
              "has no hidden.toml");
  fs::remove_all(root / "autograder/hidden/a10-tenth");
  put(root / "autograder/hidden/a3-third/hidden.toml", "schema = 1\n");
  check_error([&] { load_course(root); }, root / "autograder/hidden/a3-third", 1, 1,
              "a hidden folder for \"a3-third\", which is no assignment");
}

TEST_CASE("find_assignment takes the id or the short id, and names the assignments there are",
          "[manifest]") {
  const Course course = load_course(miniature_course("find"));
  CHECK(raylab::find_assignment(course, "a2").id == "a2-second");
  CHECK(raylab::find_assignment(course, "a2-second").id == "a2-second");
  CHECK(raylab::find_assignment(course, "a10").id == "a10-tenth");
  try {
    raylab::find_assignment(course, "a3");
    FAIL("a3 was found");
  } catch (const std::invalid_argument& error) {
    CHECK_THAT(error.what(), Catch::Contains("there is no assignment 'a3'"));
    CHECK_THAT(error.what(), Catch::Contains("did you mean 'a2'?"));
    CHECK_THAT(error.what(), Catch::Contains("a2 (a2-second), a10 (a10-tenth)"));
  }
}

TEST_CASE("A scene's time limit is the larger of the minimum and factor times the reference",
          "[manifest]") {
  const raylab::TimeLimit limit{10.0, 10.0};
  CHECK(limit.seconds_for(0.01) == 10.0);  // a fast scene still gets the minimum
  CHECK(limit.seconds_for(3.0) == 30.0);   // 10 x 3 s
  const raylab::TimeLimit no_minimum{2.5, 0.0};
  CHECK(no_minimum.seconds_for(4.0) == 10.0);
}

TEST_CASE("The course's manifests load: a1, a2, a3 with public and hidden scenes",
          "[manifest][course]") {
  const Course course = load_course(RAYLAB_SOURCE_DIR);
  CHECK(course.has_hidden);
  REQUIRE(course.assignments.size() == 3);
  const std::vector<std::string> ids = {"a1-vectors", "a2-rays-planes", "a3-spheres"};
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Manifest& manifest = course.assignments[i];
    INFO(manifest.id);
    CHECK(manifest.id == ids[i]);
    CHECK(manifest.number == static_cast<int>(i + 1));
    CHECK(manifest.short_id() == "a" + std::to_string(i + 1));
    CHECK(manifest.public_scenes().size() >= 5);
    CHECK(manifest.hidden_scenes().size() == 3);
    CHECK_FALSE(manifest.public_tests.empty());
    // The defaults of the header are the course's settings.
    CHECK(manifest.time_limit.factor == raylab::TimeLimit{}.factor);
    CHECK(manifest.time_limit.minimum_seconds == raylab::TimeLimit{}.minimum_seconds);
    CHECK(manifest.submission.max_file_bytes == raylab::SubmissionLimits{}.max_file_bytes);
    CHECK(manifest.submission.max_entries == raylab::SubmissionLimits{}.max_entries);
  }
  CHECK(course.assignments[0].first_slide == 3);
  CHECK(course.assignments[2].last_slide == 35);
  const auto a3_public = names_of(course.assignments[2].public_scenes());
  CHECK(std::find(a3_public.begin(), a3_public.end(), "off-origin-normal") != a3_public.end());
}

TEST_CASE("Each assignment's student files are the earlier ones' plus its own, as CMake builds "
          "them",
          "[manifest][course]") {
  const Course course = load_course(RAYLAB_SOURCE_DIR);
  const std::vector<std::string> units = unit_files();
  REQUIRE_FALSE(units.empty());
  std::vector<std::string> ids_so_far;
  for (const Manifest& manifest : course.assignments) {
    INFO(manifest.id);
    ids_so_far.push_back(manifest.id);
    std::vector<std::string> expected;
    for (const std::string& unit : units) {
      const std::string folder = unit.substr(0, unit.find('/'));
      if (std::find(ids_so_far.begin(), ids_so_far.end(), folder) != ids_so_far.end()) {
        expected.push_back(unit);
      }
    }
    CHECK(manifest.student_files == expected);
  }
  // And no unit file belongs to no assignment.
  CHECK(course.assignments.back().student_files == units);
}
