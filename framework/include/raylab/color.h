#pragma once
/// \file
/// \brief Color: a floating-point RGB triple, with only the operators a ray tracer needs.

namespace raylab {

/**
 * \brief A colour as red, green and blue in `float`, nominally in 0..1 (lecture slides 11–12).
 *
 * Colours are what shading computes; they become \ref Pixel "Pixels" only when an image is
 * written (see \ref to_pixel). The type is `float` on purpose: colours need no more precision,
 * and keeping them apart from the `double` geometry types means a Color can never be passed where
 * a Vector or Point is expected.
 *
 * Only four operators exist: Color + Color, Color − Color, Color × Color (channel by channel, e.g.
 * light colour times surface colour) and Color × scalar (either order). Slide 12's advice is that
 * an operator you leave out is one you cannot misuse, so there is no division, no Color + scalar,
 * no negation and no comparison; framework/src/color_test.cpp checks that they stay missing.
 * Values outside 0..1 are allowed while shading; the conversion to a Pixel clamps them.
 */
struct Color {
  float r = 0.0f;  ///< red, nominally in 0..1
  float g = 0.0f;  ///< green, nominally in 0..1
  float b = 0.0f;  ///< blue, nominally in 0..1
};

/// Channel-by-channel sum, e.g. light arriving from two sources.
constexpr Color operator+(const Color& a, const Color& b) { return {a.r + b.r, a.g + b.g, a.b + b.b}; }

/// Channel-by-channel difference, e.g. how far one colour is from another.
constexpr Color operator-(const Color& a, const Color& b) { return {a.r - b.r, a.g - b.g, a.b - b.b}; }

/// Channel-by-channel product, e.g. a light's colour filtered by a surface's colour.
constexpr Color operator*(const Color& a, const Color& b) { return {a.r * b.r, a.g * b.g, a.b * b.b}; }

/// Every channel scaled by \p s, e.g. a colour dimmed by a cosine factor.
constexpr Color operator*(const Color& c, float s) { return {c.r * s, c.g * s, c.b * s}; }

/// Every channel scaled by \p s; the same as `c * s`.
constexpr Color operator*(float s, const Color& c) { return c * s; }

}  // namespace raylab
