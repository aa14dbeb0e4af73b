#include "raylab/handout.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "raylab/file_io.h"
#include "raylab/references.h"

namespace raylab {
namespace {

namespace fs = std::filesystem;

/// Largest file a handout copies or the leak check reads (the course has none near it).
constexpr std::uintmax_t max_file_bytes = 64u << 20;
/// Shortest trimmed line that counts as distinctive (shorter ones are boilerplate: braces,
/// `return t;`, `namespace raylab {`).
constexpr std::size_t min_distinctive_length = 24;

bool starts_with(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

/// Top-level files that go in as they are.
const std::set<std::string> top_level_files = {"CMakeLists.txt", "setup.sh", ".gitignore",
                                                ".clang-format"};
/// Folders that go in whole, apart from the exceptions below.
const std::vector<std::string> included_folders = {"cmake/", "framework/", "assignments/",
                                                   "docs/", "autograder/", "reference_images/"};
/// Folders that never go in, even inside an included one.
const std::vector<std::string> secret_folders = {"solutions/", "autograder/hidden/",
                                                 "autograder/examples/"};

bool is_hidden_reference(const std::string& relative) {
  // reference_images/<aN>/hidden/...
  if (!starts_with(relative, "reference_images/")) return false;
  const std::size_t slash = relative.find('/', std::string_view("reference_images/").size());
  return slash != std::string::npos && starts_with(std::string_view(relative).substr(slash + 1), "hidden/");
}

bool is_secret(const std::string& relative) {
  return is_hidden_reference(relative) ||
         std::any_of(secret_folders.begin(), secret_folders.end(),
                     [&](const std::string& folder) { return starts_with(relative, folder); });
}

/// Every regular file under \p folder, relative to \p root, skipping build/ and .git/.
std::vector<std::string> files_under(const fs::path& root, const fs::path& folder) {
  std::vector<std::string> files;
  if (!fs::is_directory(folder)) return files;
  for (auto it = fs::recursive_directory_iterator(folder); it != fs::recursive_directory_iterator(); ++it) {
    const std::string relative = fs::relative(it->path(), root).generic_string();
    if (it->is_directory() && (relative == "build" || relative == ".git" || starts_with(relative, "build/"))) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && !it->is_symlink()) {
      files.push_back(relative);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string trim(std::string_view line) {
  const auto first = line.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = line.find_last_not_of(" \t\r");
  return std::string(line.substr(first, last - first + 1));
}

/// Secret files whose lines are compared one by one: code and scenes. (Generated data, such as
/// a hidden references.json, shares structural lines with its public twin; it is compared by
/// bytes only.)
bool is_source(const fs::path& file) {
  static const std::set<std::string> extensions = {".cpp", ".h", ".hpp", ".toml", ".cmake",
                                                   ".txt", ".md", ".sh"};
  return extensions.count(file.extension().string()) > 0;
}

bool looks_like_text(const std::string& bytes) {
  return bytes.find('\0') == std::string::npos;
}

/// The trimmed lines of \p text that are long enough to be distinctive.
std::set<std::string> long_lines(const std::string& text) {
  std::set<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string line = trim(std::string_view(text).substr(start, end - start));
    if (line.size() >= min_distinctive_length) lines.insert(std::move(line));
    start = end + 1;
  }
  return lines;
}

/// The students' presets: the configure, build and test presets named "base" or "student".
std::string student_presets(const fs::path& root) {
  nlohmann::ordered_json presets =
      nlohmann::ordered_json::parse(read_file(root / "CMakePresets.json", max_file_bytes));
  for (const char* kind : {"configurePresets", "buildPresets", "testPresets"}) {
    nlohmann::ordered_json kept = nlohmann::ordered_json::array();
    for (const auto& preset : presets.at(kind)) {
      const std::string name = preset.at("name").get<std::string>();
      if (name == "base" || name == "student") kept.push_back(preset);
    }
    presets[kind] = kept;
  }
  presets.erase("workflowPresets");
  return presets.dump(2) + "\n";
}

}  // namespace

bool belongs_in_handout(const std::string& relative) {
  if (is_secret(relative)) return false;
  if (top_level_files.count(relative) > 0) return true;
  return std::any_of(included_folders.begin(), included_folders.end(),
                     [&](const std::string& folder) { return starts_with(relative, folder); });
}

std::vector<fs::path> secret_files(const fs::path& root) {
  std::vector<fs::path> secrets;
  for (const std::string& relative : files_under(root, root)) {
    if (is_secret(relative)) secrets.emplace_back(relative);
  }
  return secrets;
}

std::vector<Leak> find_leaks(const fs::path& handout, const fs::path& root) {
  // Fingerprints of every secret; distinctive lines of the secret sources; hidden scene names.
  std::map<std::string, std::string> secret_by_fingerprint;
  std::map<std::string, std::string> secret_by_line;
  std::set<std::string> hidden_scene_names;
  for (const fs::path& secret : secret_files(root)) {
    const std::string bytes = read_file(root / secret, max_file_bytes);
    secret_by_fingerprint.emplace(fingerprint(bytes), secret.generic_string());
    if (is_source(secret) && looks_like_text(bytes)) {
      for (const std::string& line : long_lines(bytes)) secret_by_line.emplace(line, secret.generic_string());
    }
    if (starts_with(secret.generic_string(), "autograder/hidden/") && secret.extension() == ".toml" &&
        secret.filename() != "hidden.toml") {
      hidden_scene_names.insert(secret.stem().string());
    }
  }
  // A line that also stands in the tree's public code outside assignments/ (the framework, the
  // grader's own code, the docs) is common code such as `#include "raylab/plane.h"`, not a
  // secret. What remains is what only the secrets (and, if leaked, the assignments) hold.
  for (const std::string& relative : files_under(root, root)) {
    if (is_secret(relative) || starts_with(relative, "assignments/") || !belongs_in_handout(relative)) continue;
    const std::string bytes = read_file(root / relative, max_file_bytes);
    if (!looks_like_text(bytes)) continue;
    for (const std::string& line : long_lines(bytes)) secret_by_line.erase(line);
  }

  std::vector<Leak> leaks;
  for (const std::string& relative : files_under(handout, handout)) {
    const std::string bytes = read_file(handout / relative, max_file_bytes);
    if (const auto same = secret_by_fingerprint.find(fingerprint(bytes)); same != secret_by_fingerprint.end()) {
      leaks.push_back({relative, "the same bytes as " + same->second});
      continue;
    }
    const fs::path name(relative);
    if (hidden_scene_names.count(name.stem().string()) > 0 &&
        (name.extension() == ".toml" || name.extension() == ".png")) {
      leaks.push_back({relative, "the name of the hidden scene " + name.stem().string()});
      continue;
    }
    if (!looks_like_text(bytes)) continue;
    for (const std::string& line : long_lines(bytes)) {
      if (const auto found = secret_by_line.find(line); found != secret_by_line.end()) {
        leaks.push_back({relative, fmt::format("a line of {}: \"{}\"", found->second, line)});
        break;
      }
    }
  }
  return leaks;
}

HandoutSummary make_handout(const fs::path& root, const fs::path& output) {
  if (fs::exists(output) && !fs::is_empty(output)) {
    throw std::runtime_error(fmt::format("{} exists and is not empty; give a new folder",
                                         output.string()));
  }
  const fs::path readme = root / "docs" / "handout" / "README.md";
  if (!fs::exists(readme)) {
    throw std::runtime_error(fmt::format("{} is missing: the students' README", readme.string()));
  }
  HandoutSummary summary;
  auto write = [&](const std::string& relative, const std::string& bytes) {
    const fs::path target = output / relative;
    fs::create_directories(target.parent_path());
    write_file_atomically(target, bytes);
    fs::permissions(target, fs::status(root / relative).permissions());
    ++summary.files;
    summary.bytes += bytes.size();
  };
  for (const std::string& relative : files_under(root, root)) {
    if (belongs_in_handout(relative)) write(relative, read_file(root / relative, max_file_bytes));
  }
  write("CMakePresets.json", student_presets(root));
  write("README.md", read_file(readme, max_file_bytes));

  const std::vector<Leak> leaks = find_leaks(output, root);
  if (!leaks.empty()) {
    std::string message = fmt::format("the handout would leak {} secret(s), so it was not kept:", leaks.size());
    for (const Leak& leak : leaks) message += fmt::format("\n  {}: {}", leak.file.generic_string(), leak.what);
    fs::remove_all(output);
    throw std::runtime_error(message);
  }
  return summary;
}

}  // namespace raylab
