// Assignment 1, the instructors' version: the point operations (lecture "More Geometry for
// Graphics", slides 3–6). The affine rules they follow are documented in raylab/point.h.

#include "raylab/point.h"

#include "raylab/vector.h"

namespace raylab {

Vector operator-(const Point& a, const Point& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

Point operator+(const Point& p, const Vector& v) { return {p.x + v.x, p.y + v.y, p.z + v.z}; }

Point operator-(const Point& p, const Vector& v) { return {p.x - v.x, p.y - v.y, p.z - v.z}; }

}  // namespace raylab
