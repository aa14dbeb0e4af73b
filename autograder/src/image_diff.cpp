#include "raylab/image_diff.h"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <utility>

#include <OpenImageIO/imagebufalgo.h>
#include <fmt/format.h>

#include "raylab/image_error.h"
#include "raylab/image_file.h"

namespace raylab {
namespace {

namespace IBA = OIIO::ImageBufAlgo;

/// OpenImageIO's sample scale (1 = full intensity) to levels of 255, the unit of every report.
constexpr double levels_per_unit = 255.0;

/// A sample or a setting (0..1 scale) in levels of 255, rounded to 4 decimals: an 8-bit sample
/// reads as the whole number it is (220, not 219.99999237), a 16-bit one keeps its precision
/// (1/257 level), and 2.5f / 255 reads 2.5.
double sample_in_levels(float value) {
  const double scale = 1e4;
  return std::round(static_cast<double>(value) * levels_per_unit * scale) / scale;
}

/// The channel names in messages, by channel index.
constexpr std::array<char, diff_channel_count> channel_names{'R', 'G', 'B'};

/// Stops with OpenImageIO's own message when one of its operations failed.
const OIIO::ImageBuf& checked(const OIIO::ImageBuf& result, const char* operation) {
  if (result.has_error()) {
    throw std::runtime_error(
        fmt::format("OpenImageIO {} failed: {}", operation, result.geterror()));
  }
  return result;
}

/// A float copy of \p image whose data and display windows start at (0, 0), so that the
/// ImageBufAlgo operations line the two images up pixel for pixel.
OIIO::ImageBuf as_float(const OIIO::ImageBuf& image) {
  OIIO::ImageBuf result;
  if (!result.copy(image, OIIO::TypeDesc::FLOAT)) {
    throw std::runtime_error("OpenImageIO copy failed: " + result.geterror());
  }
  result.set_origin(0, 0, 0);
  result.set_full(0, image.spec().width, 0, image.spec().height, 0, 1);
  return result;
}

/// An 8-bit copy of a float image (scale by 255, clamp, round), for writing to any format.
OIIO::ImageBuf as_8bit(const OIIO::ImageBuf& image) {
  OIIO::ImageBuf result;
  if (!result.copy(image, OIIO::TypeDesc::UINT8)) {
    throw std::runtime_error("OpenImageIO copy failed: " + result.geterror());
  }
  return result;
}

std::string size_text(const OIIO::ImageSpec& spec) {
  return fmt::format("{}x{}", spec.width, spec.height);
}

/// Why \p image is not a flat 2D image with the right channels and finite samples, or nothing.
/// Counts NaN and infinite samples into \p nan_samples and \p inf_samples.
std::optional<DiffFailure> check_content(const OIIO::ImageBuf& image, const std::string& name,
                                         std::size_t& nan_samples, std::size_t& inf_samples) {
  const OIIO::ImageSpec& spec = image.spec();
  if (spec.nchannels != diff_channel_count) {
    return DiffFailure{
        DiffFailureKind::wrong_channels,
        fmt::format("{}: the image has {} channel{}; raylab compares RGB images "
                    "of exactly {} channels",
                    name, spec.nchannels, spec.nchannels == 1 ? "" : "s", diff_channel_count)};
  }
  const IBA::PixelStats stats = IBA::computePixelStats(image);
  if (stats.nancount.size() != static_cast<std::size_t>(spec.nchannels)) {
    throw std::runtime_error("OpenImageIO computePixelStats failed: " + image.geterror());
  }
  nan_samples = 0;
  inf_samples = 0;
  for (std::size_t c = 0; c < stats.nancount.size(); ++c) {
    nan_samples += stats.nancount[c];
    inf_samples += stats.infcount[c];
  }
  if (nan_samples + inf_samples > 0) {
    return DiffFailure{
        DiffFailureKind::non_finite,
        fmt::format("{}: {} sample{} NaN and {} infinite; every sample of an "
                    "image must be a finite number (a NaN usually comes from "
                    "0/0, or the square root of a negative number)",
                    name, nan_samples, nan_samples == 1 ? " is" : "s are", inf_samples)};
  }
  return std::nullopt;
}

/// Why \p image is not a flat 2D image, or nothing.
std::optional<DiffFailure> check_flat(const OIIO::ImageBuf& image, const std::string& name) {
  const OIIO::ImageSpec& spec = image.spec();
  if (!image.initialized() || spec.deep || spec.depth != 1 || spec.width <= 0 || spec.height <= 0) {
    return DiffFailure{DiffFailureKind::unreadable,
                       fmt::format("{}: not a flat 2D image (empty, deep or volumetric); raylab "
                                   "compares flat RGB images",
                                   name)};
  }
  return std::nullopt;
}

/// Stops with an ImageFileError naming the reference when it is not a valid reference: a bad
/// reference is the grader's error, never the student's.
void check_reference(const OIIO::ImageBuf& reference, const std::string& name) {
  std::size_t nan_samples = 0;
  std::size_t inf_samples = 0;
  std::optional<DiffFailure> problem = check_flat(reference, name);
  if (!problem) {
    problem = check_content(reference, name, nan_samples, inf_samples);
  }
  if (problem) {
    const std::string prefix = name + ": ";
    std::string text = problem->message;
    if (text.compare(0, prefix.size(), prefix) == 0) {
      text.erase(0, prefix.size());
    }
    throw ImageFileError(name, "not a valid reference image: " + text);
  }
}

/// The figures of one comparison under the policy (rules 2 to 4 of \ref DiffPolicy).
struct Evaluation {
  IBA::CompareResults compared{};                 ///< OpenImageIO's figures (rule 2)
  std::size_t differing_after = 0;                ///< pixels still differing (rule 3)
  std::array<double, diff_channel_count> mean{};  ///< mean candidate − reference, 0..1 scale
  bool too_many_differing = false;                ///< rule 4, first half
  std::array<bool, diff_channel_count> mean_too_large{};  ///< rule 4, second half
  bool match = false;                                     ///< the verdict
  OIIO::ImageBuf differs;                                 ///< 1 where a pixel still differs, else 0
};

/// Applies rules 2 to 4 to two float images of the same size and channels, with origin (0, 0).
Evaluation evaluate(const OIIO::ImageBuf& reference, const OIIO::ImageBuf& candidate,
                    const DiffPolicy& policy) {
  Evaluation result;
  const float threshold = policy.channel_threshold;
  const OIIO::ImageSpec& spec = reference.spec();
  const auto pixel_count =
      static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height);

  // Rule 2: OpenImageIO counts the pixels with a channel off by more than the threshold, and
  // finds the worst one.
  // (Its `error` flag only says that some pixel failed; a real error is set on the candidate.)
  result.compared = IBA::compare(candidate, reference, threshold, threshold);
  if (candidate.has_error()) {
    throw std::runtime_error("OpenImageIO compare failed: " + candidate.geterror());
  }

  // Rule 3: how far each channel of the candidate lies outside the range of the reference's
  // neighbourhood (erode = its minimum, dilate = its maximum), the worst channel per pixel.
  // (OpenImageIO 2.4's erode and dilate of width 1 return ±FLT_MAX: window 1 is the pixel itself.)
  const int window = policy.forgiveness_window;
  const OIIO::ImageBuf low =
      window == 1 ? reference : checked(IBA::erode(reference, window, window), "erode");
  const OIIO::ImageBuf high =
      window == 1 ? reference : checked(IBA::dilate(reference, window, window), "dilate");
  const OIIO::ImageBuf below = checked(IBA::sub(low, candidate), "sub");
  const OIIO::ImageBuf above = checked(IBA::sub(candidate, high), "sub");
  const OIIO::ImageBuf outside =
      checked(IBA::maxchan(checked(IBA::max(below, above), "max")), "maxchan");

  result.differs =
      OIIO::ImageBuf(OIIO::ImageSpec(spec.width, spec.height, 1, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBuf::ConstIterator<float> distance(outside);
  OIIO::ImageBuf::Iterator<float> differs(result.differs);
  for (; !distance.done(); ++distance, ++differs) {
    const bool still_differs = distance[0] > threshold;
    differs[0] = still_differs ? 1.0f : 0.0f;
    result.differing_after += still_differs ? 1 : 0;
  }

  // Rule 4: the share of pixels that still differ, and the mean signed difference per channel
  // (from OpenImageIO's double-precision sums).
  const double fraction =
      static_cast<double>(result.differing_after) / static_cast<double>(pixel_count);
  result.too_many_differing = fraction > policy.max_differing_fraction;
  const IBA::PixelStats stats =
      IBA::computePixelStats(checked(IBA::sub(candidate, reference), "sub"));
  // Sums of float differences of k/255 values land a hair above or below a whole level, so a
  // mean of exactly the limit (say, every pixel one level brighter) would match or not by
  // rounding. A thousandth of a level of slack makes "at most the limit" hold as written.
  constexpr double mean_rounding_slack = 1e-3 / 255.0;
  bool means_ok = true;
  for (std::size_t c = 0; c < result.mean.size(); ++c) {
    result.mean[c] = stats.sum.at(c) / static_cast<double>(pixel_count);
    result.mean_too_large[c] = std::abs(result.mean[c]) >
                               static_cast<double>(policy.max_mean_signed_difference) +
                                   mean_rounding_slack;
    means_ok = means_ok && !result.mean_too_large[c];
  }
  result.match = !result.too_many_differing && means_ok;
  return result;
}

/// The heatmap: the largest channel difference per pixel, over the full scale, in "inferno".
OIIO::ImageBuf make_heatmap(const OIIO::ImageBuf& reference, const OIIO::ImageBuf& candidate,
                            const DiffPolicy& policy) {
  const OIIO::ImageBuf largest =
      checked(IBA::maxchan(checked(IBA::absdiff(candidate, reference), "absdiff")), "maxchan");
  const OIIO::ImageBuf scaled = checked(IBA::div(largest, policy.heatmap_full_scale), "div");
  const float zero = 0.0f;
  const float one = 1.0f;
  const OIIO::ImageBuf clamped = checked(IBA::clamp(scaled, zero, one), "clamp");
  return as_8bit(checked(IBA::color_map(clamped, 0, "inferno"), "color_map"));
}

/// The mask: white where a pixel still differs, black elsewhere, as RGB.
OIIO::ImageBuf make_mask(const OIIO::ImageBuf& differs) {
  return as_8bit(checked(IBA::channels(differs, diff_channel_count, {0, 0, 0}), "channels"));
}

}  // namespace

void check_policy(const DiffPolicy& policy) {
  const bool valid = policy.channel_threshold >= 0.0f && policy.forgiveness_window >= 1 &&
                     policy.forgiveness_window % 2 == 1 && policy.max_differing_fraction >= 0.0 &&
                     policy.max_differing_fraction <= 1.0 &&
                     policy.max_mean_signed_difference >= 0.0f && policy.heatmap_full_scale > 0.0f;
  if (!valid) {
    throw std::invalid_argument(
        "DiffPolicy: thresholds must be at least 0, the heatmap's full scale more than 0, the "
        "differing fraction at most 1 and the forgiveness window an odd number of pixels");
  }
}

DiffReport compare_images(const OIIO::ImageBuf& reference, const OIIO::ImageBuf& candidate,
                          const DiffPolicy& policy, const DiffNames& names) {
  check_policy(policy);
  check_reference(reference, names.reference);

  // Rule 1: the hard failures, in order.
  DiffReport report;
  const OIIO::ImageSpec& reference_spec = reference.spec();
  report.width = reference_spec.width;
  report.height = reference_spec.height;
  report.pixel_count =
      static_cast<std::size_t>(report.width) * static_cast<std::size_t>(report.height);
  report.failure = check_flat(candidate, names.candidate);
  if (!report.failure && (candidate.spec().width != reference_spec.width ||
                          candidate.spec().height != reference_spec.height)) {
    report.failure = DiffFailure{
        DiffFailureKind::wrong_size,
        fmt::format("{}: the image is {} pixels, but the reference {} is {}", names.candidate,
                    size_text(candidate.spec()), names.reference, size_text(reference_spec))};
  }
  if (!report.failure) {
    report.failure =
        check_content(candidate, names.candidate, report.nan_samples, report.inf_samples);
  }
  if (report.failure) {
    report.match = false;
    return report;
  }

  const OIIO::ImageBuf reference_float = as_float(reference);
  const OIIO::ImageBuf candidate_float = as_float(candidate);
  Evaluation evaluation = evaluate(reference_float, candidate_float, policy);

  report.match = evaluation.match;
  report.differing_pixels_before_forgiveness = static_cast<std::size_t>(evaluation.compared.nfail);
  report.differing_pixels = evaluation.differing_after;
  report.differing_fraction_before_forgiveness =
      static_cast<double>(report.differing_pixels_before_forgiveness) /
      static_cast<double>(report.pixel_count);
  report.differing_fraction =
      static_cast<double>(report.differing_pixels) / static_cast<double>(report.pixel_count);
  report.too_many_differing = evaluation.too_many_differing;
  report.mean_too_large = evaluation.mean_too_large;
  for (std::size_t c = 0; c < report.mean_signed_difference.size(); ++c) {
    report.mean_signed_difference[c] = evaluation.mean[c] * levels_per_unit;
  }
  const IBA::CompareResults& compared = evaluation.compared;
  report.worst.x = compared.maxx;
  report.worst.y = compared.maxy;
  report.worst.channel = compared.maxc;
  report.worst.reference =
      sample_in_levels(reference_float.getchannel(compared.maxx, compared.maxy, 0, compared.maxc));
  report.worst.candidate =
      sample_in_levels(candidate_float.getchannel(compared.maxx, compared.maxy, 0, compared.maxc));
  if (compared.rms_error > 0.0) {
    report.psnr_db = compared.PSNR;
  }

  // Hints: the same policy against the reference transformed the way common mistakes do.
  if (!report.match) {
    const std::array<std::pair<DiffHint, std::function<OIIO::ImageBuf()>>, 3> transforms{{
        {DiffHint::upside_down, [&] { return IBA::flip(reference_float); }},
        {DiffHint::mirrored, [&] { return IBA::flop(reference_float); }},
        {DiffHint::red_blue_swapped,
         [&] {
           return IBA::channels(reference_float, diff_channel_count, {2, 1, 0});
         }},
    }};
    for (const auto& [hint, transform] : transforms) {
      const OIIO::ImageBuf transformed = transform();
      checked(transformed, hint_key(hint).c_str());
      if (evaluate(transformed, candidate_float, policy).match) {
        report.hints.push_back(hint);
      }
    }
  }

  report.heatmap = make_heatmap(reference_float, candidate_float, policy);
  report.mask = make_mask(evaluation.differs);
  return report;
}

DiffReport compare_image_files(const std::filesystem::path& reference,
                               const std::filesystem::path& candidate, const DiffPolicy& policy) {
  const DiffNames names{reference.string(), candidate.string()};
  const OIIO::ImageBuf reference_image = read_image_file(reference);
  OIIO::ImageBuf candidate_image;
  try {
    candidate_image = read_image_file(candidate);
  } catch (const ImageFileError& error) {
    check_reference(reference_image, names.reference);  // a bad reference stays an error
    DiffReport report;
    report.width = reference_image.spec().width;
    report.height = reference_image.spec().height;
    report.pixel_count =
        static_cast<std::size_t>(report.width) * static_cast<std::size_t>(report.height);
    report.failure = DiffFailure{DiffFailureKind::unreadable, error.what()};
    return report;
  }
  return compare_images(reference_image, candidate_image, policy, names);
}

std::string hint_key(DiffHint hint) {
  switch (hint) {
    case DiffHint::upside_down:
      return "upside_down";
    case DiffHint::mirrored:
      return "mirrored";
    case DiffHint::red_blue_swapped:
      return "red_blue_swapped";
  }
  return "unknown";
}

std::string hint_message(DiffHint hint) {
  switch (hint) {
    case DiffHint::upside_down:
      return "the image matches the reference turned upside down: row 0 of an image is its top "
             "row while world y points up, so a row index must run against y (slide 15)";
    case DiffHint::mirrored:
      return "the image matches the reference mirrored left to right: check the direction of "
             "the camera's right vector (the order of the operands of a cross product)";
    case DiffHint::red_blue_swapped:
      return "the image matches the reference with red and blue swapped: samples are stored "
             "in the order red, green, blue";
  }
  return "unknown hint";
}

std::string failure_key(DiffFailureKind kind) {
  switch (kind) {
    case DiffFailureKind::unreadable:
      return "unreadable";
    case DiffFailureKind::wrong_size:
      return "wrong_size";
    case DiffFailureKind::wrong_channels:
      return "wrong_channels";
    case DiffFailureKind::non_finite:
      return "non_finite";
  }
  return "unknown";
}

namespace {

/// A share as a percentage with 2 decimals, or 4 when 2 would print it equal to \p limit
/// although it is above it.
std::string percent_text(double fraction, double limit) {
  std::string text = fmt::format("{:.2f}%", fraction * 100.0);
  if (fraction > limit && text == fmt::format("{:.2f}%", limit * 100.0)) {
    text = fmt::format("{:.4f}%", fraction * 100.0);
  }
  return text;
}

}  // namespace

std::string verdict_line(const DiffReport& report, const DiffPolicy& policy) {
  if (report.failure) {
    return "differ: " + report.failure->message;
  }
  if (report.match) {
    return "match";
  }
  std::string line = "differ: ";
  if (report.too_many_differing) {
    line += fmt::format("{} of pixels differ (limit {})",
                        percent_text(report.differing_fraction, policy.max_differing_fraction),
                        percent_text(policy.max_differing_fraction, 1.0));
  }
  std::string channels;
  for (std::size_t c = 0; c < report.mean_too_large.size(); ++c) {
    if (report.mean_too_large[c]) {
      channels += fmt::format("{}{} {:+.2f}/255", channels.empty() ? "" : ", ", channel_names.at(c),
                              report.mean_signed_difference[c]);
    }
  }
  if (!channels.empty()) {
    line += fmt::format("{}mean difference too large: {} (limit +-{:.2f}/255)",
                        report.too_many_differing ? "; " : "", channels,
                        sample_in_levels(policy.max_mean_signed_difference));
  }
  return line;
}

std::string format_report(const DiffReport& report, const DiffPolicy& policy) {
  std::string text = verdict_line(report, policy) + "\n";
  if (report.failure) {
    return text;
  }
  text += fmt::format(
      "differing pixels: {} ({} of {}) after edge forgiveness, {} ({}) before (limit {})\n",
      percent_text(report.differing_fraction, policy.max_differing_fraction),
      report.differing_pixels, report.pixel_count,
      percent_text(report.differing_fraction_before_forgiveness, 1.0),
      report.differing_pixels_before_forgiveness, percent_text(policy.max_differing_fraction, 1.0));
  text += fmt::format("worst pixel: x {}, y {}, channel {}: reference {:.5g}, candidate {:.5g}\n",
                      report.worst.x, report.worst.y,
                      channel_names.at(static_cast<std::size_t>(report.worst.channel)),
                      report.worst.reference, report.worst.candidate);
  text += "mean signed difference (candidate - reference, levels of 255):";
  for (std::size_t c = 0; c < report.mean_signed_difference.size(); ++c) {
    text += fmt::format("{} {} {:+.2f}", c == 0 ? "" : ",", channel_names.at(c),
                        report.mean_signed_difference[c]);
  }
  text += fmt::format(" (limit {:.2f})\n", sample_in_levels(policy.max_mean_signed_difference));
  if (report.psnr_db) {
    text += fmt::format("PSNR: {:.2f} dB\n", *report.psnr_db);
  } else {
    text += "PSNR: infinite (the images are identical)\n";
  }
  for (const DiffHint hint : report.hints) {
    text += "hint: " + hint_message(hint) + "\n";
  }
  return text;
}

nlohmann::ordered_json report_to_json(const DiffReport& report, const DiffPolicy& policy,
                                      const DiffNames& names) {
  const nlohmann::ordered_json policy_json = {
      {"channel_threshold", sample_in_levels(policy.channel_threshold)},
      {"forgiveness_window", policy.forgiveness_window},
      {"max_differing_fraction", policy.max_differing_fraction},
      {"max_mean_signed_difference", sample_in_levels(policy.max_mean_signed_difference)},
      {"heatmap_full_scale", sample_in_levels(policy.heatmap_full_scale)},
  };
  nlohmann::ordered_json json;
  json["verdict"] = report.match ? "match" : "differ";
  json["reference"] = names.reference;
  json["candidate"] = names.candidate;

  if (report.failure) {
    nlohmann::ordered_json failure = {{"kind", failure_key(report.failure->kind)},
                                      {"message", report.failure->message}};
    if (report.failure->kind == DiffFailureKind::non_finite) {
      failure["nan_samples"] = report.nan_samples;
      failure["inf_samples"] = report.inf_samples;
    }
    json["failure"] = failure;
    json["policy"] = policy_json;
    return json;
  }
  json["failure"] = nullptr;
  json["width"] = report.width;
  json["height"] = report.height;
  json["pixels"] = report.pixel_count;
  json["differing_pixels_before_forgiveness"] = report.differing_pixels_before_forgiveness;
  json["differing_fraction_before_forgiveness"] = report.differing_fraction_before_forgiveness;
  json["differing_pixels"] = report.differing_pixels;
  json["differing_fraction"] = report.differing_fraction;
  json["worst"] = {{"x", report.worst.x},
                   {"y", report.worst.y},
                   {"channel", report.worst.channel},
                   {"reference", report.worst.reference},
                   {"candidate", report.worst.candidate}};
  json["mean_signed_difference"] = report.mean_signed_difference;
  if (report.psnr_db) {
    json["psnr_db"] = *report.psnr_db;
    json["psnr_infinite"] = false;
  } else {
    json["psnr_db"] = nullptr;
    json["psnr_infinite"] = true;
  }
  nlohmann::ordered_json hints = nlohmann::ordered_json::array();
  for (const DiffHint hint : report.hints) {
    hints.push_back({{"hint", hint_key(hint)}, {"message", hint_message(hint)}});
  }
  json["hints"] = hints;
  json["policy"] = policy_json;
  return json;
}

}  // namespace raylab
