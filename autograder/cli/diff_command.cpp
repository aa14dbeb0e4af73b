// `raylab diff REFERENCE CANDIDATE [--heatmap FILE] [--mask FILE] [--json]`: the grading image
// comparison (raylab/image_diff.h) from the command line.

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "commands.h"
#include "raylab/image_diff.h"
#include "raylab/image_error.h"
#include "raylab/image_file.h"

namespace raylab::cli {
namespace {

namespace fs = std::filesystem;

/// What the user asked `raylab diff` for.
struct DiffOptions {
  std::string reference;  ///< REFERENCE
  std::string candidate;  ///< CANDIDATE
  std::string heatmap;    ///< --heatmap FILE, empty when not asked for
  std::string mask;       ///< --mask FILE, empty when not asked for
  bool json = false;      ///< --json
};

/// The `--help` text after the options: the policy (from DiffPolicy's defaults, so it never
/// goes stale), the outputs and the exit codes.
std::string help_footer() {
  const DiffPolicy policy;
  const double threshold = static_cast<double>(policy.channel_threshold) * 255.0;
  return fmt::format(
      "How the images are compared (the grader's policy):\n"
      "  1. Hard failures first. A CANDIDATE does not match when it cannot be read or is not\n"
      "     strictly valid, when its size is not the reference's, when it has not {channels}\n"
      "     channels (RGB), or when it holds NaN or infinite samples. The message names the\n"
      "     file and the problem.\n"
      "  2. A channel of a pixel differs when it is off by more than {threshold:.6g}/255.\n"
      "  3. Edge forgiveness: a differing pixel is forgiven when each of its channels lies\n"
      "     within the range (min..max) of the reference's {window}x{window} neighbourhood,\n"
      "     widened by {threshold:.6g}/255 on both sides: an edge one pixel off is no mistake.\n"
      "  4. The images match when at most {fraction:.6g}% of the pixels still differ and the\n"
      "     mean of candidate - reference of each channel is within +-{mean:.6g}/255 (this\n"
      "     catches exposure and gamma mistakes too small for rule 2).\n"
      "  When they differ, the same rules run against the reference turned upside down,\n"
      "  mirrored left to right, and with red and blue swapped; a match there is a hint.\n"
      "\n"
      "Output: the verdict on the first line (\"match\", or \"differ: \" and why), then the\n"
      "share of differing pixels before and after forgiveness, the worst pixel, each\n"
      "channel's mean signed difference, the PSNR, and the hints; values in levels of 255.\n"
      "--json prints one JSON object instead, with the keys verdict, reference, candidate,\n"
      "failure, width, height, pixels, differing_pixels_before_forgiveness,\n"
      "differing_fraction_before_forgiveness, differing_pixels, differing_fraction, worst,\n"
      "mean_signed_difference, psnr_db, psnr_infinite, hints, policy (on a hard failure:\n"
      "verdict, reference, candidate, failure, policy); on an error it prints\n"
      "{{\"verdict\": \"error\", \"error\": MESSAGE}}.\n"
      "--heatmap: the largest channel difference of each pixel in the \"inferno\" colour map,\n"
      "from black (none) through purple and orange to light yellow ({full:.6g}/255 or more).\n"
      "--mask: white where a pixel still differs after forgiveness, black elsewhere.\n"
      "Both take any format by the file's extension (.png, .exr, .ppm, ...) and are written\n"
      "only when the images could be compared.\n"
      "\n"
      "Exit codes:\n"
      "  0  the images match\n"
      "  1  they differ, or the candidate is unreadable, invalid, of another size, not RGB,\n"
      "     or holds NaN or infinite samples\n"
      "  2  error: bad arguments, the reference unreadable or invalid, an output that cannot\n"
      "     be written",
      fmt::arg("channels", diff_channel_count), fmt::arg("threshold", threshold),
      fmt::arg("window", policy.forgiveness_window),
      fmt::arg("fraction", policy.max_differing_fraction * 100.0),
      fmt::arg("mean", static_cast<double>(policy.max_mean_signed_difference) * 255.0),
      fmt::arg("full", static_cast<double>(policy.heatmap_full_scale) * 255.0));
}

/// Says what went wrong (stderr, and a JSON object on stdout with --json); returns exit_error.
int fail(const DiffOptions& options, const std::string& message) {
  std::cerr << "raylab diff: " << message << "\n";
  if (options.json) {
    const nlohmann::ordered_json error = {{"verdict", "error"}, {"error", message}};
    std::cout << error.dump(2) << "\n";
  }
  return exit_error;
}

/// True when \p a and \p b name the same file (whether or not it exists yet).
bool same_file(const std::string& a, const std::string& b) {
  std::error_code error;
  const fs::path first = fs::weakly_canonical(a, error);
  if (error) {
    return false;
  }
  const fs::path second = fs::weakly_canonical(b, error);
  return !error && first == second;
}

/// Why the outputs cannot be written where asked (they would overwrite an input or each
/// other), or an empty string.
std::string output_problem(const DiffOptions& options) {
  for (const auto& [flag, output] :
       {std::pair{"--heatmap", &options.heatmap}, std::pair{"--mask", &options.mask}}) {
    if (output->empty()) {
      continue;
    }
    for (const std::string* input : {&options.reference, &options.candidate}) {
      if (same_file(*output, *input)) {
        return fmt::format("{} {}: that is an input image; refusing to overwrite it", flag,
                           *output);
      }
    }
  }
  if (!options.heatmap.empty() && same_file(options.heatmap, options.mask)) {
    return fmt::format("--heatmap and --mask both name {}; give them different files",
                       options.heatmap);
  }
  return {};
}

/// The command's work; returns the exit code.
int run_diff(const DiffOptions& options) {
  if (const std::string problem = output_problem(options); !problem.empty()) {
    return fail(options, problem);
  }
  const DiffPolicy policy;
  DiffReport report;
  try {
    report = compare_image_files(options.reference, options.candidate, policy);
  } catch (const ImageFileError& error) {
    return fail(options, error.what());  // the reference: the candidate's problems are reports
  }

  if (!report.failure) {
    try {
      if (!options.heatmap.empty()) {
        write_image_file(options.heatmap, report.heatmap);
      }
      if (!options.mask.empty()) {
        write_image_file(options.mask, report.mask);
      }
    } catch (const ImageFileError& error) {
      return fail(options, error.what());
    }
  }

  if (options.json) {
    const DiffNames names{options.reference, options.candidate};
    std::cout << report_to_json(report, policy, names).dump(2) << "\n";
  } else {
    std::cout << format_report(report, policy);
  }
  return report.match ? exit_ok : exit_differ;
}

}  // namespace

void add_diff_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<DiffOptions>();
  CLI::App* diff = app.add_subcommand(
      "diff",
      "Compare a rendered image (CANDIDATE) with its reference, as the grader does: a verdict,\n"
      "the figures behind it, hints for recognisable mistakes, and optionally a heatmap and a\n"
      "mask of the differences.");
  diff->add_option("REFERENCE", options->reference,
                   "the reference image (PNG, EXR, PPM, ... any format raylab reads)")
      ->required();
  diff->add_option("CANDIDATE", options->candidate, "the image to judge")->required();
  diff->add_option("--heatmap", options->heatmap,
                   "write the difference heatmap to FILE (format by extension)")
      ->type_name("FILE");
  diff->add_option("--mask", options->mask,
                   "write the mask of the pixels that still differ to FILE (white on black)")
      ->type_name("FILE");
  diff->add_flag("--json", options->json, "print one JSON object instead of text");
  diff->footer(help_footer());
  diff->callback([options, &exit_code] { exit_code = run_diff(*options); });
}

}  // namespace raylab::cli
