// The shared strict TOML reader: typed values, defaults, and errors at the offending text.
// (The scene loader's tests, scene_test.cpp, cover the same reader through scenes.)

#include "raylab/toml_reader.h"

#include <cstdint>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

using raylab::ConfigError;
using raylab::parse_toml;
using raylab::TomlTableReader;

namespace {

/// A small document that each test reads a piece of.
const std::string document_text =
    "name = \"a3\"\n"             // line 1
    "count = 7\n"                 // line 2
    "scale = 2.5\n"               // line 3
    "negative = -1\n"             // line 4
    "files = [\"a.cpp\", 3]\n"    // line 5
    "pair = [23, 35]\n"           // line 6
    "[[items]]\n"                 // line 7
    "size = 1\n"                  // line 8
    "[[items]]\n"                 // line 9
    "size = 2\n";                 // line 10

/// Runs \p read, which must throw, and checks the location and the message.
template <typename Read>
void check_error(Read read, int line, int column, const std::string& expected) {
  try {
    read();
    FAIL("no error, but one was expected");
  } catch (const ConfigError& error) {
    INFO(error.what());
    CHECK(error.file() == "test.toml");
    CHECK(error.where().line == line);
    CHECK(error.where().column == column);
    CHECK_THAT(error.problem(), Catch::Contains(expected));
    CHECK_THAT(error.what(), Catch::StartsWith("test.toml:" + std::to_string(line) + ":" +
                                               std::to_string(column) + ": "));
  }
}

}  // namespace

TEST_CASE("ConfigError reads file:line:column: problem", "[toml]") {
  const ConfigError error("a.toml", {3, 9}, "something is wrong");
  CHECK(std::string(error.what()) == "a.toml:3:9: something is wrong");
  CHECK(error.problem() == "something is wrong");
}

TEST_CASE("parse_toml reports invalid TOML at its location", "[toml]") {
  check_error([] { parse_toml("a = 1\nb = = 2\n", "test.toml"); }, 2, 5, "not valid TOML");
}

TEST_CASE("closest suggests a name at most two edits away", "[toml]") {
  CHECK(raylab::closest("look_ta", {"eye", "look_at"}) == std::string("look_at"));
  CHECK_FALSE(raylab::closest("zzzzzz", {"eye", "look_at"}).has_value());
  CHECK(raylab::closest("a3-sphere", std::vector<std::string>{"a1-vectors", "a3-spheres"}) ==
        std::string("a3-spheres"));
}

TEST_CASE("TomlTableReader reads required and optional values", "[toml]") {
  const toml::table document = parse_toml(document_text, "test.toml");
  const TomlTableReader root("test.toml", document, "the file");
  CHECK(root.required_string("name", "a name") == "a3");
  CHECK(root.required_integer("count", 0, 10) == 7);
  CHECK(root.required_number("scale", "a number") == 2.5);
  CHECK(root.optional_number("scale", 1.0) == 2.5);
  CHECK(root.optional_number("absent", 1.5) == 1.5);
  CHECK(root.optional_integer("count", 0, 10, 3) == 7);
  CHECK(root.optional_integer("absent", 0, 10, 3) == 3);
  CHECK(root.optional_string("name", "a name", "x") == "a3");
  CHECK(root.optional_string("absent", "a name", "x") == "x");
  CHECK(root.required_non_negative_number("count", "a count") == 7.0);
  CHECK(root.required_integers("pair", 2, 1, 100, "[first, last]") ==
        std::vector<std::int64_t>{23, 35});
  const auto sizes = root.read_list<std::int64_t>(
      "items", "[[items]]",
      [](const TomlTableReader& item) { return item.required_integer("size", 0, 9); });
  CHECK(sizes == std::vector<std::int64_t>{1, 2});
  CHECK(root.read_list<int>("absent", "[[absent]]", [](const TomlTableReader&) { return 0; })
            .empty());
}

TEST_CASE("TomlTableReader's errors point at the offending text", "[toml]") {
  const toml::table document = parse_toml(document_text, "test.toml");
  const TomlTableReader root("test.toml", document, "the file");
  check_error([&] { root.allow_only({"name", "count", "negative", "files", "pair", "items"}); },
              3, 1, "unknown key 'scale' in the file; the keys allowed here are");
  check_error([&] { root.required_string("missing", "a word"); }, 1, 1,
              "the file is missing 'missing' (a word)");
  check_error([&] { root.required_integer("count", 0, 5); }, 2, 9,
              "count must be an integer from 0 to 5, found 7");
  check_error([&] { root.optional_integer("scale", 0, 5, 1); }, 3, 9,
              "must be an integer from 0 to 5, found the number 2.5");
  check_error([&] { root.required_non_negative_number("negative", "a size"); }, 4, 12,
              "negative must be 0 or more, found -1");
  check_error([&] { root.required_strings("files", "file names"); }, 5, 19,
              "each entry of the file files must be a string, found the integer 3");
  check_error([&] { root.required_strings("name", "file names"); }, 1, 8,
              "must be an array of strings (file names), found the string \"a3\"");
  check_error([&] { root.required_integers("pair", 3, 1, 100, "[a, b, c]"); }, 6, 8,
              "must be an array of 3 integers [a, b, c], found an array of 2 values");
  check_error([&] { root.fail_at_element("files", 1, "this one"); }, 5, 19, "this one");
  const auto read_nothing = [](const TomlTableReader&) { return 0; };
  check_error([&] { root.read_list<int>("count", "[[count]]", read_nothing); }, 2, 9,
              "'count' must be a list of tables, written [[count]]");
  check_error([&] {
    root.read_list<int>("items", "[[items]]", [](const TomlTableReader& item) {
      item.fail_at_key("size", item.context() + " is wrong");
      return 0;
    });
  }, 8, 8, "[[items]] #1 is wrong");
}
