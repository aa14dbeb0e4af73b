#pragma once
/// \file
/// \brief ImageFileError: the one exception type for an image file that cannot be read or written.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace raylab {

/**
 * \brief An image file could not be read or written. The message names the file and says what is
 * wrong; \ref PpmError adds the byte offset.
 */
class ImageFileError : public std::runtime_error {
 public:
  /**
   * \param file
   *     the file's name as the user gave it (or a label such as "<memory>").
   * \param problem
   *     what is wrong, as a sentence a user can act on.
   */
  ImageFileError(std::string file, const std::string& problem)
      : std::runtime_error(file + ": " + problem), file_(std::move(file)) {}

  /// The file the error is about.
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

/**
 * \brief A PPM file breaks the netpbm specification at a known byte.
 *
 * The message reads `FILE: byte OFFSET: expected EXPECTED, found FOUND`, for example
 * `sky.ppm: byte 3: expected the width (a decimal number), found '-'`.
 */
class PpmError : public ImageFileError {
 public:
  /**
   * \param file
   *     the file's name.
   * \param offset
   *     the byte offset (from 0) where the problem was found.
   * \param expected
   *     what the specification requires there.
   * \param found
   *     what the file holds there, already quoted or described.
   */
  PpmError(std::string file, std::size_t offset, const std::string& expected,
           const std::string& found)
      : ImageFileError(std::move(file), "byte " + std::to_string(offset) + ": expected " +
                                            expected + ", found " + found),
        offset_(offset),
        expected_(expected),
        found_(found) {}

  /// Byte offset (from 0) of the problem.
  std::size_t offset() const { return offset_; }
  /// What the specification requires at the offset.
  const std::string& expected() const { return expected_; }
  /// What the file holds at the offset.
  const std::string& found() const { return found_; }

 private:
  std::size_t offset_;
  std::string expected_;
  std::string found_;
};

}  // namespace raylab
