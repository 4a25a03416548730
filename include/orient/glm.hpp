/// \file
/// orient: optional conversions to and from GLM (0.9.9+). Include this header only where GLM is
/// available; nothing else in orient depends on GLM.
///
/// Conventions handled: glm::qua's storage order and its four-number constructor depend on GLM's
/// version and configuration: GLM 0.9.9 and 1.0 store x, y, z, w (w, x, y, z with
/// GLM_FORCE_QUAT_DATA_WXYZ), and the constructor takes (w, x, y, z), except in GLM 1.0 with
/// GLM_FORCE_QUAT_DATA_XYZW, where it takes (x, y, z, w). So the conversions read and write the
/// named members w, x, y, z one by one (never memcpy, never the four-number constructor): right in
/// every configuration. Tested with Debian 12's GLM 0.9.9.8 in both of its layouts
/// (tests/glm_layout_*_test.cpp, the layout checked by the members' addresses), and the same tests
/// once against GLM 1.0.3's headers in all three configurations (docs/conventions.md, "GLM and
/// Eigen"). GLM matrices are column-major like orient's, indexed m[col][row], where orient
/// writes m(row, col).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "matrix.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// The orient quaternion of a GLM quaternion, read member by member (w, x, y, z), so right in every
/// GLM storage layout.
/// \param q the GLM quaternion
/// \return the same quaternion as quat (w, x, y, z)
template <class T, glm::qualifier Q> constexpr quat<T> from_glm(const glm::qua<T, Q>& q) noexcept { return {q.w, q.x, q.y, q.z}; }
/// The orient vector of a GLM 3-vector.
/// \param v the GLM vector
/// \return the same vector as vec3
template <class T, glm::qualifier Q> constexpr vec3<T> from_glm(const glm::vec<3, T, Q>& v) noexcept { return {v.x, v.y, v.z}; }
/// The orient matrix of a GLM 3x3 matrix: element (row, col) = m[col][row] (GLM indexes column first).
/// \param m the GLM matrix
/// \return the same matrix as mat3
template <class T, glm::qualifier Q> constexpr mat3<T> from_glm(const glm::mat<3, 3, T, Q>& m) noexcept {
  mat3<T> r{};
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < 3; ++i) r(i, c) = m[static_cast<glm::length_t>(c)][static_cast<glm::length_t>(i)];
  return r;
}
/// The orient matrix of a GLM 4x4 matrix: element (row, col) = m[col][row] (GLM indexes column first).
/// \param m the GLM matrix
/// \return the same matrix as mat4
template <class T, glm::qualifier Q> constexpr mat4<T> from_glm(const glm::mat<4, 4, T, Q>& m) noexcept {
  mat4<T> r{};
  for (std::size_t c = 0; c < 4; ++c)
    for (std::size_t i = 0; i < 4; ++i) r(i, c) = m[static_cast<glm::length_t>(c)][static_cast<glm::length_t>(i)];
  return r;
}

/// The GLM quaternion of q, written member by member (never the four-number constructor, whose order
/// depends on GLM's version and configuration), so right in every GLM layout.
/// \param q the quaternion
/// \return the same quaternion as glm::qua
template <class T> inline glm::qua<T> to_glm(const quat<T>& q) noexcept {
  glm::qua<T> r;  // by member: the four-number constructor's order depends on GLM's configuration
  r.w = q.w;
  r.x = q.x;
  r.y = q.y;
  r.z = q.z;
  return r;
}
/// The GLM 3-vector of v.
/// \param v the vector
/// \return the same vector as `glm::vec<3, T>`
template <class T> inline glm::vec<3, T> to_glm(const vec3<T>& v) noexcept { return glm::vec<3, T>(v.x, v.y, v.z); }
/// The GLM 3x3 matrix of m: r[col][row] = m(row, col).
/// \param m the matrix
/// \return the same matrix as `glm::mat<3, 3, T>`
template <class T> inline glm::mat<3, 3, T> to_glm(const mat3<T>& m) noexcept {
  glm::mat<3, 3, T> r(T(0));
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < 3; ++i) r[static_cast<glm::length_t>(c)][static_cast<glm::length_t>(i)] = m(i, c);
  return r;
}
/// The GLM 4x4 matrix of m: r[col][row] = m(row, col).
/// \param m the matrix
/// \return the same matrix as `glm::mat<4, 4, T>`
template <class T> inline glm::mat<4, 4, T> to_glm(const mat4<T>& m) noexcept {
  glm::mat<4, 4, T> r(T(0));
  for (std::size_t c = 0; c < 4; ++c)
    for (std::size_t i = 0; i < 4; ++i) r[static_cast<glm::length_t>(c)][static_cast<glm::length_t>(i)] = m(i, c);
  return r;
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
