#pragma once
/// \file
/// \brief Reading and writing PPM (P3 and P6) strictly by the netpbm specification.
///
/// raylab reads and writes PPM with its own code rather than OpenImageIO's: OpenImageIO 2.4's PNM
/// reader is off by one on 16-bit samples above 32767 and accepts files the specification
/// forbids (maxval 0 or 65536, negative widths, samples above maxval, trailing garbage). A grader
/// must not be lenient about the file a student's program wrote, so this reader rejects every
/// such file with the byte offset, what was expected and what was found.
///
/// The specification is netpbm's `ppm` format page (lecture slide 14 recommends the format).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "raylab/image.h"
#include "raylab/image_error.h"

namespace raylab {

/// The two PPM encodings.
enum class PpmEncoding {
  binary,  ///< "raw" PPM, magic `P6`: samples as bytes (1 per sample, or 2 big-endian when maxval ≥ 256)
  plain,   ///< "plain" PPM, magic `P3`: samples as ASCII decimal numbers
};

/**
 * \brief The samples of one PPM image exactly as the file holds them, at any maxval.
 *
 * `samples` has 3 × width × height entries, red, green, blue for each pixel, rows from the top.
 * Keeping the file's own maxval (instead of rescaling at once) makes round trips exact.
 */
struct PpmRaster {
  int width = 0;                       ///< columns, at least 1
  int height = 0;                      ///< rows, at least 1
  std::uint16_t maxval = 255;          ///< the largest sample value, 1..65535
  std::vector<std::uint16_t> samples;  ///< R, G, B per pixel, row by row from the top

  /// Two rasters are equal when size, maxval and every sample are (so a round trip is checked
  /// with one `==`).
  friend bool operator==(const PpmRaster& a, const PpmRaster& b) {
    return a.width == b.width && a.height == b.height && a.maxval == b.maxval &&
           a.samples == b.samples;
  }
  /// Two rasters differ in size, maxval or at least one sample.
  friend bool operator!=(const PpmRaster& a, const PpmRaster& b) { return !(a == b); }
};

/// Limits and choices for reading a PPM file. The defaults suit every image of the course.
struct PpmReadOptions {
  /// Largest width × height accepted. It is checked right after the header, before anything is
  /// allocated, so a header that claims 100000 × 100000 pixels is refused instead of
  /// allocating 30 GB. The default, 64 Mi pixels, is an 8192 × 8192 image.
  std::size_t max_pixels = std::size_t{1} << 26;
  /// Largest file \ref read_ppm_file reads into memory (default 1 GiB).
  std::uintmax_t max_file_bytes = std::uintmax_t{1} << 30;
  /// Which image of a multi-image file to return, from 0.
  std::size_t image_index = 0;
};

/// What \ref read_ppm returns: the chosen image, and how many images the file holds.
struct PpmReadResult {
  PpmRaster raster;             ///< the image at PpmReadOptions::image_index
  PpmEncoding encoding{};       ///< how that image was encoded
  std::size_t image_count = 0;  ///< images in the file (a P6 file may hold several, one after another)
};

/**
 * \brief Parses a PPM file held in memory.
 *
 * What is accepted, following the specification:
 * - magic `P6` or `P3`; then width, height and maxval as ASCII decimal numbers separated by
 *   whitespace (space, tab, CR, LF) and comments (`#` to the end of the line, which acts as
 *   whitespace); width and height at least 1; maxval 1..65535;
 * - exactly one whitespace byte after maxval, then the raster (a comment there is refused: the
 *   specification allows comments only before the maxval, although libnetpbm takes one);
 * - P6: 1 byte per sample when maxval < 256, else 2 bytes, most significant first;
 *   P3: decimal samples separated by whitespace (comments are allowed only in the header);
 * - every sample at most maxval;
 * - after a P6 raster, either the end of the file or another P6 image, with nothing in between
 *   (netpbm's multi-image files; every image is checked, so the count is exact; libnetpbm also
 *   skips whitespace between images, the specification does not allow it); after a P3 raster
 *   only whitespace (a plain PPM file holds exactly one image).
 *
 * PpmReadOptions::max_pixels applies to each image. A raster is allocated only after its size
 * has passed that limit and, for P6, after the rest of the file has been found long enough to
 * hold it.
 *
 * \param bytes
 *     the whole file.
 * \param file
 *     the file's name, used in error messages.
 * \param options
 *     limits and the image to return.
 * \throws PpmError naming the file, the byte offset, what was expected and what was found, for:
 *     a bad magic, a missing or malformed number, a size of 0, a negative or overflowing size, a
 *     size above the cap, maxval 0 or above 65535, a sample above maxval, a truncated raster, or
 *     trailing data; and when PpmReadOptions::image_index is not in the file.
 */
PpmReadResult read_ppm(std::string_view bytes, const std::string& file,
                       const PpmReadOptions& options = {});

/// Reads and parses a PPM file; see \ref read_ppm. Throws ImageFileError when the file cannot be
/// opened or is larger than PpmReadOptions::max_file_bytes.
PpmReadResult read_ppm_file(const std::filesystem::path& path, const PpmReadOptions& options = {});

/**
 * \brief Encodes \p raster as a PPM file, keeping its maxval.
 *
 * P6 writes the header `P6\n<width> <height>\n<maxval>\n` and the samples; P3 writes the same
 * header with `P3` and then the samples as decimal numbers separated by spaces, in lines of at
 * most 70 characters, as the specification asks.
 *
 * \throws std::invalid_argument when the raster is inconsistent (sizes below 1, maxval 0,
 *     a sample count other than 3 × width × height, or a sample above maxval).
 */
std::string encode_ppm(const PpmRaster& raster, PpmEncoding encoding = PpmEncoding::binary);

/// Writes \p raster to \p path (see \ref encode_ppm) in binary mode and atomically: a file that
/// cannot be written completely is not written at all. Throws ImageFileError.
void write_ppm_file(const std::filesystem::path& path, const PpmRaster& raster,
                    PpmEncoding encoding = PpmEncoding::binary);

/**
 * \brief Rescales one sample from 0..\p maxval to 0..255, rounding to nearest, halves upward:
 * `(sample × 255 + maxval / 2) / maxval` in integer arithmetic, where `maxval / 2` rounds down.
 *
 * It is the identity for maxval 255, and it inverts \ref raster_from_image's 16-bit
 * widening exactly: `v × 257` with maxval 65535 gives back `v`.
 *
 * \throws std::invalid_argument when \p maxval is 0 or \p sample is above \p maxval.
 */
std::uint8_t rescale_to_8_bit(std::uint16_t sample, std::uint16_t maxval);

/// Converts a raster to an 8-bit Image, each sample by \ref rescale_to_8_bit. Throws
/// std::invalid_argument when the raster is inconsistent (as \ref encode_ppm does).
Image image_from_raster(const PpmRaster& raster);

/**
 * \brief Converts an Image to a raster of 8 bits (maxval 255, samples as they are) or
 * 16 bits (maxval 65535, each sample × 257, so that 255 becomes 65535 and nothing is lost).
 * \throws std::invalid_argument when \p bit_depth is not 8 or 16, or the image is empty.
 */
PpmRaster raster_from_image(const Image& image, int bit_depth = 8);

}  // namespace raylab
