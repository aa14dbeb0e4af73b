// The scene loader: what it reads, and every error it gives, with the line and column of the
// offending text (the messages a student sees first when a scene file is wrong).

#include "raylab/scene.h"

#include <string>

#include <catch2/catch.hpp>

using raylab::load_scene_from_string;
using raylab::Scene;
using raylab::SceneError;
using raylab::Shading;

namespace {

/// A valid scene, to which each test appends or in which it replaces one line.
const std::string base_scene =
    "shading = \"flat\"\n"         // line 1
    "background = [0, 0, 0.5]\n"   // line 2
    "[image]\n"                    // line 3
    "width = 16\n"                 // line 4
    "height = 12\n"                // line 5
    "[camera]\n"                   // line 6
    "eye = [0, 0, 5]\n"            // line 7
    "look_at = [0, 0, 0]\n"        // line 8
    "up = [0, 1, 0]\n"             // line 9
    "fov = 60\n";                  // line 10

std::string replaced(const std::string& from, const std::string& to) {
  std::string text = base_scene;
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/// Loads \p text, which must fail, and checks where and what.
void check_error(const std::string& text, int line, int column, const std::string& expected) {
  INFO(text);
  try {
    load_scene_from_string(text, "test.toml");
    FAIL("the scene loaded, but should have been refused");
  } catch (const SceneError& error) {
    INFO(error.what());
    CHECK(error.file() == "test.toml");
    CHECK(error.where().line == line);
    CHECK(error.where().column == column);
    CHECK_THAT(error.what(), Catch::Contains(expected));
    CHECK_THAT(error.what(), Catch::StartsWith("test.toml:" + std::to_string(line) + ":" +
                                               std::to_string(column) + ": "));
  }
}

}  // namespace

TEST_CASE("A valid scene loads with every value in place", "[scene]") {
  const Scene scene = load_scene_from_string(base_scene +
                                                 "[[spheres]]\ncenter = [1, 2, 3]\nradius = 0.5\n"
                                                 "color = [1, 0, 0]\n"
                                                 "[[planes]]\nabcd = [0, 2, 0, 1]\n"
                                                 "[[planes]]\nnormal = [0, 0, 1]\npoint = [0, 0, -9]\n",
                                             "ok.toml");
  CHECK(scene.file == "ok.toml");
  CHECK(scene.shading == Shading::flat);
  CHECK(scene.image.width == 16);
  CHECK(scene.image.height == 12);
  CHECK(scene.background.b == 0.5f);
  CHECK(scene.camera.eye.z == 5.0);
  CHECK(scene.camera.fov_degrees == 60.0);
  REQUIRE(scene.spheres.size() == 1);
  CHECK(scene.spheres[0].center.y == 2.0);
  CHECK(scene.spheres[0].radius == 0.5);
  CHECK(scene.spheres[0].color.r == 1.0f);
  CHECK(scene.spheres[0].where.line == 11);
  REQUIRE(scene.planes.size() == 2);
  CHECK(scene.planes[0].form == raylab::ScenePlane::Form::coefficients);
  CHECK(scene.planes[0].b == 2.0);
  CHECK(scene.planes[1].form == raylab::ScenePlane::Form::normal_and_point);
  CHECK(scene.planes[1].point.z == -9.0);
  CHECK(scene.planes[1].color.g == 1.0f);  // the default colour is white
}

TEST_CASE("Optional values get their documented defaults", "[scene]") {
  const Scene scene =
      load_scene_from_string(replaced("background = [0, 0, 0.5]\n", ""), "defaults.toml");
  CHECK(scene.background.r == 0.0f);
  CHECK(scene.background.g == 0.0f);
  CHECK(scene.background.b == 0.0f);
}

TEST_CASE("TOML syntax errors name the line and column toml++ reports", "[scene]") {
  check_error(replaced("width = 16", "width = = 16"), 4, 9, "not valid TOML");
}

TEST_CASE("An unknown key is named, with the closest known key", "[scene]") {
  check_error(replaced("look_at", "look_ta"), 8, 1, "unknown key 'look_ta' in [camera]; did you mean 'look_at'?");
  check_error(base_scene + "[[spheres]]\ncenter = [0, 0, 0]\nradius = 1\ncolour = [1, 0, 0]\n", 14, 1,
              "unknown key 'colour' in [[spheres]] #1; did you mean 'color'?");
  check_error(base_scene + "lights = 3\n", 11, 1, "unknown key 'lights'");
}

TEST_CASE("Wrong types say what was expected and what was found", "[scene]") {
  check_error(replaced("eye = [0, 0, 5]", "eye = \"origin\""), 7, 7,
              "[camera] eye must be an array of 3 numbers [x, y, z], found the string \"origin\"");
  check_error(replaced("eye = [0, 0, 5]", "eye = [0, 5]"), 7, 7, "found an array of 2 values");
  check_error(replaced("up = [0, 1, 0]", "up = [0, true, 0]"), 9, 10, "must be a number, found true");
  check_error(replaced("width = 16", "width = 16.5"), 4, 9, "an integer from 1 to 8192, found the number 16.5");
  check_error(replaced("shading = \"flat\"", "shading = 3"), 1, 11, "found the integer 3");
  check_error(replaced("fov = 60", "fov = nan"), 10, 7, "must be a finite number");
  check_error(replaced("[image]\nwidth = 16\nheight = 12\n", "image = 4\n"), 3, 9, "'image' must be a table");
}

TEST_CASE("Missing keys are named with what they should hold", "[scene]") {
  check_error(replaced("fov = 60\n", ""), 6, 1, "[camera] is missing 'fov'");
  check_error(replaced("shading = \"flat\"\n", ""), 1, 1, "missing 'shading'");
  check_error(base_scene + "[[spheres]]\ncenter = [0, 0, 0]\n", 11, 1,
              "[[spheres]] #1 is missing 'radius'");
}

TEST_CASE("Degenerate planes are refused by the loader before any student code runs", "[scene]") {
  check_error(base_scene + "[[planes]]\nabcd = [0, 0, 0, 1]\n", 12, 8,
              "a = b = c = 0 is a degenerate plane");
  check_error(base_scene + "[[planes]]\nnormal = [0, 0, 0]\npoint = [0, 0, 0]\n", 12, 10,
              "normal must not be the zero vector");
  check_error(base_scene + "[[planes]]\nabcd = [0, 1, 0]\n", 12, 8, "4 numbers [a, b, c, d]");
}

TEST_CASE("A plane takes exactly one of its two forms", "[scene]") {
  check_error(base_scene + "[[planes]]\nabcd = [0, 1, 0, 1]\nnormal = [0, 1, 0]\n", 12, 8,
              "either by normal + point or by abcd, not both");
  check_error(base_scene + "[[planes]]\ncolor = [1, 1, 1]\n", 11, 1,
              "a plane needs either normal");
  check_error(base_scene + "[[planes]]\nnormal = [0, 1, 0]\n", 11, 1,
              "[[planes]] #1 is missing 'point'");
}

TEST_CASE("A sphere's radius must be positive", "[scene]") {
  check_error(base_scene + "[[spheres]]\ncenter = [0, 0, 0]\nradius = 0\n", 13, 10,
              "radius must be greater than 0, found 0");
  check_error(base_scene + "[[spheres]]\ncenter = [0, 0, 0]\nradius = -1.5\n", 13, 10,
              "found -1.5");
}

TEST_CASE("The field of view must lie strictly between 0 and 180 degrees", "[scene]") {
  check_error(replaced("fov = 60", "fov = 0"), 10, 7, "strictly between 0 and 180, found 0");
  check_error(replaced("fov = 60", "fov = 180"), 10, 7, "found 180");
  check_error(replaced("fov = 60", "fov = -30"), 10, 7, "found -30");
  CHECK_NOTHROW(load_scene_from_string(replaced("fov = 60", "fov = 179.5"), "wide.toml"));
}

TEST_CASE("The camera must look somewhere, with an up that is not along the view", "[scene]") {
  check_error(replaced("up = [0, 1, 0]", "up = [0, 0, -3]"), 9, 6,
              "up is parallel to the view direction");
  check_error(replaced("up = [0, 1, 0]", "up = [0, 0, 0]"), 9, 6, "up must not be the zero vector");
  check_error(replaced("look_at = [0, 0, 0]", "look_at = [0, 0, 5]"), 8, 11,
              "look_at is the same point as eye");
}

TEST_CASE("The image size must be 1 to 8192 pixels each way", "[scene]") {
  check_error(replaced("width = 16", "width = 0"), 4, 9, "an integer from 1 to 8192, found 0");
  check_error(replaced("height = 12", "height = 8193"), 5, 10, "found 8193");
  check_error(replaced("height = 12", "height = -4"), 5, 10, "found -4");
  CHECK_NOTHROW(load_scene_from_string(replaced("width = 16", "width = 8192"), "big.toml"));
}

TEST_CASE("Shading modes are checked, with a suggestion for a typo", "[scene]") {
  check_error(replaced("shading = \"flat\"", "shading = \"normals\""), 1, 11,
              "did you mean \"normal\"?");
  check_error(replaced("shading = \"flat\"", "shading = \"depth\""), 1, 11,
              "needs a table [depth] with near and far");
  check_error(base_scene + "[depth]\nnear = 1\nfar = 2\n", 11, 1,
              "[depth] is used by shading = \"depth\" only");
  check_error(replaced("shading = \"flat\"", "shading = \"depth\"") + "[depth]\nnear = 5\nfar = 5\n",
              13, 7, "far must be greater than near (5), found 5");
  check_error(replaced("shading = \"flat\"", "shading = \"depth\"") + "[depth]\nnear = -1\nfar = 5\n",
              12, 8, "near must be 0 or more");
  check_error(replaced("shading = \"flat\"", "shading = \"direction\"") +
                  "[[spheres]]\ncenter = [0, 0, 0]\nradius = 1\n",
              11, 1, "takes no spheres or planes");
}

TEST_CASE("Colours must have channels from 0 to 1", "[scene]") {
  check_error(replaced("background = [0, 0, 0.5]", "background = [0, 0, 255]"), 2, 14,
              "channels from 0 to 1, found 255");
}

TEST_CASE("Object lists must be arrays of tables", "[scene]") {
  // (Before [image]: a key after a table header belongs to that table.)
  check_error("spheres = 3\n" + base_scene, 1, 11, "must be a list of tables, written [[spheres]]");
  check_error("spheres = [1]\n" + base_scene, 1, 12, "each entry of 'spheres' must be a table");
}

TEST_CASE("A missing scene file is a SceneError naming it", "[scene]") {
  CHECK_THROWS_WITH(raylab::load_scene("no-such-scene.toml"),
                    Catch::StartsWith("no-such-scene.toml:1:1: cannot read the scene"));
}
