#include "raylab/file_io.h"

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "raylab/image_error.h"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path folder = fs::current_path() / "file_io" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

}  // namespace

TEST_CASE("read_file returns the bytes, binary, with NUL and CR intact", "[file_io]") {
  const fs::path folder = scratch("read");
  const std::string bytes("a\r\n\0b", 5);
  std::ofstream(folder / "f.bin", std::ios::binary) << bytes;
  CHECK(raylab::read_file(folder / "f.bin", 100) == bytes);
}

TEST_CASE("read_file refuses a missing file, a folder and a file over the cap", "[file_io]") {
  const fs::path folder = scratch("refuse");
  std::ofstream(folder / "big.bin", std::ios::binary) << std::string(101, 'x');
  CHECK_THROWS_WITH(raylab::read_file(folder / "missing.ppm", 100),
                    Catch::Contains("missing.ppm") && Catch::Contains("no such file", Catch::CaseSensitive::No));
  CHECK_THROWS_WITH(raylab::read_file(folder, 100), Catch::Contains("not a regular file"));
  CHECK_THROWS_WITH(raylab::read_file(folder / "big.bin", 100),
                    Catch::Contains("101 bytes") && Catch::Contains("limit of 100"));
}

TEST_CASE("write_file_atomically replaces the file whole and leaves no temporary behind", "[file_io]") {
  const fs::path folder = scratch("write");
  raylab::write_file_atomically(folder / "out.txt", "old");
  raylab::write_file_atomically(folder / "out.txt", "new contents");
  CHECK(raylab::read_file(folder / "out.txt", 100) == "new contents");
  CHECK(std::distance(fs::directory_iterator(folder), fs::directory_iterator()) == 1);
}

TEST_CASE("write_file_atomically into a missing folder fails and names the file", "[file_io]") {
  const fs::path folder = scratch("nofolder");
  CHECK_THROWS_AS(raylab::write_file_atomically(folder / "no" / "out.txt", "x"), raylab::ImageFileError);
  CHECK_THROWS_WITH(raylab::write_file_atomically(folder / "no" / "out.txt", "x"),
                    Catch::Contains("out.txt"));
}

TEST_CASE("temporary_sibling keeps the folder and the extension and never repeats", "[file_io]") {
  const fs::path a = raylab::temporary_sibling("dir/out.png");
  const fs::path b = raylab::temporary_sibling("dir/out.png");
  CHECK(a.parent_path() == fs::path("dir"));
  CHECK(a.extension() == ".png");
  CHECK(a != b);
}
