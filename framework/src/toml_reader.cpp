// The strict TOML table reader the course files share; see raylab/toml_reader.h.

#include "raylab/toml_reader.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

namespace raylab {

namespace {

/// The largest edit distance at which an unknown name is taken for a typo of a known one.
constexpr std::size_t max_suggestion_distance = 2;

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The first of \p known at the smallest edit distance from \p name, if close enough.
template <typename Names>
std::optional<std::string> closest_of(std::string_view name, const Names& known) {
  std::optional<std::string> best;
  std::size_t best_distance = max_suggestion_distance + 1;
  for (const auto& candidate : known) {
    const std::size_t distance = edit_distance(name, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = std::string(candidate);
    }
  }
  return best;
}

}  // namespace

toml::table parse_toml(std::string_view text, const std::string& name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& error) {
    throw ConfigError(name, location_of(error.source()),
                      fmt::format("not valid TOML: {}", error.description()));
  }
}

SourceLocation location_of(const toml::source_region& region) {
  SourceLocation where{static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
  if (where.line < 1 || where.column < 1) {
    where = {1, 1};  // the root table has no region of its own: point at the file's start
  }
  return where;
}

std::optional<std::string> closest(std::string_view name, std::initializer_list<const char*> known) {
  return closest_of(name, known);
}

std::optional<std::string> closest(std::string_view name, const std::vector<std::string>& known) {
  return closest_of(name, known);
}

std::string describe_type(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return fmt::format("the string \"{}\"", *node.value<std::string>());
    case toml::node_type::integer: return fmt::format("the integer {}", *node.value<std::int64_t>());
    case toml::node_type::floating_point: return fmt::format("the number {}", *node.value<double>());
    case toml::node_type::boolean: return *node.value<bool>() ? "true" : "false";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

TomlTableReader::TomlTableReader(std::string file, const toml::table& table, std::string context)
    : file_(std::move(file)), table_(table), context_(std::move(context)) {}

void TomlTableReader::allow_only(std::initializer_list<const char*> known) const {
  for (auto&& entry : table_) {
    // (Not a structured binding: clang 14, the fuzzers' compiler, cannot capture one in a lambda.)
    const toml::key& key = entry.first;
    const bool is_known =
        std::any_of(known.begin(), known.end(), [&](const char* k) { return key.str() == k; });
    if (is_known) continue;
    std::string problem = fmt::format("unknown key '{}' in {}", key.str(), context_);
    if (const auto suggestion = closest(key.str(), known)) {
      problem += fmt::format("; did you mean '{}'?", *suggestion);
    } else {
      problem += "; the keys allowed here are";
      const char* separator = " ";
      for (const char* k : known) {
        problem += fmt::format("{}'{}'", separator, k);
        separator = ", ";
      }
    }
    fail_at(key.source(), problem);
  }
}

const toml::node& TomlTableReader::require(const char* key, const char* expected) const {
  const toml::node* node = find(key);
  if (node == nullptr) {
    fail_at(table_.source(), fmt::format("{} is missing '{}' ({})", context_, key, expected));
  }
  return *node;
}

double TomlTableReader::number(const toml::node& node, const char* key) const {
  if (const auto* integer = node.as_integer()) {
    return static_cast<double>(integer->get());
  }
  if (const auto* floating = node.as_floating_point()) {
    if (!std::isfinite(floating->get())) {
      fail_at(node.source(), fmt::format("{} {} must be a finite number, found {}", context_, key,
                                         describe_type(node)));
    }
    return floating->get();
  }
  fail_at(node.source(),
          fmt::format("{} {} must be a number, found {}", context_, key, describe_type(node)));
}

double TomlTableReader::required_number(const char* key, const char* expected) const {
  return number(require(key, expected), key);
}

double TomlTableReader::required_non_negative_number(const char* key, const char* expected) const {
  const double value = required_number(key, expected);
  if (value < 0.0) {
    fail_at_key(key, fmt::format("{} {} must be 0 or more, found {}", context_, key, value));
  }
  return value;
}

double TomlTableReader::optional_number(const char* key, double fallback) const {
  const toml::node* node = find(key);
  return node == nullptr ? fallback : number(*node, key);
}

std::int64_t TomlTableReader::integer(const toml::node& node, const char* key, std::int64_t low,
                                      std::int64_t high) const {
  const std::string expected = fmt::format("an integer from {} to {}", low, high);
  const auto* integer = node.as_integer();
  if (integer == nullptr) {
    fail_at(node.source(), fmt::format("{} {} must be {}, found {}", context_, key, expected,
                                       describe_type(node)));
  }
  if (integer->get() < low || integer->get() > high) {
    fail_at(node.source(), fmt::format("{} {} must be {}, found {}", context_, key, expected,
                                       integer->get()));
  }
  return integer->get();
}

std::int64_t TomlTableReader::required_integer(const char* key, std::int64_t low,
                                               std::int64_t high) const {
  const std::string expected = fmt::format("an integer from {} to {}", low, high);
  return integer(require(key, expected.c_str()), key, low, high);
}

std::int64_t TomlTableReader::optional_integer(const char* key, std::int64_t low,
                                               std::int64_t high, std::int64_t fallback) const {
  const toml::node* node = find(key);
  return node == nullptr ? fallback : integer(*node, key, low, high);
}

std::string TomlTableReader::string(const toml::node& node, const char* key,
                                    const char* expected) const {
  const auto* text = node.as_string();
  if (text == nullptr) {
    fail_at(node.source(), fmt::format("{} {} must be {}, found {}", context_, key, expected,
                                       describe_type(node)));
  }
  return text->get();
}

std::string TomlTableReader::required_string(const char* key, const char* expected) const {
  return string(require(key, expected), key, expected);
}

std::string TomlTableReader::optional_string(const char* key, const char* expected,
                                             std::string fallback) const {
  const toml::node* node = find(key);
  return node == nullptr ? std::move(fallback) : string(*node, key, expected);
}

std::vector<std::string> TomlTableReader::required_strings(const char* key,
                                                           const char* expected) const {
  const toml::node& node = require(key, expected);
  const auto* array = node.as_array();
  if (array == nullptr) {
    fail_at(node.source(), fmt::format("{} {} must be an array of strings ({}), found {}",
                                       context_, key, expected, describe_type(node)));
  }
  std::vector<std::string> values;
  for (const toml::node& element : *array) {
    const auto* text = element.as_string();
    if (text == nullptr) {
      fail_at(element.source(), fmt::format("each entry of {} {} must be a string, found {}",
                                            context_, key, describe_type(element)));
    }
    values.push_back(text->get());
  }
  return values;
}

std::vector<double> TomlTableReader::numbers(const toml::node& node, const char* key,
                                             std::size_t count, const char* shape) const {
  const auto* array = node.as_array();
  if (array == nullptr || array->size() != count) {
    const std::string found = array == nullptr
                                  ? describe_type(node)
                                  : fmt::format("an array of {} values", array->size());
    fail_at(node.source(), fmt::format("{} {} must be an array of {} numbers {}, found {}",
                                       context_, key, count, shape, found));
  }
  std::vector<double> values;
  for (const toml::node& element : *array) {
    values.push_back(number(element, key));
  }
  return values;
}

std::vector<std::int64_t> TomlTableReader::required_integers(const char* key, std::size_t count,
                                                             std::int64_t low, std::int64_t high,
                                                             const char* shape) const {
  const std::string expected = fmt::format("an array of {} integers {}", count, shape);
  const toml::node& node = require(key, expected.c_str());
  const auto* array = node.as_array();
  if (array == nullptr || array->size() != count) {
    const std::string found = array == nullptr
                                  ? describe_type(node)
                                  : fmt::format("an array of {} values", array->size());
    fail_at(node.source(),
            fmt::format("{} {} must be {}, found {}", context_, key, expected, found));
  }
  std::vector<std::int64_t> values;
  for (const toml::node& element : *array) {
    values.push_back(integer(element, key, low, high));
  }
  return values;
}

const toml::table* TomlTableReader::optional_table(const char* key) const {
  const toml::node* node = find(key);
  if (node == nullptr) return nullptr;
  const auto* table = node->as_table();
  if (table == nullptr) {
    fail_at(node->source(), fmt::format("'{}' must be a table ([{}]), found {}", key, key,
                                        describe_type(*node)));
  }
  return table;
}

const toml::table& TomlTableReader::required_table(const char* key, const char* expected) const {
  require(key, expected);
  return *optional_table(key);
}

const toml::array* TomlTableReader::optional_table_array(const char* key,
                                                         const char* header) const {
  const toml::node* node = find(key);
  if (node == nullptr) return nullptr;
  const auto* array = node->as_array();
  if (array == nullptr) {
    fail_at(node->source(), fmt::format("'{}' must be a list of tables, written {} (one table "
                                        "per entry), found {}",
                                        key, header, describe_type(*node)));
  }
  return array;
}

TomlTableReader TomlTableReader::entry_reader(const toml::array& array, std::size_t index,
                                              const char* key, const char* header) const {
  const toml::node& element = array[index];
  const auto* table = element.as_table();
  if (table == nullptr) {
    fail_at(element.source(), fmt::format("each entry of '{}' must be a table, found {}", key,
                                          describe_type(element)));
  }
  return TomlTableReader(file_, *table, fmt::format("{} #{}", header, index + 1));
}

SourceLocation TomlTableReader::where() const { return location_of(table_.source()); }

void TomlTableReader::fail_at(const toml::source_region& region, const std::string& problem) const {
  throw ConfigError(file_, location_of(region), problem);
}

void TomlTableReader::fail_at_key(const char* key, const std::string& problem) const {
  const toml::node* node = find(key);
  fail_at(node != nullptr ? node->source() : table_.source(), problem);
}

void TomlTableReader::fail_at_element(const char* key, std::size_t index,
                                      const std::string& problem) const {
  const toml::node* node = find(key);
  if (node != nullptr) {
    if (const auto* array = node->as_array(); array != nullptr && index < array->size()) {
      fail_at((*array)[index].source(), problem);
    }
  }
  fail_at_key(key, problem);
}

}  // namespace raylab
