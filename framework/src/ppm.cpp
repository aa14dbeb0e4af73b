#include "raylab/ppm.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "raylab/file_io.h"

// The rules below follow netpbm's format pages (ppm(5), and pbm(5) for the plain format). Where
// libnetpbm is more lenient than its own specification (it skips whitespace between images and
// takes a comment right after the maxval) this reader follows the specification.

namespace raylab {
namespace {

/// The largest maxval the format allows: samples are at most two bytes.
constexpr std::uint32_t largest_maxval = 65535;
/// Maxvals up to this take one byte per sample in a raw raster; larger ones take two.
constexpr std::uint32_t largest_one_byte_maxval = 255;
/// The specification's limit on the length of a line of a plain raster.
constexpr std::size_t plain_line_limit = 70;
/// Samples per pixel: red, green, blue.
constexpr std::size_t channels = 3;
/// The largest width or height: the sizes are `int`s in PpmRaster and Image.
constexpr std::uint64_t largest_size = static_cast<std::uint64_t>(std::numeric_limits<int>::max());
/// A number longer than this is shown shortened in an error message.
constexpr std::size_t longest_shown_number = 20;

const char* const channel_names[channels] = {"red", "green", "blue"};

/// Whitespace as the specification defines it: blank, TAB, CR, LF (and nothing else).
bool is_whitespace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

bool is_digit(char c) { return c >= '0' && c <= '9'; }

/// Describes one byte for an error message: `'x'` when it is printable, else its hex value.
std::string describe_byte(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte > 0x20 && byte < 0x7f) {
    return std::string("'") + c + "'";
  }
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned>(byte));
  const std::string described = std::string("byte ") + hex;
  switch (c) {
    case ' ': return described + " (a space)";
    case '\t': return described + " (a tab)";
    case '\n': return described + " (a line feed)";
    case '\r': return described + " (a carriage return)";
    default: return described;
  }
}

/// "pixel (x, y)" for the sample with index \p sample_index in a raster \p width pixels wide.
std::string describe_sample_position(std::size_t sample_index, int width) {
  const std::size_t pixel = sample_index / channels;
  const std::size_t columns = static_cast<std::size_t>(width);
  return std::string("the ") + channel_names[sample_index % channels] + " sample of pixel (" +
         std::to_string(pixel % columns) + ", " + std::to_string(pixel / columns) + ")";
}

/// A decimal number as it appears in the file.
struct Number {
  std::uint64_t value = 0;  ///< its value, or something above every limit when it overflowed
  std::string_view text;    ///< its digits, for error messages
  std::size_t offset = 0;   ///< where its first digit is

  /// The digits, shortened when there are very many.
  std::string shown() const {
    if (text.size() <= longest_shown_number) {
      return std::string(text);
    }
    return std::string(text.substr(0, longest_shown_number)) + "... (" +
           std::to_string(text.size()) + " digits)";
  }
};

/// The header of one image.
struct Header {
  PpmEncoding encoding{};       ///< P6 or P3
  int width = 0;                ///< columns, at least 1
  int height = 0;               ///< rows, at least 1
  std::uint16_t maxval = 0;     ///< 1..65535
  std::size_t size_offset = 0;  ///< where the width begins, for the size-limit error
};

/**
 * \brief A read position in the bytes of a file, which knows the file's name and its offset, so
 * that every error it raises says where it happened and what was found there.
 */
class Cursor {
 public:
  Cursor(std::string_view bytes, const std::string& file) : bytes_(bytes), file_(file) {}

  /// The offset of the next byte, from 0.
  std::size_t offset() const { return offset_; }
  /// True when every byte has been read.
  bool at_end() const { return offset_ >= bytes_.size(); }
  /// How many bytes are left.
  std::size_t remaining() const { return bytes_.size() - offset_; }
  /// The next byte; only when not at_end().
  char peek() const { return bytes_[offset_]; }
  /// Reads the next byte; only when not at_end().
  char next() { return bytes_[offset_++]; }
  /// True when the bytes at the offset are \p prefix.
  bool starts_with(std::string_view prefix) const {
    return bytes_.substr(offset_, prefix.size()) == prefix;
  }
  /// Reads up to \p count bytes (fewer at the end of the file).
  std::string_view take(std::size_t count) {
    const std::string_view taken = bytes_.substr(offset_, count);
    offset_ += taken.size();
    return taken;
  }

  /// What is at the current offset, for an error message.
  std::string describe_here() const { return at_end() ? "end of file" : describe_byte(peek()); }

  /// Throws a PpmError at the current offset, describing what is there.
  [[noreturn]] void fail(const std::string& expected) const { fail(expected, describe_here()); }
  /// Throws a PpmError at the current offset.
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    fail_at(offset_, expected, found);
  }
  /// Throws a PpmError at \p offset.
  [[noreturn]] void fail_at(std::size_t offset, const std::string& expected,
                            const std::string& found) const {
    throw PpmError(file_, offset, expected, found);
  }

  /// Skips blanks, TABs, CRs and LFs; returns how many.
  std::size_t skip_whitespace() {
    const std::size_t start = offset_;
    while (!at_end() && is_whitespace(peek())) {
      ++offset_;
    }
    return offset_ - start;
  }

  /// Skips whitespace and comments (`#` up to the next CR or LF), as libnetpbm's pm_getc does in
  /// a header: a comment counts as whitespace. Returns how many bytes were skipped.
  std::size_t skip_header_whitespace() {
    const std::size_t start = offset_;
    while (!at_end()) {
      if (is_whitespace(peek())) {
        ++offset_;
      } else if (peek() == '#') {
        while (!at_end() && peek() != '\n' && peek() != '\r') {
          ++offset_;
        }
      } else {
        break;
      }
    }
    return offset_ - start;
  }

  /// Reads a decimal number at the current offset (which must hold a digit). The value
  /// saturates instead of overflowing, so a limit check still sees it as too big.
  std::optional<Number> read_number() {
    if (at_end() || !is_digit(peek())) {
      return std::nullopt;
    }
    Number number;
    number.offset = offset_;
    constexpr std::uint64_t saturated = std::numeric_limits<std::uint64_t>::max() / 10 - 9;
    while (!at_end() && is_digit(peek())) {
      const auto digit = static_cast<std::uint64_t>(next() - '0');
      number.value = number.value >= saturated ? saturated : number.value * 10 + digit;
    }
    number.text = bytes_.substr(number.offset, offset_ - number.offset);
    return number;
  }

 private:
  std::string_view bytes_;
  const std::string& file_;
  std::size_t offset_ = 0;
};

// --- The header ----------------------------------------------------------------------------------

/// What a magic number other than P3 or P6 is, for the error message.
std::string describe_other_magic(std::string_view magic) {
  if (magic.size() == 2 && magic[0] == 'P') {
    switch (magic[1]) {
      case '1': return "'P1' (a plain PBM bitmap, which raylab does not read)";
      case '4': return "'P4' (a raw PBM bitmap, which raylab does not read)";
      case '2': return "'P2' (a plain PGM grayscale image, which raylab does not read)";
      case '5': return "'P5' (a raw PGM grayscale image, which raylab does not read)";
      case '7': return "'P7' (a PAM image, which raylab does not read)";
      default: break;
    }
  }
  if (magic.substr(0, 2) == "\x89P") {
    return "byte 0x89 (this looks like a PNG file, not a PPM file)";
  }
  return magic.empty() ? "end of file" : describe_byte(magic[0]);
}

/// Reads the two-byte magic number: P6 or P3, anything else is refused with what it is.
PpmEncoding read_magic(Cursor& cursor) {
  const std::string expected = "the magic number 'P6' or 'P3' of a PPM image";
  const std::size_t start = cursor.offset();
  const std::string_view magic = cursor.take(2);
  if (magic == "P6") {
    return PpmEncoding::binary;
  }
  if (magic == "P3") {
    return PpmEncoding::plain;
  }
  if (magic.size() == 2 && magic[0] == 'P' && magic[1] >= '1' && magic[1] <= '7') {
    cursor.fail_at(start, expected, describe_other_magic(magic));
  }
  // Point at the first byte that is wrong.
  if (magic.empty() || magic[0] != 'P') {
    cursor.fail_at(start, expected, describe_other_magic(magic));
  }
  cursor.fail_at(start + 1, expected,
                 magic.size() < 2 ? std::string("end of file") : describe_byte(magic[1]));
}

/// Reads one header number, after at least one whitespace byte or comment.
Number read_header_number(Cursor& cursor, const std::string& what) {
  cursor.skip_header_whitespace();
  const std::optional<Number> number = cursor.read_number();
  if (!number) {
    cursor.fail(what + " (a decimal number)");
  }
  return *number;
}

/// Reads the width or the height: 1 to the largest int.
int read_size(Cursor& cursor, const std::string& what) {
  const Number number = read_header_number(cursor, what);
  if (number.value < 1) {
    cursor.fail_at(number.offset, what + " of at least 1", number.shown());
  }
  if (number.value > largest_size) {
    cursor.fail_at(number.offset, what + " of at most " + std::to_string(largest_size),
                   number.shown());
  }
  return static_cast<int>(number.value);
}

/// Reads the maxval: 1 to 65535.
std::uint16_t read_maxval(Cursor& cursor) {
  const Number number = read_header_number(cursor, "the maxval");
  if (number.value < 1 || number.value > largest_maxval) {
    cursor.fail_at(number.offset, "the maxval, 1 to " + std::to_string(largest_maxval),
                   number.shown());
  }
  return static_cast<std::uint16_t>(number.value);
}

/// Refuses an image larger than the limit, before anything is allocated for it.
void check_pixel_count(const Cursor& cursor, const Header& header, std::size_t max_pixels) {
  const std::uint64_t pixels =
      static_cast<std::uint64_t>(header.width) * static_cast<std::uint64_t>(header.height);
  if (pixels > max_pixels) {
    cursor.fail_at(header.size_offset,
                   "an image of at most " + std::to_string(max_pixels) + " pixels",
                   std::to_string(header.width) + " x " + std::to_string(header.height) + " = " +
                       std::to_string(pixels) + " pixels");
  }
}

/// Reads a header up to and including the one whitespace byte before the raster.
Header read_header(Cursor& cursor, const PpmReadOptions& options) {
  Header header;
  header.encoding = read_magic(cursor);
  if (!cursor.at_end() && !is_whitespace(cursor.peek()) && cursor.peek() != '#') {
    cursor.fail("whitespace after the magic number");
  }
  cursor.skip_header_whitespace();
  header.size_offset = cursor.offset();
  header.width = read_size(cursor, "the width");
  header.height = read_size(cursor, "the height");
  header.maxval = read_maxval(cursor);
  // The specification: exactly one whitespace byte, then the raster. (Comments are allowed only
  // before the maxval.)
  if (cursor.at_end() || !is_whitespace(cursor.peek())) {
    cursor.fail("one whitespace byte after the maxval");
  }
  cursor.next();
  check_pixel_count(cursor, header, options.max_pixels);
  return header;
}

// --- The raster ----------------------------------------------------------------------------------

/// 3 × width × height; fits a size_t because the pixel count has passed the limit.
std::size_t sample_count(const Header& header) {
  return static_cast<std::size_t>(header.width) * static_cast<std::size_t>(header.height) *
         channels;
}

/// Refuses sample \p sample_index, whose text is \p value, for being above the maxval.
void fail_above_maxval(const Cursor& cursor, std::size_t offset, const Header& header,
                       std::size_t sample_index, const std::string& value) {
  cursor.fail_at(offset, "a sample of at most the maxval " + std::to_string(header.maxval),
                 value + " as " + describe_sample_position(sample_index, header.width));
}

/// Refuses a raw raster that the rest of the file is too short to hold, before allocating it.
void check_raw_raster_fits(const Cursor& cursor, const Header& header, std::size_t sample_bytes) {
  const std::size_t samples = sample_count(header);
  const std::size_t available_samples = cursor.remaining() / sample_bytes;
  if (available_samples >= samples) {
    return;
  }
  // Only a max_pixels far beyond any real image could make the byte count overflow.
  const bool overflows = samples > std::numeric_limits<std::size_t>::max() / sample_bytes;
  const std::string raster_bytes =
      overflows ? "more than " + std::to_string(std::numeric_limits<std::size_t>::max())
                : std::to_string(samples * sample_bytes);
  cursor.fail_at(cursor.offset() + cursor.remaining(),
                 raster_bytes + " bytes of raster (" +
                     std::to_string(header.width) + " x " + std::to_string(header.height) +
                     " pixels, 3 samples of " + std::to_string(sample_bytes) + " byte" +
                     (sample_bytes == 1 ? "" : "s") + " each)",
                 "end of file after " + std::to_string(cursor.remaining()) + " bytes, in " +
                     describe_sample_position(available_samples, header.width));
}

/// Reads a P6 raster: 1 byte per sample up to maxval 255, else 2, most significant first.
std::vector<std::uint16_t> read_raw_raster(Cursor& cursor, const Header& header) {
  const std::size_t sample_bytes = header.maxval > largest_one_byte_maxval ? 2 : 1;
  check_raw_raster_fits(cursor, header, sample_bytes);
  const std::size_t samples = sample_count(header);
  std::vector<std::uint16_t> raster(samples);
  for (std::size_t i = 0; i < samples; ++i) {
    const std::size_t offset = cursor.offset();
    unsigned value = static_cast<unsigned char>(cursor.next());
    if (sample_bytes == 2) {
      value = (value << 8) | static_cast<unsigned char>(cursor.next());
    }
    if (value > header.maxval) {
      fail_above_maxval(cursor, offset, header, i, std::to_string(value));
    }
    raster[i] = static_cast<std::uint16_t>(value);
  }
  return raster;
}

/// Reads a P3 raster: decimal samples separated by whitespace (no comments).
std::vector<std::uint16_t> read_plain_raster(Cursor& cursor, const Header& header) {
  const std::size_t samples = sample_count(header);
  std::vector<std::uint16_t> raster;
  // Every sample takes at least two bytes (a digit and a separator), so this never reserves
  // more than the file could fill.
  raster.reserve(std::min(samples, cursor.remaining() / 2 + 1));
  for (std::size_t i = 0; i < samples; ++i) {
    cursor.skip_whitespace();
    const std::optional<Number> number = cursor.read_number();
    if (!number) {
      const std::string expected =
          describe_sample_position(i, header.width) + " (a decimal number)";
      if (!cursor.at_end() && cursor.peek() == '#') {
        cursor.fail(expected, "'#' (comments are allowed only in the header)");
      }
      cursor.fail(expected);
    }
    if (number->value > header.maxval) {
      fail_above_maxval(cursor, number->offset, header, i, number->shown());
    }
    raster.push_back(static_cast<std::uint16_t>(number->value));
  }
  return raster;
}

// --- The file ------------------------------------------------------------------------------------

/// Reads one image (header and raster) at the cursor.
std::pair<PpmRaster, PpmEncoding> read_image(Cursor& cursor, const PpmReadOptions& options) {
  const Header header = read_header(cursor, options);
  PpmRaster raster;
  raster.width = header.width;
  raster.height = header.height;
  raster.maxval = header.maxval;
  raster.samples = header.encoding == PpmEncoding::binary ? read_raw_raster(cursor, header)
                                                          : read_plain_raster(cursor, header);
  return {std::move(raster), header.encoding};
}

/// After a plain raster: only whitespace up to the end of the file.
void check_plain_ending(Cursor& cursor) {
  cursor.skip_whitespace();
  if (!cursor.at_end()) {
    cursor.fail("only whitespace after the last sample (a plain PPM file holds one image)");
  }
}

/// After a raw raster: the end of the file, or true when another raw image follows.
bool another_raw_image_follows(const Cursor& cursor) {
  if (cursor.at_end()) {
    return false;
  }
  if (cursor.starts_with("P6")) {
    return true;
  }
  const std::string expected = "the end of the file, or another image starting with 'P6'";
  if (cursor.starts_with("P3")) {
    cursor.fail(expected, "'P3' (a plain PPM image cannot follow another image)");
  }
  cursor.fail(expected);
}

}  // namespace

PpmReadResult read_ppm(std::string_view bytes, const std::string& file,
                       const PpmReadOptions& options) {
  Cursor cursor(bytes, file);
  PpmReadResult result;
  bool more = true;
  while (more) {
    auto [raster, encoding] = read_image(cursor, options);
    if (result.image_count == options.image_index) {
      result.raster = std::move(raster);
      result.encoding = encoding;
    }
    ++result.image_count;
    if (encoding == PpmEncoding::plain) {
      check_plain_ending(cursor);
      more = false;
    } else {
      more = another_raw_image_follows(cursor);
    }
  }
  if (options.image_index >= result.image_count) {
    cursor.fail("image " + std::to_string(options.image_index) + " (counting from 0)",
                "end of file after " + std::to_string(result.image_count) +
                    (result.image_count == 1 ? " image" : " images"));
  }
  return result;
}

PpmReadResult read_ppm_file(const std::filesystem::path& path, const PpmReadOptions& options) {
  return read_ppm(read_file(path, options.max_file_bytes), path.string(), options);
}

// --- Writing -------------------------------------------------------------------------------------

namespace {

/// Throws std::invalid_argument unless \p raster is a consistent image.
void validate(const PpmRaster& raster) {
  if (raster.width < 1 || raster.height < 1) {
    throw std::invalid_argument("PPM raster size " + std::to_string(raster.width) + " x " +
                                std::to_string(raster.height) +
                                " is invalid: both must be at least 1");
  }
  if (raster.maxval < 1) {
    throw std::invalid_argument("PPM raster maxval 0 is invalid: it must be 1 to 65535");
  }
  const std::size_t expected = static_cast<std::size_t>(raster.width) *
                               static_cast<std::size_t>(raster.height) * channels;
  if (raster.samples.size() != expected) {
    throw std::invalid_argument("PPM raster of " + std::to_string(raster.width) + " x " +
                                std::to_string(raster.height) + " pixels has " +
                                std::to_string(raster.samples.size()) + " samples instead of " +
                                std::to_string(expected));
  }
  for (std::size_t i = 0; i < raster.samples.size(); ++i) {
    if (raster.samples[i] > raster.maxval) {
      throw std::invalid_argument("PPM raster sample " + std::to_string(raster.samples[i]) +
                                  " (" + describe_sample_position(i, raster.width) +
                                  ") is above the maxval " + std::to_string(raster.maxval));
    }
  }
}

/// `P6\n<width> <height>\n<maxval>\n` (or P3).
std::string header_text(const PpmRaster& raster, PpmEncoding encoding) {
  return std::string(encoding == PpmEncoding::binary ? "P6" : "P3") + "\n" +
         std::to_string(raster.width) + " " + std::to_string(raster.height) + "\n" +
         std::to_string(raster.maxval) + "\n";
}

/// Appends the samples as bytes, two per sample (most significant first) above maxval 255.
void append_raw_samples(std::string& out, const PpmRaster& raster) {
  const bool two_bytes = raster.maxval > largest_one_byte_maxval;
  out.reserve(out.size() + raster.samples.size() * (two_bytes ? 2 : 1));
  for (const std::uint16_t sample : raster.samples) {
    if (two_bytes) {
      out.push_back(static_cast<char>(sample >> 8));
    }
    out.push_back(static_cast<char>(sample & 0xff));
  }
}

/// Each image row starts a new line; a line is wrapped before it would pass the limit.
void append_plain_samples(std::string& out, const PpmRaster& raster) {
  const std::size_t row_samples = static_cast<std::size_t>(raster.width) * channels;
  std::size_t line_length = 0;
  for (std::size_t i = 0; i < raster.samples.size(); ++i) {
    const std::string number = std::to_string(raster.samples[i]);
    if (line_length > 0 && (i % row_samples == 0 ||
                            line_length + 1 + number.size() > plain_line_limit)) {
      out.push_back('\n');
      line_length = 0;
    }
    if (line_length > 0) {
      out.push_back(' ');
      ++line_length;
    }
    out += number;
    line_length += number.size();
  }
  out.push_back('\n');
}

/// Throws std::invalid_argument unless 1 ≤ maxval and sample ≤ maxval.
void check_rescale_arguments(std::uint16_t sample, std::uint16_t maxval) {
  if (maxval < 1 || sample > maxval) {
    throw std::invalid_argument("rescale_to_8_bit: sample " + std::to_string(sample) +
                                " with maxval " + std::to_string(maxval) +
                                " is invalid: maxval must be at least 1 and the sample at most "
                                "maxval");
  }
}

}  // namespace

std::string encode_ppm(const PpmRaster& raster, PpmEncoding encoding) {
  validate(raster);
  std::string out = header_text(raster, encoding);
  if (encoding == PpmEncoding::binary) {
    append_raw_samples(out, raster);
  } else {
    append_plain_samples(out, raster);
  }
  return out;
}

void write_ppm_file(const std::filesystem::path& path, const PpmRaster& raster,
                    PpmEncoding encoding) {
  write_file_atomically(path, encode_ppm(raster, encoding));
}

std::uint8_t rescale_to_8_bit(std::uint16_t sample, std::uint16_t maxval) {
  check_rescale_arguments(sample, maxval);
  const std::uint32_t scaled = (std::uint32_t{sample} * 255u + maxval / 2u) / maxval;
  return static_cast<std::uint8_t>(scaled);
}

Image image_from_raster(const PpmRaster& raster) {
  validate(raster);
  Image image(raster.width, raster.height);
  std::size_t i = 0;
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x, i += channels) {
      image.at(x, y) = Pixel{rescale_to_8_bit(raster.samples[i], raster.maxval),
                             rescale_to_8_bit(raster.samples[i + 1], raster.maxval),
                             rescale_to_8_bit(raster.samples[i + 2], raster.maxval)};
    }
  }
  return image;
}

PpmRaster raster_from_image(const Image& image, int bit_depth) {
  /// 255 × 257 = 65535: widening by 257 maps 0..255 onto 0..65535 exactly (v becomes vv in hex).
  constexpr std::uint16_t widening = 257;
  if (bit_depth != 8 && bit_depth != 16) {
    throw std::invalid_argument("PPM bit depth " + std::to_string(bit_depth) +
                                " is invalid: it must be 8 or 16");
  }
  if (image.width() < 1 || image.height() < 1) {
    throw std::invalid_argument("cannot make a PPM raster of an empty image");
  }
  PpmRaster raster;
  raster.width = image.width();
  raster.height = image.height();
  const bool wide = bit_depth == 16;
  raster.maxval = wide ? std::uint16_t{65535} : std::uint16_t{255};
  const std::uint16_t factor = wide ? widening : std::uint16_t{1};
  raster.samples.reserve(image.pixels().size() * channels);
  for (const Pixel& pixel : image.pixels()) {
    for (const std::uint8_t sample : {pixel.r, pixel.g, pixel.b}) {
      raster.samples.push_back(static_cast<std::uint16_t>(sample * factor));
    }
  }
  return raster;
}

}  // namespace raylab
