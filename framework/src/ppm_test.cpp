// Unit tests of the PPM reader and writer on hand-made bytes: what the specification accepts,
// every rejection with its byte offset and message, the writer's exact output, and the
// conversions to and from Image. framework/src/ppm_netpbm_test.cpp checks the same code against
// netpbm's own tools.

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "raylab/ppm.h"

namespace raylab {
namespace {

using Samples = std::vector<std::uint16_t>;

/// The name every in-memory test file gets in error messages.
const std::string test_file = "test.ppm";

/// Builds a string from a literal that may hold NUL bytes.
template <std::size_t N>
std::string bytes_of(const char (&literal)[N]) {
  return std::string(literal, N - 1);
}

/// Reads \p bytes and expects a PpmError; returns it so a test can check offset and message.
PpmError rejection(const std::string& bytes, const PpmReadOptions& options = {}) {
  try {
    (void)read_ppm(bytes, test_file, options);
  } catch (const PpmError& error) {
    return error;
  }
  FAIL("read_ppm accepted a file it must refuse: " << bytes.substr(0, 40));
  throw std::logic_error("unreachable");
}

PpmRaster raster_of(int width, int height, std::uint16_t maxval, Samples samples) {
  PpmRaster raster;
  raster.width = width;
  raster.height = height;
  raster.maxval = maxval;
  raster.samples = std::move(samples);
  return raster;
}

/// A raster whose samples run through many values, 0 and maxval included.
PpmRaster ramp(int width, int height, std::uint16_t maxval) {
  PpmRaster raster = raster_of(width, height, maxval, {});
  const std::size_t count = static_cast<std::size_t>(width * height) * 3;
  for (std::size_t i = 0; i < count; ++i) {
    raster.samples.push_back(static_cast<std::uint16_t>((i * 7919) % (std::size_t{maxval} + 1)));
  }
  raster.samples.back() = maxval;
  return raster;
}

}  // namespace

// --- Accepted files --------------------------------------------------------------------------

TEST_CASE("read_ppm reads a minimal binary PPM", "[ppm]") {
  const PpmReadResult result = read_ppm(bytes_of("P6\n2 1\n255\n\x01\x02\x03\xfd\xfe\xff"), test_file);
  CHECK(result.encoding == PpmEncoding::binary);
  CHECK(result.image_count == 1);
  CHECK(result.raster.width == 2);
  CHECK(result.raster.height == 1);
  CHECK(result.raster.maxval == 255);
  CHECK(result.raster.samples == Samples{1, 2, 3, 253, 254, 255});
}

TEST_CASE("read_ppm reads 16-bit binary samples most significant byte first", "[ppm]") {
  const PpmReadResult result =
      read_ppm(bytes_of("P6 1 1 65535\n\x12\x34\x00\x01\xff\xff"), test_file);
  CHECK(result.raster.samples == Samples{0x1234, 1, 65535});
}

TEST_CASE("read_ppm takes two bytes per sample from maxval 256 on, one byte up to 255", "[ppm]") {
  CHECK(read_ppm(bytes_of("P6 1 1 256\n\x01\x00\x00\xff\x00\x00"), test_file).raster.samples ==
        Samples{256, 255, 0});
  CHECK(read_ppm(bytes_of("P6 1 1 255\n\x01\x00\x00"), test_file).raster.samples ==
        Samples{1, 0, 0});
}

TEST_CASE("read_ppm reads a plain PPM", "[ppm]") {
  const PpmReadResult result = read_ppm("P3\n2 1\n1000\n0 1 2\n\t998 999\r\n1000", test_file);
  CHECK(result.encoding == PpmEncoding::plain);
  CHECK(result.raster.maxval == 1000);
  CHECK(result.raster.samples == Samples{0, 1, 2, 998, 999, 1000});
}

TEST_CASE("read_ppm accepts maxval 1 and maxval 65535 in plain PPM", "[ppm]") {
  CHECK(read_ppm("P3 1 1 1 0 1 1\n", test_file).raster.samples == Samples{0, 1, 1});
  CHECK(read_ppm("P3 1 1 65535 65535 0 00012", test_file).raster.samples ==
        Samples{65535, 0, 12});
}

TEST_CASE("read_ppm takes comments and every kind of whitespace in the header", "[ppm]") {
  // A comment runs from '#' to the next CR or LF and counts as whitespace, wherever whitespace
  // may stand before the maxval: right after the magic, inside a gap, and right after a number.
  const std::string header =
      "P6#right after the magic\n"
      "\t2#right after the width\r"
      " \r\n# a whole line\n"
      "1\t\t# before the maxval\n"
      "255\n";
  const PpmReadResult result = read_ppm(header + "abcdef", test_file);
  CHECK(result.raster.width == 2);
  CHECK(result.raster.height == 1);
  CHECK(result.raster.samples == Samples{'a', 'b', 'c', 'd', 'e', 'f'});
}

TEST_CASE("read_ppm takes exactly one whitespace byte after the maxval", "[ppm]") {
  // The raster's first bytes are whitespace values themselves: they are samples, not padding.
  const PpmReadResult lf = read_ppm("P6 1 1 255\n\n \t", test_file);
  CHECK(lf.raster.samples == Samples{'\n', ' ', '\t'});
  const PpmReadResult cr = read_ppm("P6 1 1 255\r\r\nx", test_file);
  CHECK(cr.raster.samples == Samples{'\r', '\n', 'x'});
}

TEST_CASE("read_ppm allows whitespace, and nothing else, after a plain raster", "[ppm]") {
  CHECK(read_ppm("P3 1 1 9 1 2 3 \n\r\t \n", test_file).raster.samples == Samples{1, 2, 3});
  CHECK(read_ppm("P3 1 1 9 1 2 3", test_file).raster.samples == Samples{1, 2, 3});
}

TEST_CASE("read_ppm counts the images of a multi-image file and returns the one asked for",
          "[ppm]") {
  const std::string file = bytes_of("P6 1 1 255\n\x01\x02\x03") +
                           bytes_of("P6 2 1 7\n\x04\x05\x06\x07\x00\x01") +
                           bytes_of("P6 1 1 65535\n\x01\x00\x02\x00\x03\x00");
  const PpmReadResult first = read_ppm(file, test_file);
  CHECK(first.image_count == 3);
  CHECK(first.raster.samples == Samples{1, 2, 3});

  PpmReadOptions options;
  options.image_index = 1;
  const PpmReadResult second = read_ppm(file, test_file, options);
  CHECK(second.image_count == 3);
  CHECK(second.raster.width == 2);
  CHECK(second.raster.maxval == 7);
  CHECK(second.raster.samples == Samples{4, 5, 6, 7, 0, 1});

  options.image_index = 2;
  CHECK(read_ppm(file, test_file, options).raster.samples == Samples{256, 512, 768});
}

TEST_CASE("read_ppm ends a plain file's image list with its one image", "[ppm]") {
  const std::string file = bytes_of("P6 1 1 255\n\x01\x02\x03") + "P3 1 1 255 4 5 6\n";
  const PpmError error = rejection(file);
  CHECK(error.offset() == 14);
  CHECK(error.found() == "'P3' (a plain PPM image cannot follow another image)");
}

// --- Rejections: the magic number ------------------------------------------------------------

TEST_CASE("read_ppm refuses an empty file", "[ppm]") {
  const PpmError error = rejection("");
  CHECK(error.offset() == 0);
  CHECK(error.expected() == "the magic number 'P6' or 'P3' of a PPM image");
  CHECK(error.found() == "end of file");
}

TEST_CASE("read_ppm refuses a bad magic number at its first wrong byte", "[ppm]") {
  CHECK(rejection("Q6 1 1 255\nabc").offset() == 0);
  CHECK(rejection("Q6 1 1 255\nabc").found() == "'Q'");
  CHECK(rejection("P9 1 1 255\nabc").offset() == 1);
  CHECK(rejection("P9 1 1 255\nabc").found() == "'9'");
  CHECK(rejection("p6 1 1 255\nabc").found() == "'p'");
  CHECK(rejection("P").offset() == 1);
  CHECK(rejection("P").found() == "end of file");
  CHECK(rejection("\nP6 1 1 255\nabc").found() == "byte 0x0a (a line feed)");
}

TEST_CASE("read_ppm names the netpbm formats it does not read", "[ppm]") {
  CHECK(rejection("P1 1 1 1").found() == "'P1' (a plain PBM bitmap, which raylab does not read)");
  CHECK(rejection("P4 1 1 x").found() == "'P4' (a raw PBM bitmap, which raylab does not read)");
  CHECK(rejection("P2 1 1 255 0").found() ==
        "'P2' (a plain PGM grayscale image, which raylab does not read)");
  CHECK(rejection("P5 1 1 255\nx").found() ==
        "'P5' (a raw PGM grayscale image, which raylab does not read)");
  CHECK(rejection("P7\nWIDTH 1\n").found() == "'P7' (a PAM image, which raylab does not read)");
  CHECK(rejection("P5 1 1 255\nx").offset() == 0);
}

TEST_CASE("read_ppm recognises a PNG file given as PPM", "[ppm]") {
  const PpmError error = rejection(bytes_of("\x89PNG\r\n\x1a\n"));
  CHECK(error.offset() == 0);
  CHECK(error.found() == "byte 0x89 (this looks like a PNG file, not a PPM file)");
}

TEST_CASE("read_ppm wants whitespace right after the magic number", "[ppm]") {
  const PpmError error = rejection("P61 1 255\nabc");
  CHECK(error.offset() == 2);
  CHECK(error.expected() == "whitespace after the magic number");
  CHECK(error.found() == "'1'");
}

// --- Rejections: the sizes and the maxval ----------------------------------------------------

TEST_CASE("read_ppm's message names file, offset, expectation and finding", "[ppm]") {
  const PpmError error = rejection("P6 -1 1 255\n");
  CHECK(std::string(error.what()) ==
        "test.ppm: byte 3: expected the width (a decimal number), found '-'");
  CHECK(error.file() == test_file);
  CHECK(error.offset() == 3);
}

TEST_CASE("read_ppm refuses negative sizes", "[ppm]") {
  const PpmError error = rejection("P3 1 -1 255\n");
  CHECK(error.offset() == 5);
  CHECK(error.expected() == "the height (a decimal number)");
  CHECK(error.found() == "'-'");
}

TEST_CASE("read_ppm refuses a size of 0", "[ppm]") {
  const PpmError width = rejection("P6 0 1 255\n");
  CHECK(width.offset() == 3);
  CHECK(width.expected() == "the width of at least 1");
  CHECK(width.found() == "0");
  const PpmError height = rejection("P6 1 000 255\n");
  CHECK(height.offset() == 5);
  CHECK(height.expected() == "the height of at least 1");
  CHECK(height.found() == "000");
}

TEST_CASE("read_ppm refuses a size too big for an int", "[ppm]") {
  const PpmError error = rejection("P6 2147483648 1 255\n");
  CHECK(error.offset() == 3);
  CHECK(error.expected() == "the width of at most 2147483647");
  CHECK(error.found() == "2147483648");
  // A number far beyond 64 bits neither overflows nor floods the message.
  const PpmError huge = rejection("P6 1 " + std::string(100, '9') + " 255\n");
  CHECK(huge.offset() == 5);
  CHECK(huge.found() == "99999999999999999999... (100 digits)");
}

TEST_CASE("read_ppm refuses garbage where a number belongs", "[ppm]") {
  const PpmError error = rejection("P6 1 x 255\n");
  CHECK(error.offset() == 5);
  CHECK(error.expected() == "the height (a decimal number)");
  CHECK(error.found() == "'x'");
  CHECK(rejection("P6 12a 1 255\n").offset() == 5);
  CHECK(rejection("P6 1 1 +255\n").found() == "'+'");
  CHECK(rejection("P6 1 1").found() == "end of file");
  CHECK(rejection("P6 1 1").expected() == "the maxval (a decimal number)");
  CHECK(rejection("P6 1 1 # a comment to the end").offset() == 29);
}

TEST_CASE("read_ppm refuses maxval 0 and maxval above 65535", "[ppm]") {
  const PpmError zero = rejection("P6 1 1 0\nabc");
  CHECK(zero.offset() == 7);
  CHECK(zero.expected() == "the maxval, 1 to 65535");
  CHECK(zero.found() == "0");
  const PpmError above = rejection("P6 1 1 65536\nabcdef");
  CHECK(above.offset() == 7);
  CHECK(above.found() == "65536");
  CHECK(rejection("P3 1 1 18446744073709551617 1 1 1").found() == "18446744073709551617");
}

TEST_CASE("read_ppm wants exactly one whitespace byte after the maxval", "[ppm]") {
  const PpmError missing = rejection("P6 1 1 255");
  CHECK(missing.offset() == 10);
  CHECK(missing.expected() == "one whitespace byte after the maxval");
  CHECK(missing.found() == "end of file");
  // The specification allows comments only before the maxval.
  const PpmError comment = rejection("P6 1 1 255# comment\nabc");
  CHECK(comment.offset() == 10);
  CHECK(comment.found() == "'#'");
}

TEST_CASE("read_ppm refuses a 100000 x 100000 header at once, without allocating", "[ppm]") {
  // 10^10 pixels would be 30 GB of samples; the limit is checked before any allocation, so this
  // is quick (and would die of bad_alloc, not PpmError, if it tried).
  const auto start = std::chrono::steady_clock::now();
  for (const char* magic : {"P6", "P3"}) {
    const PpmError error = rejection(std::string(magic) + " 100000 100000 255\n\x01\x02\x03");
    CHECK(error.offset() == 3);
    CHECK(error.expected() == "an image of at most 67108864 pixels");
    CHECK(error.found() == "100000 x 100000 = 10000000000 pixels");
  }
  const PpmError largest = rejection("P6 2147483647 2147483647 255\n");
  CHECK(largest.found() == "2147483647 x 2147483647 = 4611686014132420609 pixels");
  const auto elapsed = std::chrono::steady_clock::now() - start;
  CHECK(elapsed < std::chrono::seconds(1));
}

TEST_CASE("read_ppm applies PpmReadOptions::max_pixels to every image", "[ppm]") {
  PpmReadOptions options;
  options.max_pixels = 4;
  CHECK_NOTHROW(read_ppm(bytes_of("P6 2 2 1\n\0\0\0\0\0\0\0\0\0\0\0\0"), test_file, options));
  const std::string second = bytes_of("P6 1 1 1\n\0\0\0") + "P6 5 1 1\n" + std::string(15, '\0');
  const PpmError error = rejection(second, options);
  CHECK(error.offset() == 15);
  CHECK(error.expected() == "an image of at most 4 pixels");
  CHECK(error.found() == "5 x 1 = 5 pixels");
}

TEST_CASE("read_ppm without a pixel limit still allocates nothing for a huge header", "[ppm]") {
  PpmReadOptions options;
  options.max_pixels = std::numeric_limits<std::size_t>::max();
  // 3 x (2^31 - 1)^2 samples of 2 bytes: even the byte count would overflow 64 bits.
  const PpmError raw = rejection("P6 2147483647 2147483647 65535\nab", options);
  CHECK(raw.offset() == 33);
  CHECK(raw.expected() ==
        "more than 18446744073709551615 bytes of raster (2147483647 x 2147483647 pixels, "
        "3 samples of 2 bytes each)");
  const PpmError plain = rejection("P3 2147483647 2147483647 65535\n1 2 3", options);
  CHECK(plain.offset() == 36);
  CHECK(plain.found() == "end of file");
}

// --- Rejections: the raster ------------------------------------------------------------------

TEST_CASE("read_ppm refuses a raw raster that the file is too short to hold, before allocating",
          "[ppm]") {
  // 1000 x 1000 pixels pass the size limit, but the 10 bytes left cannot hold 3 MB of raster.
  const PpmError error = rejection("P6 1000 1000 255\n" + std::string(10, 'x'));
  CHECK(error.offset() == 27);
  CHECK(error.expected() ==
        "3000000 bytes of raster (1000 x 1000 pixels, 3 samples of 1 byte each)");
  CHECK(error.found() == "end of file after 10 bytes, in the green sample of pixel (3, 0)");
}

TEST_CASE("read_ppm refuses a truncated 16-bit raster", "[ppm]") {
  const PpmError error = rejection(bytes_of("P6 2 1 65535\n\x00\x01\x00\x02\x00\x03\x00\x04\x00"));
  CHECK(error.offset() == 22);
  CHECK(error.expected() == "12 bytes of raster (2 x 1 pixels, 3 samples of 2 bytes each)");
  CHECK(error.found() == "end of file after 9 bytes, in the green sample of pixel (1, 0)");
}

TEST_CASE("read_ppm refuses a raw sample above maxval, naming pixel and channel", "[ppm]") {
  const PpmError error = rejection(bytes_of("P6 2 2 100\n\0\0\0\0\x65\0\0\0\0\0\0\0"));
  CHECK(error.offset() == 15);
  CHECK(error.expected() == "a sample of at most the maxval 100");
  CHECK(error.found() == "101 as the green sample of pixel (1, 0)");
  const PpmError wide = rejection(bytes_of("P6 1 2 1000\n\0\0\0\0\0\0\0\0\0\0\x03\xe9"));
  CHECK(wide.offset() == 22);
  CHECK(wide.found() == "1001 as the blue sample of pixel (0, 1)");
}

TEST_CASE("read_ppm refuses a plain sample above maxval, naming pixel and channel", "[ppm]") {
  const PpmError error = rejection("P3 2 1 255\n1 2 3\n4 300 6\n");
  CHECK(error.offset() == 19);
  CHECK(error.expected() == "a sample of at most the maxval 255");
  CHECK(error.found() == "300 as the green sample of pixel (1, 0)");
  CHECK(rejection("P3 1 1 65535 1 2 99999999999999999999999").found() ==
        "99999999999999999999... (23 digits) as the blue sample of pixel (0, 0)");
}

TEST_CASE("read_ppm refuses a truncated plain raster", "[ppm]") {
  const PpmError error = rejection("P3 2 1 255\n1 2 3\n4 5\n");
  CHECK(error.offset() == 21);
  CHECK(error.expected() == "the blue sample of pixel (1, 0) (a decimal number)");
  CHECK(error.found() == "end of file");
}

TEST_CASE("read_ppm refuses garbage in a plain raster", "[ppm]") {
  const PpmError error = rejection("P3 1 1 255\n1 2 x\n");
  CHECK(error.offset() == 15);
  CHECK(error.found() == "'x'");
  CHECK(rejection("P3 1 1 255\n1,2,3\n").offset() == 12);
  CHECK(rejection("P3 1 1 255\n1 -2 3\n").found() == "'-'");
  CHECK(rejection("P3 1 1 255\n1\v2 3\n").found() == "byte 0x0b");
}

TEST_CASE("read_ppm refuses a comment in a plain raster", "[ppm]") {
  const PpmError error = rejection("P3 1 1 255\n1 # two\n2 3\n");
  CHECK(error.offset() == 13);
  CHECK(error.expected() == "the green sample of pixel (0, 0) (a decimal number)");
  CHECK(error.found() == "'#' (comments are allowed only in the header)");
}

TEST_CASE("read_ppm refuses trailing garbage after a plain raster", "[ppm]") {
  const PpmError error = rejection("P3 1 1 255\n1 2 3 4\n");
  CHECK(error.offset() == 17);
  CHECK(error.expected() == "only whitespace after the last sample (a plain PPM file holds one image)");
  CHECK(error.found() == "'4'");
  CHECK(rejection("P3 1 1 255\n1 2 3x").found() == "'x'");
}

TEST_CASE("read_ppm refuses trailing garbage after a raw raster, even a newline", "[ppm]") {
  const PpmError newline = rejection("P6 1 1 255\nabc\n");
  CHECK(newline.offset() == 14);
  CHECK(newline.expected() == "the end of the file, or another image starting with 'P6'");
  CHECK(newline.found() == "byte 0x0a (a line feed)");
  CHECK(rejection("P6 1 1 255\nabcd").found() == "'d'");
  CHECK(rejection("P6 1 1 255\nabcP").found() == "'P'");
}

TEST_CASE("read_ppm checks every image of a multi-image file", "[ppm]") {
  const std::string file = "P6 1 1 255\nabcP6 1 1 0\nabc";
  const PpmError error = rejection(file);
  CHECK(error.offset() == 21);
  CHECK(error.found() == "0");
}

TEST_CASE("read_ppm refuses an image_index that is not in the file", "[ppm]") {
  PpmReadOptions options;
  options.image_index = 2;
  const PpmError error = rejection("P6 1 1 255\nabcP6 1 1 255\ndef", options);
  CHECK(error.offset() == 28);
  CHECK(error.expected() == "image 2 (counting from 0)");
  CHECK(error.found() == "end of file after 2 images");
}

// --- Files -----------------------------------------------------------------------------------

TEST_CASE("read_ppm_file reads a file and names it in errors", "[ppm]") {
  const std::filesystem::path path = "ppm_test_read.ppm";
  {
    std::ofstream out(path, std::ios::binary);
    out << "P6 1 1 255\nab";
  }
  try {
    (void)read_ppm_file(path);
    FAIL("a truncated file was accepted");
  } catch (const PpmError& error) {
    CHECK(error.file() == "ppm_test_read.ppm");
    CHECK(error.offset() == 13);
  }
  PpmReadOptions options;
  options.max_file_bytes = 4;
  CHECK_THROWS_AS(read_ppm_file(path, options), ImageFileError);
  CHECK_THROWS_AS(read_ppm_file("no-such-file.ppm"), ImageFileError);
}

TEST_CASE("write_ppm_file writes the encoded bytes and leaves no temporary file", "[ppm]") {
  const std::filesystem::path folder = "ppm_test_write";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directory(folder);
  const PpmRaster raster = ramp(3, 2, 65535);
  write_ppm_file(folder / "out.ppm", raster, PpmEncoding::plain);
  CHECK(read_ppm_file(folder / "out.ppm").raster == raster);
  write_ppm_file(folder / "out.ppm", raster);  // overwrite, binary
  CHECK(read_ppm_file(folder / "out.ppm").encoding == PpmEncoding::binary);
  CHECK(std::distance(std::filesystem::directory_iterator(folder),
                      std::filesystem::directory_iterator()) == 1);
  CHECK_THROWS_AS(write_ppm_file(folder / "missing" / "out.ppm", raster), ImageFileError);
}

// --- The writer ------------------------------------------------------------------------------

TEST_CASE("encode_ppm writes the documented binary header and samples", "[ppm]") {
  CHECK(encode_ppm(raster_of(2, 1, 255, {1, 2, 3, 4, 5, 255})) ==
        bytes_of("P6\n2 1\n255\n\x01\x02\x03\x04\x05\xff"));
  CHECK(encode_ppm(raster_of(1, 1, 65535, {0x1234, 1, 65535})) ==
        bytes_of("P6\n1 1\n65535\n\x12\x34\x00\x01\xff\xff"));
  CHECK(encode_ppm(raster_of(1, 1, 256, {256, 0, 255})) ==
        bytes_of("P6\n1 1\n256\n\x01\x00\x00\x00\x00\xff"));
}

TEST_CASE("encode_ppm writes plain PPM one row per line", "[ppm]") {
  CHECK(encode_ppm(raster_of(2, 2, 9, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 0, 1}), PpmEncoding::plain) ==
        "P3\n2 2\n9\n0 1 2 3 4 5\n6 7 8 9 0 1\n");
}

TEST_CASE("encode_ppm wraps plain lines at 70 characters", "[ppm]") {
  const PpmRaster raster = raster_of(40, 1, 65535, Samples(120, 65535));
  const std::string text = encode_ppm(raster, PpmEncoding::plain);
  std::size_t start = 0;
  std::size_t longest = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    REQUIRE(end != std::string::npos);  // the file ends with a newline
    longest = std::max(longest, end - start);
    start = end + 1;
  }
  // "65535" and a space are 6 characters: 11 samples make 65, a 12th would make 71.
  CHECK(longest == 65);
  CHECK(read_ppm(text, test_file).raster == raster);
}

TEST_CASE("encode_ppm refuses an inconsistent raster", "[ppm]") {
  CHECK_THROWS_AS(encode_ppm(raster_of(0, 1, 255, {})), std::invalid_argument);
  CHECK_THROWS_AS(encode_ppm(raster_of(1, -1, 255, {})), std::invalid_argument);
  CHECK_THROWS_AS(encode_ppm(raster_of(1, 1, 0, {0, 0, 0})), std::invalid_argument);
  CHECK_THROWS_AS(encode_ppm(raster_of(1, 1, 255, {0, 0})), std::invalid_argument);
  CHECK_THROWS_AS(encode_ppm(raster_of(1, 1, 255, {0, 0, 0, 0})), std::invalid_argument);
  CHECK_THROWS_WITH(encode_ppm(raster_of(2, 1, 100, {0, 0, 0, 0, 0, 101}), PpmEncoding::plain),
                    "PPM raster sample 101 (the blue sample of pixel (1, 0)) is above the "
                    "maxval 100");
}

TEST_CASE("encode_ppm and read_ppm round trip exactly, both encodings, odd sizes", "[ppm]") {
  for (const std::uint16_t maxval : std::vector<std::uint16_t>{1, 7, 255, 256, 1000, 65535}) {
    for (const auto& [width, height] : {std::pair{1, 1}, std::pair{37, 5}, std::pair{2, 9}}) {
      const PpmRaster raster = ramp(width, height, maxval);
      for (const PpmEncoding encoding : {PpmEncoding::binary, PpmEncoding::plain}) {
        const PpmReadResult back = read_ppm(encode_ppm(raster, encoding), test_file);
        CHECK(back.encoding == encoding);
        CHECK(back.raster == raster);
      }
    }
  }
}

// --- Conversions -----------------------------------------------------------------------------

TEST_CASE("ppm: rescale_to_8_bit rounds to nearest, halves upward", "[ppm]") {
  for (unsigned v = 0; v <= 255; ++v) {
    const auto sample = static_cast<std::uint16_t>(v);
    CHECK(rescale_to_8_bit(sample, 255) == v);  // the identity at maxval 255
    CHECK(rescale_to_8_bit(static_cast<std::uint16_t>(v * 257), 65535) == v);  // inverts × 257
  }
  CHECK(rescale_to_8_bit(0, 1) == 0);
  CHECK(rescale_to_8_bit(1, 1) == 255);
  // maxval 2: (1 × 255 + 1) / 2 = 128, the half 127.5 rounds up.
  CHECK(rescale_to_8_bit(1, 2) == 128);
  // maxval 1000: 2 × 255 = 510, (510 + 500) / 1000 = 1; 1 × 255 = 255, (255 + 500) / 1000 = 0.
  CHECK(rescale_to_8_bit(2, 1000) == 1);
  CHECK(rescale_to_8_bit(1, 1000) == 0);
  CHECK(rescale_to_8_bit(65535, 65535) == 255);
}

TEST_CASE("ppm: rescale_to_8_bit refuses maxval 0 and samples above maxval", "[ppm]") {
  CHECK_THROWS_AS(rescale_to_8_bit(0, 0), std::invalid_argument);
  CHECK_THROWS_AS(rescale_to_8_bit(256, 255), std::invalid_argument);
}

TEST_CASE("ppm: image_from_raster rescales every sample; raster_from_image widens by 257", "[ppm]") {
  const PpmRaster raster = raster_of(2, 1, 1000, {0, 500, 1000, 2, 998, 1});
  const Image image = image_from_raster(raster);
  REQUIRE(image.width() == 2);
  REQUIRE(image.height() == 1);
  CHECK(image.at(0, 0) == Pixel{0, 128, 255});
  CHECK(image.at(1, 0) == Pixel{1, 254, 0});

  const PpmRaster eight = raster_from_image(image);
  CHECK(eight.maxval == 255);
  CHECK(eight.samples == Samples{0, 128, 255, 1, 254, 0});
  const PpmRaster sixteen = raster_from_image(image, 16);
  CHECK(sixteen.maxval == 65535);
  CHECK(sixteen.samples == Samples{0, 128 * 257, 65535, 257, 254 * 257, 0});
  CHECK_THROWS_AS(image_from_raster(raster_of(1, 1, 255, {0})), std::invalid_argument);
}

TEST_CASE("ppm: raster_from_image refuses other bit depths and an empty image", "[ppm]") {
  CHECK_THROWS_AS(raster_from_image(Image(1, 1), 12), std::invalid_argument);
  CHECK_THROWS_AS(raster_from_image(Image()), std::invalid_argument);
}

TEST_CASE("ppm: Image to 8 and 16 bit, P3 and P6, and back is exact", "[ppm]") {
  Image image(5, 3);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) {
      const auto v = static_cast<std::uint8_t>(x * 60 + y);
      image.at(x, y) = Pixel{v, static_cast<std::uint8_t>(255 - v), static_cast<std::uint8_t>(y * 127)};
    }
  }
  for (const int depth : {8, 16}) {
    for (const PpmEncoding encoding : {PpmEncoding::binary, PpmEncoding::plain}) {
      const std::string file = encode_ppm(raster_from_image(image, depth), encoding);
      CHECK(image_from_raster(read_ppm(file, test_file).raster) == image);
    }
  }
}

}  // namespace raylab
