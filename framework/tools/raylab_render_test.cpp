// raylab-render run as a student runs it: exit codes 0, 1, 2, 3, what it prints, and the files it
// writes (the image whole or not at all, the statistics, the trace).

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "raylab/image_file.h"
#include "raylab/needs.h"
#include "raylab/scene.h"

namespace fs = std::filesystem;
using raylab::test::CommandResult;
using raylab::test::fresh_folder;
using raylab::test::run_program;

namespace {

CommandResult render(const std::vector<std::string>& args) { return run_program(RAYLAB_RENDER, args); }

CommandResult render_with_stubs(const std::vector<std::string>& args) {
  return run_program(RAYLAB_RENDER_STUDENT, args);
}

std::string course_scene(const std::string& relative) {
  return (fs::path(RAYLAB_SOURCE_DIR) / relative).string();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

const std::string spheres_scene = "assignments/a3-spheres/scenes/off-origin-normal.toml";

}  // namespace

TEST_CASE("raylab-render renders a scene and exits 0", "[render][cli]") {
  const fs::path folder = fresh_folder("render_ok");
  const fs::path out = folder / "image.png";
  const CommandResult result = render({course_scene(spheres_scene), "-o", out.string()});
  INFO(result.err);
  CHECK(result.exit_code == 0);
  REQUIRE(fs::exists(out));
  const raylab::Image image = raylab::read_image(out);
  CHECK(image.width() == 200);
  CHECK(image.height() == 150);
}

TEST_CASE("raylab-render --help explains the command and exits 0", "[render][cli]") {
  const CommandResult result = render({"--help"});
  CHECK(result.exit_code == 0);
  CHECK_THAT(result.out, Catch::Contains("--trace") && Catch::Contains("--stats") &&
                             Catch::Contains("Exit codes"));
}

TEST_CASE("A bad scene exits 2 with file:line:column and writes nothing", "[render][cli]") {
  const fs::path folder = fresh_folder("render_bad_scene");
  const fs::path scene = folder / "bad.toml";
  write_text(scene, "shading = \"mask\"\n[image]\nwidth = 16\nheight = 12\n[camera]\n"
                    "eye = [0, 0, 5]\nlook_at = [0, 0, 0]\nup = [0, 1, 0]\nfov = 60\n"
                    "[[spheres]]\ncenter = [0, 0, 0]\nradius = -1\n");
  const fs::path out = folder / "image.png";
  const CommandResult result = render({scene.string(), "-o", out.string()});
  CHECK(result.exit_code == 2);
  CHECK_THAT(result.err, Catch::Contains(scene.string() + ":12:10: a sphere's radius must be "
                                                           "greater than 0"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("A scene that needs a stub exits 3, names the function, its file and its slides, and "
          "writes no image", "[render][cli]") {
  const fs::path folder = fresh_folder("render_stub");
  const fs::path out = folder / "image.png";
  const CommandResult result = render_with_stubs({course_scene(spheres_scene), "-o", out.string()});
  CHECK(result.exit_code == 3);
  CHECK_THAT(result.err, Catch::Contains("needs operator-(Point, Point), which is not implemented"));
  CHECK_THAT(result.err, Catch::Contains("assignments/a1-vectors/point.cpp"));
  CHECK_THAT(result.err, Catch::Contains("slides 3\u20136 of the lecture"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("Every course scene needing a stub is reported as exit 3, never a crash",
          "[render][cli]") {
  const fs::path folder = fresh_folder("render_stub_all");
  for (const char* assignment : {"a1-vectors", "a2-rays-planes", "a3-spheres"}) {
    const fs::path scenes = fs::path(RAYLAB_SOURCE_DIR) / "assignments" / assignment / "scenes";
    for (const auto& entry : fs::directory_iterator(scenes)) {
      const CommandResult result =
          render_with_stubs({entry.path().string(), "-o", (folder / "x.png").string(), "--threads", "3"});
      INFO(entry.path().string() << "\n" << result.err);
      CHECK(result.exit_code == 3);
      CHECK_THAT(result.err, Catch::Contains("is not implemented yet"));
      // The stub reported is one that required_units names for the scene: the names agree.
      const std::string marker = " needs ";
      const auto from = result.err.find(marker);
      const auto to = result.err.find(", which is not implemented");
      REQUIRE(from != std::string::npos);
      REQUIRE(to != std::string::npos);
      const std::string function = result.err.substr(from + marker.size(), to - from - marker.size());
      const std::vector<std::string> needed = raylab::required_units(raylab::load_scene(entry.path()));
      CHECK(std::find(needed.begin(), needed.end(), function) != needed.end());
    }
  }
}

TEST_CASE("A scene without planes runs no plane code, one without spheres no sphere code",
          "[render][cli]") {
  const fs::path folder = fresh_folder("render_needs_only");
  const fs::path root(RAYLAB_SOURCE_DIR);
  const auto same_as_reference = [&](const char* renderer, const fs::path& scene) {
    const fs::path reference = folder / "reference.png";
    const fs::path mixed = folder / "mixed.png";
    REQUIRE(render({scene.string(), "-o", reference.string()}).exit_code == 0);
    const CommandResult result = run_program(renderer, {scene.string(), "-o", mixed.string()});
    INFO(scene.string() << "\n" << result.err);
    REQUIRE(result.exit_code == 0);
    CHECK(raylab::read_image(reference) == raylab::read_image(mixed));
  };
  // Every a3 scene has spheres only: the plane stubs are never reached.
  for (const auto& entry : fs::directory_iterator(root / "assignments/a3-spheres/scenes")) {
    same_as_reference(RAYLAB_RENDER_STUB_PLANES, entry.path());
  }
  // Every a2 scene has planes only: the sphere stubs (intersect and normal) are never reached.
  for (const auto& entry : fs::directory_iterator(root / "assignments/a2-rays-planes/scenes")) {
    same_as_reference(RAYLAB_RENDER_STUB_SPHERES, entry.path());
  }
  // And a scene with both reports the missing plane code.
  const CommandResult both = run_program(
      RAYLAB_RENDER_STUB_PLANES,
      {(root / "autograder/hidden/a3-spheres/spheres-on-plane-normal.toml").string(), "-o",
       (folder / "both.png").string()});
  CHECK(both.exit_code == 3);
  CHECK_THAT(both.err, Catch::Contains("needs Plane::Plane(a, b, c, d), which is not implemented"));
}

TEST_CASE("raylab-render --stats writes the render statistics as JSON", "[render][cli]") {
  const fs::path folder = fresh_folder("render_stats");
  const fs::path stats = folder / "stats.json";
  const CommandResult result = render({course_scene(spheres_scene), "-o", (folder / "i.ppm").string(),
                                       "--threads", "3", "--stats", stats.string()});
  INFO(result.err);
  REQUIRE(result.exit_code == 0);
  const nlohmann::json json = nlohmann::json::parse(read_text(stats));
  for (const char* key : {"scene", "width", "height", "threads", "render_seconds", "rays",
                          "intersection_tests", "hits", "nan_pixels"}) {
    INFO(key);
    CHECK(json.contains(key));
  }
  CHECK(json["threads"] == 3);
  CHECK(json["rays"] == 200 * 150);
  CHECK(json["intersection_tests"] == 2 * 200 * 150);
  CHECK(json["nan_pixels"] == 0);
  CHECK(json["render_seconds"].get<double>() >= 0.0);
  CHECK(json["scene"] == course_scene(spheres_scene));
}

TEST_CASE("raylab-render --trace shows every step for one pixel and names each object", "[render][cli]") {
  const fs::path folder = fresh_folder("render_trace");
  const CommandResult result =
      render({course_scene("autograder/hidden/a3-spheres/spheres-on-plane-normal.toml"), "-o",
              (folder / "i.png").string(), "--trace", "100,75"});
  INFO(result.out << result.err);
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.out, Catch::Contains("pixel (100, 75)"));
  CHECK_THAT(result.out, Catch::Contains("camera ray: origin (0, 2, 6), direction ("));
  CHECK_THAT(result.out, Catch::Contains("sphere #1 (center (-1.5, 0, 0), radius 1; line"));
  CHECK_THAT(result.out, Catch::Contains("sphere #2"));
  CHECK_THAT(result.out, Catch::Contains("sphere #3"));
  CHECK_THAT(result.out, Catch::Contains("plane #1 (abcd [0, 1, 0, 1]; line"));
  CHECK_THAT(result.out, Catch::Contains("nearest hit: "));
  CHECK_THAT(result.out, Catch::Contains("normal at ("));
  CHECK_THAT(result.out, Catch::Contains("colour: ("));
  CHECK_THAT(result.out, Catch::Contains("pixel: ("));
}

TEST_CASE("raylab-render --trace with stubs says which step is not implemented", "[render][cli]") {
  const fs::path folder = fresh_folder("render_trace_stub");
  const CommandResult result = render_with_stubs(
      {course_scene(spheres_scene), "-o", (folder / "i.png").string(), "--trace", "0,0"});
  CHECK(result.exit_code == 3);
  CHECK_THAT(result.out, Catch::Contains("building the camera's basis: not implemented: "
                                         "operator-(Point, Point)"));
}

TEST_CASE("Bad arguments exit 1", "[render][cli]") {
  const fs::path folder = fresh_folder("render_bad_args");
  const std::string scene = course_scene(spheres_scene);
  const std::string out = (folder / "i.png").string();
  CHECK(render({scene}).exit_code == 1);                                   // no -o
  CHECK(render({scene, "-o", out, "--threads", "0"}).exit_code == 1);      // below 1
  const CommandResult bad_trace = render({scene, "-o", out, "--trace", "3"});
  CHECK(bad_trace.exit_code == 1);
  CHECK_THAT(bad_trace.err, Catch::Contains("--trace wants a pixel as X,Y"));
  const CommandResult outside = render({scene, "-o", out, "--trace", "200,0"});
  CHECK(outside.exit_code == 1);
  CHECK_THAT(outside.err, Catch::Contains("outside the 200 x 150 image"));
  const CommandResult unknown_format = render({scene, "-o", (folder / "i.nosuchformat").string()});
  CHECK(unknown_format.exit_code == 1);
  CHECK_FALSE(fs::exists(out));
}
