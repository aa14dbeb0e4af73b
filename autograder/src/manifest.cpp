// The assignment manifests and the hidden scene lists: the shared strict TOML reader
// (raylab/toml_reader.h) reads them, this file checks what they say against the tree.

#include "raylab/manifest.h"

#include <algorithm>
#include <initializer_list>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "raylab/file_io.h"
#include "raylab/image_error.h"
#include "raylab/toml_reader.h"

namespace raylab {

namespace fs = std::filesystem;

double TimeLimit::seconds_for(double reference_seconds) const {
  return std::max(minimum_seconds, factor * reference_seconds);
}

std::string Manifest::short_id() const { return id.substr(0, id.find('-')); }

std::vector<ManifestScene> Manifest::public_scenes() const {
  std::vector<ManifestScene> chosen;
  std::copy_if(scenes.begin(), scenes.end(), std::back_inserter(chosen),
               [](const ManifestScene& scene) { return !scene.hidden; });
  return chosen;
}

std::vector<ManifestScene> Manifest::hidden_scenes() const {
  std::vector<ManifestScene> chosen;
  std::copy_if(scenes.begin(), scenes.end(), std::back_inserter(chosen),
               [](const ManifestScene& scene) { return scene.hidden; });
  return chosen;
}

namespace {

/// The schema version this code reads.
constexpr std::int64_t manifest_schema = 1;

/// The largest manifest or hidden list read: 1 MiB (they are a few kilobytes).
constexpr std::uintmax_t max_manifest_bytes = 1u << 20;

/// The largest byte limit a manifest may set for a submission: 1 TiB, far beyond any sense.
constexpr std::int64_t max_byte_limit = std::int64_t{1} << 40;

/// The most archive entries a manifest may allow.
constexpr std::int64_t max_entry_limit = 1000000;

/// The highest assignment number and slide number accepted.
constexpr std::int64_t max_number = 999;

/// The manifests' file names.
constexpr const char* manifest_file_name = "assignment.toml";
constexpr const char* hidden_list_file_name = "hidden.toml";

/// The keys each table may hold.
constexpr std::initializer_list<const char*> manifest_keys = {
    "schema", "id", "number", "title", "lecture", "slides", "files", "time_limit", "submission",
    "scenes"};
constexpr std::initializer_list<const char*> files_keys = {"student", "public_tests"};
constexpr std::initializer_list<const char*> time_limit_keys = {"factor", "minimum_seconds"};
constexpr std::initializer_list<const char*> submission_keys = {
    "max_file_bytes", "max_archive_bytes", "max_expanded_bytes", "max_entries"};
constexpr std::initializer_list<const char*> scene_keys = {"file", "points"};
constexpr std::initializer_list<const char*> hidden_keys = {"schema", "assignment", "scenes"};

/// Runs \p load and turns the shared reader's ConfigError into a ManifestError, word for word.
template <typename Load>
auto as_manifest_errors(Load load) {
  try {
    return load();
  } catch (const ManifestError&) {
    throw;
  } catch (const ConfigError& error) {
    throw ManifestError(error.file(), error.where(), error.problem());
  }
}

/// The text of \p file, or a ManifestError at its start.
std::string read_manifest_text(const fs::path& file) {
  try {
    return read_file(file, max_manifest_bytes);
  } catch (const ImageFileError& error) {
    throw ManifestError(file.string(), SourceLocation{1, 1},
                        fmt::format("cannot read the file: {}", error.what()));
  }
}

/// True when \p path is relative and stays inside the folder it is relative to.
bool stays_inside(const fs::path& path) {
  if (path.empty() || path.is_absolute() || path.has_root_name()) return false;
  return std::none_of(path.begin(), path.end(), [](const fs::path& part) { return part == ".."; });
}

/// Checks that element \p index of the array \p key names a file inside \p base that exists.
/// \p what says what it is, e.g. "student file"; \p base_name how messages name \p base.
fs::path existing_file(const TomlTableReader& table, const char* key, std::size_t index,
                       const std::string& relative, const fs::path& base,
                       const std::string& what, const std::string& base_name) {
  if (!stays_inside(relative)) {
    table.fail_at_element(key, index,
                          fmt::format("the {} \"{}\" must be a path relative to {}, without '..'",
                                      what, relative, base_name));
  }
  const fs::path file = (base / relative).lexically_normal();
  std::error_code error;
  if (!fs::is_regular_file(file, error)) {
    table.fail_at_element(key, index, fmt::format("the {} \"{}\" does not exist (looked for {})",
                                                  what, relative, file.string()));
  }
  return file;
}

/// Refuses a second entry equal to an earlier one of \p values.
void refuse_duplicates(const TomlTableReader& table, const char* key,
                       const std::vector<std::string>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::find(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(i), values[i]) !=
        values.begin() + static_cast<std::ptrdiff_t>(i)) {
      table.fail_at_element(key, i, fmt::format("\"{}\" is listed twice", values[i]));
    }
  }
}

/// Reads the schema version and refuses any but the one this code knows.
void check_schema(const TomlTableReader& root) {
  const std::int64_t schema = root.required_integer("schema", 1, max_number);
  if (schema != manifest_schema) {
    root.fail_at_key("schema", fmt::format("schema {} is not one this raylab reads; it reads "
                                           "schema = {}",
                                           schema, manifest_schema));
  }
}

/// A [[scenes]] entry as written: the file (relative to \p base, checked to exist) and points.
struct SceneEntry {
  fs::path file;        ///< absolute
  double points = 0.0;  ///< ≥ 0
};

/// Reads the [[scenes]] list of \p root; each file relative to \p base.
std::vector<SceneEntry> read_scene_entries(const TomlTableReader& root, const fs::path& base) {
  return root.read_list<SceneEntry>("scenes", "[[scenes]]", [&](const TomlTableReader& scene) {
    scene.allow_only(scene_keys);
    const std::string relative = scene.required_string("file", "the scene file, e.g. "
                                                               "\"scenes/origin-flat.toml\"");
    if (!stays_inside(relative) || fs::path(relative).extension() != ".toml") {
      scene.fail_at_key("file", fmt::format("{} file \"{}\" must be a .toml path relative to "
                                            "the folder of this file, without '..'",
                                            scene.context(), relative));
    }
    SceneEntry entry;
    entry.file = (base / relative).lexically_normal();
    std::error_code error;
    if (!fs::is_regular_file(entry.file, error)) {
      scene.fail_at_key("file", fmt::format("{} file \"{}\" does not exist (looked for {})",
                                            scene.context(), relative, entry.file.string()));
    }
    entry.points = scene.required_non_negative_number("points", "what the scene is worth, >= 0");
    return entry;
  });
}

/// Adds \p entries to \p manifest as scenes, refusing a name it already has. \p root is the
/// table that listed them, for the error's location.
void add_scenes(Manifest& manifest, const std::vector<SceneEntry>& entries, bool hidden,
                const TomlTableReader& root) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    ManifestScene scene{entries[i].file, entries[i].file.stem().string(), entries[i].points,
                        hidden};
    const auto same_name = [&](const ManifestScene& other) { return other.name == scene.name; };
    const auto earlier = std::find_if(manifest.scenes.begin(), manifest.scenes.end(), same_name);
    if (earlier != manifest.scenes.end()) {
      root.fail_at_element("scenes", i,
                           fmt::format("{} has two scenes named \"{}\" ({} and {}); each "
                                       "scene's file name must be unique in its assignment",
                                       manifest.id, scene.name, earlier->file.string(),
                                       scene.file.string()));
    }
    manifest.scenes.push_back(std::move(scene));
  }
}

/// The *.toml files directly in \p folder, sorted, leaving out \p except.
std::vector<fs::path> toml_files_in(const fs::path& folder, const fs::path& except = {}) {
  std::vector<fs::path> files;
  std::error_code error;
  if (!fs::is_directory(folder, error)) return files;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    const fs::path path = entry.path().lexically_normal();
    if (entry.is_regular_file() && path.extension() == ".toml" && path != except) {
      files.push_back(path);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Refuses a scene file in \p folder that \p entries do not list: no scene is forgotten.
void refuse_unlisted(const TomlTableReader& root, const std::vector<SceneEntry>& entries,
                     const fs::path& folder, const fs::path& except, const std::string& shown) {
  for (const fs::path& file : toml_files_in(folder, except)) {
    const bool listed = std::any_of(entries.begin(), entries.end(),
                                    [&](const SceneEntry& entry) { return entry.file == file; });
    if (!listed) {
      root.fail_at_key("scenes", fmt::format("the scene {}{} is not listed; add a [[scenes]] "
                                             "entry for it (with its points) or remove the file",
                                             shown, file.filename().string()));
    }
  }
}

/// Reads the [files] table into \p manifest.
void read_files(const TomlTableReader& root, Manifest& manifest) {
  const TomlTableReader files(
      root.file(), root.required_table("files", "a table [files] with student and public_tests"),
      "[files]");
  files.allow_only(files_keys);

  const fs::path assignments = manifest.folder.parent_path();
  manifest.student_files = files.required_strings(
      "student", "the files students write, relative to assignments/");
  if (manifest.student_files.empty()) {
    files.fail_at_key("student", "[files] student must name at least one file students write");
  }
  refuse_duplicates(files, "student", manifest.student_files);
  for (std::size_t i = 0; i < manifest.student_files.size(); ++i) {
    existing_file(files, "student", i, manifest.student_files[i], assignments, "student file",
                  "assignments/");
    manifest.student_files[i] =
        fs::path(manifest.student_files[i]).lexically_normal().generic_string();
  }

  const std::vector<std::string> tests =
      files.required_strings("public_tests", "the public tests, relative to the manifest");
  refuse_duplicates(files, "public_tests", tests);
  for (std::size_t i = 0; i < tests.size(); ++i) {
    manifest.public_tests.push_back(existing_file(files, "public_tests", i, tests[i],
                                                  manifest.folder, "public test",
                                                  "the assignment's folder"));
  }
}

/// Reads the [time_limit] table.
TimeLimit read_time_limit(const TomlTableReader& root) {
  const TomlTableReader table(
      root.file(),
      root.required_table("time_limit", "a table [time_limit] with factor and minimum_seconds"),
      "[time_limit]");
  table.allow_only(time_limit_keys);
  TimeLimit limit;
  limit.factor = table.required_number("factor", "times the reference's render time, > 0");
  if (!(limit.factor > 0.0)) {
    table.fail_at_key("factor", fmt::format("[time_limit] factor must be greater than 0, found {}",
                                            limit.factor));
  }
  limit.minimum_seconds =
      table.required_non_negative_number("minimum_seconds", "the shortest limit, in seconds");
  return limit;
}

/// Reads the [submission] table.
SubmissionLimits read_submission(const TomlTableReader& root) {
  const TomlTableReader table(
      root.file(),
      root.required_table("submission", "a table [submission] with max_file_bytes, "
                                        "max_archive_bytes, max_expanded_bytes, max_entries"),
      "[submission]");
  table.allow_only(submission_keys);
  const auto bytes = [&](const char* key) {
    return static_cast<std::uintmax_t>(table.required_integer(key, 1, max_byte_limit));
  };
  SubmissionLimits limits;
  limits.max_file_bytes = bytes("max_file_bytes");
  limits.max_archive_bytes = bytes("max_archive_bytes");
  limits.max_expanded_bytes = bytes("max_expanded_bytes");
  limits.max_entries =
      static_cast<std::size_t>(table.required_integer("max_entries", 1, max_entry_limit));
  return limits;
}

/// Reads and checks one manifest; \p number_where receives where its number is written.
Manifest read_manifest(const fs::path& given, SourceLocation& number_where) {
  const std::string name = given.string();
  const std::string text = read_manifest_text(given);
  return as_manifest_errors([&] {
    const toml::table document = parse_toml(text, name);
    const TomlTableReader root(name, document, "the manifest");
    root.allow_only(manifest_keys);
    check_schema(root);

    Manifest manifest;
    manifest.file = fs::absolute(given).lexically_normal();
    manifest.folder = manifest.file.parent_path();
    manifest.id = root.required_string("id", "the assignment's folder name, e.g. \"a3-spheres\"");
    const std::string folder_name = manifest.folder.filename().string();
    if (manifest.id != folder_name) {
      root.fail_at_key("id", fmt::format("id \"{}\" must equal the name of the manifest's folder, "
                                         "\"{}\"",
                                         manifest.id, folder_name));
    }
    manifest.number = static_cast<int>(root.required_integer("number", 1, max_number));
    if (const toml::node* number = root.find("number"); number != nullptr) {
      number_where = location_of(number->source());
    }
    manifest.title = root.required_string("title", "the assignment's title, e.g. \"Spheres\"");
    if (manifest.title.empty()) root.fail_at_key("title", "title must not be empty");
    manifest.lecture =
        root.required_string("lecture", "the lecture's short name, e.g. \"more-geometry\"");
    const auto slides = root.required_integers("slides", 2, 1, max_number, "[first, last]");
    manifest.first_slide = static_cast<int>(slides[0]);
    manifest.last_slide = static_cast<int>(slides[1]);
    if (manifest.first_slide > manifest.last_slide) {
      root.fail_at_key("slides", fmt::format("slides [{}, {}] must be [first, last] with first "
                                             "<= last",
                                             manifest.first_slide, manifest.last_slide));
    }
    read_files(root, manifest);
    manifest.time_limit = read_time_limit(root);
    manifest.submission = read_submission(root);

    const std::vector<SceneEntry> scenes = read_scene_entries(root, manifest.folder);
    refuse_unlisted(root, scenes, manifest.folder / "scenes", {}, "scenes/");
    add_scenes(manifest, scenes, false, root);
    return manifest;
  });
}

/// The names of \p course's assignments, for messages: "a1 (a1-vectors), a2 (...)".
std::string assignment_names(const Course& course) {
  std::string names;
  for (const Manifest& manifest : course.assignments) {
    if (!names.empty()) names += ", ";
    names += fmt::format("{} ({})", manifest.short_id(), manifest.id);
  }
  return names;
}

}  // namespace

Manifest load_manifest(const fs::path& file) {
  SourceLocation number_where;
  return read_manifest(file, number_where);
}

void add_hidden_scenes(Manifest& manifest, const fs::path& hidden_list) {
  const std::string name = hidden_list.string();
  const std::string text = read_manifest_text(hidden_list);
  as_manifest_errors([&] {
    const toml::table document = parse_toml(text, name);
    const TomlTableReader root(name, document, "the hidden list");
    root.allow_only(hidden_keys);
    check_schema(root);
    const fs::path list = fs::absolute(hidden_list).lexically_normal();
    const fs::path folder = list.parent_path();

    const std::string assignment =
        root.required_string("assignment", "the assignment's id, e.g. \"a3-spheres\"");
    if (assignment != folder.filename().string()) {
      root.fail_at_key("assignment",
                       fmt::format("assignment \"{}\" must equal the name of the hidden list's "
                                   "folder, \"{}\"",
                                   assignment, folder.filename().string()));
    }
    if (assignment != manifest.id) {
      root.fail_at_key("assignment", fmt::format("this hidden list is for \"{}\", not for \"{}\"",
                                                 assignment, manifest.id));
    }
    const std::vector<SceneEntry> scenes = read_scene_entries(root, folder);
    refuse_unlisted(root, scenes, folder, list, "");
    add_scenes(manifest, scenes, true, root);
    return 0;
  });
}

Course load_course(const fs::path& root) {
  Course course;
  course.root = fs::absolute(root).lexically_normal();
  const fs::path assignments = course.root / "assignments";
  std::error_code error;
  if (!fs::is_directory(assignments, error)) {
    throw ManifestError(assignments.string(), SourceLocation{1, 1},
                        "no assignments folder here: is this a raylab tree?");
  }

  // Every assignments/<id>/assignment.toml; folders without one (assignments/testing) are not
  // assignments.
  std::vector<fs::path> manifests;
  for (const fs::directory_entry& entry : fs::directory_iterator(assignments)) {
    if (entry.is_directory() && fs::is_regular_file(entry.path() / manifest_file_name, error)) {
      manifests.push_back(entry.path() / manifest_file_name);
    }
  }
  std::sort(manifests.begin(), manifests.end());

  std::vector<std::pair<Manifest, SourceLocation>> loaded;
  for (const fs::path& file : manifests) {
    SourceLocation number_where;
    Manifest manifest = read_manifest(file, number_where);
    loaded.emplace_back(std::move(manifest), number_where);
  }
  std::stable_sort(loaded.begin(), loaded.end(), [](const auto& a, const auto& b) {
    return a.first.number < b.first.number;
  });
  for (std::size_t i = 1; i < loaded.size(); ++i) {
    const Manifest& previous = loaded[i - 1].first;
    const Manifest& manifest = loaded[i].first;
    if (manifest.number == previous.number) {
      throw ManifestError(manifest.file.string(), loaded[i].second,
                          fmt::format("number {} is also the number of {}; each assignment "
                                      "needs its own",
                                      manifest.number, previous.id));
    }
  }
  for (auto& entry : loaded) {
    const auto same_short_id = [&](const Manifest& other) {
      return other.short_id() == entry.first.short_id();
    };
    if (std::any_of(course.assignments.begin(), course.assignments.end(), same_short_id)) {
      throw ManifestError(entry.first.file.string(), SourceLocation{1, 1},
                          fmt::format("the short name \"{}\" (the id up to its first '-') is "
                                      "also another assignment's; students could not pick one",
                                      entry.first.short_id()));
    }
    course.assignments.push_back(std::move(entry.first));
  }

  // The hidden lists, on the instructors' side only.
  const fs::path hidden = course.root / "autograder" / "hidden";
  if (fs::is_directory(hidden, error)) {
    course.has_hidden = true;
    std::vector<fs::path> folders;
    for (const fs::directory_entry& entry : fs::directory_iterator(hidden)) {
      if (entry.is_directory()) folders.push_back(entry.path());
    }
    std::sort(folders.begin(), folders.end());
    for (const fs::path& folder : folders) {
      const std::string id = folder.filename().string();
      const auto manifest =
          std::find_if(course.assignments.begin(), course.assignments.end(),
                       [&](const Manifest& candidate) { return candidate.id == id; });
      const fs::path list = folder / hidden_list_file_name;
      if (manifest == course.assignments.end()) {
        throw ManifestError(folder.string(), SourceLocation{1, 1},
                            fmt::format("a hidden folder for \"{}\", which is no assignment "
                                        "(there are {})",
                                        id, assignment_names(course)));
      }
      if (!fs::is_regular_file(list, error)) {
        throw ManifestError(list.string(), SourceLocation{1, 1},
                            fmt::format("the hidden folder of {} has no {}: list its scenes "
                                        "there",
                                        id, hidden_list_file_name));
      }
      add_hidden_scenes(*manifest, list);
    }
  }
  return course;
}

const Manifest& find_assignment(const Course& course, std::string_view name) {
  std::vector<std::string> names;
  for (const Manifest& manifest : course.assignments) {
    if (manifest.id == name || manifest.short_id() == name) return manifest;
    names.push_back(manifest.short_id());
    names.push_back(manifest.id);
  }
  if (course.assignments.empty()) {
    throw std::invalid_argument(fmt::format("there is no assignment '{}': {} has no "
                                            "assignments",
                                            name, course.root.string()));
  }
  std::string message = fmt::format("there is no assignment '{}'", name);
  if (const auto suggestion = closest(name, names)) {
    message += fmt::format("; did you mean '{}'?", *suggestion);
  }
  message += fmt::format(" The assignments are {}.", assignment_names(course));
  throw std::invalid_argument(message);
}

}  // namespace raylab
