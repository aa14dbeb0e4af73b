#include "raylab/file_io.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

#include "raylab/image_error.h"

namespace raylab {
namespace {

std::string reason(const std::error_code& error) { return error.message(); }

}  // namespace

std::string read_file(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  const std::string name = path.string();
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error) {
    throw ImageFileError(name, "cannot open: " + reason(error));
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw ImageFileError(name, "cannot open: not a regular file");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) {
    throw ImageFileError(name, "cannot read its size: " + reason(error));
  }
  if (size > max_bytes) {
    throw ImageFileError(name, "is " + std::to_string(size) + " bytes, more than the limit of " +
                                   std::to_string(max_bytes) + " bytes");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ImageFileError(name, std::string("cannot open: ") + std::strerror(errno));
  }
  std::string contents(static_cast<std::size_t>(size), '\0');
  in.read(contents.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) {
    throw ImageFileError(name, "could not read all " + std::to_string(size) + " bytes");
  }
  return contents;
}

std::filesystem::path temporary_sibling(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path temporary = path;
  temporary.replace_filename("." + path.stem().string() + ".tmp-" + std::to_string(::getpid()) +
                             "-" + std::to_string(counter++) + path.extension().string());
  return temporary;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  const std::string name = path.string();
  const std::filesystem::path temporary = temporary_sibling(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw ImageFileError(name, std::string("cannot write: ") + std::strerror(errno));
    }
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      const std::string why = std::strerror(errno);
      out.close();
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw ImageFileError(name, "cannot write: " + why);
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw ImageFileError(name, "cannot write: " + reason(error));
  }
}

}  // namespace raylab
