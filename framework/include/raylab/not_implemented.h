#pragma once
/// \file
/// \brief NotImplemented: what a stub throws, so that an empty body is never a silent wrong answer.

#include <stdexcept>
#include <string>

namespace raylab {

/// A range of slides of one lecture, as stubs and docs cite them.
struct Slides {
  const char* lecture;  ///< the lecture's short name, e.g. "more-geometry"
  int first;            ///< the first slide that explains the function
  int last;             ///< the last one (equal to \ref first for a single slide)
};

/// The lecture "More Geometry for Graphics" (the course's lecture 2), slides \p first to \p last.
constexpr Slides more_geometry(int first, int last) { return {"more-geometry", first, last}; }

/// A lecture's title, from its short name; the short name itself when it is unknown.
std::string lecture_title(const char* lecture);

/// "slides 3–4 of the lecture "More Geometry for Graphics"" (or "slide 8 of ...").
std::string describe(const Slides& slides);

/**
 * \brief Thrown by every stub a student has not written yet.
 *
 * The message names the function, the file to write it in and the slides that explain it, e.g.
 * `dot(Vector, Vector) is not implemented yet: write it in assignments/a1-vectors/vector.cpp
 * (slides 3–4 of the lecture "More Geometry for Graphics")`. The renderer and the grader catch
 * it and report "needs dot(Vector, Vector), not implemented" instead of crashing.
 */
class NotImplemented : public std::logic_error {
 public:
  /**
   * \param function
   *     the function as a student would recognise it, e.g. "Sphere::intersect".
   * \param student_file
   *     where the student writes it, from the top of the tree.
   * \param slides
   *     the slides that explain it.
   */
  NotImplemented(std::string function, std::string student_file, const Slides& slides);

  /// The function that is not implemented.
  const std::string& function() const { return function_; }
  /// The file a student writes it in.
  const std::string& student_file() const { return student_file_; }
  /// The slides that explain it.
  const Slides& slides() const { return slides_; }

 private:
  std::string function_;
  std::string student_file_;
  Slides slides_;
};

}  // namespace raylab
