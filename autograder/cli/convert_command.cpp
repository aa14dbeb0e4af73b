// `raylab convert IN OUT`: converts between image formats. PPM is read and written by raylab's own
// strict code (framework/include/raylab/ppm.h); every other format goes through OpenImageIO.

#include <algorithm>
#include <cctype>
#include <iostream>
#include <memory>
#include <string>

#include <OpenImageIO/imagebufalgo.h>

#include "commands.h"
#include "raylab/image_file.h"

namespace raylab::cli {
namespace {

struct ConvertArguments {
  std::string input;
  std::string output;
  int bit_depth = 0;
  bool plain = false;
};

std::string lowercase_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/// Formats that store integers only, which cannot hold NaN or infinity.
bool holds_integers_only(const std::string& path) {
  const std::string extension = lowercase_extension(path);
  return has_ppm_extension(path) || extension == ".png" || extension == ".jpg" ||
         extension == ".jpeg";
}

/// Refuses to turn NaN or infinite samples into numbers silently.
void check_finite(const OIIO::ImageBuf& image, const ConvertArguments& args) {
  if (!holds_integers_only(args.output) || !image.spec().format.is_floating_point()) {
    return;
  }
  const OIIO::ImageBufAlgo::PixelStats stats = OIIO::ImageBufAlgo::computePixelStats(image);
  std::uintmax_t nan = 0;
  std::uintmax_t inf = 0;
  for (const auto count : stats.nancount) nan += count;
  for (const auto count : stats.infcount) inf += count;
  if (nan + inf > 0) {
    throw ImageFileError(args.input, "holds " + std::to_string(nan) + " NaN and " +
                                         std::to_string(inf) + " infinite samples, which " +
                                         args.output + " cannot store; fix the image first");
  }
}

int run_convert(const ConvertArguments& args) {
  const OIIO::ImageBuf image = read_image_file(args.input);
  check_finite(image, args);
  ImageWriteOptions options;
  options.bit_depth = args.bit_depth;
  options.ppm_encoding = args.plain ? PpmEncoding::plain : PpmEncoding::binary;
  write_image_file(args.output, image, options);
  const OIIO::ImageSpec& spec = image.spec();
  std::cout << "raylab convert: wrote " << args.output << " (" << spec.width << " x "
            << spec.height << ", " << spec.nchannels << " channels)\n";
  return exit_ok;
}

}  // namespace

void add_convert_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ConvertArguments>();
  CLI::App* command = app.add_subcommand(
      "convert",
      "Convert an image to another format; the output's extension picks the format.\n"
      "PPM (.ppm, P3 and P6, 8 and 16 bit) is read and written by raylab's own strict code;\n"
      "PNG, EXR, JPEG, TIFF and the rest go through OpenImageIO. The output is written whole\n"
      "or not at all. Exit 0 on success, 2 with a message naming the file otherwise.");
  command->add_option("IN", args->input, "image to read (any format)")->required();
  command->add_option("OUT", args->output, "image to write; .ppm, .png, .exr, .jpg, .tif, ...")
      ->required();
  command->add_option("--depth", args->bit_depth,
                      "bits per sample for integer formats: 8 or 16 (default: 8 when the input "
                      "has 8-bit samples, else 16)")
      ->check(CLI::IsMember({8, 16}));
  command->add_flag("--plain", args->plain, "write plain (P3, ASCII) instead of binary (P6) PPM");
  command->callback([args, &exit_code] { exit_code = run_convert(*args); });
}

}  // namespace raylab::cli
