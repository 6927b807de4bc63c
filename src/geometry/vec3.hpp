// A minimal 3-vector for set-up code (the engine itself works on structure-of-arrays).
#pragma once

#include <cmath>

namespace hvisim {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }

// Rotation by `angle_rad` about the y axis (tilts +z towards +x).
inline Vec3 rotate_about_y(Vec3 a, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * a.x + s * a.z, a.y, -s * a.x + c * a.z};
}

}  // namespace hvisim
