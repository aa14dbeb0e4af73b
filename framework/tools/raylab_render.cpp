// raylab-render: renders a scene file with whichever units this build linked (the student's
// stubs and code, or the instructors' solutions).
//
// Exit codes (the contract the grader and the tests rely on):
//   0  rendered, the image written
//   1  anything else: bad arguments, an image that cannot be written, an unexpected error
//   2  a bad scene: FILE:LINE:COLUMN: what was expected
//   3  a function the scene needs is not implemented yet (the message names it, the file to
//      write it in and the slides); no image is written

#include <charconv>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "raylab/image_error.h"
#include "raylab/image_file.h"
#include "raylab/needs.h"
#include "raylab/not_implemented.h"
#include "raylab/render_stats.h"
#include "raylab/renderer.h"
#include "raylab/scene.h"
#include "raylab/trace.h"

namespace {

constexpr int exit_rendered = 0;
constexpr int exit_other_error = 1;
constexpr int exit_bad_scene = 2;
constexpr int exit_not_implemented = 3;

/// The most threads a render may ask for; more would only cost memory for stacks.
constexpr int max_threads = 256;

struct Arguments {
  std::string scene;
  std::string output;
  int threads = 0;
  std::string stats;
  std::string trace;
};

/// A pixel given as "X,Y".
struct PixelArgument {
  int x = 0;
  int y = 0;
};

/// Reads a whole decimal integer from \p text, or fails.
bool parse_int(std::string_view text, int& value) {
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  return !text.empty() && error == std::errc{} && stop == end;
}

/// "X,Y" as a pixel, or nothing when it is not two integers separated by a comma.
std::optional<PixelArgument> parse_pixel(std::string_view text) {
  const std::size_t comma = text.find(',');
  PixelArgument pixel;
  if (comma == std::string_view::npos || !parse_int(text.substr(0, comma), pixel.x) ||
      !parse_int(text.substr(comma + 1), pixel.y)) {
    return std::nullopt;
  }
  return pixel;
}

int run(const Arguments& args) {
  const raylab::Scene scene = raylab::load_scene(args.scene);

  if (!args.trace.empty()) {
    const std::optional<PixelArgument> pixel = parse_pixel(args.trace);
    if (!pixel) {
      std::cerr << "raylab-render: --trace wants a pixel as X,Y (column, row; row 0 at the top), "
                   "e.g. --trace 80,60; found '" << args.trace << "'\n";
      return exit_other_error;
    }
    raylab::trace_pixel(scene, pixel->x, pixel->y, std::cout);
  }

  raylab::RenderOptions options;
  options.threads = args.threads;
  const raylab::RenderResult result = raylab::render(scene, options);
  raylab::write_image(args.output, result.image);
  if (!args.stats.empty()) {
    raylab::write_render_stats(args.stats, args.scene, result);
  }

  std::cout << fmt::format("raylab-render: {} -> {} ({} x {}, shading \"{}\", {} threads, {:.3f} s)\n",
                           args.scene, args.output, scene.image.width, scene.image.height,
                           raylab::to_string(scene.shading), result.threads, result.seconds);
  if (result.image.nan_count() > 0) {
    std::cerr << fmt::format("raylab-render: warning: {} pixels had a NaN colour and are shown in "
                             "magenta (255, 0, 255); trace one with --trace X,Y to see where the "
                             "NaN comes from\n",
                             result.image.nan_count());
  }
  return exit_rendered;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "raylab-render: renders a scene file (TOML) to an image, with the units this build links\n"
      "(your own code in the student preset, the reference solutions in the solution preset).\n"
      "\n"
      "Exit codes: 0 rendered; 1 any other error (arguments, output file); 2 the scene file is\n"
      "wrong (the message says FILE:LINE:COLUMN and what was expected); 3 the scene needs a\n"
      "function you have not written yet (the message names it, its file and its slides; no\n"
      "image is written). The image is written whole or not at all."};
  app.name("raylab-render");
  // Which units this binary links and what compiled it: `raylab refs` records this beside the
  // reference images, and refuses a renderer whose units are not the solutions.
  app.set_version_flag("--version", std::string("raylab-render ") + RAYLAB_VERSION +
                                         ", units: " + RAYLAB_UNITS_FLAVOR + ", compiler: " +
                                         RAYLAB_COMPILER);

  Arguments args;
  app.add_option("SCENE", args.scene, "the scene file to render (.toml; see the docs' 'Scene files')")
      ->required();
  app.add_option("-o,--output", args.output,
                 "the image to write; its extension picks the format (.png, .ppm, .exr, ...)")
      ->required();
  app.add_option("--threads", args.threads,
                 "worker threads (default: one per hardware thread); the image is the same for "
                 "any number")
      ->check(CLI::Range(1, max_threads));
  app.add_option("--stats", args.stats,
                 "also write render statistics as JSON: scene, width, height, threads, "
                 "render_seconds, rays, intersection_tests, hits, nan_pixels");
  app.add_option("--trace", args.trace,
                 "print every step for one pixel X,Y (column, row; row 0 at the top): the camera "
                 "ray, each object's intersection, the hit kept, the normal, the colour, the pixel")
      ->type_name("X,Y");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exit_other_error;
  }

  try {
    return run(args);
  } catch (const raylab::SceneError& e) {
    std::cerr << e.what() << "\n";
    return exit_bad_scene;
  } catch (const raylab::NotImplemented& e) {
    std::cerr << fmt::format("raylab-render: {} needs {}, which is not implemented yet.\n"
                             "  Write it in {} ({}).\n"
                             "  No image was written.\n",
                             args.scene, e.function(), e.student_file(), raylab::describe(e.slides()));
    return exit_not_implemented;
  } catch (const raylab::ImageFileError& e) {
    std::cerr << "raylab-render: cannot write the image: " << e.what() << "\n";
    return exit_other_error;
  } catch (const std::exception& e) {
    std::cerr << "raylab-render: " << e.what() << "\n";
    return exit_other_error;
  }
}
