/// \file
/// orient: text output of orient's values: operator<< for std::ostream, and {fmt} formatters on request.
///
/// Not included by orient.hpp (it pulls in `<ostream>`, `<sstream>` and `<string>`): include `<orient/io.hpp>`
/// where you print.
///
/// Format. One line per value: the type's name, then its members in declaration order as name=value,
/// separated by ", " (no other spaces). The names say the component order, so it never has to be
/// remembered (quat stores w first, vec4 w last; GLM's to_string writes `quat(w, {x, y, z})`):
///
///     vec3<T>                 vec3(x=1, y=2, z=3)
///     vec4<T>                 vec4(x=1, y=2, z=3, w=4)
///     quat<T>                 quat(w=1, x=0, y=0, z=0)                           (the identity)
///     euler<T>                euler(a0=0.5, a1=0, a2=-1)                         (radians, sequence order)
///     mat3<T>, mat4<T>        mat3(rows=[[1, 2, 3], [4, 5, 6], [7, 8, 9]])       row by row: row r lists m(r, 0),
///                             m(r, 1), ... as the matrix reads on paper (not the column-major storage order)
///     axis_angle<T>           axis_angle(axis=vec3(x=0, y=0, z=1), angle=0.5)
///     trs<T>                  trs(translation=vec3(...), rotation=quat(...), scale=vec3(...))
///     euler_decomposition<T>  euler_decomposition(angles=euler(...), gimbal_lock=false, lock_distance=...,
///                             coupling=1, coupled_angle=...)
///     clip_space              clip_space(left_handed=false, zero_to_one=true)    (booleans: true, false)
///     euler_order             XYZ       its name(): scipy's spelling (upper case intrinsic, lower case
///                                       extrinsic), which parse_euler_order reads back; "invalid" if invalid
///     euler_frame             intrinsic, extrinsic
///     status                  not_finite  the enumerator's name (to_string(s) is the English description);
///                                       a value outside the enumeration prints as status(42)
///     checked<V>              checked(value=quat(w=nan, x=nan, y=nan, z=nan), error=zero_norm): the value as
///                             above, or, for other V, with V's own operator<< (checked_keys: value=3)
///     vec2<T>                 vec2(x=1, y=2)                                     (rotation2d.hpp)
///     mat2<T>                 mat2(rows=[[0, -1], [1, 0]])                       row by row, as mat3
///     rot2<T>                 rot2(c=0.5, s=0.8660254037844386)                  (c = cos, s = sin)
///     swing_twist_result<T>   swing_twist_result(swing=quat(...), twist=quat(...))
///     axis_map                x,z,-y    its name(): the text parse_axis_map reads back (no spaces, so ", "
///                                       still separates members: checked(value=x,z,-y, error=ok));
///                                       "invalid" for the invalid map
///     signed_axis             neg_y     the enumerator's name (x, y, z, neg_x, neg_y, neg_z, invalid); a
///                                       value outside the enumeration prints as signed_axis(9)
///     euler_in_order<T>       euler_in_order(angles=euler(a0=0.5, a1=0, a2=-1), order=ZYX)
///     tools::unreal::rotator<T>  rotator(pitch=0.5, yaw=1, roll=0)               (radians, as stored)
///     bezier_segment<T>       bezier_segment(p0=quat(...), p1=quat(...), p2=quat(...), p3=quat(...))
///     shoemake_controls<T>    shoemake_controls(in=quat(...), out=quat(...))
///     kernels::sincos_result<T>  sincos_result(sin=0, cos=1)
///
/// The operators of rotator and sincos_result are declared in their types' namespaces (tools::unreal,
/// kernels), where argument-dependent lookup finds them. Not printed: the curve classes
/// (bezier_spline, squad_spline, cumulative_bspline, arc_length_parametrization: containers of keys
/// and times behind an interface, not values to display; print their keys), the batch views (spans
/// over the caller's buffers) and batch::view_error (to_string(e) names it; io.hpp does not include
/// batch.hpp), and detail:: types.
///
/// Numbers. Every component of scalar type T prints with `std::numeric_limits<T>::max_digits10`
/// significant digits (float 9, double 17, x87 long double 21) in printf's \%g style in the "C" locale:
/// fixed or exponent notation, whichever \%g picks, trailing zeros dropped (1, 0.5, -0, 1.00000002e+30,
/// 4.9406564584124654e-324). That is enough digits for the text to read back to the same bits: every
/// finite value round-trips exactly, subnormals and -0 included (tests/io_test.cpp, random bit patterns
/// of every exponent and the edge values, float, double and long double). Non-finite components print
/// as inf, -inf, nan and -nan, on every platform (MSVC's printf would write -nan(ind)); a NaN keeps its
/// sign, not its payload: it reads back as the default quiet NaN of that sign. Under -ffast-math the
/// text is the same: the classification and the sign are read from the bits (detail/fp_bits.hpp), and
/// a float is widened to double from its bits too (the conversion instruction reads a subnormal as 0
/// where DAZ is set). Reading the numbers back: std::strtof / strtod / strtold and std::from_chars
/// read all of them; std::istream's operator>> reads the finite ones (subnormals included) but, in
/// libstdc++, not inf and nan.
///
/// Stream state. The stream's precision, flags (fixed, scientific, showpos, uppercase, boolalpha, ...)
/// and locale are neither used nor changed: the text is written to a private std::ostringstream in
/// the classic "C" locale (no decimal comma or digit grouping from the stream's locale or from
/// std::locale::global) and then inserted as one string, so the stream's width, fill and adjustment
/// apply to the whole text (as for std::complex) and the width is reset to 0, as after any formatted
/// output. Always max_digits10, never the stream's precision: a precision set on purpose cannot be told
/// from the default 6, and 6 digits would print a unit quaternion that reads back as another one, off
/// unit length by up to ~1e-6; print the members yourself for a shorter display. Errors are those of
/// any insertion (failbit, badbit; exceptions only if the stream's exceptions() mask asks for them, or
/// if allocating the string fails), so these functions are not noexcept. Narrow streams (std::ostream)
/// only: no std::wostream.
///
/// {fmt}. Define ORIENT_IO_FMT to 1 before including this header (or in the build: -DORIENT_IO_FMT=1) to
/// also get fmt::formatter specialisations of every type above; this header then includes
/// `<fmt/format.h>` (`#error` if there is none). `fmt::format("{}", x)` is exactly the operator<< text. The
/// format spec takes fill (one character), alignment and width, which apply to the whole text:
/// `"{:>60}"`, `"{:*^70}"`, `"{:{}}"`; a precision or a presentation type (`"{:.3}"`, `"{:s}"`, `"{:?}"`) is refused
/// with fmt::format_error (at compile time where fmt checks the format string): a precision would cut
/// the text, not round the numbers. Opt-in rather than automatic when `<fmt/format.h>` exists or when
/// {fmt} was included first: formatters that appear depending on what is installed, or on the order
/// of includes, would change what a build does without anyone asking. Tested with {fmt} 9.1.
///
/// std::format. Define ORIENT_IO_STD_FORMAT to 1 (C++20, a standard library with `<format>`) to get
/// std::formatter specialisations of the same types, with the same text and the same spec rules
/// (std::format_error for a precision or a presentation type). Opt-in for the same reason as {fmt},
/// and because some standard libraries ship `<format>` as experimental (libc++ 16 needs
/// -fexperimental-library). Tested with clang++ 16 and libc++ 16 (tests/std_format/, run by .ci/run);
/// GCC 12's libstdc++ has no `<format>`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <locale>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include "bezier.hpp"
#include "checked.hpp"
#include "config.hpp"
#include "euler.hpp"
#include "exp_log.hpp"
#include "handedness.hpp"
#include "kernels.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "rotation2d.hpp"
#include "swing_twist.hpp"
#include "tool_conventions.hpp"
#include "transform.hpp"
#include "vector.hpp"
#include "view.hpp"

#ifndef ORIENT_IO_FMT
#define ORIENT_IO_FMT 0
#endif
#if ORIENT_IO_FMT
#if __has_include(<fmt/format.h>)
#include <fmt/format.h>
#else
#error "orient/io.hpp: ORIENT_IO_FMT is 1 but <fmt/format.h> was not found"
#endif
#endif
#ifndef ORIENT_IO_STD_FORMAT
/// Define to 1 (C++20, a standard library with `<format>`) to also get std::formatter specialisations
/// of the printed types, with the operator<< text (see io.hpp); 0 by default. ORIENT_IO_FMT does the
/// same for {fmt}.
#define ORIENT_IO_STD_FORMAT 0
#endif
#if ORIENT_IO_STD_FORMAT
#if __has_include(<format>) && __cplusplus >= 202002L
#include <format>
#include <string_view>
#else
#error "orient/io.hpp: ORIENT_IO_STD_FORMAT is 1 but there is no <format> (C++20 and a standard library that has it)"
#endif
#endif

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// Writes v as `vec3(x=1, y=2, z=3)`. The number format and the stream rules: io.hpp.
/// \param os the stream
/// \param v the vector
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const vec3<T>& v);
/// Writes v as `vec4(x=1, y=2, z=3, w=4)`. The number format and the stream rules: io.hpp.
/// \param os the stream
/// \param v the vector
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const vec4<T>& v);
/// Writes q as `quat(w=1, x=0, y=0, z=0)` (here the identity). The number format and the stream rules:
/// io.hpp.
/// \param os the stream
/// \param q the quaternion
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const quat<T>& q);
/// Writes e as `euler(a0=0.5, a1=0, a2=-1)` (radians, sequence order). The number format and the stream
/// rules: io.hpp.
/// \param os the stream
/// \param e the Euler angles
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const euler<T>& e);
/// Writes m row by row as `mat3(rows=[[1, 2, 3], [4, 5, 6], [7, 8, 9]])`: row r lists m(r, 0), m(r, 1), ...
/// as the matrix reads on paper (not the column-major storage order). The number format and the stream rules:
/// io.hpp.
/// \param os the stream
/// \param m the matrix
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const mat3<T>& m);
/// Writes m row by row as `mat4(rows=[[...], [...], [...], [...]])`, as for mat3. The number format and the
/// stream rules: io.hpp.
/// \param os the stream
/// \param m the matrix
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const mat4<T>& m);
/// Writes a as `axis_angle(axis=vec3(x=0, y=0, z=1), angle=0.5)`. The number format and the stream rules:
/// io.hpp.
/// \param os the stream
/// \param a the axis and angle
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const axis_angle<T>& a);
/// Writes x as `trs(translation=vec3(...), rotation=quat(...), scale=vec3(...))`. The number format and the
/// stream rules: io.hpp.
/// \param os the stream
/// \param x the transform
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const trs<T>& x);
/// Writes d as `euler_decomposition(angles=euler(...), gimbal_lock=false, lock_distance=..., coupling=1,
/// coupled_angle=...)`. The number format and the stream rules: io.hpp.
/// \param os the stream
/// \param d the decomposition
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const euler_decomposition<T>& d);
/// Writes c as `clip_space(left_handed=false, zero_to_one=true)` (booleans: true, false). The number format
/// and the stream rules: io.hpp.
/// \param os the stream
/// \param c the clip space
/// \return os
inline std::ostream& operator<<(std::ostream& os, const clip_space& c);
/// Writes its name(), e.g.\ `XYZ`: scipy's spelling (upper case intrinsic, lower case extrinsic), which
/// parse_euler_order reads back; "invalid" if invalid. The number format and the stream rules: io.hpp.
/// \param os the stream
/// \param order the Euler order
/// \return os
inline std::ostream& operator<<(std::ostream& os, const euler_order& order);
/// Writes `intrinsic` or `extrinsic`. The number format and the stream rules: io.hpp.
/// \param os the stream
/// \param frame the frame
/// \return os
inline std::ostream& operator<<(std::ostream& os, euler_frame frame);
/// Writes the enumerator's name, e.g.\ `not_finite` (to_string(s) is the English description); a value
/// outside the enumeration prints as `status(42)`. The number format and the stream rules: io.hpp.
/// \param os the stream
/// \param s the status
/// \return os
inline std::ostream& operator<<(std::ostream& os, status s);
/// Writes c as `checked(value=quat(w=nan, x=nan, y=nan, z=nan), error=zero_norm)`: the value as its own
/// operator<< writes it (checked_keys: `value=3`), for every V that can be printed (orient's types above,
/// or any V with an operator<<). The number format and the stream rules: io.hpp.
/// \param os the stream
/// \param c the value and its status
/// \return os
template <class V> auto operator<<(std::ostream& os, const checked<V>& c) -> decltype(void(os << c.value), os);
/// Writes v as `vec2(x=1, y=2)`. The number format and the stream rules: io.hpp.
/// \param os the stream
/// \param v the vector
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const vec2<T>& v);
/// Writes m row by row as `mat2(rows=[[0, -1], [1, 0]])`, as for mat3. The number format and the stream
/// rules: io.hpp.
/// \param os the stream
/// \param m the matrix
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const mat2<T>& m);
/// Writes r as `rot2(c=0.5, s=0.8660254037844386)` (c = cos, s = sin). The number format and the stream
/// rules: io.hpp.
/// \param os the stream
/// \param r the 2D rotation
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const rot2<T>& r);
/// Writes r as `swing_twist_result(swing=quat(...), twist=quat(...))`. The number format and the stream
/// rules: io.hpp.
/// \param os the stream
/// \param r the swing and twist
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const swing_twist_result<T>& r);
/// Writes its name(), e.g.\ `x,z,-y`: the text parse_axis_map reads back (no spaces, so ", " still separates
/// members: `checked(value=x,z,-y, error=ok)`); "invalid" for the invalid map. The number format and the
/// stream rules: io.hpp.
/// \param os the stream
/// \param m the axis map
/// \return os
inline std::ostream& operator<<(std::ostream& os, const axis_map& m);
/// Writes the enumerator's name (x, y, z, neg_x, neg_y, neg_z, invalid); a value outside the enumeration
/// prints as `signed_axis(9)`. The number format and the stream rules: io.hpp.
/// \param os the stream
/// \param a the signed axis
/// \return os
inline std::ostream& operator<<(std::ostream& os, signed_axis a);
/// Writes e as `euler_in_order(angles=euler(a0=0.5, a1=0, a2=-1), order=ZYX)`. The number format and the
/// stream rules: io.hpp.
/// \param os the stream
/// \param e the angles and their order
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const euler_in_order<T>& e);
/// Writes b as `bezier_segment(p0=quat(...), p1=quat(...), p2=quat(...), p3=quat(...))`. The number format
/// and the stream rules: io.hpp.
/// \param os the stream
/// \param b the segment
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const bezier_segment<T>& b);
/// Writes c as `shoemake_controls(in=quat(...), out=quat(...))`. The number format and the stream rules:
/// io.hpp.
/// \param os the stream
/// \param c the control points
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const shoemake_controls<T>& c);

// In the namespaces of their types, where argument-dependent lookup finds them.
namespace kernels {
/// Writes r as `sincos_result(sin=0, cos=1)`. The number format and the stream rules: io.hpp.
/// \param os the stream
/// \param r the sine and cosine
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const sincos_result<T>& r);
}  // namespace kernels

}  // namespace ORIENT_ISA_NAMESPACE

namespace tools::unreal {
inline namespace ORIENT_ISA_NAMESPACE {
/// Writes r as `rotator(pitch=0.5, yaw=1, roll=0)` (radians, as stored). The number format and the stream
/// rules: io.hpp.
/// \param os the stream
/// \param r the rotator
/// \return os
template <class T> std::ostream& operator<<(std::ostream& os, const rotator<T>& r);
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace tools::unreal

inline namespace ORIENT_ISA_NAMESPACE {

namespace detail {

/// The finite float x as the double of the same value, built from its bits: the usual conversion
/// reads a subnormal float as 0 where DAZ is set (-ffast-math start-up code), and ostream prints a
/// float through a double.
inline double io_exact_double(float x) noexcept {
  const std::uint32_t b = bits_of_value(x);
  int exponent = static_cast<int>((b >> 23) & 0xffu);  // biased; x is finite, so below 255
  std::uint32_t fraction = b & 0x7fffffu;
  std::uint64_t magnitude = 0;  // +0 stays 0
  if (exponent != 0 || fraction != 0) {
    if (exponent == 0) {  // subnormal, 0.f 2^-126: normalise to 1.f' 2^(e - 127), a normal double
      exponent = 1;
      while ((fraction & 0x800000u) == 0) {
        fraction <<= 1;
        --exponent;
      }
      fraction &= 0x7fffffu;
    }
    magnitude = (static_cast<std::uint64_t>(exponent + (1023 - 127)) << 52) | (static_cast<std::uint64_t>(fraction) << 29);
  }
  const std::uint64_t d = (static_cast<std::uint64_t>(b >> 31) << 63) | magnitude;
  double r;
  std::memcpy(&r, &d, sizeof r);
  return r;
}
/// x with max_digits10 digits in %g style, or inf / -inf / nan / -nan by its bits. s is the private
/// stream of io_text (classic locale), so its precision may be changed here.
template <class T> inline void io_write_scalar(std::ostream& s, T x) {
  if (detail::is_nan(x)) {
    s << (sign_bit(x) ? "-nan" : "nan");
  } else if (detail::is_inf(x)) {
    s << (sign_bit(x) ? "-inf" : "inf");
  } else {
    s.precision(std::numeric_limits<T>::max_digits10);
    if constexpr (std::is_same_v<T, float>)
      s << io_exact_double(x);
    else
      s << x;
  }
}
inline void io_write(std::ostream& s, float x) { io_write_scalar(s, x); }
inline void io_write(std::ostream& s, double x) { io_write_scalar(s, x); }
inline void io_write(std::ostream& s, long double x) { io_write_scalar(s, x); }
inline void io_write(std::ostream& s, bool b) { s << (b ? "true" : "false"); }
inline void io_write(std::ostream& s, int i) { s << i; }

template <class T> inline void io_write(std::ostream& s, const vec3<T>& v) {
  s << "vec3(x=";
  io_write_scalar(s, v.x);
  s << ", y=";
  io_write_scalar(s, v.y);
  s << ", z=";
  io_write_scalar(s, v.z);
  s << ')';
}
template <class T> inline void io_write(std::ostream& s, const vec4<T>& v) {
  s << "vec4(x=";
  io_write_scalar(s, v.x);
  s << ", y=";
  io_write_scalar(s, v.y);
  s << ", z=";
  io_write_scalar(s, v.z);
  s << ", w=";
  io_write_scalar(s, v.w);
  s << ')';
}
template <class T> inline void io_write(std::ostream& s, const quat<T>& q) {
  s << "quat(w=";
  io_write_scalar(s, q.w);
  s << ", x=";
  io_write_scalar(s, q.x);
  s << ", y=";
  io_write_scalar(s, q.y);
  s << ", z=";
  io_write_scalar(s, q.z);
  s << ')';
}
template <class T> inline void io_write(std::ostream& s, const euler<T>& e) {
  s << "euler(a0=";
  io_write_scalar(s, e.a0);
  s << ", a1=";
  io_write_scalar(s, e.a1);
  s << ", a2=";
  io_write_scalar(s, e.a2);
  s << ')';
}
/// "name(rows=[[m00, m01, ...], [m10, ...], ...])" for an n x n matrix M.
template <std::size_t n, class M> inline void io_write_rows(std::ostream& s, const char* name, const M& m) {
  s << name << "(rows=[";
  for (std::size_t r = 0; r < n; ++r) {
    s << (r == 0 ? "[" : ", [");
    for (std::size_t c = 0; c < n; ++c) {
      if (c != 0) s << ", ";
      io_write_scalar(s, m(r, c));
    }
    s << ']';
  }
  s << "])";
}
template <class T> inline void io_write(std::ostream& s, const mat3<T>& m) { io_write_rows<3>(s, "mat3", m); }
template <class T> inline void io_write(std::ostream& s, const mat4<T>& m) { io_write_rows<4>(s, "mat4", m); }
template <class T> inline void io_write(std::ostream& s, const axis_angle<T>& a) {
  s << "axis_angle(axis=";
  io_write(s, a.axis);
  s << ", angle=";
  io_write_scalar(s, a.angle);
  s << ')';
}
template <class T> inline void io_write(std::ostream& s, const trs<T>& x) {
  s << "trs(translation=";
  io_write(s, x.translation);
  s << ", rotation=";
  io_write(s, x.rotation);
  s << ", scale=";
  io_write(s, x.scale);
  s << ')';
}
template <class T> inline void io_write(std::ostream& s, const euler_decomposition<T>& d) {
  s << "euler_decomposition(angles=";
  io_write(s, d.angles);
  s << ", gimbal_lock=";
  io_write(s, d.gimbal_lock);
  s << ", lock_distance=";
  io_write_scalar(s, d.lock_distance);
  s << ", coupling=";
  io_write(s, d.coupling);
  s << ", coupled_angle=";
  io_write_scalar(s, d.coupled_angle);
  s << ')';
}
inline void io_write(std::ostream& s, const clip_space& c) {
  s << "clip_space(left_handed=";
  io_write(s, c.left_handed);
  s << ", zero_to_one=";
  io_write(s, c.zero_to_one);
  s << ')';
}
inline void io_write(std::ostream& s, const euler_order& order) { s << order.name(); }
inline void io_write(std::ostream& s, euler_frame frame) {
  if (frame == euler_frame::extrinsic)
    s << "extrinsic";
  else if (frame == euler_frame::intrinsic)
    s << "intrinsic";
  else
    s << "euler_frame(" << static_cast<unsigned>(frame) << ')';
}
/// The enumerator's name, or nullptr for a value outside the enumeration. No default case: -Wswitch
/// (-Wall) reports an enumerator added to status and missing here.
constexpr const char* io_status_name(status s) noexcept {
  switch (s) {
    case status::ok:
      return "ok";
    case status::not_finite:
      return "not_finite";
    case status::zero_norm:
      return "zero_norm";
    case status::not_unit:
      return "not_unit";
    case status::not_orthonormal:
      return "not_orthonormal";
    case status::reflection:
      return "reflection";
    case status::singular:
      return "singular";
    case status::not_affine:
      return "not_affine";
    case status::unknown_name:
      return "unknown_name";
    case status::bad_times:
      return "bad_times";
    case status::out_of_domain:
      return "out_of_domain";
    case status::not_unique:
      return "not_unique";
  }
  return nullptr;
}
inline void io_write(std::ostream& s, status st) {
  const char* name = io_status_name(st);
  if (name != nullptr)
    s << name;
  else
    s << "status(" << static_cast<std::underlying_type_t<status>>(st) << ')';
}
template <class T> inline void io_write(std::ostream& s, const vec2<T>& v) {
  s << "vec2(x=";
  io_write_scalar(s, v.x);
  s << ", y=";
  io_write_scalar(s, v.y);
  s << ')';
}
template <class T> inline void io_write(std::ostream& s, const mat2<T>& m) { io_write_rows<2>(s, "mat2", m); }
template <class T> inline void io_write(std::ostream& s, const rot2<T>& r) {
  s << "rot2(c=";
  io_write_scalar(s, r.c);
  s << ", s=";
  io_write_scalar(s, r.s);
  s << ')';
}
template <class T> inline void io_write(std::ostream& s, const swing_twist_result<T>& r) {
  s << "swing_twist_result(swing=";
  io_write(s, r.swing);
  s << ", twist=";
  io_write(s, r.twist);
  s << ')';
}
/// m.name(), at most 8 characters ("-x,-y,-z"): written with its length counted here, as g++ -O2
/// -Wstringop-overread otherwise reports a strlen past the end of the name table (a false positive).
inline void io_write(std::ostream& s, const axis_map& m) {
  const char* name = m.name();
  std::size_t n = 0;
  while (n < 8 && name[n] != '\0') ++n;
  s.write(name, static_cast<std::streamsize>(n));
}
/// The enumerator's name, or nullptr for a value outside the enumeration (no default case: -Wswitch).
constexpr const char* io_signed_axis_name(signed_axis a) noexcept {
  switch (a) {
    case signed_axis::x:
      return "x";
    case signed_axis::y:
      return "y";
    case signed_axis::z:
      return "z";
    case signed_axis::neg_x:
      return "neg_x";
    case signed_axis::neg_y:
      return "neg_y";
    case signed_axis::neg_z:
      return "neg_z";
    case signed_axis::invalid:
      return "invalid";
  }
  return nullptr;
}
inline void io_write(std::ostream& s, signed_axis a) {
  const char* name = io_signed_axis_name(a);
  if (name != nullptr)
    s << name;
  else
    s << "signed_axis(" << static_cast<unsigned>(a) << ')';
}
template <class T> inline void io_write(std::ostream& s, const euler_in_order<T>& e) {
  s << "euler_in_order(angles=";
  io_write(s, e.angles);
  s << ", order=";
  io_write(s, e.order);
  s << ')';
}
template <class T> inline void io_write(std::ostream& s, const tools::unreal::rotator<T>& r) {
  s << "rotator(pitch=";
  io_write_scalar(s, r.pitch);
  s << ", yaw=";
  io_write_scalar(s, r.yaw);
  s << ", roll=";
  io_write_scalar(s, r.roll);
  s << ')';
}
template <class T> inline void io_write(std::ostream& s, const bezier_segment<T>& b) {
  s << "bezier_segment(p0=";
  io_write(s, b.p0);
  s << ", p1=";
  io_write(s, b.p1);
  s << ", p2=";
  io_write(s, b.p2);
  s << ", p3=";
  io_write(s, b.p3);
  s << ')';
}
template <class T> inline void io_write(std::ostream& s, const shoemake_controls<T>& c) {
  s << "shoemake_controls(in=";
  io_write(s, c.in);
  s << ", out=";
  io_write(s, c.out);
  s << ')';
}
template <class T> inline void io_write(std::ostream& s, const kernels::sincos_result<T>& r) {
  s << "sincos_result(sin=";
  io_write_scalar(s, r.sin);
  s << ", cos=";
  io_write_scalar(s, r.cos);
  s << ')';
}
/// Any other value (checked<std::size_t>'s index, a user's type): its own operator<<, on the private
/// stream with the default precision.
template <class V> inline void io_write(std::ostream& s, const V& v) {
  s.precision(6);
  s << v;
}
template <class V> inline void io_write(std::ostream& s, const checked<V>& c) {
  s << "checked(value=";
  io_write(s, c.value);
  s << ", error=";
  io_write(s, c.error);
  s << ')';
}

/// The text of v, formatted in a fresh stream in the classic locale.
template <class V> inline std::string io_text(const V& v) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  io_write(s, v);
  return s.str();
}

#if ORIENT_IO_FMT || ORIENT_IO_STD_FORMAT
/// Whether a format spec for an orient type holds only fill, alignment and width (a dynamic width
/// {} or {n} included) before its closing '}'.
template <class It> constexpr bool io_spec_is_fill_align_width(It it, It end) {
  const auto is_align = [](char c) { return c == '<' || c == '>' || c == '^'; };
  if (it != end && it + 1 != end && *it != '{' && *it != '}' && is_align(it[1]))
    it += 2;  // fill and alignment
  else if (it != end && is_align(*it))
    ++it;
  if (it != end && *it == '{') {  // dynamic width: {} or {n}
    while (it != end && *it != '}') ++it;
    if (it != end) ++it;
  } else {
    while (it != end && *it >= '0' && *it <= '9') ++it;
  }
  return it == end || *it == '}';
}
/// Refuses a format spec: throws Error (the library's format_error), at compile time a non-constant
/// expression where the library checks format strings then; without exceptions, std::abort.
template <class Error> [[noreturn]] inline void io_refuse_spec() {
#if defined(__cpp_exceptions)
  throw Error("orient types take only fill, alignment and width in a format spec");
#else
  std::abort();
#endif
}
/// The text of a value, Base being the string formatter of {fmt} or of std: the io_text of the
/// value, formatted as a string with the spec's fill, alignment and width; a precision or a
/// presentation type is refused (Error: the library's format_error).
template <class V, class Base, class View, class Error> struct io_formatter : Base {
  template <class ParseContext> constexpr auto parse(ParseContext& ctx) -> decltype(ctx.begin()) {
    if (!io_spec_is_fill_align_width(ctx.begin(), ctx.end())) io_refuse_spec<Error>();
    return Base::parse(ctx);
  }
  template <class FormatContext> auto format(const V& v, FormatContext& ctx) const -> decltype(ctx.out()) {
    const std::string text = io_text(v);
    return Base::format(View(text.data(), text.size()), ctx);
  }
};
/// Whether checked<V> has a formatter: V is printable with operator<<.
template <class V, class = void> struct io_printable : std::false_type {};
template <class V>
struct io_printable<V, std::void_t<decltype(std::declval<std::ostream&>() << std::declval<const V&>())>> : std::true_type {};
#endif
#if ORIENT_IO_FMT
template <class V>
using fmt_formatter = io_formatter<V, fmt::formatter<fmt::string_view, char>, fmt::string_view, fmt::format_error>;
#endif
#if ORIENT_IO_STD_FORMAT
template <class V>
using std_formatter = io_formatter<V, std::formatter<std::string_view, char>, std::string_view, std::format_error>;
#endif

}  // namespace detail

// Definitions of the functions declared above.

template <class T> std::ostream& operator<<(std::ostream& os, const vec3<T>& v) { return os << detail::io_text(v); }
template <class T> std::ostream& operator<<(std::ostream& os, const vec4<T>& v) { return os << detail::io_text(v); }
template <class T> std::ostream& operator<<(std::ostream& os, const quat<T>& q) { return os << detail::io_text(q); }
template <class T> std::ostream& operator<<(std::ostream& os, const euler<T>& e) { return os << detail::io_text(e); }
template <class T> std::ostream& operator<<(std::ostream& os, const mat3<T>& m) { return os << detail::io_text(m); }
template <class T> std::ostream& operator<<(std::ostream& os, const mat4<T>& m) { return os << detail::io_text(m); }
template <class T> std::ostream& operator<<(std::ostream& os, const axis_angle<T>& a) { return os << detail::io_text(a); }
template <class T> std::ostream& operator<<(std::ostream& os, const trs<T>& x) { return os << detail::io_text(x); }
template <class T> std::ostream& operator<<(std::ostream& os, const euler_decomposition<T>& d) {
  return os << detail::io_text(d);
}
inline std::ostream& operator<<(std::ostream& os, const clip_space& c) { return os << detail::io_text(c); }
inline std::ostream& operator<<(std::ostream& os, const euler_order& order) { return os << detail::io_text(order); }
inline std::ostream& operator<<(std::ostream& os, euler_frame frame) { return os << detail::io_text(frame); }
inline std::ostream& operator<<(std::ostream& os, status s) { return os << detail::io_text(s); }
template <class V> auto operator<<(std::ostream& os, const checked<V>& c) -> decltype(void(os << c.value), os) {
  return os << detail::io_text(c);
}
template <class T> std::ostream& operator<<(std::ostream& os, const vec2<T>& v) { return os << detail::io_text(v); }
template <class T> std::ostream& operator<<(std::ostream& os, const mat2<T>& m) { return os << detail::io_text(m); }
template <class T> std::ostream& operator<<(std::ostream& os, const rot2<T>& r) { return os << detail::io_text(r); }
template <class T> std::ostream& operator<<(std::ostream& os, const swing_twist_result<T>& r) { return os << detail::io_text(r); }
inline std::ostream& operator<<(std::ostream& os, const axis_map& m) { return os << detail::io_text(m); }
inline std::ostream& operator<<(std::ostream& os, signed_axis a) { return os << detail::io_text(a); }
template <class T> std::ostream& operator<<(std::ostream& os, const euler_in_order<T>& e) { return os << detail::io_text(e); }
template <class T> std::ostream& operator<<(std::ostream& os, const bezier_segment<T>& b) { return os << detail::io_text(b); }
template <class T> std::ostream& operator<<(std::ostream& os, const shoemake_controls<T>& c) { return os << detail::io_text(c); }
namespace kernels {
template <class T> std::ostream& operator<<(std::ostream& os, const sincos_result<T>& r) {
  return os << ::orient::detail::io_text(r);
}
}  // namespace kernels

}  // namespace ORIENT_ISA_NAMESPACE

namespace tools::unreal {
inline namespace ORIENT_ISA_NAMESPACE {
template <class T> std::ostream& operator<<(std::ostream& os, const rotator<T>& r) { return os << ::orient::detail::io_text(r); }
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace tools::unreal

}  // namespace orient

// The formatted types: templates on the scalar, then plain types (their members live in orient's
// per-configuration namespace, like every orient function).
// clang-format off
/// X(name) for each formatted class template (internal to this header: undefined at its end).
#define ORIENT_IO_TEMPLATES(X) \
  X(orient::vec3) \
  X(orient::vec4) \
  X(orient::quat) \
  X(orient::euler) \
  X(orient::mat3) \
  X(orient::mat4) \
  X(orient::axis_angle) \
  X(orient::trs) \
  X(orient::euler_decomposition) \
  X(orient::vec2) \
  X(orient::mat2) \
  X(orient::rot2) \
  X(orient::swing_twist_result) \
  X(orient::euler_in_order) \
  X(orient::tools::unreal::rotator) \
  X(orient::bezier_segment) \
  X(orient::shoemake_controls) \
  X(orient::kernels::sincos_result)
/// X(name) for each formatted plain type (internal to this header: undefined at its end).
#define ORIENT_IO_PLAIN_TYPES(X) \
  X(orient::clip_space) \
  X(orient::euler_order) \
  X(orient::euler_frame) \
  X(orient::status) \
  X(orient::axis_map) \
  X(orient::signed_axis)
// clang-format on

#if ORIENT_IO_FMT
// Name is a (template) name, not an expression: it cannot be parenthesised.
// NOLINTBEGIN(bugprone-macro-parentheses)
/// The {fmt} formatter of the class template Name (internal to this header: undefined after use).
#define ORIENT_IO_FMT_TEMPLATE(Name) \
  template <class T> struct fmt::formatter<Name<T>, char> : orient::detail::fmt_formatter<Name<T>> {};
/// The {fmt} formatter of the plain type Name (internal to this header: undefined after use).
#define ORIENT_IO_FMT_PLAIN(Name) \
  template <> struct fmt::formatter<Name, char> : orient::detail::fmt_formatter<Name> {};
// NOLINTEND(bugprone-macro-parentheses)
ORIENT_IO_TEMPLATES(ORIENT_IO_FMT_TEMPLATE)
ORIENT_IO_PLAIN_TYPES(ORIENT_IO_FMT_PLAIN)
/// \namespace fmt
/// {fmt}'s namespace (not part of orient): io.hpp specialises fmt::formatter for every printed type when
/// ORIENT_IO_FMT is 1.

/// The {fmt} formatter of `checked<V>` for every printable V: the operator<< text.
template <class V>
struct fmt::formatter<orient::checked<V>, char, std::enable_if_t<orient::detail::io_printable<V>::value>>
    : orient::detail::fmt_formatter<orient::checked<V>> {};
#undef ORIENT_IO_FMT_TEMPLATE
#undef ORIENT_IO_FMT_PLAIN
#endif

#if ORIENT_IO_STD_FORMAT
// NOLINTBEGIN(bugprone-macro-parentheses)
#define ORIENT_IO_STD_TEMPLATE(Name) \
  template <class T> struct std::formatter<Name<T>, char> : orient::detail::std_formatter<Name<T>> {};
#define ORIENT_IO_STD_PLAIN(Name) \
  template <> struct std::formatter<Name, char> : orient::detail::std_formatter<Name> {};
// NOLINTEND(bugprone-macro-parentheses)
ORIENT_IO_TEMPLATES(ORIENT_IO_STD_TEMPLATE)
ORIENT_IO_PLAIN_TYPES(ORIENT_IO_STD_PLAIN)
template <class V>
requires(orient::detail::io_printable<V>::value) struct std::formatter<orient::checked<V>, char>
    : orient::detail::std_formatter<orient::checked<V>> {};
#undef ORIENT_IO_STD_TEMPLATE
#undef ORIENT_IO_STD_PLAIN
#endif
#undef ORIENT_IO_TEMPLATES
#undef ORIENT_IO_PLAIN_TYPES
