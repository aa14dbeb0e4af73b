#pragma once
/// \file
/// \brief The grading image comparison: is a rendered image the reference image, give or take
/// what a correct renderer may legitimately differ by? Used by `raylab diff` and by the grader.

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <nlohmann/json.hpp>

namespace raylab {

/// The number of channels every compared image must have: raylab's images are RGB.
inline constexpr int diff_channel_count = 3;

/**
 * \brief The numbers that decide whether two images match. Every one is a setting here, with
 * its reason, so the grade of a submission can be defended figure by figure.
 *
 * Sample values are on OpenImageIO's scale, where 1 is full intensity (an 8-bit sample v is
 * v/255); the defaults are written as a number of 8-bit levels over 255.
 *
 * The rules, in order (\ref compare_images):
 * 1. hard failures: the candidate cannot be read or is not strictly valid, has a size other than
 *    the reference's, has not \ref diff_channel_count channels, or holds NaN or infinite samples;
 * 2. a channel of a pixel differs when it is off by more than \ref channel_threshold;
 * 3. edge forgiveness: a differing pixel is forgiven when every channel of the candidate lies
 *    within the range of the reference's \ref forgiveness_window × \ref forgiveness_window
 *    neighbourhood (its minimum by erosion, its maximum by dilation), widened on both sides by
 *    \ref channel_threshold;
 * 4. the images match when at most \ref max_differing_fraction of the pixels still differ and
 *    the mean signed difference (candidate − reference) of every channel is at most
 *    \ref max_mean_signed_difference in absolute value.
 */
struct DiffPolicy {
  /// A channel differs when |candidate − reference| is larger than this: 2.5 levels of 255.
  /// Two renderers that round a colour differently are 1 level apart, and a threshold at exactly
  /// k/255 would flake on that rounding (the difference of two 8-bit samples is a whole number
  /// of levels, so k + 0.5 levels is never hit exactly); 2 levels of slack allow a float
  /// rounding difference on top of a different rounding rule, and 3 levels are a real error.
  float channel_threshold = 2.5f / 255.0f;

  /// The side, in pixels, of the square neighbourhood of edge forgiveness (odd; 1 turns
  /// forgiveness off). 3 forgives an edge that is one pixel off, which is what a ray through a
  /// pixel centre against a slightly different (but correct) intersection test gives along
  /// silhouettes; a wrong object, shifted by more, is not forgiven (except along the rim of a
  /// missing one, where the candidate's background lies within the reference's range).
  int forgiveness_window = 3;

  /// The images match only if at most this share of pixels (0.001 = 0.1%) still differ after
  /// edge forgiveness: a handful of grazing-ray pixels in a 640×480 image (up to 307), but not a
  /// misplaced sphere.
  double max_differing_fraction = 0.001;

  /// The images match only if, for every channel, the mean of candidate − reference over all
  /// pixels is at most this in absolute value: 1 level of 255. Catches exposure and gamma
  /// mistakes that move every pixel by less than \ref channel_threshold (a correct render is off
  /// by ±1 level here and there, which averages out far below 1 level).
  float max_mean_signed_difference = 1.0f / 255.0f;

  /// The difference that the heatmap shows at the top of its colour map: 32 levels of 255.
  /// A difference at \ref channel_threshold (2.5 levels) stays near black (8% of the scale), so
  /// rounding noise does not light up; the shading mistakes students make (a missing
  /// normalisation, a wrong gamma: 10–30 levels) get distinct colours along the ramp, and a
  /// wrong object (usually 100+ levels) saturates, which is what a TA should see first.
  float heatmap_full_scale = 32.0f / 255.0f;
};

/// What makes a candidate impossible to compare (a hard failure).
enum class DiffFailureKind {
  unreadable,      ///< the file cannot be read, or is not strictly valid, or is not a flat 2D image
  wrong_size,      ///< width × height differ from the reference's
  wrong_channels,  ///< not \ref diff_channel_count channels
  non_finite,      ///< NaN or infinite samples
};

/// A hard failure: the candidate was not compared, and does not match.
struct DiffFailure {
  DiffFailureKind kind = DiffFailureKind::unreadable;  ///< what is wrong
  std::string message;  ///< one sentence naming the file and the problem (and both sizes)
};

/// A recognisable mistake: the candidate matches a transformed reference under the same policy.
enum class DiffHint {
  upside_down,       ///< matches the reference turned upside down (ImageBufAlgo::flip)
  mirrored,          ///< matches the reference mirrored left to right (ImageBufAlgo::flop)
  red_blue_swapped,  ///< matches the reference with its red and blue channels swapped
};

/// The pixel and channel where candidate and reference differ most.
struct WorstPixel {
  int x = 0;               ///< column, from 0 at the left
  int y = 0;               ///< row, from 0 at the top (raster order)
  int channel = 0;         ///< 0 red, 1 green, 2 blue
  double reference = 0.0;  ///< the reference's sample, in levels of 255
  double candidate = 0.0;  ///< the candidate's sample, in levels of 255
};

/**
 * \brief Everything a comparison found. When \ref failure is set, the candidate was not compared
 * and only \ref match (false), \ref failure and the NaN/Inf counts mean anything.
 */
struct DiffReport {
  bool match = false;                  ///< the verdict: true when the images match
  std::optional<DiffFailure> failure;  ///< set for a hard failure (then \ref match is false)

  int width = 0;                                        ///< the images' width in pixels
  int height = 0;                                       ///< the images' height in pixels
  std::size_t pixel_count = 0;                          ///< width × height
  std::size_t differing_pixels_before_forgiveness = 0;  ///< pixels with a channel over threshold
  std::size_t differing_pixels = 0;  ///< pixels that still differ after edge forgiveness
  double differing_fraction_before_forgiveness = 0.0;  ///< the first, as a share of pixel_count
  double differing_fraction = 0.0;  ///< the second, as a share of pixel_count (0..1)
  bool too_many_differing = false;  ///< differing_fraction exceeds the policy's limit
  /// Mean of candidate − reference per channel (R, G, B), in levels of 255.
  std::array<double, diff_channel_count> mean_signed_difference{};
  /// For each channel, whether its mean signed difference exceeds the policy's limit.
  std::array<bool, diff_channel_count> mean_too_large{};
  WorstPixel worst;  ///< where the largest channel difference is
  /// Peak signal-to-noise ratio in dB (OpenImageIO's: peak 1, or the brightest sample if
  /// brighter); empty when the images are identical, where it is infinite.
  std::optional<double> psnr_db;
  std::size_t nan_samples = 0;  ///< NaN samples in the candidate (counted when sizes fit)
  std::size_t inf_samples = 0;  ///< infinite samples in the candidate
  std::vector<DiffHint> hints;  ///< recognisable mistakes, only for a differing candidate

  /// Largest channel difference per pixel over DiffPolicy::heatmap_full_scale, through
  /// OpenImageIO's "inferno" colour map: 8-bit RGB, the images' size. Empty on a hard failure.
  OIIO::ImageBuf heatmap;
  /// The pixels that still differ after edge forgiveness in white, the rest black: 8-bit RGB,
  /// the images' size. Empty on a hard failure.
  OIIO::ImageBuf mask;
};

/// The names the messages of a comparison use for its two images (file names, usually).
struct DiffNames {
  std::string reference = "reference";  ///< the reference image's name
  std::string candidate = "candidate";  ///< the candidate image's name
};

/// \throws std::invalid_argument when \p policy is not usable: a negative threshold, a heatmap
/// full scale of 0 or less, a differing fraction outside 0..1, an even or non-positive window.
void check_policy(const DiffPolicy& policy);

/**
 * \brief Compares a candidate image with a reference under \p policy (see \ref DiffPolicy for
 * the rules), with figures, hints, heatmap and mask.
 *
 * Any pixel type and any data-window origin are accepted; samples are compared as floats.
 *
 * \param reference
 *     the reference image; it must have \ref diff_channel_count channels and finite samples.
 * \param candidate
 *     the image under test; everything wrong with it is a hard failure in the report.
 * \param policy
 *     the thresholds.
 * \param names
 *     the names messages give the two images.
 * \throws ImageFileError (naming the reference) when the reference itself is not a valid
 *     reference: that is the grader's problem, not the candidate's.
 * \throws std::invalid_argument when \p policy is not usable (\ref check_policy).
 */
DiffReport compare_images(const OIIO::ImageBuf& reference, const OIIO::ImageBuf& candidate,
                          const DiffPolicy& policy = {}, const DiffNames& names = {});

/**
 * \brief Reads two image files (\ref read_image_file) and compares them (\ref compare_images).
 * A candidate that cannot be read is a hard failure in the report (DiffFailureKind::unreadable).
 *
 * \throws ImageFileError when the reference cannot be read or is not a valid reference.
 */
DiffReport compare_image_files(const std::filesystem::path& reference,
                               const std::filesystem::path& candidate,
                               const DiffPolicy& policy = {});

/// The hint's identifier in JSON: "upside_down", "mirrored", "red_blue_swapped".
std::string hint_key(DiffHint hint);

/// The hint as a sentence for a student, with the likely cause.
std::string hint_message(DiffHint hint);

/// The failure kind's identifier in JSON: "unreadable", "wrong_size", "wrong_channels",
/// "non_finite".
std::string failure_key(DiffFailureKind kind);

/**
 * \brief The verdict line of `raylab diff`: "match"; "differ: 3.20% of pixels differ (limit
 * 0.10%)"; "differ: mean difference too large: R +2.00/255, B +1.40/255 (limit +-1.00/255)"
 * (only the channels over the limit); both of these, joined by "; "; or "differ: " and the hard
 * failure's message.
 */
std::string verdict_line(const DiffReport& report, const DiffPolicy& policy = {});

/**
 * \brief The report for people: \ref verdict_line, then the figures (differing pixels before and
 * after forgiveness, worst pixel, mean signed difference per channel, PSNR), then the hints,
 * one per line, each line ending in a newline.
 */
std::string format_report(const DiffReport& report, const DiffPolicy& policy = {});

/**
 * \brief The report as one JSON object, as `raylab diff --json` prints it (keys in the order
 * below, the verdict first).
 *
 * Keys (colour values in levels of 255, shares as fractions 0..1):
 * - `verdict`: "match" or "differ".
 * - `reference`, `candidate`: the two names (from \p names).
 * - `failure`: null, or for a hard failure an object {`kind` (\ref failure_key), `message`,
 *   and for `non_finite` also `nan_samples`, `inf_samples`}. With a failure, the keys below
 *   are absent.
 * - `width`, `height`, `pixels`: the size and width × height.
 * - `differing_pixels_before_forgiveness`, `differing_fraction_before_forgiveness`: pixels with
 *   a channel off by more than the threshold.
 * - `differing_pixels`, `differing_fraction`: those that still differ after edge forgiveness.
 * - `worst`: {`x`, `y`, `channel` (0 R, 1 G, 2 B), `reference`, `candidate`}.
 * - `mean_signed_difference`: [R, G, B], the mean of candidate − reference.
 * - `psnr_db`: a number, or null when the images are identical; `psnr_infinite`: true then.
 * - `hints`: an array of {`hint` (\ref hint_key), `message`}; empty when there is none.
 * - `policy`: {`channel_threshold`, `forgiveness_window`, `max_differing_fraction`,
 *   `max_mean_signed_difference`, `heatmap_full_scale`}: the settings used (levels of 255,
 *   pixels, fraction, levels, levels).
 */
nlohmann::ordered_json report_to_json(const DiffReport& report, const DiffPolicy& policy = {},
                                      const DiffNames& names = {});

}  // namespace raylab
