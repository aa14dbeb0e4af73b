#include "raylab/image_file.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "raylab/file_io.h"

namespace raylab {
namespace {

/// True when the file starts with a netpbm magic number, `P1` to `P7`: such files are raylab's
/// to read (PPM), or to refuse with a clear message (PBM, PGM, PAM), never OpenImageIO's.
bool starts_with_netpbm_magic(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[2] = {0, 0};
  in.read(magic, 2);
  return in.gcount() == 2 && magic[0] == 'P' && magic[1] >= '1' && magic[1] <= '7';
}

/// Rescales a sample of 0..maxval to 0..65535, rounding to nearest, halves upward.
std::uint16_t rescale_to_16_bit(std::uint16_t sample, std::uint16_t maxval) {
  const std::uint32_t scaled = (std::uint32_t{sample} * 65535u + maxval / 2u) / maxval;
  return static_cast<std::uint16_t>(scaled);
}

OIIO::ImageBuf buffer_from_raster(const PpmRaster& raster) {
  const bool eight_bit = raster.maxval <= 255;
  const OIIO::ImageSpec spec(raster.width, raster.height, 3,
                             eight_bit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16);
  OIIO::ImageBuf buffer(spec);
  if (eight_bit) {
    std::vector<std::uint8_t> bytes(raster.samples.size());
    std::transform(raster.samples.begin(), raster.samples.end(), bytes.begin(),
                   [&](std::uint16_t v) { return rescale_to_8_bit(v, raster.maxval); });
    buffer.set_pixels(buffer.roi(), OIIO::TypeDesc::UINT8, bytes.data());
  } else {
    std::vector<std::uint16_t> words(raster.samples.size());
    std::transform(raster.samples.begin(), raster.samples.end(), words.begin(),
                   [&](std::uint16_t v) { return rescale_to_16_bit(v, raster.maxval); });
    buffer.set_pixels(buffer.roi(), OIIO::TypeDesc::UINT16, words.data());
  }
  return buffer;
}

OIIO::ImageBuf read_with_openimageio(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw ImageFileError(name, std::filesystem::exists(path, error) ? "cannot open: not a regular file"
                                                                    : "cannot open: no such file");
  }
  OIIO::ImageBuf buffer(name);
  // force = true loads every pixel now, so a truncated or corrupt file fails here, whole.
  if (!buffer.read(0, 0, true, OIIO::TypeDesc::UNKNOWN) || buffer.has_error()) {
    std::string why = buffer.geterror();
    if (why.empty()) {
      why = "OpenImageIO could not read it";
    }
    throw ImageFileError(name, "cannot read as an image: " + why);
  }
  return buffer;
}

int pick_bit_depth(const OIIO::ImageBuf& image, const ImageWriteOptions& options,
                   const std::string& name) {
  if (options.bit_depth == 8 || options.bit_depth == 16) {
    return options.bit_depth;
  }
  if (options.bit_depth != 0) {
    throw ImageFileError(name, "bit depth " + std::to_string(options.bit_depth) +
                                   " is not supported; use 8 or 16");
  }
  return image.spec().format == OIIO::TypeDesc::UINT8 ? 8 : 16;
}

void write_ppm_from_buffer(const std::filesystem::path& path, const OIIO::ImageBuf& image,
                           const ImageWriteOptions& options) {
  const std::string name = path.string();
  const OIIO::ImageSpec& spec = image.spec();
  if (spec.nchannels != 3) {
    throw ImageFileError(name, "PPM holds RGB images (3 channels); this image has " +
                                   std::to_string(spec.nchannels));
  }
  const int depth = pick_bit_depth(image, options, name);
  PpmRaster raster;
  raster.width = spec.width;
  raster.height = spec.height;
  raster.maxval = depth == 8 ? 255 : 65535;
  raster.samples.resize(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) * 3u);
  // OpenImageIO converts to the integer type by scaling, clamping and rounding to nearest.
  if (depth == 8) {
    std::vector<std::uint8_t> bytes(raster.samples.size());
    image.get_pixels(image.roi(), OIIO::TypeDesc::UINT8, bytes.data());
    std::copy(bytes.begin(), bytes.end(), raster.samples.begin());
  } else {
    image.get_pixels(image.roi(), OIIO::TypeDesc::UINT16, raster.samples.data());
  }
  write_ppm_file(path, raster, options.ppm_encoding);
}

void write_with_openimageio(const std::filesystem::path& path, const OIIO::ImageBuf& image,
                            const ImageWriteOptions& options) {
  const std::string name = path.string();
  const std::string extension = path.extension().string();
  if (extension.empty()) {
    throw ImageFileError(name, "has no extension, so no image format can be chosen; "
                               "name it .png, .ppm, .exr, .jpg or .tif");
  }
  if (!OIIO::ImageOutput::create(name)) {
    OIIO::geterror();  // clear OpenImageIO's message; ours says more
    throw ImageFileError(name, "no image format is known for the extension '" + extension +
                                   "'; use .png, .ppm, .exr, .jpg or .tif");
  }
  OIIO::TypeDesc type = OIIO::TypeDesc::UNKNOWN;
  if (options.bit_depth == 8) {
    type = OIIO::TypeDesc::UINT8;
  } else if (options.bit_depth == 16) {
    type = OIIO::TypeDesc::UINT16;
  } else if (options.bit_depth != 0) {
    throw ImageFileError(name, "bit depth " + std::to_string(options.bit_depth) +
                                   " is not supported; use 8 or 16");
  }
  // Write to a temporary sibling with the same extension, then rename: atomic.
  const std::filesystem::path temporary = temporary_sibling(path);
  const std::string format = extension.substr(1);
  if (!image.write(temporary.string(), type, format)) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw ImageFileError(name, "cannot write: " + image.geterror());
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw ImageFileError(name, "cannot write: " + error.message());
  }
}

}  // namespace

bool has_ppm_extension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".ppm" || extension == ".pnm";
}

OIIO::ImageBuf read_image_file(const std::filesystem::path& path,
                               const PpmReadOptions& ppm_options) {
  if (has_ppm_extension(path) || starts_with_netpbm_magic(path)) {
    return buffer_from_raster(read_ppm_file(path, ppm_options).raster);
  }
  return read_with_openimageio(path);
}

void write_image_file(const std::filesystem::path& path, const OIIO::ImageBuf& image,
                      const ImageWriteOptions& options) {
  if (image.spec().width < 1 || image.spec().height < 1) {
    throw ImageFileError(path.string(), "cannot write an empty image");
  }
  if (has_ppm_extension(path)) {
    write_ppm_from_buffer(path, image, options);
  } else {
    write_with_openimageio(path, image, options);
  }
}

OIIO::ImageBuf to_image_buf(const Image& image) {
  const OIIO::ImageSpec spec(image.width(), image.height(), 3, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf buffer(spec);
  buffer.set_pixels(buffer.roi(), OIIO::TypeDesc::UINT8, image.pixels().data());
  return buffer;
}

Image to_image(const OIIO::ImageBuf& buffer, const std::string& file) {
  const OIIO::ImageSpec& spec = buffer.spec();
  if (spec.nchannels != 3) {
    throw ImageFileError(file, "has " + std::to_string(spec.nchannels) +
                                   " channels; raylab images are RGB (3 channels)");
  }
  Image image(spec.width, spec.height);
  std::vector<Pixel> pixels(image.pixels().size());
  buffer.get_pixels(buffer.roi(), OIIO::TypeDesc::UINT8, pixels.data());
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      image.at(x, y) = pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width()) +
                              static_cast<std::size_t>(x)];
    }
  }
  return image;
}

Image read_image(const std::filesystem::path& path) {
  const std::string name = path.string();
  if (has_ppm_extension(path) || starts_with_netpbm_magic(path)) {
    // Straight from the raster, by the PPM rescaling rule (ppm.h), not through a 16-bit detour.
    return image_from_raster(read_ppm_file(path).raster);
  }
  return to_image(read_with_openimageio(path), name);
}

void write_image(const std::filesystem::path& path, const Image& image,
                 const ImageWriteOptions& options) {
  write_image_file(path, to_image_buf(image), options);
}

}  // namespace raylab
