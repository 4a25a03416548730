/// \file
/// orient: optional conversions to and from Eigen (3.3+). Include this header only where Eigen is
/// available; nothing else in orient depends on Eigen.
///
/// Conventions handled: Eigen::Quaternion's constructor takes (w, x, y, z) like orient::quat, but
/// its coeffs() are stored x, y, z, w; Eigen matrices are indexed (row, col) like orient's, in
/// column-major storage by default. Both libraries use Hamilton quaternions acting as q v q*.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "matrix.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// The orient quaternion of an Eigen quaternion, from q.w(), q.x(), q.y(), q.z() (Eigen stores its
/// coeffs() x, y, z, w; both are Hamilton quaternions acting as q v q*).
/// \param q the Eigen quaternion
/// \return the same quaternion as quat (w, x, y, z)
template <class T, int Options> inline quat<T> from_eigen(const Eigen::Quaternion<T, Options>& q) noexcept {
  return {q.w(), q.x(), q.y(), q.z()};
}
/// The orient vector of an Eigen 3-vector.
/// \param v the Eigen vector
/// \return the same vector as vec3
template <class T, int Options> inline vec3<T> from_eigen(const Eigen::Matrix<T, 3, 1, Options>& v) noexcept {
  return {v.x(), v.y(), v.z()};
}
/// The orient matrix of an Eigen 3x3 matrix, element by element (both index (row, col)), in any
/// Eigen storage order.
/// \param m the Eigen matrix
/// \return the same matrix as mat3
template <class T, int Options> inline mat3<T> from_eigen(const Eigen::Matrix<T, 3, 3, Options>& m) noexcept {
  mat3<T> r{};
  for (Eigen::Index c = 0; c < 3; ++c)
    for (Eigen::Index i = 0; i < 3; ++i) r(static_cast<std::size_t>(i), static_cast<std::size_t>(c)) = m(i, c);
  return r;
}
/// The orient matrix of an Eigen 4x4 matrix, element by element (both index (row, col)), in any
/// Eigen storage order.
/// \param m the Eigen matrix
/// \return the same matrix as mat4
template <class T, int Options> inline mat4<T> from_eigen(const Eigen::Matrix<T, 4, 4, Options>& m) noexcept {
  mat4<T> r{};
  for (Eigen::Index c = 0; c < 4; ++c)
    for (Eigen::Index i = 0; i < 4; ++i) r(static_cast<std::size_t>(i), static_cast<std::size_t>(c)) = m(i, c);
  return r;
}

/// The Eigen quaternion of q (Eigen's constructor takes (w, x, y, z), like orient::quat).
/// \param q the quaternion
/// \return the same quaternion as Eigen::Quaternion
template <class T> inline Eigen::Quaternion<T> to_eigen(const quat<T>& q) noexcept {
  return Eigen::Quaternion<T>(q.w, q.x, q.y, q.z);
}
/// The Eigen 3-vector of v.
/// \param v the vector
/// \return the same vector as `Eigen::Matrix<T, 3, 1>`
template <class T> inline Eigen::Matrix<T, 3, 1> to_eigen(const vec3<T>& v) noexcept {
  return Eigen::Matrix<T, 3, 1>(v.x, v.y, v.z);
}
/// The Eigen 3x3 matrix of m, element by element (both index (row, col)).
/// \param m the matrix
/// \return the same matrix as `Eigen::Matrix<T, 3, 3>` (column-major, Eigen's default)
template <class T> inline Eigen::Matrix<T, 3, 3> to_eigen(const mat3<T>& m) noexcept {
  Eigen::Matrix<T, 3, 3> r;
  for (Eigen::Index c = 0; c < 3; ++c)
    for (Eigen::Index i = 0; i < 3; ++i) r(i, c) = m(static_cast<std::size_t>(i), static_cast<std::size_t>(c));
  return r;
}
/// The Eigen 4x4 matrix of m, element by element (both index (row, col)).
/// \param m the matrix
/// \return the same matrix as `Eigen::Matrix<T, 4, 4>` (column-major, Eigen's default)
template <class T> inline Eigen::Matrix<T, 4, 4> to_eigen(const mat4<T>& m) noexcept {
  Eigen::Matrix<T, 4, 4> r;
  for (Eigen::Index c = 0; c < 4; ++c)
    for (Eigen::Index i = 0; i < 4; ++i) r(i, c) = m(static_cast<std::size_t>(i), static_cast<std::size_t>(c));
  return r;
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
