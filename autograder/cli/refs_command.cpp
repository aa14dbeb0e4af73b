// `raylab refs [--check]`: render the reference images from the solutions, or check them.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.h"
#include "raylab/manifest.h"
#include "raylab/process.h"
#include "raylab/references.h"

namespace raylab::cli {
namespace {

struct RefsArguments {
  bool check = false;
  std::vector<std::string> assignments;
  std::string root = RAYLAB_SOURCE_DIR;
  std::string renderer;
  std::string output;
  std::string scratch;
};

int run_refs(const RefsArguments& args) {
  const Course course = load_course(args.root);
  ReferenceOptions options;
  options.renderer = args.renderer.empty() ? executable_folder() / "raylab-render"
                                           : std::filesystem::path(args.renderer);
  options.output = args.output.empty() ? course.root / "reference_images"
                                       : std::filesystem::path(args.output);
  options.assignments = args.assignments;
  options.progress = [](const std::string& line) { std::cout << "  " << line << "\n" << std::flush; };
  if (!course.has_hidden) {
    std::cout << "raylab refs: this tree has no autograder/hidden/ (a handout?): public scenes only\n";
  }

  if (!args.check) {
    std::cout << "raylab refs: rendering references with " << options.renderer.string() << "\n";
    make_references(course, options);
    std::cout << "raylab refs: written under " << options.output.string() << "\n";
    return exit_ok;
  }

  const std::filesystem::path scratch =
      args.scratch.empty() ? std::filesystem::temp_directory_path() / "raylab-refs-check"
                           : std::filesystem::path(args.scratch);
  std::filesystem::remove_all(scratch);
  std::cout << "raylab refs --check: rendering again with " << options.renderer.string() << "\n";
  const std::vector<ReferenceCheck> checks = check_references(course, options, scratch);
  const auto failed = static_cast<std::size_t>(
      std::count_if(checks.begin(), checks.end(), [](const ReferenceCheck& c) { return !c.ok; }));
  std::cout << fmt::format("raylab refs --check: {} of {} references up to date\n",
                           checks.size() - failed, checks.size());
  for (const ReferenceCheck& check : checks) {
    if (!check.ok) {
      std::cout << fmt::format("  FAILED {}/{}: {}\n", check.assignment, check.scene, check.problem);
    }
  }
  std::filesystem::remove_all(scratch);
  return failed == 0 ? exit_ok : exit_differ;
}

}  // namespace

void add_refs_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RefsArguments>();
  CLI::App* command = app.add_subcommand(
      "refs",
      "Render the reference images of every scene, public and hidden, with the solutions'\n"
      "raylab-render into reference_images/<aN>/ (hidden ones in reference_images/<aN>/hidden/),\n"
      "each list with a references.json (scene fingerprint, size, render time, renderer version).\n"
      "With --check, render again and compare with the stored references by the grading\n"
      "comparison (raylab diff): exit 0 when all are up to date, 1 when any is missing, stale\n"
      "or different, 2 on an error.");
  command->add_flag("--check", args->check, "verify the references instead of writing them");
  command->add_option("--assignment", args->assignments,
                      "only these assignments (a1 or a1-vectors; repeatable); default all");
  command->add_option("--root", args->root, "the course tree (default: the tree raylab was built from)")
      ->capture_default_str();
  command->add_option("--renderer", args->renderer,
                      "the solutions' raylab-render (default: the one beside this raylab)");
  command->add_option("--output", args->output,
                      "where the references live (default: ROOT/reference_images)");
  command->add_option("--scratch", args->scratch,
                      "scratch folder for --check's renders (default: a temporary folder)");
  command->callback([args, &exit_code] { exit_code = run_refs(*args); });
}

}  // namespace raylab::cli
