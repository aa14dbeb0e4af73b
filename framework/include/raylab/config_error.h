#pragma once
/// \file
/// \brief ConfigError: a course file (a scene, a manifest) is wrong at a given line and column.
///
/// Deliberately free of toml++: code that only reports these errors (the command line, the
/// grader's reports) includes this header and nothing of the parser. The reader that raises them
/// is \ref TomlTableReader (raylab/toml_reader.h).

#include <stdexcept>
#include <string>

namespace raylab {

/// Where in a text file something was written, for messages and traces.
struct SourceLocation {
  int line = 0;    ///< 1-based line; 0 when unknown
  int column = 0;  ///< 1-based column; 0 when unknown
};

/**
 * \brief A course file is malformed or asks for something impossible.
 *
 * `what()` reads `FILE:LINE:COLUMN: PROBLEM`, the form compilers use, so editors jump to it.
 * Each loader throws its own subclass (\ref SceneError, \ref ManifestError), so a caller can
 * catch one kind of file's errors or all of them.
 */
class ConfigError : public std::runtime_error {
 public:
  /**
   * \param file
   *     the file's name, as given to the loader.
   * \param where
   *     the line and column of the offending text.
   * \param problem
   *     what is wrong and what was expected, as a sentence.
   */
  ConfigError(std::string file, SourceLocation where, std::string problem);

  /// The file's name, as given to the loader.
  const std::string& file() const { return file_; }
  /// Where in the file the problem is.
  SourceLocation where() const { return where_; }
  /// What is wrong, without the location.
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  SourceLocation where_;
  std::string problem_;
};

}  // namespace raylab
