#pragma once
/// \file
/// \brief The subcommands of the `raylab` command line. Each `add_*_command` registers one
/// subcommand (with its own `--help`) on the app; when the user picks it, its callback runs the
/// work and stores the process's exit code in \p exit_code.

#include <CLI/CLI.hpp>

namespace raylab::cli {

/// Exit codes shared by every subcommand.
enum ExitCode : int {
  exit_ok = 0,       ///< success (`diff`: the images match)
  exit_differ = 1,   ///< `diff`: the images differ
  exit_error = 2,    ///< bad command line, unreadable or invalid input, output not written
};

/// `raylab convert IN OUT`: image formats; PPM through raylab's reader/writer, the rest
/// through OpenImageIO.
void add_convert_command(CLI::App& app, int& exit_code);

/// `raylab diff REFERENCE CANDIDATE [--heatmap F] [--mask F] [--json]`: the grading comparison.
void add_diff_command(CLI::App& app, int& exit_code);

/// `raylab refs [--check]`: render the reference images from the solutions, or verify them.
void add_refs_command(CLI::App& app, int& exit_code);

/// `raylab handout OUTDIR`: the students' tree, leak-checked.
void add_handout_command(CLI::App& app, int& exit_code);

}  // namespace raylab::cli
