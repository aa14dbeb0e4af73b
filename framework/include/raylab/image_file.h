#pragma once
/// \file
/// \brief Reading and writing image files of any format: PPM through raylab's own reader and
/// writer (\ref ppm.h), every other format (PNG, EXR, JPEG, TIFF, ...) through OpenImageIO.

#include <filesystem>

#include <OpenImageIO/imagebuf.h>

#include "raylab/image.h"
#include "raylab/image_error.h"
#include "raylab/ppm.h"

namespace raylab {

/// How \ref write_image_file stores samples in a PPM file.
struct ImageWriteOptions {
  /// P6 or P3; used for `.ppm` files only.
  PpmEncoding ppm_encoding = PpmEncoding::binary;
  /// 8 or 16 bits per sample for PPM (and the integer formats OpenImageIO writes); 0 picks 8
  /// when the buffer holds 8-bit data and 16 otherwise.
  int bit_depth = 0;
};

/// True when \p path names a PPM file by its extension (`.ppm`, `.pnm`, any case).
bool has_ppm_extension(const std::filesystem::path& path);

/**
 * \brief Reads an image file into an OpenImageIO buffer, every pixel loaded.
 *
 * A file whose content starts with a netpbm magic (`P1`..`P7`) goes through \ref read_ppm_file
 * (so PGM, PBM and PAM are refused with a clear message); a 8-bit PPM becomes a UINT8 buffer,
 * any other maxval a UINT16 buffer with samples rescaled to 0..65535 by
 * `(v × 65535 + maxval / 2) / maxval`. Everything else is OpenImageIO's: a file it reads
 * only in part (truncated, corrupt) is an error, not a partial image.
 *
 * \throws ImageFileError naming the file and what is wrong.
 */
OIIO::ImageBuf read_image_file(const std::filesystem::path& path,
                               const PpmReadOptions& ppm_options = {});

/**
 * \brief Writes an image buffer, atomically (the old file, if any, stays until the new one is
 * complete). `.ppm`/`.pnm` go through \ref write_ppm_file and need 3 channels; other extensions
 * go to OpenImageIO, which picks the format by the extension.
 *
 * \throws ImageFileError when the format is unknown, the buffer does not fit the format, or the
 *     file cannot be written.
 */
void write_image_file(const std::filesystem::path& path, const OIIO::ImageBuf& image,
                      const ImageWriteOptions& options = {});

/// An 8-bit RGB OpenImageIO buffer holding the same pixels as \p image.
OIIO::ImageBuf to_image_buf(const Image& image);

/**
 * \brief The Image of an RGB buffer: samples are converted to 8 bits by OpenImageIO's
 * conversion to UINT8 (scale by 255, clamp, round to nearest).
 * \throws ImageFileError (with \p file as its name) when the buffer has not exactly 3 channels.
 */
Image to_image(const OIIO::ImageBuf& buffer, const std::string& file);

/// Reads any image file as an 8-bit RGB Image: \ref read_image_file, then \ref to_image.
Image read_image(const std::filesystem::path& path);

/// Writes an 8-bit RGB Image to any format: \ref to_image_buf, then \ref write_image_file.
void write_image(const std::filesystem::path& path, const Image& image,
                 const ImageWriteOptions& options = {});

}  // namespace raylab
