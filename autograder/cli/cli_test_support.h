#pragma once
/// \file
/// \brief Runs the real `raylab` binary from a test, as a user would, and captures what it says.

#include <filesystem>
#include <string>
#include <vector>

namespace raylab::test {

/// What a finished command left behind.
struct CommandResult {
  int exit_code = -1;   ///< the process's exit status (128 + signal when a signal killed it)
  std::string out;      ///< everything it wrote to standard output
  std::string err;      ///< everything it wrote to standard error
};

/// Runs `raylab ARGS...` (the binary this build made) and waits for it. No shell is involved,
/// so arguments need no quoting.
CommandResult run_raylab(const std::vector<std::string>& args);

/// Runs any program by path with \p args (argv[0] is \p program) and waits for it.
CommandResult run_program(const std::string& program, const std::vector<std::string>& args);

/// A fresh empty folder under the test's working directory, named after \p name.
std::filesystem::path fresh_folder(const std::string& name);

}  // namespace raylab::test
