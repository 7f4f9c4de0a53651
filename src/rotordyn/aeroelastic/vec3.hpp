// A plain 3-vector of the rotating blade frame for the elastic rotor's load sums (force
// summation in elastic_rotor.cpp and spanwise_loads.cpp): allocation-free, no aliasing rules.
#pragma once

namespace rotordyn::aeroelastic::detail {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

}  // namespace rotordyn::aeroelastic::detail
