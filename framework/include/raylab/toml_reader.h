#pragma once
/// \file
/// \brief The strict TOML reading that every course file shares (scenes, assignment manifests,
/// hidden scene lists): toml++ parses, \ref TomlTableReader checks each table key by key.
///
/// Strict means: an unknown key is an error (with the closest known key as a suggestion), a
/// value of the wrong type is an error saying what was expected and what was found, and every
/// error names the file, the line and the column. Errors are \ref ConfigError; each loader turns
/// them into its own kind at its API boundary (\ref SceneError, \ref ManifestError).

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "raylab/config_error.h"

namespace raylab {

/**
 * \brief Parses \p text as TOML; \p name is the file name used in messages.
 * \throws ConfigError at the parser's location, "not valid TOML: ...", when the text is not TOML.
 */
toml::table parse_toml(std::string_view text, const std::string& name);

/// The start of \p region as a SourceLocation; 1:1 when the region is unknown (the root table).
SourceLocation location_of(const toml::source_region& region);

/**
 * \brief The name in \p known closest to \p name, if it is close enough to be a typo of it.
 *
 * Close enough: at most two single-character edits (insertions, deletions, substitutions) away.
 * For "did you mean" suggestions.
 */
std::optional<std::string> closest(std::string_view name, std::initializer_list<const char*> known);

/// \copydoc closest(std::string_view, std::initializer_list<const char*>)
std::optional<std::string> closest(std::string_view name, const std::vector<std::string>& known);

/// What \p node is, for "expected X, found Y": "a table", "the integer 3", "the string \"x\"", ...
std::string describe_type(const toml::node& node);

/**
 * \brief Reads one TOML table of a course file: its known keys, typed values, and errors that
 * point at the offending text.
 *
 * A reader names its table in messages by its *context*, e.g. "[camera]" or "[[spheres]] #2",
 * and messages read "CONTEXT KEY must be EXPECTED, found WHAT". Every failure throws
 * \ref ConfigError. A reader refers to its table: the parsed document must outlive it.
 */
class TomlTableReader {
 public:
  /**
   * \param file
   *     the file's name, for messages.
   * \param table
   *     the table to read; it must outlive the reader.
   * \param context
   *     how messages name the table, e.g. "[camera]".
   */
  TomlTableReader(std::string file, const toml::table& table, std::string context);

  /// The file's name, as messages give it.
  const std::string& file() const { return file_; }
  /// How messages name this table.
  const std::string& context() const { return context_; }
  /// The table read.
  const toml::table& table() const { return table_; }

  /// Refuses any key that is not in \p known, suggesting the closest known one.
  void allow_only(std::initializer_list<const char*> known) const;

  /// The node at \p key, or nullptr.
  const toml::node* find(const char* key) const { return table_.get(key); }

  /// The node at \p key; a missing key is an error saying what it should hold (\p expected).
  const toml::node& require(const char* key, const char* expected) const;

  /// The finite number (an integer or a float) at \p node, the value of \p key.
  double number(const toml::node& node, const char* key) const;

  /// A required finite number; \p expected says what it is, for a missing key.
  double required_number(const char* key, const char* expected) const;

  /// A required finite number that is 0 or more.
  double required_non_negative_number(const char* key, const char* expected) const;

  /// An optional finite number; \p fallback when the key is absent.
  double optional_number(const char* key, double fallback) const;

  /// A required integer in [\p low, \p high].
  std::int64_t required_integer(const char* key, std::int64_t low, std::int64_t high) const;

  /// An optional integer in [\p low, \p high]; \p fallback when the key is absent.
  std::int64_t optional_integer(const char* key, std::int64_t low, std::int64_t high,
                                std::int64_t fallback) const;

  /// A required string; \p expected says what it holds.
  std::string required_string(const char* key, const char* expected) const;

  /// An optional string; \p fallback when the key is absent.
  std::string optional_string(const char* key, const char* expected, std::string fallback) const;

  /// A required array of strings (it may be empty); \ref fail_at_element points at one of them.
  std::vector<std::string> required_strings(const char* key, const char* expected) const;

  /// An array of exactly \p count finite numbers at \p node; \p shape describes it, "[x, y, z]".
  std::vector<double> numbers(const toml::node& node, const char* key, std::size_t count,
                              const char* shape) const;

  /// A required array of exactly \p count integers, each in [\p low, \p high]; \p shape
  /// describes it, e.g. "[first, last]".
  std::vector<std::int64_t> required_integers(const char* key, std::size_t count,
                                              std::int64_t low, std::int64_t high,
                                              const char* shape) const;

  /// The optional sub-table at \p key, or nullptr; anything else there is an error.
  const toml::table* optional_table(const char* key) const;

  /// The required sub-table at \p key; \p expected says what it holds.
  const toml::table& required_table(const char* key, const char* expected) const;

  /**
   * \brief An optional array of tables (`[[key]]`), each entry read by \p read_entry.
   *
   * \param key
   *     the array's key, e.g. "spheres".
   * \param header
   *     how the file writes an entry, e.g. "[[spheres]]"; entries are named "[[spheres]] #1", ...
   * \param read_entry
   *     called with a TomlTableReader for each entry, in file order; returns an \p Entry.
   * \return the entries, empty when the key is absent.
   */
  template <typename Entry, typename ReadEntry>
  std::vector<Entry> read_list(const char* key, const char* header, ReadEntry read_entry) const {
    std::vector<Entry> entries;
    const toml::array* array = optional_table_array(key, header);
    if (array == nullptr) return entries;
    for (std::size_t index = 0; index < array->size(); ++index) {
      entries.push_back(read_entry(entry_reader(*array, index, key, header)));
    }
    return entries;
  }

  /// Where this table starts.
  SourceLocation where() const;

  /// Throws a ConfigError at \p region.
  [[noreturn]] void fail_at(const toml::source_region& region, const std::string& problem) const;

  /// Throws a ConfigError at the value of \p key (or at the table when the key is absent).
  [[noreturn]] void fail_at_key(const char* key, const std::string& problem) const;

  /// Throws a ConfigError at element \p index (from 0) of the array at \p key (or at the key's
  /// value, or the table, when there is no such element).
  [[noreturn]] void fail_at_element(const char* key, std::size_t index,
                                    const std::string& problem) const;

 private:
  /// The array at \p key, or nullptr when absent; anything but an array is an error.
  const toml::array* optional_table_array(const char* key, const char* header) const;
  /// A reader for entry \p index of \p array, which must be a table.
  TomlTableReader entry_reader(const toml::array& array, std::size_t index, const char* key,
                               const char* header) const;
  /// The integer at \p node, the value of \p key, in [\p low, \p high].
  std::int64_t integer(const toml::node& node, const char* key, std::int64_t low,
                       std::int64_t high) const;
  /// The string at \p node, the value of \p key.
  std::string string(const toml::node& node, const char* key, const char* expected) const;

  std::string file_;
  const toml::table& table_;
  std::string context_;
};

}  // namespace raylab
