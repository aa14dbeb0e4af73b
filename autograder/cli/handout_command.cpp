// `raylab handout OUTDIR`: the students' tree, leak-checked by content.

#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "commands.h"
#include "raylab/handout.h"

namespace raylab::cli {

void add_handout_command(CLI::App& app, int& exit_code) {
  struct Arguments {
    std::string output;
    std::string root = RAYLAB_SOURCE_DIR;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "handout",
      "Write the students' tree into OUTDIR (a new or empty folder): the framework, the\n"
      "assignments with their stubs, public tests and scenes, the public reference images, the\n"
      "docs and the students' README; CMakePresets.json keeps only the student preset. Never\n"
      "included: solutions/, autograder/hidden/, autograder/examples/, hidden references.\n"
      "Afterwards every file is checked by content against those secrets (same bytes, a\n"
      "distinctive line of a solution, a hidden scene's name); on any leak the handout is\n"
      "removed and each leak is listed. Exit 0 written, 2 refused.");
  command->add_option("OUTDIR", args->output, "the folder to write (must not exist or be empty)")
      ->required();
  command->add_option("--root", args->root, "the course tree (default: the tree raylab was built from)")
      ->capture_default_str();
  command->callback([args, &exit_code] {
    const HandoutSummary summary = make_handout(args->root, args->output);
    std::cout << fmt::format(
        "raylab handout: wrote {} files ({:.1f} KiB) to {}; no secrets found in them.\n"
        "Students build it with: cmake --preset student && cmake --build --preset student\n",
        summary.files, static_cast<double>(summary.bytes) / 1024.0, args->output);
    exit_code = exit_ok;
  });
}

}  // namespace raylab::cli
