// `raylab diff`, run as a user runs it, on image files: exit codes, what it prints, what it
// writes and what it does not.

#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>

#include <OpenImageIO/imagebuf.h>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "test_images.h"

namespace fs = std::filesystem;
using raylab::test::Levels;
using raylab::test::make_image;
using raylab::test::run_raylab;

namespace {

/// The side of the test images.
constexpr int side = 64;

/// The test picture (see test_images.h).
Levels picture(int x, int y) { return raylab::test::asymmetric(x, y); }

/// The picture with a 20 × 20 box of the wrong colour at (36, 36).
Levels picture_with_wrong_box(int x, int y) {
  if (x >= 36 && x < 56 && y >= 36 && y < 56) {
    return Levels{0.0, 0.0, 0.0};
  }
  return picture(x, y);
}

/// Writes \p image with OpenImageIO itself (not raylab's writer, which is not under test here).
fs::path write(const OIIO::ImageBuf& image, const fs::path& path) {
  REQUIRE(image.write(path.string()));
  return path;
}

/// The test images in a fresh folder named \p name.
struct Files {
  fs::path folder;     ///< where they are
  fs::path reference;  ///< reference.png: the picture
  fs::path same;       ///< same.png: the picture again
  fs::path wrong;      ///< wrong.png: the picture with a wrong 20 × 20 box
  fs::path flipped;    ///< flipped.png: the picture upside down
};

Files make_files(const std::string& name) {
  Files files;
  files.folder = raylab::test::fresh_folder(name);
  files.reference = write(make_image(side, side, picture), files.folder / "reference.png");
  files.same = write(make_image(side, side, picture), files.folder / "same.png");
  files.wrong = write(make_image(side, side, picture_with_wrong_box), files.folder / "wrong.png");
  files.flipped =
      write(make_image(side, side, [](int x, int y) { return picture(x, side - 1 - y); }),
            files.folder / "flipped.png");
  return files;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("diff of identical images: exit 0, 'match' first", "[cli][diff]") {
  const Files files = make_files("diff-match");
  const auto result = run_raylab({"diff", files.reference.string(), files.same.string()});
  INFO(result.out << result.err);
  CHECK(result.exit_code == 0);
  CHECK(first_line(result.out) == "match");
  CHECK(contains(result.out, "PSNR: infinite"));
}

TEST_CASE("diff of a wrong box: exit 1, the share of differing pixels first", "[cli][diff]") {
  const Files files = make_files("diff-wrong");
  const auto result = run_raylab({"diff", files.reference.string(), files.wrong.string()});
  INFO(result.out << result.err);
  CHECK(result.exit_code == 1);
  CHECK(first_line(result.out).rfind("differ: ", 0) == 0);
  CHECK(contains(first_line(result.out), "% of pixels differ (limit 0.10%)"));
  CHECK(contains(result.out, "worst pixel: "));
  CHECK(contains(result.out, "mean signed difference"));
  CHECK_FALSE(contains(result.out, "hint:"));
}

TEST_CASE("diff of an upside-down image: exit 1 and the hint", "[cli][diff]") {
  const Files files = make_files("diff-flipped");
  const auto result = run_raylab({"diff", files.reference.string(), files.flipped.string()});
  INFO(result.out << result.err);
  CHECK(result.exit_code == 1);
  CHECK(contains(result.out, "hint: the image matches the reference turned upside down"));
}

TEST_CASE("diff of a float EXR with one NaN: exit 1, a hard failure naming the file",
          "[cli][diff]") {
  const fs::path folder = raylab::test::fresh_folder("diff-nan");
  const OIIO::TypeDesc type = OIIO::TypeDesc::FLOAT;
  const fs::path reference = write(make_image(8, 8, picture, type), folder / "reference.exr");
  OIIO::ImageBuf nan_image = make_image(8, 8, picture, type);
  const std::array<float, 3> nan_pixel{0.5f, std::numeric_limits<float>::quiet_NaN(), 0.5f};
  nan_image.setpixel(2, 5, nan_pixel.data(), 3);
  const fs::path candidate = write(nan_image, folder / "nan.exr");
  const fs::path heatmap = folder / "heatmap.png";

  const auto result =
      run_raylab({"diff", reference.string(), candidate.string(), "--heatmap", heatmap.string()});
  INFO(result.out << result.err);
  CHECK(result.exit_code == 1);
  CHECK(first_line(result.out).rfind("differ: " + candidate.string() + ": 1 sample is NaN", 0) ==
        0);
  CHECK_FALSE(fs::exists(heatmap));  // nothing to show: the images were not compared

  const auto json = run_raylab({"diff", "--json", reference.string(), candidate.string()});
  CHECK(json.exit_code == 1);
  const nlohmann::json parsed = nlohmann::json::parse(json.out);
  CHECK(parsed["failure"]["kind"] == "non_finite");
  CHECK(parsed["failure"]["nan_samples"] == 1);
}

TEST_CASE("diff of another size: exit 1, both sizes in the message", "[cli][diff]") {
  const Files files = make_files("diff-size");
  const fs::path small = write(make_image(side, 48, picture), files.folder / "small.png");
  const auto result = run_raylab({"diff", files.reference.string(), small.string()});
  INFO(result.out << result.err);
  CHECK(result.exit_code == 1);
  const std::string line = first_line(result.out);
  CHECK(contains(line, small.string()));
  CHECK(contains(line, "64x48"));
  CHECK(contains(line, "64x64"));
}

TEST_CASE("diff of a candidate with 4 channels: exit 1", "[cli][diff]") {
  const Files files = make_files("diff-channels");
  const fs::path rgba = files.folder / "rgba.png";
  write(OIIO::ImageBuf(OIIO::ImageSpec(side, side, 4, OIIO::TypeDesc::UINT8)), rgba);
  const auto result = run_raylab({"diff", files.reference.string(), rgba.string()});
  INFO(result.out << result.err);
  CHECK(result.exit_code == 1);
  CHECK(contains(first_line(result.out), rgba.string() + ": the image has 4 channels"));
}

TEST_CASE("diff of an unreadable or missing candidate: exit 1, naming the file", "[cli][diff]") {
  const Files files = make_files("diff-bad-candidate");
  const fs::path junk = files.folder / "junk.png";
  std::ofstream(junk) << "not an image";
  for (const fs::path& candidate : {junk, files.folder / "missing.png"}) {
    const auto result = run_raylab({"diff", files.reference.string(), candidate.string()});
    INFO(result.out << result.err);
    CHECK(result.exit_code == 1);
    CHECK(first_line(result.out).rfind("differ: " + candidate.string(), 0) == 0);
  }
}

TEST_CASE("diff with an unreadable reference: exit 2 and no heatmap written", "[cli][diff]") {
  const Files files = make_files("diff-bad-reference");
  const fs::path junk = files.folder / "junk.png";
  std::ofstream(junk) << "not an image";
  const fs::path heatmap = files.folder / "heatmap.png";
  for (const fs::path& reference : {junk, files.folder / "missing.png"}) {
    const auto result = run_raylab(
        {"diff", reference.string(), files.same.string(), "--heatmap", heatmap.string()});
    INFO(result.out << result.err);
    CHECK(result.exit_code == 2);
    CHECK(contains(result.err, reference.string()));
    CHECK(result.out.empty());
    CHECK_FALSE(fs::exists(heatmap));
  }
  const auto json = run_raylab({"diff", "--json", junk.string(), files.same.string()});
  CHECK(json.exit_code == 2);
  CHECK(nlohmann::json::parse(json.out)["verdict"] == "error");
}

TEST_CASE("diff with bad arguments: exit 2", "[cli][diff]") {
  const Files files = make_files("diff-args");
  const std::string reference = files.reference.string();
  CHECK(run_raylab({"diff"}).exit_code == 2);
  CHECK(run_raylab({"diff", reference}).exit_code == 2);
  CHECK(run_raylab({"diff", reference, reference, "--bogus"}).exit_code == 2);
  CHECK(run_raylab({"diff", reference, reference, "--heatmap"}).exit_code == 2);
  CHECK(run_raylab({"diff", reference, reference, reference}).exit_code == 2);
}

TEST_CASE("diff --json prints one object that nlohmann parses", "[cli][diff]") {
  const Files files = make_files("diff-json");
  const auto same = run_raylab({"diff", "--json", files.reference.string(), files.same.string()});
  INFO(same.out << same.err);
  CHECK(same.exit_code == 0);
  const nlohmann::json match = nlohmann::json::parse(same.out);
  CHECK(match["verdict"] == "match");
  CHECK(match["failure"].is_null());
  CHECK(match["psnr_db"].is_null());
  CHECK(match["psnr_infinite"] == true);
  CHECK(match["pixels"] == side * side);
  CHECK(match["reference"] == files.reference.string());

  const auto flipped =
      run_raylab({"diff", "--json", files.reference.string(), files.flipped.string()});
  CHECK(flipped.exit_code == 1);
  const nlohmann::json differ = nlohmann::json::parse(flipped.out);
  CHECK(differ["verdict"] == "differ");
  CHECK(differ["differing_fraction"].get<double>() > 0.001);
  CHECK(differ["psnr_db"].is_number());
  REQUIRE(differ["hints"].size() == 1);
  CHECK(differ["hints"][0]["hint"] == "upside_down");
  CHECK(differ["worst"].contains("x"));
  CHECK(differ["mean_signed_difference"].size() == 3);
}

TEST_CASE("diff --heatmap and --mask write images of the reference's size", "[cli][diff]") {
  const Files files = make_files("diff-outputs");
  const fs::path heatmap = files.folder / "heatmap.png";
  const fs::path mask = files.folder / "mask.ppm";
  const auto result = run_raylab({"diff", files.reference.string(), files.wrong.string(),
                                  "--heatmap", heatmap.string(), "--mask", mask.string()});
  INFO(result.out << result.err);
  CHECK(result.exit_code == 1);
  for (const fs::path& written : {heatmap, mask}) {
    OIIO::ImageBuf image(written.string());
    REQUIRE(image.read());
    CHECK(image.spec().width == side);
    CHECK(image.spec().height == side);
    CHECK(image.nchannels() == 3);
  }
  OIIO::ImageBuf mask_image(mask.string());
  REQUIRE(mask_image.read());
  CHECK(mask_image.getchannel(45, 45, 0, 0) == 1.0f);  // inside the wrong box
  CHECK(mask_image.getchannel(2, 60, 0, 0) == 0.0f);   // where the images agree
}

TEST_CASE("diff with an output that cannot be written: exit 2", "[cli][diff]") {
  const Files files = make_files("diff-unwritable");
  const fs::path nowhere = files.folder / "no-such-folder" / "heatmap.png";
  const auto result = run_raylab(
      {"diff", files.reference.string(), files.wrong.string(), "--heatmap", nowhere.string()});
  INFO(result.out << result.err);
  CHECK(result.exit_code == 2);
  CHECK(contains(result.err, nowhere.string()));
}

TEST_CASE("diff refuses to write an output over an input: exit 2, the input unchanged",
          "[cli][diff]") {
  const Files files = make_files("diff-overwrite");
  const auto size_before = fs::file_size(files.reference);
  const auto result = run_raylab({"diff", files.reference.string(), files.wrong.string(),
                                  "--mask", files.reference.string()});
  INFO(result.out << result.err);
  CHECK(result.exit_code == 2);
  CHECK(fs::file_size(files.reference) == size_before);
  CHECK(run_raylab({"diff", files.reference.string(), files.same.string()}).exit_code == 0);
}

TEST_CASE("diff --help explains the policy and the exit codes", "[cli][diff]") {
  const auto result = run_raylab({"diff", "--help"});
  CHECK(result.exit_code == 0);
  CHECK(contains(result.out, "more than 2.5/255"));
  CHECK(contains(result.out, "3x3 neighbourhood"));
  CHECK(contains(result.out, "at most 0.1% of the pixels"));
  CHECK(contains(result.out, "+-1/255"));
  CHECK(contains(result.out, "Exit codes:"));
  CHECK(contains(result.out, "--heatmap"));
}
