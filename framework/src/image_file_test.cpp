#include "raylab/image_file.h"

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "raylab/file_io.h"

namespace fs = std::filesystem;
using raylab::Image;
using raylab::Pixel;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path folder = fs::current_path() / "image_file" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

/// A small image with a different value in every channel of every pixel.
Image gradient(int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.at(x, y) = Pixel{static_cast<std::uint8_t>(x * 40), static_cast<std::uint8_t>(y * 60),
                             static_cast<std::uint8_t>(255 - x - y)};
    }
  }
  return image;
}

}  // namespace

TEST_CASE("Images round-trip exactly through PPM, PNG and TIFF", "[image_file]") {
  const fs::path folder = scratch("roundtrip");
  const Image original = gradient(5, 4);
  for (const char* name : {"a.ppm", "a.png", "a.tif"}) {
    raylab::write_image(folder / name, original);
    CHECK(raylab::read_image(folder / name) == original);
  }
}

TEST_CASE("PPM files are read by raylab's strict reader, whatever their extension", "[image_file]") {
  const fs::path folder = scratch("strict");
  // maxval 65536 is invalid; OpenImageIO 2.4 would accept it. Named .png to prove that the
  // content, not the extension, picks the reader.
  raylab::write_file_atomically(folder / "bad.png", std::string("P6 1 1 65536\n\0\0\0\0\0\0", 19));
  CHECK_THROWS_WITH(raylab::read_image(folder / "bad.png"), Catch::Contains("maxval"));
  raylab::write_file_atomically(folder / "gray.pgm", "P5 1 1 255\n\x80");
  CHECK_THROWS_WITH(raylab::read_image(folder / "gray.pgm"), Catch::Contains("PGM"));
}

TEST_CASE("A 16-bit PPM becomes a UINT16 buffer and writes back as 16 bits", "[image_file]") {
  const fs::path folder = scratch("sixteen");
  raylab::PpmRaster raster;
  raster.width = 2;
  raster.height = 1;
  raster.maxval = 65535;
  raster.samples = {0, 1, 32767, 32768, 65534, 65535};
  raylab::write_ppm_file(folder / "deep.ppm", raster);
  const OIIO::ImageBuf buffer = raylab::read_image_file(folder / "deep.ppm");
  CHECK(buffer.spec().format == OIIO::TypeDesc::UINT16);
  raylab::write_image_file(folder / "copy.ppm", buffer);
  CHECK(raylab::read_ppm_file(folder / "copy.ppm").raster.samples == raster.samples);
  raylab::write_image_file(folder / "copy.png", buffer);
  const OIIO::ImageBuf png = raylab::read_image_file(folder / "copy.png");
  std::vector<std::uint16_t> samples(6);
  png.get_pixels(png.roi(), OIIO::TypeDesc::UINT16, samples.data());
  CHECK(samples == raster.samples);
}

TEST_CASE("Unreadable and unwritable files are errors that name the file", "[image_file]") {
  const fs::path folder = scratch("errors");
  CHECK_THROWS_WITH(raylab::read_image(folder / "missing.png"),
                    Catch::Contains("missing.png") && Catch::Contains("no such file"));
  raylab::write_file_atomically(folder / "junk.png", "\x89PNG\r\n\x1a\n truncated");
  CHECK_THROWS_WITH(raylab::read_image(folder / "junk.png"), Catch::Contains("junk.png"));
  CHECK_THROWS_WITH(raylab::write_image(folder / "out.xyz", gradient(2, 2)),
                    Catch::Contains("out.xyz") && Catch::Contains("extension"));
  CHECK_THROWS_WITH(raylab::write_image(folder / "noext", gradient(2, 2)),
                    Catch::Contains("no extension"));
  CHECK_FALSE(fs::exists(folder / "out.xyz"));
}

TEST_CASE("A failed write leaves the old file as it was", "[image_file]") {
  const fs::path folder = scratch("atomic");
  raylab::write_image(folder / "keep.ppm", gradient(3, 3));
  const std::string before = raylab::read_file(folder / "keep.ppm", 1 << 20);
  OIIO::ImageBuf two_channels(OIIO::ImageSpec(2, 2, 2, OIIO::TypeDesc::UINT8));
  CHECK_THROWS_WITH(raylab::write_image_file(folder / "keep.ppm", two_channels),
                    Catch::Contains("3 channels"));
  CHECK(raylab::read_file(folder / "keep.ppm", 1 << 20) == before);
  CHECK(std::distance(fs::directory_iterator(folder), fs::directory_iterator()) == 1);
}

TEST_CASE("An image with other than 3 channels is refused as an Image", "[image_file]") {
  OIIO::ImageBuf rgba(OIIO::ImageSpec(2, 2, 4, OIIO::TypeDesc::UINT8));
  CHECK_THROWS_WITH(raylab::to_image(rgba, "rgba.png"),
                    Catch::Contains("rgba.png") && Catch::Contains("4 channels"));
}
