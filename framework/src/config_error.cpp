#include "raylab/config_error.h"

#include <utility>

namespace raylab {

namespace {

/// "file:line:column: problem", the compilers' form.
std::string located_message(const std::string& file, SourceLocation where,
                            const std::string& problem) {
  return file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": " +
         problem;
}

}  // namespace

ConfigError::ConfigError(std::string file, SourceLocation where, std::string problem)
    : std::runtime_error(located_message(file, where, problem)),
      file_(std::move(file)),
      where_(where),
      problem_(std::move(problem)) {}

}  // namespace raylab
