#include "raylab/handout.h"

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "raylab/file_io.h"

namespace fs = std::filesystem;

namespace {

void put(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

/// A miniature course tree: a stub, its solution, a hidden scene, a public and a hidden reference.
fs::path miniature_tree(const std::string& name) {
  const fs::path root = fs::current_path() / "handout-trees" / name;
  fs::remove_all(root);
  put(root / "CMakeLists.txt", "project(mini)\n");
  put(root / "CMakePresets.json",
      R"({"version": 6, "configurePresets": [{"name": "base"}, {"name": "student"}, {"name": "dev"}],
          "buildPresets": [{"name": "student"}, {"name": "dev"}],
          "testPresets": [{"name": "dev"}], "workflowPresets": [{"name": "dev"}]})");
  put(root / "docs/handout/README.md", "# for students\n");
  put(root / "README.md", "# for instructors: see autograder/hidden\n");
  put(root / "framework/src/shared.cpp", "#include \"raylab/sphere.h\"  // shared by stub and solution\n");
  put(root / "assignments/a1/sphere.cpp",
      "#include \"raylab/sphere.h\"  // shared by stub and solution\nthrow NotImplemented(\"Sphere::intersect\");\n");
  put(root / "solutions/a1/sphere.cpp",
      "#include \"raylab/sphere.h\"  // shared by stub and solution\n"
      "const double q = -(h + std::copysign(std::sqrt(discriminant), h));\n");
  put(root / "autograder/hidden/a1/secret-scene.toml", "shading = \"mask\"  # the hidden scene's text\n");
  put(root / "autograder/hidden/a1/hidden.toml", "schema = 1\n");
  put(root / "autograder/src/grader.cpp", "int grade();  // the grader itself is not secret\n");
  put(root / "reference_images/a1/public.png", "PNG-public");
  put(root / "reference_images/a1/hidden/secret-scene.png", "PNG-hidden-bytes");
  put(root / "solutions/a1/notes.txt", "x");
  return root;
}

}  // namespace

TEST_CASE("the allow-list takes the student parts and never a secret", "[autograder][handout]") {
  CHECK(raylab::belongs_in_handout("framework/src/ppm.cpp"));
  CHECK(raylab::belongs_in_handout("assignments/a3-spheres/sphere.cpp"));
  CHECK(raylab::belongs_in_handout("reference_images/a3-spheres/origin-flat.png"));
  CHECK(raylab::belongs_in_handout("autograder/src/image_diff.cpp"));
  CHECK(raylab::belongs_in_handout("CMakeLists.txt"));
  CHECK_FALSE(raylab::belongs_in_handout("solutions/a3-spheres/sphere.cpp"));
  CHECK_FALSE(raylab::belongs_in_handout("autograder/hidden/a3-spheres/far-big-depth.toml"));
  CHECK_FALSE(raylab::belongs_in_handout("autograder/examples/a3-spheres/correct/sphere.cpp"));
  CHECK_FALSE(raylab::belongs_in_handout("reference_images/a3-spheres/hidden/far-big-depth.png"));
  CHECK_FALSE(raylab::belongs_in_handout(".ci/run"));
  CHECK_FALSE(raylab::belongs_in_handout("README.md"));  // the students get their own
  CHECK_FALSE(raylab::belongs_in_handout("notes/anything.txt"));  // not on the allow-list
}

TEST_CASE("a handout of the miniature tree holds the student parts and passes the leak check", "[autograder][handout]") {
  const fs::path root = miniature_tree("clean");
  const fs::path out = root.parent_path() / "clean-handout";
  fs::remove_all(out);
  const raylab::HandoutSummary summary = raylab::make_handout(root, out);
  CHECK(summary.files == 8);  // the 5 student-side files, docs/handout/README.md, presets, README
  CHECK(fs::exists(out / "assignments/a1/sphere.cpp"));
  CHECK(fs::exists(out / "reference_images/a1/public.png"));
  CHECK_FALSE(fs::exists(out / "solutions"));
  CHECK_FALSE(fs::exists(out / "autograder/hidden"));
  CHECK_FALSE(fs::exists(out / "reference_images/a1/hidden"));
  CHECK(raylab::read_file(out / "README.md", 1000) == "# for students\n");
  const std::string presets = raylab::read_file(out / "CMakePresets.json", 10000);
  CHECK(presets.find("\"student\"") != std::string::npos);
  CHECK(presets.find("\"dev\"") == std::string::npos);
  CHECK(presets.find("workflowPresets") == std::string::npos);
  CHECK(raylab::find_leaks(out, root).empty());
}

TEST_CASE("the leak check finds secrets by content, under any name", "[autograder][handout]") {
  const fs::path root = miniature_tree("leaky");
  const fs::path out = root.parent_path() / "leaky-handout";
  fs::remove_all(out);
  raylab::make_handout(root, out);

  SECTION("a solution copied under another name") {
    fs::copy_file(root / "solutions/a1/sphere.cpp", out / "framework/src/innocent.cpp");
    const auto leaks = raylab::find_leaks(out, root);
    REQUIRE(leaks.size() == 1);
    CHECK(leaks[0].what.find("same bytes as solutions/a1/sphere.cpp") != std::string::npos);
  }
  SECTION("one line of solution code pasted into a stub") {
    put(out / "assignments/a1/sphere.cpp",
        "// hint:\n  const double q = -(h + std::copysign(std::sqrt(discriminant), h));\n");
    const auto leaks = raylab::find_leaks(out, root);
    REQUIRE(leaks.size() == 1);
    CHECK(leaks[0].what.find("a line of solutions/a1/sphere.cpp") != std::string::npos);
  }
  SECTION("a hidden reference image renamed") {
    fs::copy_file(root / "reference_images/a1/hidden/secret-scene.png", out / "reference_images/a1/other.png");
    CHECK(raylab::find_leaks(out, root).size() == 1);
  }
  SECTION("a file named like a hidden scene") {
    put(out / "assignments/a1/scenes/secret-scene.toml", "shading = \"flat\"\n");
    const auto leaks = raylab::find_leaks(out, root);
    REQUIRE(leaks.size() == 1);
    CHECK(leaks[0].what.find("hidden scene secret-scene") != std::string::npos);
  }
  SECTION("a line shared with the public code is not a leak") {
    put(out / "assignments/a1/extra.cpp", "#include \"raylab/sphere.h\"  // shared by stub and solution\n");
    CHECK(raylab::find_leaks(out, root).empty());
  }
}

TEST_CASE("make_handout refuses to keep a leaking handout and to overwrite a folder", "[autograder][handout]") {
  const fs::path root = miniature_tree("refused");
  // A stub that carries solution code: the handout is written, found leaking, and removed.
  put(root / "assignments/a1/sphere.cpp", "const double q = -(h + std::copysign(std::sqrt(discriminant), h));\n");
  const fs::path out = root.parent_path() / "refused-handout";
  fs::remove_all(out);
  CHECK_THROWS_WITH(raylab::make_handout(root, out), Catch::Contains("leak") && Catch::Contains("assignments/a1/sphere.cpp"));
  CHECK_FALSE(fs::exists(out));
  put(out / "keep.txt", "mine");
  CHECK_THROWS_WITH(raylab::make_handout(root, out), Catch::Contains("not empty"));
  CHECK(raylab::read_file(out / "keep.txt", 100) == "mine");
}
