// orient: optional conversions to and from Eigen (3.3+). Include this header only where Eigen is
// available; nothing else in orient depends on Eigen.
//
// Conventions handled: Eigen::Quaternion's constructor takes (w, x, y, z) like orient::quat, but
// its coeffs() are stored x, y, z, w; Eigen matrices are indexed (row, col) like orient's, in
// column-major storage by default. Both libraries use Hamilton quaternions acting as q v q*.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "matrix.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

template <class T, int Options> inline quat<T> from_eigen(const Eigen::Quaternion<T, Options>& q) noexcept {
  return {q.w(), q.x(), q.y(), q.z()};
}
template <class T, int Options> inline vec3<T> from_eigen(const Eigen::Matrix<T, 3, 1, Options>& v) noexcept {
  return {v.x(), v.y(), v.z()};
}
template <class T, int Options> inline mat3<T> from_eigen(const Eigen::Matrix<T, 3, 3, Options>& m) noexcept {
  mat3<T> r{};
  for (Eigen::Index c = 0; c < 3; ++c)
    for (Eigen::Index i = 0; i < 3; ++i) r(static_cast<std::size_t>(i), static_cast<std::size_t>(c)) = m(i, c);
  return r;
}
template <class T, int Options> inline mat4<T> from_eigen(const Eigen::Matrix<T, 4, 4, Options>& m) noexcept {
  mat4<T> r{};
  for (Eigen::Index c = 0; c < 4; ++c)
    for (Eigen::Index i = 0; i < 4; ++i) r(static_cast<std::size_t>(i), static_cast<std::size_t>(c)) = m(i, c);
  return r;
}

template <class T> inline Eigen::Quaternion<T> to_eigen(const quat<T>& q) noexcept {
  return Eigen::Quaternion<T>(q.w, q.x, q.y, q.z);
}
template <class T> inline Eigen::Matrix<T, 3, 1> to_eigen(const vec3<T>& v) noexcept {
  return Eigen::Matrix<T, 3, 1>(v.x, v.y, v.z);
}
template <class T> inline Eigen::Matrix<T, 3, 3> to_eigen(const mat3<T>& m) noexcept {
  Eigen::Matrix<T, 3, 3> r;
  for (Eigen::Index c = 0; c < 3; ++c)
    for (Eigen::Index i = 0; i < 3; ++i) r(i, c) = m(static_cast<std::size_t>(i), static_cast<std::size_t>(c));
  return r;
}
template <class T> inline Eigen::Matrix<T, 4, 4> to_eigen(const mat4<T>& m) noexcept {
  Eigen::Matrix<T, 4, 4> r;
  for (Eigen::Index c = 0; c < 4; ++c)
    for (Eigen::Index i = 0; i < 4; ++i) r(i, c) = m(static_cast<std::size_t>(i), static_cast<std::size_t>(c));
  return r;
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
