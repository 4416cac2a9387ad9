// Small 3-vector used throughout the engine. Plain aggregate, all
// operations inline so the hot loops see through them.
//
// Vec3T<L> holds three lanes of type L: a double (Vec3, everywhere), or
// four spheres' values at once (__m256d, whose + - * / GCC's vector
// extensions provide lane by lane), so that a law written once over
// Vec3T<L> serves the scalar paths and the four-wide ones (core/lanes.hpp).
#pragma once

#include "core/lanes.hpp"

namespace finepack {

template <class L>
struct Vec3T {
  L x{};
  L y{};
  L z{};

  constexpr Vec3T& operator+=(const Vec3T& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  constexpr Vec3T& operator-=(const Vec3T& o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  constexpr Vec3T& operator*=(L s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
};

using Vec3 = Vec3T<double>;

template <class L>
constexpr Vec3T<L> operator+(Vec3T<L> a, const Vec3T<L>& b) {
  return a += b;
}
template <class L>
constexpr Vec3T<L> operator-(Vec3T<L> a, const Vec3T<L>& b) {
  return a -= b;
}
template <class L>
constexpr Vec3T<L> operator-(const Vec3T<L>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class L>
constexpr Vec3T<L> operator*(Vec3T<L> a, L s) {
  return a *= s;
}
template <class L>
constexpr Vec3T<L> operator*(L s, Vec3T<L> a) {
  return a *= s;
}
template <class L>
constexpr Vec3T<L> operator/(const Vec3T<L>& a, L s) {
  return {a.x / s, a.y / s, a.z / s};
}
constexpr bool operator==(const Vec3& a, const Vec3& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

template <class L>
constexpr L dot(const Vec3T<L>& a, const Vec3T<L>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class L>
constexpr Vec3T<L> cross(const Vec3T<L>& a, const Vec3T<L>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class L>
constexpr L norm2(const Vec3T<L>& a) {
  return dot(a, a);
}
template <class L>
inline L norm(const Vec3T<L>& a) {
  return lanes::sqrt(norm2(a));
}
// Each lane of `yes` where `mask` holds, else of `no`.
template <class L, class M>
inline Vec3T<L> select(M mask, const Vec3T<L>& yes, const Vec3T<L>& no) {
  return {lanes::select(mask, yes.x, no.x), lanes::select(mask, yes.y, no.y),
          lanes::select(mask, yes.z, no.z)};
}

}  // namespace finepack
