#include "raylab/references.h"

#include <algorithm>
#include <cstdint>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "raylab/file_io.h"
#include "raylab/image_diff.h"
#include "raylab/process.h"

namespace raylab {
namespace {

namespace fs = std::filesystem;

/// Largest references.json or render statistics file read back.
constexpr std::uintmax_t max_json_bytes = 4u << 20;

/// The assignments \p options selects, in course order.
std::vector<const Manifest*> selected(const Course& course, const ReferenceOptions& options) {
  std::vector<const Manifest*> chosen;
  if (options.assignments.empty()) {
    for (const Manifest& manifest : course.assignments) chosen.push_back(&manifest);
    return chosen;
  }
  for (const std::string& name : options.assignments) {
    chosen.push_back(&find_assignment(course, name));
  }
  return chosen;
}

/// The two scene lists of an assignment: public, then hidden when the course has them.
std::vector<std::pair<bool, std::vector<ManifestScene>>> scene_groups(const Course& course,
                                                                      const Manifest& manifest) {
  std::vector<std::pair<bool, std::vector<ManifestScene>>> groups;
  groups.emplace_back(false, manifest.public_scenes());
  if (course.has_hidden) {
    groups.emplace_back(true, manifest.hidden_scenes());
  }
  return groups;
}

std::string relative_to_root(const Course& course, const fs::path& file) {
  return fs::relative(file, course.root).generic_string();
}

/// Renders \p scene to \p image with the solution renderer; returns its statistics.
nlohmann::json render(const ReferenceOptions& options, const ManifestScene& scene,
                      const fs::path& image, const fs::path& stats) {
  ProcessOptions process;
  process.timeout_seconds = options.timeout_seconds;
  const ProcessResult result = run_process(
      {options.renderer.string(), scene.file.string(), "-o", image.string(), "--stats", stats.string()},
      process);
  if (!result.succeeded()) {
    throw std::runtime_error(fmt::format("rendering {} failed ({}):\n{}", scene.file.string(),
                                         result.describe(), result.err));
  }
  nlohmann::json parsed = nlohmann::json::parse(read_file(stats, max_json_bytes));
  fs::remove(stats);
  return parsed;
}

nlohmann::ordered_json to_json(const ReferenceList& list) {
  nlohmann::ordered_json json;
  json["assignment"] = list.assignment;
  json["hidden"] = list.hidden;
  json["renderer"] = list.renderer;
  json["images"] = nlohmann::ordered_json::array();
  for (const ReferenceImage& image : list.images) {
    json["images"].push_back({{"scene", image.scene},
                              {"scene_hash", image.scene_hash},
                              {"image", image.image},
                              {"width", image.width},
                              {"height", image.height},
                              {"render_seconds", image.render_seconds}});
  }
  return json;
}

/// The PNG files in \p folder (not in its subfolders).
std::set<std::string> png_files(const fs::path& folder) {
  std::set<std::string> names;
  if (!fs::is_directory(folder)) return names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().extension() == ".png") {
      names.insert(entry.path().filename().string());
    }
  }
  return names;
}

void report(const ReferenceOptions& options, const std::string& line) {
  if (options.progress) options.progress(line);
}

}  // namespace

std::string fingerprint(std::string_view bytes) {
  // FNV-1a, 64 bits: enough to notice that a scene file changed; not a security measure.
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ull;
  }
  return fmt::format("fnv1a64:{:016x}", hash);
}

std::string solution_renderer_version(const fs::path& renderer) {
  const ProcessResult result = run_process({renderer.string(), "--version"});
  std::string line = result.out.substr(0, result.out.find('\n'));
  if (!result.succeeded() || line.find("raylab-render") == std::string::npos) {
    throw std::runtime_error(fmt::format("{} is not a raylab-render ({}): {}", renderer.string(),
                                         result.describe(), result.err));
  }
  if (line.find("units: solution,") == std::string::npos) {
    throw std::runtime_error(fmt::format(
        "{} says \"{}\": reference images must be rendered with the solutions (the solution or "
        "dev preset's raylab-render)",
        renderer.string(), line));
  }
  return line;
}

fs::path reference_folder(const fs::path& output, const std::string& id, bool hidden) {
  return hidden ? output / id / "hidden" : output / id;
}

void make_references(const Course& course, const ReferenceOptions& options) {
  const std::string version = solution_renderer_version(options.renderer);
  for (const Manifest* manifest : selected(course, options)) {
    for (const auto& [hidden, scenes] : scene_groups(course, *manifest)) {
      const fs::path folder = reference_folder(options.output, manifest->id, hidden);
      fs::create_directories(folder);
      ReferenceList list{manifest->id, hidden, version, {}};
      for (const ManifestScene& scene : scenes) {
        const std::string image = scene.name + ".png";
        const nlohmann::json stats =
            render(options, scene, folder / image, folder / (".stats-" + scene.name + ".json"));
        ReferenceImage entry;
        entry.scene = relative_to_root(course, scene.file);
        entry.scene_hash = fingerprint(read_file(scene.file, max_json_bytes));
        entry.image = image;
        entry.width = stats.at("width").get<int>();
        entry.height = stats.at("height").get<int>();
        entry.render_seconds = stats.at("render_seconds").get<double>();
        list.images.push_back(entry);
        report(options, fmt::format("{}{}/{}: {} x {}, {:.3f} s", manifest->id,
                                    hidden ? "/hidden" : "", scene.name, entry.width,
                                    entry.height, entry.render_seconds));
      }
      for (const std::string& stale : png_files(folder)) {
        const bool listed = std::any_of(list.images.begin(), list.images.end(),
                                        [&](const ReferenceImage& i) { return i.image == stale; });
        if (!listed) {
          fs::remove(folder / stale);
          report(options, fmt::format("removed {}: its scene is gone", (folder / stale).string()));
        }
      }
      write_file_atomically(folder / "references.json", to_json(list).dump(2) + "\n");
    }
  }
}

ReferenceList read_reference_list(const fs::path& file) {
  try {
    const nlohmann::json json = nlohmann::json::parse(read_file(file, max_json_bytes));
    ReferenceList list;
    list.assignment = json.at("assignment").get<std::string>();
    list.hidden = json.at("hidden").get<bool>();
    list.renderer = json.at("renderer").get<std::string>();
    for (const nlohmann::json& image : json.at("images")) {
      list.images.push_back({image.at("scene").get<std::string>(),
                             image.at("scene_hash").get<std::string>(),
                             image.at("image").get<std::string>(), image.at("width").get<int>(),
                             image.at("height").get<int>(),
                             image.at("render_seconds").get<double>()});
    }
    return list;
  } catch (const nlohmann::json::exception& error) {
    throw std::runtime_error(fmt::format("{}: not a valid references.json: {}", file.string(),
                                         error.what()));
  }
}

std::vector<ReferenceCheck> check_references(const Course& course, const ReferenceOptions& options,
                                             const fs::path& scratch) {
  solution_renderer_version(options.renderer);
  std::vector<ReferenceCheck> checks;
  for (const Manifest* manifest : selected(course, options)) {
    for (const auto& [hidden, scenes] : scene_groups(course, *manifest)) {
      const fs::path folder = reference_folder(options.output, manifest->id, hidden);
      const fs::path list_file = folder / "references.json";
      ReferenceList list;
      if (fs::exists(list_file)) {
        list = read_reference_list(list_file);
      }
      const fs::path work = scratch / manifest->id / (hidden ? "hidden" : "public");
      fs::create_directories(work);
      std::set<std::string> expected_images;
      for (const ManifestScene& scene : scenes) {
        ReferenceCheck check{manifest->id, scene.name, false, ""};
        const std::string relative = relative_to_root(course, scene.file);
        const auto entry = std::find_if(list.images.begin(), list.images.end(),
                                        [&](const ReferenceImage& i) { return i.scene == relative; });
        expected_images.insert(scene.name + ".png");
        if (entry == list.images.end() || !fs::exists(folder / entry->image)) {
          check.problem = "no reference image; run `raylab refs`";
        } else if (entry->scene_hash != fingerprint(read_file(scene.file, max_json_bytes))) {
          check.problem = "the scene changed since its reference was rendered; run `raylab refs`";
        } else {
          const fs::path rendered = work / (scene.name + ".png");
          render(options, scene, rendered, work / (scene.name + ".stats.json"));
          const DiffReport diff = compare_image_files(folder / entry->image, rendered);
          check.ok = diff.match;
          if (!diff.match) {
            check.problem = "the solution now renders it differently: " + verdict_line(diff) +
                            "; if that is intended, run `raylab refs`";
          }
        }
        report(options, fmt::format("{}{}/{}: {}", manifest->id, hidden ? "/hidden" : "",
                                    scene.name, check.ok ? "ok" : check.problem));
        checks.push_back(check);
      }
      for (const std::string& leftover : png_files(folder)) {
        if (expected_images.count(leftover) == 0) {
          checks.push_back({manifest->id, leftover, false,
                            "a reference without a scene; run `raylab refs` to remove it"});
          report(options, fmt::format("{}: {} has no scene", manifest->id, leftover));
        }
      }
    }
  }
  return checks;
}

}  // namespace raylab
