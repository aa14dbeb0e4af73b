#pragma once
/// \file
/// \brief Whole-file reading with a size cap, and atomic writing.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace raylab {

/**
 * \brief Reads a whole file in binary mode.
 * \param path
 *     the file.
 * \param max_bytes
 *     largest size accepted; checked before anything is read.
 * \throws ImageFileError when the file cannot be opened or read, is not a regular file, or is
 *     larger than \p max_bytes.
 */
std::string read_file(const std::filesystem::path& path, std::uintmax_t max_bytes);

/**
 * \brief Writes \p contents to \p path in binary mode, atomically.
 *
 * The bytes go to a temporary file in the same folder, which is then renamed over \p path; so
 * either the complete new file is there or the old one (if any) is left as it was. Nothing half
 * written is ever left behind, even when the disk is full.
 *
 * \throws ImageFileError naming the file and the reason.
 */
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

/**
 * \brief A temporary path next to \p path, for writers that cannot write to memory first.
 *
 * The name keeps \p path's extension (libraries choose a format by it) and holds the process id
 * and a counter, so concurrent writers never collide.
 */
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

}  // namespace raylab
