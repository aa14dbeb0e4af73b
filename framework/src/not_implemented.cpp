#include "raylab/not_implemented.h"

#include <cstring>
#include <utility>

namespace raylab {

std::string lecture_title(const char* lecture) {
  if (std::strcmp(lecture, "more-geometry") == 0) {
    return "More Geometry for Graphics";
  }
  return lecture;
}

std::string describe(const Slides& slides) {
  const std::string range = slides.first == slides.last
                                ? "slide " + std::to_string(slides.first)
                                : "slides " + std::to_string(slides.first) + "\u2013" +
                                      std::to_string(slides.last);
  return range + " of the lecture \"" + lecture_title(slides.lecture) + "\"";
}

NotImplemented::NotImplemented(std::string function, std::string student_file,
                               const Slides& slides)
    : std::logic_error(function + " is not implemented yet: write it in " + student_file + " (" +
                       describe(slides) + ")"),
      function_(std::move(function)),
      student_file_(std::move(student_file)),
      slides_(slides) {}

}  // namespace raylab
