#pragma once
/// \file
/// \brief Running another program with a time limit, capturing what it prints, and killing
/// everything it started when the limit runs out.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace raylab {

/// How to run a program.
struct ProcessOptions {
  /// Wall-clock limit in seconds; when it runs out the program's whole process group is killed.
  double timeout_seconds = 60.0;
  /// The most of its standard output and of its standard error that is kept (the rest is
  /// drained and counted, so an endless printer cannot fill the disk or the memory).
  std::size_t max_captured_bytes = 1 << 20;
  /// The working directory; the current one when empty.
  std::filesystem::path working_directory;
};

/// What a finished (or killed) program left behind.
struct ProcessResult {
  std::optional<int> exit_code;  ///< its exit status, when it exited by itself
  std::optional<int> signal;     ///< the signal that ended it, when one did
  bool timed_out = false;        ///< true when the time limit killed it
  double seconds = 0.0;          ///< wall-clock time it ran
  std::string out;               ///< standard output, at most ProcessOptions::max_captured_bytes
  std::string err;               ///< standard error, likewise
  bool out_truncated = false;    ///< more output than was kept
  bool err_truncated = false;    ///< more error output than was kept

  /// True when it exited by itself with status 0.
  bool succeeded() const { return exit_code && *exit_code == 0; }
  /// "exit 3", "killed by signal 11 (Segmentation fault)", "timed out after 10 s".
  std::string describe() const;
};

/**
 * \brief Runs \p argv (argv[0] is the program's path; no shell is involved) and waits for it.
 *
 * The program gets /dev/null as its standard input and its own process group, so a time-out
 * kills it and everything it started. Output goes through temporary files, read back up to the
 * cap. \throws std::runtime_error when the program cannot be started at all.
 */
ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options = {});

/// The folder of the running executable (`/proc/self/exe` on Linux), for finding its siblings.
std::filesystem::path executable_folder();

}  // namespace raylab
