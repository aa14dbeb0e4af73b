// netpbm as the independent oracle for the PPM reader and writer: files that netpbm's own tools
// write are read by read_ppm and compared, sample by sample, with what `pamtable` prints for the
// same file; every file our writer makes must pass `pamvalidate` and read back in netpbm with the
// same samples. The tools are found on PATH (CMake checked they exist, see
// cmake/RaylabDependencies.cmake). Scratch files go to the working directory.

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "raylab/ppm.h"

namespace raylab {
namespace {

using Samples = std::vector<std::uint16_t>;

/// Runs a shell command; returns its exit status (or -1 when it did not exit normally).
int run(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Runs a netpbm command that must succeed (its messages go to the test's output).
void netpbm(const std::string& command) {
  INFO("command: " << command);
  REQUIRE(run(command) == 0);
}

/// Runs a command and returns what it prints on standard output.
std::string capture(const std::string& command) {
  INFO("command: " << command);
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  REQUIRE(pipe);
  std::string output;
  char buffer[4096];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0) {
    output.append(buffer, count);
  }
  REQUIRE(pclose(pipe.release()) == 0);
  return output;
}

/// The samples of the first image in \p file as `pamtable` prints them: one row per line,
/// pixels separated by '|', samples by blanks.
Samples pamtable_samples(const std::string& file) {
  std::string table = capture("pamtable " + file);
  for (char& c : table) {
    if (c == '|') {
      c = ' ';
    }
  }
  std::istringstream in(table);
  Samples samples;
  unsigned value = 0;
  while (in >> value) {
    samples.push_back(static_cast<std::uint16_t>(value));
  }
  return samples;
}

/// Width, height and maxval of the first image in a file, as `pamfile -machine` prints them.
struct NetpbmInfo {
  int width = 0;
  int height = 0;
  unsigned maxval = 0;
};

NetpbmInfo pamfile_info(const std::string& file) {
  // "FILE: PPM RAW WIDTH HEIGHT DEPTH MAXVAL RGB"
  std::istringstream in(capture("pamfile -machine " + file));
  std::string name, format, kind;
  int depth = 0;
  NetpbmInfo info;
  in >> name >> format >> kind >> info.width >> info.height >> depth >> info.maxval;
  REQUIRE(in);
  return info;
}

/// How many images `pamfile -count` says \p file holds ("FILE: N images").
std::size_t pamfile_count(const std::string& file) {
  std::istringstream in(capture("pamfile -count " + file));
  std::string name;
  std::size_t count = 0;
  in >> name >> count;
  REQUIRE(in);
  return count;
}

/// Checks that our reader and netpbm agree on every sample, the size and the maxval of \p file.
void check_reads_like_netpbm(const std::string& file) {
  INFO("file: " << file);
  const PpmRaster raster = read_ppm_file(file).raster;
  const NetpbmInfo info = pamfile_info(file);
  CHECK(raster.width == info.width);
  CHECK(raster.height == info.height);
  CHECK(raster.maxval == info.maxval);
  CHECK(raster.samples == pamtable_samples(file));
}

/// A noisy colour image made by netpbm alone: three pgmnoise planes joined by rgb3toppm.
void make_noise_ppm(const std::string& file, int width, int height, unsigned maxval) {
  const std::string size = " " + std::to_string(width) + " " + std::to_string(height);
  const std::string options = " -maxval=" + std::to_string(maxval);
  for (const char* plane : {"r", "g", "b"}) {
    const int seed = plane[0];
    netpbm("pgmnoise -randomseed=" + std::to_string(seed) + options + size + " > " + file + "." +
           plane + ".pgm");
  }
  netpbm("rgb3toppm " + file + ".r.pgm " + file + ".g.pgm " + file + ".b.pgm > " + file);
}

/// A raster we write, whose samples run through many values, 0 and maxval included.
PpmRaster ramp(int width, int height, std::uint16_t maxval) {
  PpmRaster raster;
  raster.width = width;
  raster.height = height;
  raster.maxval = maxval;
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3;
  for (std::size_t i = 0; i < count; ++i) {
    raster.samples.push_back(static_cast<std::uint16_t>((i * 40503) % (std::size_t{maxval} + 1)));
  }
  raster.samples.back() = maxval;
  return raster;
}

std::string read_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

std::size_t longest_line(const std::string& text) {
  std::size_t longest = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      end = text.size();
    }
    longest = std::max(longest, end - start);
    start = end + 1;
  }
  return longest;
}

}  // namespace

// --- netpbm writes, we read ------------------------------------------------------------------

TEST_CASE("netpbm: read_ppm reads what ppmmake writes", "[ppm][netpbm]") {
  netpbm("ppmmake rgb:ff/80/01 37 5 > ppmmake_37x5.ppm");
  check_reads_like_netpbm("ppmmake_37x5.ppm");
  netpbm("ppmmake rgb:00/7f/ff 1 1 > ppmmake_1x1.ppm");
  check_reads_like_netpbm("ppmmake_1x1.ppm");
}

TEST_CASE("netpbm: read_ppm reads a noisy 8-bit P6 pixel by pixel", "[ppm][netpbm]") {
  make_noise_ppm("noise8.ppm", 37, 5, 255);
  check_reads_like_netpbm("noise8.ppm");
}

TEST_CASE("netpbm: read_ppm reads a noisy 16-bit P6, samples above 32767 included",
          "[ppm][netpbm]") {
  // OpenImageIO 2.4 is off by one on exactly these samples (see ppm.h).
  make_noise_ppm("noise16.ppm", 23, 7, 65535);
  check_reads_like_netpbm("noise16.ppm");
  const Samples samples = read_ppm_file("noise16.ppm").raster.samples;
  CHECK(std::count_if(samples.begin(), samples.end(), [](std::uint16_t s) { return s > 32767; }) >
        0);
}

TEST_CASE("netpbm: read_ppm reads pnmtoplainpnm's P3", "[ppm][netpbm]") {
  make_noise_ppm("plain_source.ppm", 37, 5, 255);
  netpbm("pnmtoplainpnm plain_source.ppm > plain.ppm");
  const PpmReadResult result = read_ppm_file("plain.ppm");
  CHECK(result.encoding == PpmEncoding::plain);
  CHECK(result.raster.samples == pamtable_samples("plain_source.ppm"));
  make_noise_ppm("plain_source16.ppm", 5, 3, 65535);
  netpbm("pnmtoplainpnm plain_source16.ppm > plain16.ppm");
  CHECK(read_ppm_file("plain16.ppm").raster.samples == pamtable_samples("plain_source16.ppm"));
}

TEST_CASE("netpbm: read_ppm reads pamdepth's maxvals, one and two bytes per sample",
          "[ppm][netpbm]") {
  make_noise_ppm("depth_source.ppm", 11, 3, 255);
  for (const int maxval : {1, 3, 254, 256, 1000, 65535}) {
    const std::string file = "depth_" + std::to_string(maxval) + ".ppm";
    netpbm("pamdepth " + std::to_string(maxval) + " depth_source.ppm > " + file);
    check_reads_like_netpbm(file);
  }
}

TEST_CASE("netpbm: read_ppm reads what pnmcat and pnmflip make", "[ppm][netpbm]") {
  make_noise_ppm("left.ppm", 4, 3, 255);
  make_noise_ppm("right.ppm", 5, 3, 255);
  netpbm("pnmcat -lr left.ppm right.ppm > cat_lr.ppm");
  check_reads_like_netpbm("cat_lr.ppm");
  netpbm("pnmcat -tb left.ppm left.ppm > cat_tb.ppm");
  check_reads_like_netpbm("cat_tb.ppm");
  netpbm("pnmflip -tb right.ppm > flip_tb.ppm");
  check_reads_like_netpbm("flip_tb.ppm");
  netpbm("pnmflip -r90 right.ppm > flip_r90.ppm");
  check_reads_like_netpbm("flip_r90.ppm");
}

TEST_CASE("netpbm: read_ppm counts and picks the images of a multi-image file",
          "[ppm][netpbm]") {
  make_noise_ppm("part0.ppm", 3, 2, 255);
  make_noise_ppm("part1.ppm", 1, 1, 65535);
  netpbm("ppmmake rgb:10/20/30 7 5 > part2.ppm");
  netpbm("cat part0.ppm part1.ppm part2.ppm > multi.ppm");
  REQUIRE(pamfile_count("multi.ppm") == 3);
  for (std::size_t index = 0; index < 3; ++index) {
    PpmReadOptions options;
    options.image_index = index;
    const PpmReadResult result = read_ppm_file("multi.ppm", options);
    CHECK(result.image_count == 3);
    CHECK(result.raster.samples == pamtable_samples("part" + std::to_string(index) + ".ppm"));
  }
}

// --- We write, netpbm reads ------------------------------------------------------------------

TEST_CASE("netpbm: every file write_ppm_file writes passes pamvalidate with the same samples",
          "[ppm][netpbm]") {
  for (const std::uint16_t maxval : std::vector<std::uint16_t>{1, 255, 1000, 65535}) {
    for (const auto& [width, height] : {std::pair{1, 1}, std::pair{37, 5}, std::pair{3, 40}}) {
      const PpmRaster raster = ramp(width, height, maxval);
      for (const PpmEncoding encoding : {PpmEncoding::binary, PpmEncoding::plain}) {
        const std::string file = std::string("ours_") +
                                 (encoding == PpmEncoding::binary ? "p6_" : "p3_") +
                                 std::to_string(maxval) + "_" + std::to_string(width) + "x" +
                                 std::to_string(height) + ".ppm";
        INFO("file: " << file);
        write_ppm_file(file, raster, encoding);
        CHECK(run("pamvalidate < " + file + " > /dev/null") == 0);
        const NetpbmInfo info = pamfile_info(file);
        CHECK(info.width == width);
        CHECK(info.height == height);
        CHECK(info.maxval == maxval);
        CHECK(pamtable_samples(file) == raster.samples);
        if (encoding == PpmEncoding::plain) {
          CHECK(longest_line(read_text(file)) <= 70);
        }
      }
    }
  }
}

TEST_CASE("netpbm: P3 and P6 convert into each other exactly, through netpbm and through us",
          "[ppm][netpbm]") {
  for (const std::uint16_t maxval : std::vector<std::uint16_t>{255, 65535}) {
    const PpmRaster raster = ramp(37, 5, maxval);
    const std::string suffix = std::to_string(maxval) + ".ppm";
    write_ppm_file("convert_p6_" + suffix, raster, PpmEncoding::binary);
    netpbm("pnmtoplainpnm convert_p6_" + suffix + " > convert_netpbm_p3_" + suffix);
    CHECK(read_ppm_file("convert_netpbm_p3_" + suffix).raster == raster);

    write_ppm_file("convert_p3_" + suffix, raster, PpmEncoding::plain);
    netpbm("ppmtoppm < convert_p3_" + suffix + " > convert_netpbm_p6_" + suffix);
    const PpmReadResult raw = read_ppm_file("convert_netpbm_p6_" + suffix);
    CHECK(raw.encoding == PpmEncoding::binary);
    CHECK(raw.raster == raster);
  }
}

TEST_CASE("netpbm: 8 and 16 bit convert into each other exactly, as pamdepth does",
          "[ppm][netpbm]") {
  make_noise_ppm("widen8.ppm", 9, 4, 255);
  const PpmRaster eight = read_ppm_file("widen8.ppm").raster;
  // Our widening to 16 bits is pamdepth's.
  netpbm("pamdepth 65535 widen8.ppm > widen16_netpbm.ppm");
  const PpmRaster sixteen = raster_from_image(image_from_raster(eight), 16);
  CHECK(read_ppm_file("widen16_netpbm.ppm").raster == sixteen);
  // And back: rescale_to_8_bit undoes it.
  CHECK(raster_from_image(image_from_raster(sixteen), 8) == eight);
}

TEST_CASE("netpbm: rescale_to_8_bit rounds as pamdepth 255 does", "[ppm][netpbm]") {
  for (const int maxval : {3, 1000, 65535}) {
    const std::string source = "rescale_source_" + std::to_string(maxval) + ".ppm";
    const std::string narrowed = "rescale_255_" + std::to_string(maxval) + ".ppm";
    make_noise_ppm(source, 16, 16, static_cast<unsigned>(maxval));
    netpbm("pamdepth 255 " + source + " > " + narrowed);
    INFO("maxval " << maxval);
    CHECK(raster_from_image(image_from_raster(read_ppm_file(source).raster)) ==
          read_ppm_file(narrowed).raster);
  }
}

// --- netpbm refuses what we refuse -----------------------------------------------------------

TEST_CASE("netpbm: files read_ppm refuses, netpbm refuses too", "[ppm][netpbm]") {
  // Where libnetpbm is lenient (whitespace after the last image, a comment right after the
  // maxval, width 0, and ppmtoppm takes PGM and PBM too) the specification decides; these are
  // the cases both reject.
  const std::vector<std::string> broken = {
      "P6 1 1 0\nabc",                        // maxval 0
      "P6 1 1 65536\nabcdef",                 // maxval above 65535
      std::string("P6 1 1 100\n\x00\x65\x00", 14),  // a sample above maxval
      "P6 2 2 255\nabcdefghi",                // a truncated raster
      "P6 1 1 65535\nabcde",                  // a truncated 16-bit raster
      "P3 1 1 255\n1 2 x\n",                  // garbage in a plain raster
      "P3 1 1 255\n1 2 256\n",                // a plain sample above maxval
  };
  for (std::size_t i = 0; i < broken.size(); ++i) {
    const std::string file = "broken_" + std::to_string(i) + ".ppm";
    {
      std::ofstream out(file, std::ios::binary);
      out << broken[i];
    }
    INFO("file: " << file);
    CHECK_THROWS_AS(read_ppm_file(file), PpmError);
    CHECK(run("ppmtoppm < " + file + " > /dev/null 2>&1") != 0);
  }
}

}  // namespace raylab
