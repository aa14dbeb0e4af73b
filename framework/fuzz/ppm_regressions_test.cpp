// Replays every input the fuzzer (framework/fuzz/ppm_fuzz.cpp) ever caught, and its seed corpus,
// through read_ppm in the ordinary test build: each file must either parse or be refused with a
// PpmError, never anything else (no other exception, no crash, no sanitizer report under the
// asan preset). A parsed file must also satisfy the fuzzer's invariants.

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "raylab/ppm.h"

namespace raylab {
namespace {

/// The same small limit the fuzzer uses, so an input replays exactly as it was found.
constexpr std::size_t fuzz_max_pixels = std::size_t{1} << 16;

std::vector<std::filesystem::path> inputs_in(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> inputs;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().filename() != "README.md") {
      inputs.push_back(entry.path());
    }
  }
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

std::string contents_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

/// Reads one input; it must parse (and keep the invariants) or throw PpmError.
void check_input(const std::filesystem::path& path) {
  INFO("input: " << path.string());
  const std::string bytes = contents_of(path);
  PpmReadOptions options;
  options.max_pixels = fuzz_max_pixels;
  try {
    const PpmReadResult result = read_ppm(bytes, path.filename().string(), options);
    const PpmRaster& raster = result.raster;
    CHECK(raster.samples.size() ==
          3 * static_cast<std::size_t>(raster.width) * static_cast<std::size_t>(raster.height));
    CHECK(result.image_count >= 1);
    CHECK(read_ppm(encode_ppm(raster, result.encoding), "round trip", options).raster == raster);
  } catch (const PpmError& error) {
    CHECK(error.offset() <= bytes.size());
    CHECK_FALSE(error.expected().empty());
    CHECK_FALSE(error.found().empty());
  }
}

void check_folder(const std::filesystem::path& folder, std::size_t minimum_inputs) {
  const std::vector<std::filesystem::path> inputs = inputs_in(folder);
  CHECK(inputs.size() >= minimum_inputs);
  for (const auto& path : inputs) {
    check_input(path);
  }
}

}  // namespace

TEST_CASE("ppm fuzz regressions: every caught input parses or throws PpmError", "[ppm][fuzz]") {
  check_folder(RAYLAB_FUZZ_REGRESSIONS_DIR, 1);
}

TEST_CASE("ppm fuzz corpus: every seed parses or throws PpmError", "[ppm][fuzz]") {
  check_folder(RAYLAB_FUZZ_CORPUS_DIR, 5);
}

}  // namespace raylab
