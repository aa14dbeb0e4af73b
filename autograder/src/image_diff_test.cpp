// The grading comparison on images made in code: each rule of DiffPolicy, each hard failure,
// each hint, and what the report says about them.

#include "raylab/image_diff.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include <OpenImageIO/imagebuf.h>
#include <catch2/catch.hpp>

#include "test_images.h"

#include "raylab/image_error.h"

namespace fs = std::filesystem;
using raylab::compare_images;
using raylab::DiffFailureKind;
using raylab::DiffHint;
using raylab::DiffNames;
using raylab::DiffReport;
using raylab::test::asymmetric;
using raylab::test::Levels;
using raylab::test::make_image;

namespace {

/// The side of most test images: 64 × 64 = 4096 pixels, so the 0.1% limit is 4 pixels.
constexpr int side = 64;

/// A float RGB buffer filled with \p value (0..1 scale).
OIIO::ImageBuf make_float_image(int width, int height, float value) {
  OIIO::ImageBuf image(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::array<float, 3> sample{value, value, value};
      image.setpixel(x, y, sample.data(), 3);
    }
  }
  return image;
}

/// The share of pixel [x, x+1) × [y, y+1) that the box [left, left+size) × [top, top+size)
/// covers: what an antialiased renderer (or a box filter) gives along the box's edges.
double coverage(int x, int y, double left, double top, double size) {
  const double width = std::max(0.0, std::min(x + 1.0, left + size) - std::max(double(x), left));
  const double height = std::max(0.0, std::min(y + 1.0, top + size) - std::max(double(y), top));
  return width * height;
}

/// A dark-grey background with a light antialiased box of \p size pixels at (left, top).
OIIO::ImageBuf box_image(double left, double top, double size = 20.0) {
  return make_image(side, side, [=](int x, int y) {
    const double c = coverage(x, y, left, top, size);
    const double background = 40.0;
    const double box = 220.0;
    return Levels{background + c * (box - background), background + c * (box - background) * 0.8,
                  background + c * (box - background) * 0.5};
  });
}

OIIO::ImageBuf asymmetric_image() { return make_image(side, side, asymmetric); }

/// The sample of channel \p c of pixel (x, y), in levels of 255.
double level_at(const OIIO::ImageBuf& image, int x, int y, int c) {
  return static_cast<double>(image.getchannel(x, y, 0, c)) * 255.0;
}

}  // namespace

TEST_CASE("identical images match, with infinite PSNR and an empty mask", "[autograder][diff]") {
  const OIIO::ImageBuf image = asymmetric_image();
  const DiffReport report = compare_images(image, image);
  CHECK(report.match);
  CHECK_FALSE(report.failure);
  CHECK(report.pixel_count == side * side);
  CHECK(report.differing_pixels == 0);
  CHECK(report.differing_pixels_before_forgiveness == 0);
  CHECK_FALSE(report.psnr_db);
  CHECK(report.hints.empty());
  for (const double mean : report.mean_signed_difference) {
    CHECK(mean == 0.0);
  }
  REQUIRE(report.mask.initialized());
  CHECK(report.mask.spec().width == side);
  CHECK(report.mask.spec().height == side);
  CHECK(report.mask.nchannels() == 3);
  CHECK(level_at(report.mask, 10, 10, 0) == 0.0);
  CHECK(raylab::verdict_line(report) == "match");
}

TEST_CASE("an antialiased box shifted by one pixel matches through edge forgiveness",
          "[autograder][diff]") {
  const OIIO::ImageBuf reference = box_image(20.3, 20.6);
  const OIIO::ImageBuf candidate = box_image(21.3, 20.6);
  const DiffReport report = compare_images(reference, candidate);
  // Without forgiveness it would differ: both vertical edges (2 columns of 21 rows or more) are
  // far over the limit of 0.1% of 4096 pixels (4 pixels).
  CHECK(report.differing_pixels_before_forgiveness >= 40);
  CHECK(report.differing_fraction_before_forgiveness > 0.001);
  CHECK(report.differing_pixels == 0);
  CHECK(report.match);
}

TEST_CASE("the forgiveness window is a setting: window 1 forgives nothing", "[autograder][diff]") {
  raylab::DiffPolicy strict;
  strict.forgiveness_window = 1;
  const DiffReport report = compare_images(box_image(20.3, 20.6), box_image(21.3, 20.6), strict);
  CHECK(report.differing_pixels == report.differing_pixels_before_forgiveness);
  CHECK_FALSE(report.match);
}

TEST_CASE("a box in the wrong place differs, and the mask and heatmap show where",
          "[autograder][diff]") {
  const OIIO::ImageBuf reference = box_image(8.0, 8.0);
  const OIIO::ImageBuf candidate = box_image(36.0, 36.0);
  const DiffReport report = compare_images(reference, candidate);
  CHECK_FALSE(report.match);
  CHECK(report.too_many_differing);
  // Both boxes (2 × 400 pixels) differ. Forgiveness forgives the rim of the reference's box
  // (4 × 19 pixels), where the candidate's background lies within the reference's range, and
  // nothing of the candidate's box, where the reference is flat background: 800 − 76 = 724.
  CHECK(report.differing_pixels_before_forgiveness == 800);
  CHECK(report.differing_pixels == 724);
  CHECK(report.differing_fraction == Approx(724.0 / 4096.0));
  CHECK(report.hints.empty());
  CHECK(raylab::verdict_line(report).rfind("differ: 17.68% of pixels differ (limit 0.10%)", 0) ==
        0);
  // The worst pixel: 220 against 40 in red, inside one of the boxes.
  CHECK(report.worst.channel == 0);
  CHECK(std::abs(report.worst.reference - report.worst.candidate) == Approx(180.0));

  REQUIRE(report.mask.initialized());
  CHECK(level_at(report.mask, 45, 45, 0) == 255.0);  // inside the candidate's box
  CHECK(level_at(report.mask, 15, 15, 1) == 255.0);  // inside the reference's box
  CHECK(level_at(report.mask, 2, 60, 2) == 0.0);     // background
  REQUIRE(report.heatmap.initialized());
  CHECK(report.heatmap.spec().width == side);
  CHECK(report.heatmap.spec().height == side);
  CHECK(report.heatmap.nchannels() == 3);
  // "inferno" runs from near black (no difference) to light yellow (full scale and over).
  CHECK(level_at(report.heatmap, 2, 60, 0) < 10.0);
  CHECK(level_at(report.heatmap, 45, 45, 0) > 240.0);
  CHECK(level_at(report.heatmap, 45, 45, 1) > 240.0);
}

TEST_CASE("a policy that cannot work is refused", "[autograder][diff]") {
  const OIIO::ImageBuf image = asymmetric_image();
  raylab::DiffPolicy even;
  even.forgiveness_window = 2;
  CHECK_THROWS_AS(compare_images(image, image, even), std::invalid_argument);
  raylab::DiffPolicy negative;
  negative.channel_threshold = -1.0f;
  CHECK_THROWS_AS(compare_images(image, image, negative), std::invalid_argument);
}

TEST_CASE("a channel differs only beyond 2.5 levels", "[autograder][diff]") {
  const OIIO::ImageBuf reference = make_image(side, side, [](int, int) {
    return Levels{100.0, 100.0, 100.0};
  });
  // A 20 × 20 patch off by `offset` levels in green (the mean moves by far less than 1 level
  // for 2 levels: 2 × 400 / 4096 ≈ 0.2).
  auto patch = [&](double offset) {
    return make_image(side, side, [=](int x, int y) {
      const bool inside = x >= 10 && x < 30 && y >= 10 && y < 30;
      return Levels{100.0, inside ? 100.0 + offset : 100.0, 100.0};
    });
  };
  const DiffReport two = compare_images(reference, patch(2.0));
  CHECK(two.differing_pixels_before_forgiveness == 0);
  CHECK(two.match);
  const DiffReport three = compare_images(reference, patch(-3.0));
  CHECK(three.differing_pixels_before_forgiveness == 400);
  // The inner 18 × 18 pixels see only the flat reference around them: forgiven only on the rim.
  CHECK(three.differing_pixels >= 18 * 18);
  CHECK_FALSE(three.match);
}

TEST_CASE("up to 0.1% of pixels may differ, one more does not", "[autograder][diff]") {
  // 100 × 100 = 10,000 pixels: the limit is 10 pixels. Isolated spikes on a flat background are
  // never forgiven, and 11 spikes of 100 levels move the mean by 0.11 levels only.
  const int size = 100;
  const OIIO::ImageBuf reference = make_image(size, size, [](int, int) {
    return Levels{50.0, 50.0, 50.0};
  });
  auto spikes = [&](int count) {
    return make_image(size, size, [=](int x, int y) {
      const bool spike = y == 50 && x % 5 == 0 && x / 5 < count;
      return spike ? Levels{150.0, 50.0, 50.0} : Levels{50.0, 50.0, 50.0};
    });
  };
  const DiffReport ten = compare_images(reference, spikes(10));
  CHECK(ten.differing_pixels == 10);
  CHECK(ten.match);
  const DiffReport eleven = compare_images(reference, spikes(11));
  CHECK(eleven.differing_pixels == 11);
  CHECK_FALSE(eleven.match);
  CHECK(eleven.too_many_differing);
}

TEST_CASE("an exposure shift of +2 levels everywhere differs through the mean rule",
          "[autograder][diff]") {
  const OIIO::ImageBuf reference = asymmetric_image();
  const OIIO::ImageBuf candidate = make_image(side, side, [](int x, int y) {
    Levels colour = asymmetric(x, y);
    for (double& value : colour) {
      value += 2.0;
    }
    return colour;
  });
  const DiffReport report = compare_images(reference, candidate);
  // Every pixel is under the threshold...
  CHECK(report.differing_pixels_before_forgiveness == 0);
  CHECK_FALSE(report.too_many_differing);
  // ...but every channel is 2 levels too bright on average.
  CHECK_FALSE(report.match);
  for (std::size_t c = 0; c < 3; ++c) {
    CHECK(report.mean_signed_difference[c] == Approx(2.0).margin(1e-3));
    CHECK(report.mean_too_large[c]);
  }
  CHECK(raylab::verdict_line(report) ==
        "differ: mean difference too large: R +2.00/255, G +2.00/255, B +2.00/255 "
        "(limit +-1.00/255)");
  CHECK(report.psnr_db);
  CHECK(*report.psnr_db == Approx(20.0 * std::log10(255.0 / 2.0)).margin(0.01));
}

TEST_CASE("a shift of exactly the mean limit, 1 level everywhere, still matches",
          "[autograder][diff]") {
  const OIIO::ImageBuf reference = asymmetric_image();
  for (const double shift : {1.0, -1.0}) {
    const OIIO::ImageBuf candidate = make_image(side, side, [shift](int x, int y) {
      Levels colour = asymmetric(x, y);
      for (double& value : colour) {
        value += shift;
      }
      return colour;
    });
    const DiffReport report = compare_images(reference, candidate);
    INFO("shift " << shift);
    CHECK(report.match);
  }
}

TEST_CASE("an upside-down image differs and the hint says so", "[autograder][diff]") {
  const OIIO::ImageBuf reference = asymmetric_image();
  const OIIO::ImageBuf candidate =
      make_image(side, side, [](int x, int y) { return asymmetric(x, side - 1 - y); });
  const DiffReport report = compare_images(reference, candidate);
  CHECK_FALSE(report.match);
  REQUIRE(report.hints.size() == 1);
  CHECK(report.hints[0] == DiffHint::upside_down);
  CHECK(raylab::format_report(report).find("hint: the image matches the reference turned "
                                           "upside down") != std::string::npos);
}

TEST_CASE("a mirrored image differs and the hint says so", "[autograder][diff]") {
  const OIIO::ImageBuf candidate =
      make_image(side, side, [](int x, int y) { return asymmetric(side - 1 - x, y); });
  const DiffReport report = compare_images(asymmetric_image(), candidate);
  CHECK_FALSE(report.match);
  REQUIRE(report.hints.size() == 1);
  CHECK(report.hints[0] == DiffHint::mirrored);
  CHECK(raylab::hint_key(report.hints[0]) == "mirrored");
}

TEST_CASE("red and blue swapped differs and the hint says so", "[autograder][diff]") {
  const OIIO::ImageBuf candidate = make_image(side, side, [](int x, int y) {
    const Levels colour = asymmetric(x, y);
    return Levels{colour[2], colour[1], colour[0]};
  });
  const DiffReport report = compare_images(asymmetric_image(), candidate);
  CHECK_FALSE(report.match);
  REQUIRE(report.hints.size() == 1);
  CHECK(report.hints[0] == DiffHint::red_blue_swapped);
}

TEST_CASE("one NaN sample is a hard failure, counted", "[autograder][diff]") {
  const OIIO::ImageBuf reference = make_float_image(8, 8, 0.5f);
  OIIO::ImageBuf candidate = make_float_image(8, 8, 0.5f);
  const std::array<float, 3> nan_pixel{0.5f, std::numeric_limits<float>::quiet_NaN(), 0.5f};
  candidate.setpixel(3, 4, nan_pixel.data(), 3);
  const DiffReport report =
      compare_images(reference, candidate, {}, DiffNames{"ref.exr", "nan.exr"});
  CHECK_FALSE(report.match);
  REQUIRE(report.failure);
  CHECK(report.failure->kind == DiffFailureKind::non_finite);
  CHECK(report.nan_samples == 1);
  CHECK(report.inf_samples == 0);
  CHECK(report.failure->message.find("nan.exr") != std::string::npos);
  CHECK(report.failure->message.find("1 sample is NaN") != std::string::npos);
  CHECK_FALSE(report.heatmap.initialized());
  CHECK(raylab::verdict_line(report).rfind("differ: nan.exr: ", 0) == 0);
}

TEST_CASE("infinite samples are a hard failure, counted", "[autograder][diff]") {
  const OIIO::ImageBuf reference = make_float_image(8, 8, 0.5f);
  OIIO::ImageBuf candidate = make_float_image(8, 8, 0.5f);
  const float inf = std::numeric_limits<float>::infinity();
  const std::array<float, 3> inf_pixel{inf, 0.5f, -inf};
  candidate.setpixel(0, 0, inf_pixel.data(), 3);
  const DiffReport report = compare_images(reference, candidate);
  REQUIRE(report.failure);
  CHECK(report.failure->kind == DiffFailureKind::non_finite);
  CHECK(report.inf_samples == 2);
}

TEST_CASE("a size other than the reference's is a hard failure naming both sizes",
          "[autograder][diff]") {
  const OIIO::ImageBuf reference = make_float_image(64, 64, 0.5f);
  const OIIO::ImageBuf candidate = make_float_image(64, 48, 0.5f);
  const DiffReport report =
      compare_images(reference, candidate, {}, DiffNames{"ref.png", "small.png"});
  CHECK_FALSE(report.match);
  REQUIRE(report.failure);
  CHECK(report.failure->kind == DiffFailureKind::wrong_size);
  const std::string& message = report.failure->message;
  CHECK(message.find("small.png") != std::string::npos);
  CHECK(message.find("64x48") != std::string::npos);
  CHECK(message.find("64x64") != std::string::npos);
}

TEST_CASE("a candidate without exactly 3 channels is a hard failure", "[autograder][diff]") {
  const OIIO::ImageBuf reference = make_float_image(8, 8, 0.5f);
  for (const int channels : {1, 4}) {
    const OIIO::ImageBuf candidate(OIIO::ImageSpec(8, 8, channels, OIIO::TypeDesc::UINT8));
    const DiffReport report = compare_images(reference, candidate, {}, DiffNames{"r", "rgba.png"});
    CHECK_FALSE(report.match);
    REQUIRE(report.failure);
    CHECK(report.failure->kind == DiffFailureKind::wrong_channels);
    CHECK(report.failure->message.find("rgba.png: the image has " + std::to_string(channels) +
                                       " channel") != std::string::npos);
  }
}

TEST_CASE("a reference that is not valid is an error, not the candidate's failure",
          "[autograder][diff]") {
  const OIIO::ImageBuf rgba(OIIO::ImageSpec(8, 8, 4, OIIO::TypeDesc::UINT8));
  const OIIO::ImageBuf rgb = make_float_image(8, 8, 0.5f);
  CHECK_THROWS_AS(compare_images(rgba, rgb), raylab::ImageFileError);
  OIIO::ImageBuf nan_reference = make_float_image(8, 8, 0.5f);
  const std::array<float, 3> nan_pixel{std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f};
  nan_reference.setpixel(1, 1, nan_pixel.data(), 3);
  CHECK_THROWS_WITH(compare_images(nan_reference, rgb, {}, DiffNames{"ref.exr", "c"}),
                    Catch::Contains("ref.exr") && Catch::Contains("not a valid reference"));
}

TEST_CASE("a data window that does not start at (0, 0) is compared pixel for pixel",
          "[autograder][diff]") {
  const OIIO::ImageBuf reference = asymmetric_image();
  OIIO::ImageBuf candidate = asymmetric_image();
  candidate.set_origin(5, 7);
  CHECK(compare_images(reference, candidate).match);
}

TEST_CASE("the JSON report has the documented keys", "[autograder][diff]") {
  const OIIO::ImageBuf image = asymmetric_image();
  const nlohmann::ordered_json same =
      raylab::report_to_json(compare_images(image, image), {}, DiffNames{"a.png", "b.png"});
  CHECK(same["verdict"] == "match");
  CHECK(same["reference"] == "a.png");
  CHECK(same["candidate"] == "b.png");
  CHECK(same["failure"].is_null());
  CHECK(same["psnr_db"].is_null());
  CHECK(same["psnr_infinite"] == true);
  CHECK(same["pixels"] == side * side);
  CHECK(same["mean_signed_difference"].size() == 3);
  CHECK(same["hints"].is_array());
  CHECK(same["policy"]["channel_threshold"] == Approx(2.5));
  CHECK(same["policy"]["max_differing_fraction"] == Approx(0.001));
  for (const char* key :
       {"width", "height", "differing_pixels", "differing_fraction",
        "differing_pixels_before_forgiveness", "differing_fraction_before_forgiveness", "worst"}) {
    CHECK(same.contains(key));
  }

  const OIIO::ImageBuf flipped =
      make_image(side, side, [](int x, int y) { return asymmetric(x, side - 1 - y); });
  const nlohmann::ordered_json differ = raylab::report_to_json(compare_images(image, flipped));
  CHECK(differ["verdict"] == "differ");
  CHECK(differ["psnr_infinite"] == false);
  CHECK(differ["psnr_db"].is_number());
  REQUIRE(differ["hints"].size() == 1);
  CHECK(differ["hints"][0]["hint"] == "upside_down");

  const nlohmann::ordered_json failed =
      raylab::report_to_json(compare_images(image, make_float_image(3, 3, 0.0f)));
  CHECK(failed["verdict"] == "differ");
  CHECK(failed["failure"]["kind"] == "wrong_size");
  CHECK_FALSE(failed.contains("psnr_db"));
}

TEST_CASE("files: an unreadable candidate is a hard failure, an unreadable reference an error",
          "[autograder][diff]") {
  const fs::path folder = fs::current_path() / "image_diff_files";
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path reference = folder / "reference.png";
  REQUIRE(asymmetric_image().write(reference.string()));
  const fs::path missing = folder / "missing.png";

  const DiffReport same = raylab::compare_image_files(reference, reference);
  CHECK(same.match);

  const DiffReport report = raylab::compare_image_files(reference, missing);
  CHECK_FALSE(report.match);
  REQUIRE(report.failure);
  CHECK(report.failure->kind == DiffFailureKind::unreadable);
  CHECK(report.failure->message.find("missing.png") != std::string::npos);

  CHECK_THROWS_AS(raylab::compare_image_files(missing, reference), raylab::ImageFileError);
}
