// libFuzzer target for the PPM reader. Every input goes through read_ppm with a small pixel
// limit; an input that parses must keep the reader's promises:
//   - 3 × width × height samples, each at most maxval, maxval 1..65535, sizes at least 1;
//   - encode_ppm + read_ppm gives the same raster back, in both encodings;
//   - every image the count announces can be picked by image_index;
//   - image_from_raster accepts it.
// An input that does not parse must be refused with a PpmError whose offset lies in the input.
// Anything else (another exception, a crash, a sanitizer report) is a bug. Build and run: see
// framework/fuzz/CMakeLists.txt; what it found is kept in framework/fuzz/regressions/.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "raylab/ppm.h"

namespace {

/// Small enough that each input runs in microseconds, large enough for every header shape.
constexpr std::size_t fuzz_max_pixels = std::size_t{1} << 16;
/// Picking every image of a file with many images would be quadratic; the first few suffice.
constexpr std::size_t images_to_pick = 4;

/// Stops the fuzzer with a message when an invariant fails.
void require(bool condition, const char* what) {
  if (!condition) {
    __builtin_printf("ppm_fuzz: invariant broken: %s\n", what);
    std::abort();
  }
}

void check_raster(const raylab::PpmRaster& raster) {
  require(raster.width >= 1 && raster.height >= 1, "sizes at least 1");
  require(raster.maxval >= 1, "maxval at least 1");
  require(raster.samples.size() == 3 * static_cast<std::size_t>(raster.width) *
                                       static_cast<std::size_t>(raster.height),
          "3 x width x height samples");
  for (const std::uint16_t sample : raster.samples) {
    require(sample <= raster.maxval, "every sample at most maxval");
  }
}

void check_round_trip(const raylab::PpmRaster& raster, const raylab::PpmReadOptions& options) {
  for (const raylab::PpmEncoding encoding :
       {raylab::PpmEncoding::binary, raylab::PpmEncoding::plain}) {
    const raylab::PpmReadResult back =
        raylab::read_ppm(raylab::encode_ppm(raster, encoding), "round trip", options);
    require(back.raster == raster, "encode_ppm + read_ppm gives the raster back");
    require(back.encoding == encoding && back.image_count == 1, "one image, as encoded");
  }
}

void check_every_image_can_be_picked(std::string_view bytes, std::size_t count,
                                     raylab::PpmReadOptions options) {
  for (std::size_t index = 1; index < count && index < images_to_pick; ++index) {
    options.image_index = index;
    const raylab::PpmReadResult picked = raylab::read_ppm(bytes, "fuzz input", options);
    require(picked.image_count == count, "the same count whichever image is picked");
    check_raster(picked.raster);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  raylab::PpmReadOptions options;
  options.max_pixels = fuzz_max_pixels;
  try {
    const raylab::PpmReadResult result = raylab::read_ppm(bytes, "fuzz input", options);
    require(result.image_count >= 1, "at least one image");
    check_raster(result.raster);
    check_round_trip(result.raster, options);
    check_every_image_can_be_picked(bytes, result.image_count, options);
    (void)raylab::image_from_raster(result.raster);
  } catch (const raylab::PpmError& error) {
    require(error.offset() <= size, "the error's offset lies in the input");
  }
  return 0;
}
