// `raylab convert`, run as a user runs it.

#include <filesystem>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "cli_test_support.h"
#include "raylab/file_io.h"
#include "raylab/image_file.h"

namespace fs = std::filesystem;
using raylab::test::run_raylab;

namespace {

const fs::path samples = fs::path(RAYLAB_SOURCE_DIR) / "autograder/demo/samples";

}  // namespace

TEST_CASE("convert turns the sample PPM into PNG, TIFF and plain PPM without losing a pixel", "[cli][convert]") {
  const fs::path out = raylab::test::fresh_folder("convert-ok");
  const raylab::Image reference = raylab::read_image(samples / "reference.ppm");
  for (const char* name : {"a.png", "a.tif", "a.ppm"}) {
    const auto result = run_raylab({"convert", (samples / "reference.ppm").string(), (out / name).string()});
    INFO(result.err);
    CHECK(result.exit_code == 0);
    CHECK(result.out.find("wrote") != std::string::npos);
    CHECK(raylab::read_image(out / name) == reference);
  }
  const auto plain = run_raylab({"convert", "--plain", (out / "a.png").string(), (out / "plain.ppm").string()});
  CHECK(plain.exit_code == 0);
  CHECK(raylab::read_ppm_file(out / "plain.ppm").encoding == raylab::PpmEncoding::plain);
  CHECK(raylab::read_image(out / "plain.ppm") == reference);
}

TEST_CASE("convert --depth 16 widens 8-bit samples exactly", "[cli][convert]") {
  const fs::path out = raylab::test::fresh_folder("convert-depth");
  const auto result = run_raylab({"convert", "--depth", "16", (samples / "reference.ppm").string(),
                                  (out / "deep.ppm").string()});
  CHECK(result.exit_code == 0);
  const raylab::PpmRaster deep = raylab::read_ppm_file(out / "deep.ppm").raster;
  const raylab::PpmRaster shallow = raylab::read_ppm_file(samples / "reference.ppm").raster;
  REQUIRE(deep.maxval == 65535);
  REQUIRE(deep.samples.size() == shallow.samples.size());
  for (std::size_t i = 0; i < deep.samples.size(); ++i) {
    REQUIRE(deep.samples[i] == shallow.samples[i] * 257);
  }
}

TEST_CASE("convert fails with exit 2, names the file, and writes nothing on bad input", "[cli][convert]") {
  const fs::path out = raylab::test::fresh_folder("convert-bad");
  raylab::write_file_atomically(out / "broken.ppm", "P6\n4 4\n255\nshort");
  const auto truncated = run_raylab({"convert", (out / "broken.ppm").string(), (out / "x.png").string()});
  CHECK(truncated.exit_code == 2);
  CHECK(truncated.err.find("broken.ppm") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "x.png"));

  const auto missing = run_raylab({"convert", (out / "nope.png").string(), (out / "y.png").string()});
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("nope.png") != std::string::npos);

  const auto unknown = run_raylab({"convert", (samples / "reference.ppm").string(), (out / "z.xyz").string()});
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err.find("z.xyz") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "z.xyz"));
  CHECK(std::distance(fs::directory_iterator(out), fs::directory_iterator()) == 1);  // broken.ppm only
}

TEST_CASE("convert refuses NaN samples where the output format cannot hold them", "[cli][convert]") {
  const fs::path out = raylab::test::fresh_folder("convert-nan");
  OIIO::ImageBuf image(OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::FLOAT));
  const float nan_pixel[3] = {std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f};
  image.setpixel(1, 1, nan_pixel);
  raylab::write_image_file(out / "nan.exr", image);
  const auto result = run_raylab({"convert", (out / "nan.exr").string(), (out / "nan.png").string()});
  CHECK(result.exit_code == 2);
  CHECK(result.err.find("1 NaN") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "nan.png"));
  CHECK(run_raylab({"convert", (out / "nan.exr").string(), (out / "copy.exr").string()}).exit_code == 0);
}

TEST_CASE("convert and raylab have --help, and bad command lines exit 2", "[cli][convert]") {
  const auto help = run_raylab({"convert", "--help"});
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("OpenImageIO") != std::string::npos);
  CHECK(run_raylab({"--help"}).exit_code == 0);
  CHECK(run_raylab({}).exit_code == 2);
  CHECK(run_raylab({"convert", "only-one-argument.png"}).exit_code == 2);
  CHECK(run_raylab({"convert", "--depth", "12", "a.png", "b.png"}).exit_code == 2);
  CHECK(run_raylab({"no-such-command"}).exit_code == 2);
}
