/// \file
/// orient: Euler angles in all 24 conventions (12 axis sequences x intrinsic / extrinsic).
///
/// Conventions (docs/conventions.md, docs/euler.md). An euler<T>{a0, a1, a2} holds three angles in radians,
/// angle i belonging to axis i of the sequence. With R_x, R_y, R_z the active right-handed rotations
/// about the coordinate axes (transform.hpp):
///
///       extrinsic (fixed axes)  "xyz":  R = R_z(a2) R_y(a1) R_x(a0)    (x applied first)
///       intrinsic (moving axes) "XYZ":  R = R_X(a0) R_Y(a1) R_Z(a2)    (GLM's eulerAngleXYZ)
///
/// These are scipy's 'xyz' and 'XYZ'. Intrinsic (i, j, k) with angles (a0, a1, a2) is extrinsic
/// (k, j, i) with angles (a2, a1, a0); the implementation uses that identity and one code path.
/// Sequences with three different axes are Tait-Bryan (xyz xzy yxz yzx zxy zyx), those whose first
/// and last axes agree are proper Euler (xyx xzx yxy yzy zxz zyz).
///
/// to_euler returns canonical angles: a0, a2 in [-pi, pi]; a1 in [-pi/2, pi/2] (Tait-Bryan) or
/// [0, pi] (proper Euler). At gimbal lock (a1 = +-pi/2, resp. 0 or pi) only a0 + a2 or a0 - a2 is
/// determined; then a2 = 0 (scipy's rule) and a1 is exactly the lock value. to_euler_decomposition() also
/// reports the distance from lock and the determined combination; to_euler(q, order, previous)
/// picks, among all triples describing q, the one nearest to `previous` (animation curves).
///
/// Method. q -> Euler uses the "direct" formulation of Bernardes & Viollet (PLoS ONE 17(11):
/// e0276302, 2022): after a fixed linear change of coordinates, every sequence is the proper-Euler
/// sequence (i, j, i), in which q has Hopf coordinates
///
///         (A, B, C, D) = (cos(b/2) cos p, cos(b/2) sin p, sin(b/2) cos m, sin(b/2) sin m),
///
/// with b the middle angle and p = (a2 + a0) / 2, m = (a2 - a0) / 2. Unlike the paper (and scipy)
/// we never form p and m: the outer angles are the arguments of products of complex numbers,
///
///         a0 = arg((A + iB) conj(C + iD)),   a2 = arg((A + iB)(C + iD)),
///
/// one atan2 each, already in [-pi, pi] (no wrapping, no rounded pi constants), and the Tait-Bryan
/// middle angle b - pi/2 is 2 atan2(r_cd - r_ab, r_cd + r_ab) (an angle-difference identity) instead
/// of a subtraction of a rounded pi/2. Near lock the outer angles are individually ill-conditioned,
/// but their error enters the rotation multiplied by sin(b/2) (resp. cos(b/2)), so the rotation the
/// returned angles describe stays accurate all the way to exact lock. No asin, no fixed threshold.
/// Measured rotation error (tests/euler_accuracy_test.cpp, 113-bit reference) in the doc comments.
/// Bad input (docs/robustness.md): an invalid order, a zero or NaN quaternion give NaN angles (and
/// NaN quaternions / matrices from angles that are NaN or infinite, and in float and double from
/// |angle| >= 2^51, from_euler and to_mat3 alike); parse_euler_order reports unknown_name for
/// anything but the 24 scipy spellings, with an invalid order as its value.
/// Every conversion also takes the convention by name (from_euler(e, "ZXY"): parse_euler_order's
/// spellings, NaN for any other), and from_euler_deg / to_euler_deg take and give degrees (exact
/// +-90 / 180 at gimbal lock; accuracy at their declaration).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <type_traits>

#include "angles.hpp"
#include "checked.hpp"
#include "config.hpp"
#include "detail/lanes.hpp"
#include "kernels.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "rotation_matrix.hpp"

namespace orient {

// ---- angle triple --------------------------------------------------------------------------------

/// Three Euler angles in radians, in the order of the convention's axis sequence: e[i] (or ai) is
/// the angle about axis i of the sequence. An aggregate like vec3: euler<double>{yaw, pitch, roll}.
template <class T> struct euler {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  using value_type = T;  ///< the scalar type T
  T a0, a1, a2;
  /// \var a0
  /// The first angle, about axis 0 of the sequence, in radians.
  //
  /// \var a1
  /// The middle angle, about axis 1 of the sequence, in radians.
  //
  /// \var a2
  /// The last angle, about axis 2 of the sequence, in radians.

  /// e[0] = a0, e[1] = a1, e[2] = a2. Precondition i in 0..2 (debug-asserted); a larger i gives a2,
  /// never an access out of bounds.
  /// \param i the angle's position in the sequence, 0, 1 or 2
  /// \return a reference to angle i
  ORIENT_FORCE_INLINE constexpr T& operator[](std::size_t i) noexcept {
    ORIENT_ASSERT(i < 3, "euler::operator[]: index must be 0, 1 or 2");
    return i == 0 ? a0 : (i == 1 ? a1 : a2);
  }
  /// e[0] = a0, e[1] = a1, e[2] = a2, read-only; the same precondition (a larger i gives a2).
  /// \param i the angle's position in the sequence, 0, 1 or 2
  /// \return a const reference to angle i
  ORIENT_FORCE_INLINE constexpr const T& operator[](std::size_t i) const noexcept {
    ORIENT_ASSERT(i < 3, "euler::operator[]: index must be 0, 1 or 2");
    return i == 0 ? a0 : (i == 1 ? a1 : a2);
  }
};

inline namespace ORIENT_ISA_NAMESPACE {

/// Exact component-wise comparison. Different triples can describe the same rotation: compare
/// from_euler() results with same_rotation() when that is what you mean.
/// \param a, b the triples to compare
/// \return true when a.a0 == b.a0, a.a1 == b.a1 and a.a2 == b.a2 (false if any is NaN)
template <class T> constexpr bool operator==(const euler<T>& a, const euler<T>& b) noexcept {
  return a.a0 == b.a0 && a.a1 == b.a1 && a.a2 == b.a2;
}
/// Exact component-wise comparison: !(a == b).
/// \param a, b the triples to compare
/// \return true when any angle differs (or is NaN)
template <class T> constexpr bool operator!=(const euler<T>& a, const euler<T>& b) noexcept { return !(a == b); }

/// All three angles converted from degrees to radians (angles.hpp).
/// \param e Euler angles in degrees
/// \return the angles in radians, each deg_to_rad(e.ai)
template <class T> constexpr euler<T> deg_to_rad(const euler<T>& e) noexcept {
  return {deg_to_rad(e.a0), deg_to_rad(e.a1), deg_to_rad(e.a2)};
}
/// All three angles converted from radians to degrees.
/// \param e Euler angles in radians
/// \return the angles in degrees, each rad_to_deg(e.ai)
template <class T> constexpr euler<T> rad_to_deg(const euler<T>& e) noexcept {
  return {rad_to_deg(e.a0), rad_to_deg(e.a1), rad_to_deg(e.a2)};
}

/// The triple with every angle converted to U: orient::cast<float>(ed). Widening is exact,
/// narrowing rounds each angle once, to nearest (relative <= `eps_v<U>` / 2; cast(vec3) in
/// vector.hpp has the rules for range and NaN).
/// \param e the triple to convert
/// \return the triple in U
template <class U, class T> constexpr euler<U> cast(const euler<T>& e) noexcept {
  return {static_cast<U>(e.a0), static_cast<U>(e.a1), static_cast<U>(e.a2)};
}

}  // namespace ORIENT_ISA_NAMESPACE

// ---- conventions ---------------------------------------------------------------------------------

/// Whether the axes of an Euler convention stay fixed (extrinsic) or move with the body (intrinsic).
enum class euler_frame : std::uint8_t {
  extrinsic = 0,  ///< about the fixed axes of the reference frame (scipy's lower-case "xyz")
  intrinsic = 1,  ///< about the axes of the rotating body, each moved by the rotations before it ("XYZ")
};

/// An Euler-angle convention: an axis sequence (0 = x, 1 = y, 2 = z; consecutive axes differ) and a
/// frame. A literal value type: constexpr, comparable, cheap to copy. Use the 24 constants
/// intrinsic::xyz ... extrinsic::zyz or parse_euler_order("XYZ"); the constructor accepts any axes
/// and valid() says whether they form one of the 24 conventions (the conversion functions require
/// a valid order; an invalid one gives NaN angles). An axis argument >= 3 is stored as 3 (not
/// narrowed modulo 256), so euler_order(256, 1, 2, f) is invalid, never a disguised "xyz".
class euler_order {
 public:
  /// The sequence (axis0, axis1, axis2) in `frame`; any axes are accepted (valid() says whether they
  /// form one of the 24 conventions; an axis >= 3 is stored as 3).
  /// \param axis0, axis1, axis2 the axes of angles a0, a1, a2: 0 = x, 1 = y, 2 = z
  /// \param frame extrinsic (fixed axes) or intrinsic (moving axes)
  ORIENT_FORCE_INLINE constexpr euler_order(std::size_t axis0, std::size_t axis1, std::size_t axis2, euler_frame frame) noexcept
      : axes_{stored_axis(axis0), stored_axis(axis1), stored_axis(axis2)}, frame_(frame) {}

  /// Axis i (0 = x, 1 = y, 2 = z; 3 in an invalid order) of the sequence. Precondition i in 0..2
  /// (debug-asserted); a larger i reads axis 2, never out of bounds.
  /// \param i the position in the sequence, 0, 1 or 2
  /// \return the axis: 0 = x, 1 = y, 2 = z, 3 in an invalid order
  ORIENT_FORCE_INLINE constexpr std::size_t axis(std::size_t i) const noexcept {
    ORIENT_ASSERT(i < 3, "euler_order::axis: index must be 0, 1 or 2");
    return axes_[i < 3 ? i : 2];
  }
  /// The frame: extrinsic (fixed axes) or intrinsic (moving axes).
  /// \return the euler_frame given to the constructor
  ORIENT_FORCE_INLINE constexpr euler_frame frame() const noexcept { return frame_; }
  /// \return true for an intrinsic (moving-axis, upper-case "XYZ") convention
  ORIENT_FORCE_INLINE constexpr bool is_intrinsic() const noexcept { return frame_ == euler_frame::intrinsic; }
  /// \return true for an extrinsic (fixed-axis, lower-case "xyz") convention
  ORIENT_FORCE_INLINE constexpr bool is_extrinsic() const noexcept { return frame_ == euler_frame::extrinsic; }
  /// First and last axes equal (xyx, zxz, ...): middle angle in [0, pi], lock at 0 and pi.
  /// \return true for a proper-Euler sequence
  ORIENT_FORCE_INLINE constexpr bool is_proper_euler() const noexcept { return axes_[0] == axes_[2]; }
  /// Three different axes (xyz, zyx, ...): middle angle in [-pi/2, pi/2], lock at +-pi/2.
  /// \return true for a Tait-Bryan sequence
  ORIENT_FORCE_INLINE constexpr bool is_tait_bryan() const noexcept { return axes_[0] != axes_[2]; }
  /// One of the 24 conventions: every axis in 0..2 and consecutive axes different.
  /// \return true when the conversion functions accept this order
  ORIENT_FORCE_INLINE constexpr bool valid() const noexcept {
    // & rather than &&: no short-circuit branches, so loops over an order known only at run time
    // keep no control flow (from_euler, to_euler vectorise; the result is the same).
    return (axes_[0] < 3) & (axes_[1] < 3) & (axes_[2] < 3) & (axes_[0] != axes_[1]) & (axes_[1] != axes_[2]) &
           ((frame_ == euler_frame::extrinsic) | (frame_ == euler_frame::intrinsic));
  }
  /// The same rotation family described in the other frame: intrinsic (i, j, k) with (a0, a1, a2)
  /// equals extrinsic (k, j, i) with (a2, a1, a0). Reverse the angles too when you use it.
  /// \return the reversed sequence in the other frame
  ORIENT_FORCE_INLINE constexpr euler_order reversed() const noexcept {
    return {axes_[2], axes_[1], axes_[0], is_intrinsic() ? euler_frame::extrinsic : euler_frame::intrinsic};
  }
  /// Position in euler_orders (0..11 extrinsic xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz,
  /// 12..23 the intrinsic ones in the same order); 24 for an invalid order.
  /// \return the index, 0..24
  ORIENT_FORCE_INLINE constexpr std::size_t index() const noexcept {
    if (!valid()) return 24;
    // Tait-Bryan sequences are numbered 0..5 by (first axis, second axis), proper ones 6..11.
    const std::size_t second = axes_[1] > axes_[0] ? axes_[1] - 1u : axes_[1];  // 0 or 1
    const std::size_t seq = (is_proper_euler() ? 6u : 0u) + 2u * axes_[0] + second;
    return (is_intrinsic() ? 12u : 0u) + seq;
  }
  /// scipy's spelling: lower case for extrinsic ("xyz"), upper case for intrinsic ("XYZ");
  /// "invalid" for an invalid order. A static string.
  /// \return the name, a static null-terminated string
  ORIENT_FORCE_INLINE constexpr const char* name() const noexcept;

  /// Same axes and same frame.
  /// \param a, b the orders to compare
  /// \return true when a and b are the same convention (or both invalid with the same stored axes)
  friend ORIENT_FORCE_INLINE constexpr bool operator==(const euler_order& a, const euler_order& b) noexcept {
    return a.axes_[0] == b.axes_[0] && a.axes_[1] == b.axes_[1] && a.axes_[2] == b.axes_[2] && a.frame_ == b.frame_;
  }
  /// !(a == b).
  /// \param a, b the orders to compare
  /// \return true when the axes or the frame differ
  friend ORIENT_FORCE_INLINE constexpr bool operator!=(const euler_order& a, const euler_order& b) noexcept { return !(a == b); }

 private:
  /// 0, 1, 2 as given; anything larger saturates to 3 (an invalid axis) before the narrowing.
  ORIENT_FORCE_INLINE static constexpr std::uint8_t stored_axis(std::size_t a) noexcept {
    return static_cast<std::uint8_t>(a < 3 ? a : 3);
  }

  std::uint8_t axes_[3];
  euler_frame frame_;
};

/// euler_order::name(): "xyz" (extrinsic), "XYZ" (intrinsic), "invalid".
/// \param order the convention
/// \return order.name(), a static null-terminated string
constexpr const char* to_string(const euler_order& order) noexcept { return order.name(); }

/// Extrinsic (fixed-axis) conventions: extrinsic::xyz is R = R_z(a2) R_y(a1) R_x(a0); scipy 'xyz'.
namespace extrinsic {
inline constexpr euler_order xyz{0, 1, 2, euler_frame::extrinsic};  ///< R = R_z(a2) R_y(a1) R_x(a0), scipy 'xyz'
inline constexpr euler_order xzy{0, 2, 1, euler_frame::extrinsic};  ///< R = R_y(a2) R_z(a1) R_x(a0), scipy 'xzy'
inline constexpr euler_order yxz{1, 0, 2, euler_frame::extrinsic};  ///< R = R_z(a2) R_x(a1) R_y(a0), scipy 'yxz'
inline constexpr euler_order yzx{1, 2, 0, euler_frame::extrinsic};  ///< R = R_x(a2) R_z(a1) R_y(a0), scipy 'yzx'
inline constexpr euler_order zxy{2, 0, 1, euler_frame::extrinsic};  ///< R = R_y(a2) R_x(a1) R_z(a0), scipy 'zxy'
inline constexpr euler_order zyx{2, 1, 0, euler_frame::extrinsic};  ///< R = R_x(a2) R_y(a1) R_z(a0), scipy 'zyx'
inline constexpr euler_order xyx{0, 1, 0, euler_frame::extrinsic};  ///< R = R_x(a2) R_y(a1) R_x(a0), scipy 'xyx'
inline constexpr euler_order xzx{0, 2, 0, euler_frame::extrinsic};  ///< R = R_x(a2) R_z(a1) R_x(a0), scipy 'xzx'
inline constexpr euler_order yxy{1, 0, 1, euler_frame::extrinsic};  ///< R = R_y(a2) R_x(a1) R_y(a0), scipy 'yxy'
inline constexpr euler_order yzy{1, 2, 1, euler_frame::extrinsic};  ///< R = R_y(a2) R_z(a1) R_y(a0), scipy 'yzy'
inline constexpr euler_order zxz{2, 0, 2, euler_frame::extrinsic};  ///< R = R_z(a2) R_x(a1) R_z(a0), scipy 'zxz'
inline constexpr euler_order zyz{2, 1, 2, euler_frame::extrinsic};  ///< R = R_z(a2) R_y(a1) R_z(a0), scipy 'zyz'
}  // namespace extrinsic

/// Intrinsic (moving-axis) conventions: intrinsic::xyz is R = R_x(a0) R_y(a1) R_z(a2), GLM's
/// eulerAngleXYZ, scipy 'XYZ'. intrinsic::zyx is the aerospace yaw-pitch-roll (a0 = yaw).
namespace intrinsic {
inline constexpr euler_order xyz{0, 1, 2, euler_frame::intrinsic};  ///< R = R_x(a0) R_y(a1) R_z(a2), scipy 'XYZ'
inline constexpr euler_order xzy{0, 2, 1, euler_frame::intrinsic};  ///< R = R_x(a0) R_z(a1) R_y(a2), scipy 'XZY'
inline constexpr euler_order yxz{1, 0, 2, euler_frame::intrinsic};  ///< R = R_y(a0) R_x(a1) R_z(a2), scipy 'YXZ'
inline constexpr euler_order yzx{1, 2, 0, euler_frame::intrinsic};  ///< R = R_y(a0) R_z(a1) R_x(a2), scipy 'YZX'
inline constexpr euler_order zxy{2, 0, 1, euler_frame::intrinsic};  ///< R = R_z(a0) R_x(a1) R_y(a2), scipy 'ZXY'
inline constexpr euler_order zyx{2, 1, 0, euler_frame::intrinsic};  ///< R = R_z(a0) R_y(a1) R_x(a2), scipy 'ZYX'
inline constexpr euler_order xyx{0, 1, 0, euler_frame::intrinsic};  ///< R = R_x(a0) R_y(a1) R_x(a2), scipy 'XYX'
inline constexpr euler_order xzx{0, 2, 0, euler_frame::intrinsic};  ///< R = R_x(a0) R_z(a1) R_x(a2), scipy 'XZX'
inline constexpr euler_order yxy{1, 0, 1, euler_frame::intrinsic};  ///< R = R_y(a0) R_x(a1) R_y(a2), scipy 'YXY'
inline constexpr euler_order yzy{1, 2, 1, euler_frame::intrinsic};  ///< R = R_y(a0) R_z(a1) R_y(a2), scipy 'YZY'
inline constexpr euler_order zxz{2, 0, 2, euler_frame::intrinsic};  ///< R = R_z(a0) R_x(a1) R_z(a2), scipy 'ZXZ'
inline constexpr euler_order zyz{2, 1, 2, euler_frame::intrinsic};  ///< R = R_z(a0) R_y(a1) R_z(a2), scipy 'ZYZ'
}  // namespace intrinsic

/// All 24 conventions, in euler_order::index() order (12 extrinsic, then 12 intrinsic).
inline constexpr std::array<euler_order, 24> euler_orders{
    extrinsic::xyz, extrinsic::xzy, extrinsic::yxz, extrinsic::yzx, extrinsic::zxy, extrinsic::zyx,
    extrinsic::xyx, extrinsic::xzx, extrinsic::yxy, extrinsic::yzy, extrinsic::zxz, extrinsic::zyz,
    intrinsic::xyz, intrinsic::xzy, intrinsic::yxz, intrinsic::yzx, intrinsic::zxy, intrinsic::zyx,
    intrinsic::xyx, intrinsic::xzx, intrinsic::yxy, intrinsic::yzy, intrinsic::zxz, intrinsic::zyz};

inline namespace ORIENT_ISA_NAMESPACE {

/// Parses a convention as scipy spells it: three letters, all lower case for extrinsic ("xyz",
/// "zxz") or all upper case for intrinsic ("XYZ", "ZXZ"), consecutive axes different.
/// status::unknown_name for anything else: mixed case ("XyZ"), repeated consecutive axes ("xxy"),
/// other letters ("abc"), wrong length ("ab", ""). The value of a failed parse is an invalid order
/// (axes 3 3 3: valid() is false, name() is "invalid"), the order's counterpart of a NaN-filled
/// value: from_euler, to_mat3 and to_euler given it return NaN, so an ignored status cannot
/// pass for a convention. constexpr.
/// \param name the convention's name, e.g. "xyz" or "ZXZ"
/// \return the order and status::ok, or an invalid order and status::unknown_name
constexpr checked<euler_order> parse_euler_order(std::string_view name) noexcept {
  const checked<euler_order> bad{euler_order{3, 3, 3, euler_frame::extrinsic}, status::unknown_name};
  if (name.size() != 3) return bad;
  std::size_t axes[3] = {3, 3, 3};
  int upper = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const char c = name[i];
    if (c >= 'x' && c <= 'z')
      axes[i] = static_cast<std::size_t>(c - 'x');
    else if (c >= 'X' && c <= 'Z') {
      axes[i] = static_cast<std::size_t>(c - 'X');
      ++upper;
    } else
      return bad;
  }
  if (upper != 0 && upper != 3) return bad;
  const euler_order order{axes[0], axes[1], axes[2], upper == 3 ? euler_frame::intrinsic : euler_frame::extrinsic};
  if (!order.valid()) return bad;
  return {order, status::ok};
}

// ---- Euler -> rotation ---------------------------------------------------------------------------

/// The unit quaternion of Euler angles e in convention `order`:
///
///     extrinsic (i, j, k):  q = q_k(a2) q_j(a1) q_i(a0),   intrinsic (i, j, k):  q = q_i(a0) q_j(a1) q_k(a2),
///
/// with q_n(a) = cos(a/2) + sin(a/2) e_n, multiplied as sparse quaternions (every component of the
/// result is one product per factor, summed in two terms: no matrix, no renormalisation). sin/cos
/// are orient::kernels::sincos_bounded (branch-free, so loops over from_euler vectorise; float
/// without AVX uses std::sin / std::cos, faster in scalar code, see detail::half_angle_sincos): accurate
/// for |a| <= 2 sincos_domain (2^15 rad double, 2^21 float); up to |a| = 2^51 the kernels' reduction
/// adds at most half an ulp of a/2 (relative eps/2 of the angle, like one more rounding of it), and
/// from |a| = 2^51 on, or for infinite angles, the result is NaN (see detail::half_angle_sincos;
/// to_mat3 follows the same rule; long double uses std:: and is exact for every finite
/// angle). NaN for an invalid order. Measured rotation error <= 2.2 eps (float, double, long double, all 24
/// conventions, |a| < 4.2), unit to 1.3 eps (tests/euler_accuracy_test.cpp), unchanged by the kernels.
/// Cost: three sincos of the half angles and the products of three axis quaternions (9 multiplies
/// beyond the first); branch-free, so loops over it vectorise (speed: docs/performance.md).
/// \param e Euler angles in radians, angle i about axis i of the sequence
/// \param order the convention; an invalid one gives NaN angles
/// \return the unit quaternion; NaN for an invalid order or an angle the kernels refuse (see above)
template <class T> ORIENT_KERNELS_INLINE quat<T> from_euler(const euler<T>& e, const euler_order& order) noexcept;

/// The conventions by name: from_euler(e, "ZXY") is from_euler(e, parse_euler_order("ZXY").value),
/// and so for to_mat3, to_mat4, to_euler, to_euler_decomposition and the degree functions below.
/// They accept exactly the 24 names parse_euler_order accepts ("xyz" extrinsic, "XYZ" intrinsic,
/// scipy's spelling); any other name gives NaN, as an invalid euler_order does (call
/// parse_euler_order for the status: status::unknown_name). The name is parsed on every call (three
/// characters; constexpr): in a loop, parse it once and pass the euler_order.
/// \param e Euler angles in radians, angle i about axis i of the sequence
/// \param order_name the convention as scipy spells it ("xyz" extrinsic, "XYZ" intrinsic); any other name gives NaN
/// \return from_euler(e, parse_euler_order(order_name).value)
template <class T> inline quat<T> from_euler(const euler<T>& e, std::string_view order_name) noexcept {
  return from_euler(e, parse_euler_order(order_name).value);
}

/// The rotation matrix of Euler angles e in convention `order`, as the product of the three
/// elementary matrices (extrinsic (i, j, k): R_k(a2) R_j(a1) R_i(a0); intrinsic: R_i(a0) R_j(a1)
/// R_k(a2)), built from sin/cos of the full angles (std::sin / std::cos); the zeros of the
/// elementary matrices stay exact. Equal to to_mat3(from_euler(e, order)) up to rounding, with the
/// same domain: NaN for an invalid order and, in float and double, for any |angle| >= 2^51 or
/// infinite (detail::euler_angle_limit: from_euler refuses those, so both functions say NaN rather
/// than one of them a rotation; long double: both exact for every finite angle).
/// Measured <= 1.2 eps per element (tests/euler_accuracy_test.cpp).
/// \param e Euler angles in radians, angle i about axis i of the sequence
/// \param order the convention; an invalid one gives NaN angles
/// \return the rotation matrix; NaN for an invalid order or a refused angle
template <class T> inline mat3<T> to_mat3(const euler<T>& e, const euler_order& order) noexcept;
/// to_mat3 with the convention by name (see from_euler(e, name)).
/// \param e Euler angles in radians, angle i about axis i of the sequence
/// \param order_name the convention as scipy spells it ("xyz" extrinsic, "XYZ" intrinsic); any other name gives NaN
/// \return to_mat3(e, parse_euler_order(order_name).value)
template <class T> inline mat3<T> to_mat3(const euler<T>& e, std::string_view order_name) noexcept {
  return to_mat3(e, parse_euler_order(order_name).value);
}

/// to_mat3() as a homogeneous 4x4 matrix (no translation).
/// \param e Euler angles in radians, angle i about axis i of the sequence
/// \param order the convention; an invalid one gives NaN angles
/// \return the 4x4 matrix with to_mat3(e, order) in its upper left, last row and column (0 0 0 1)
template <class T> inline mat4<T> to_mat4(const euler<T>& e, const euler_order& order) noexcept {
  return to_mat4(to_mat3(e, order));
}
/// to_mat4 with the convention by name.
/// \param e Euler angles in radians, angle i about axis i of the sequence
/// \param order_name the convention as scipy spells it ("xyz" extrinsic, "XYZ" intrinsic); any other name gives NaN
/// \return to_mat4(e, parse_euler_order(order_name).value)
template <class T> inline mat4<T> to_mat4(const euler<T>& e, std::string_view order_name) noexcept {
  return to_mat4(to_mat3(e, order_name));
}

// ---- rotation -> Euler ---------------------------------------------------------------------------

/// Everything to_euler_decomposition() learns about a rotation besides its canonical angles.
template <class T> struct euler_decomposition {
  /// The canonical triple (as to_euler returns it).
  euler<T> angles;
  /// True when lock_distance <= the lock tolerance: then a1 is exactly the lock value (+-pi/2,
  /// resp. 0 or pi, rounded to T), a2 == 0 and a0 == coupled_angle.
  bool gimbal_lock;
  /// How far the rotation is from gimbal lock: |a1 - nearest lock value| in [0, pi/2] (lock values
  /// +-pi/2 for Tait-Bryan, 0 and pi for proper Euler), which is also the rotation angle from q to
  /// the nearest gimbal-locked rotation. Accurate to ~1 eps absolute at every distance.
  T lock_distance;
  /// Which combination of the outer angles the rotation determines near the nearest lock:
  /// +1 for a0 + a2, -1 for a0 - a2. The lost degree of freedom is the other combination.
  int coupling;
  /// The determined combination a0 + coupling * a2, wrapped to [-pi, pi], computed directly from q
  /// (accurate to ~1 eps even where a0 and a2 separately are ill-conditioned).
  T coupled_angle;
};

/// The default lock tolerance of to_euler_decomposition and the continuity-preserving to_euler, in
/// radians of middle angle: 2 eps. Derivation: snapping the middle angle to the lock value moves the rotation by exactly lock_distance (the rotation distance to
/// the locked set, see euler_decomposition), and at lock only a0 +- a2 matters, which we compute
/// to ~1.4 eps; so snapping within 2 eps costs <= 3.4 eps, inside the 4-eps contract. A quaternion
/// built exactly at lock and rounded to T stays exactly at lock (the lock conditions are
/// equalities of |components|, which rounding preserves), so exact lock needs no tolerance at all;
/// the tolerance catches what arithmetic puts within a few eps of lock: from_euler of the rounded
/// pi/2 lands up to 1.8 eps away (double; 0.7 float), to_quat of a rounded locked matrix up to
/// 1.3 eps (measured over all 24 conventions). 2 eps recognises all of those, 1 eps only 91 %.
template <class T> inline constexpr T euler_lock_tolerance = T(2) * eps_v<T>;

/// Canonical Euler angles of the rotation q in convention `order`, with gimbal-lock information.
///
/// Method: Bernardes & Viollet's direct formulation with product-of-complex outer angles (header
/// comment). Ranges: a0, a2 in [-pi, pi]; a1 in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper).
/// Gimbal lock: when lock_distance <= lock_tolerance (radians of middle angle, default 2 eps; see
/// euler_lock_tolerance for the derivation), a1 is set to the exact lock value, a2 = 0
/// and a0 carries the determined combination (scipy's rule). Larger tolerances trade up to
/// `lock_tolerance` radians of rotation error for a guaranteed a2 = 0 near lock.
/// Input: any non-zero finite q, not necessarily unit (the angles are those of q / |q|; only ratios
/// of components are used); components must stay within sqrt of T's range (no hypot scaling).
/// A zero or NaN quaternion or an invalid order gives NaN angles. q and -q give identical results.
/// Measured rotation error of the returned angles, all 24 conventions, float and double, random,
/// near lock (1e-15 .. 1e-3 and just inside / outside the tolerance) and exactly at lock, unit and
/// non-unit q: <= 3.4 eps (the bound derived above; measured maxima in docs/euler.md, ~2.9 eps;
/// float ~2.1 eps since it is computed in double). tests/euler_accuracy_test.cpp. atan2 and sqrt are
/// orient::kernels (float: the float-accuracy polynomial evaluated in double); the measured maxima
/// are unchanged by that (3.02 double, 2.80 float, worst over all tests of the file).
/// \param q the rotation, any finite non-zero quaternion (need not be unit)
/// \param order the convention; an invalid one gives NaN angles
/// \param lock_tolerance radians of middle angle within which the rotation counts as gimbal-locked
/// \return the canonical angles with gimbal_lock, lock_distance, coupling and coupled_angle
template <class T>
inline euler_decomposition<T> to_euler_decomposition(
    const quat<T>& q, const euler_order& order, detail::type_identity_t<T> lock_tolerance = euler_lock_tolerance<T>) noexcept;

/// Canonical Euler angles of q in convention `order`: to_euler_decomposition(q, order).angles (bit for bit),
/// without the two extra atan2 for the lock report and without a branch on the data
/// (detail::euler_core), so loops over it vectorise. Same ranges, lock rule, domain and error
/// bound. Cost: two square roots and three atan2 (float: in double); speed: docs/performance.md.
/// \param q the rotation, any finite non-zero quaternion (need not be unit)
/// \param order the convention; an invalid one gives NaN angles
/// \return the canonical angles; NaN for a zero or NaN q or an invalid order
template <class T> ORIENT_KERNELS_INLINE euler<T> to_euler(const quat<T>& q, const euler_order& order) noexcept;
/// to_euler with the convention by name (see from_euler(e, name)).
/// \param q the rotation, any finite non-zero quaternion (need not be unit)
/// \param order_name the convention as scipy spells it ("xyz" extrinsic, "XYZ" intrinsic); any other name gives NaN
/// \return to_euler(q, parse_euler_order(order_name).value)
template <class T> inline euler<T> to_euler(const quat<T>& q, std::string_view order_name) noexcept {
  return to_euler(q, parse_euler_order(order_name).value);
}

/// Canonical Euler angles of a rotation matrix: to_euler(to_quat(m), order). m must be a rotation
/// (orthonormal, det +1; use to_quat_nearest / checked_to_quat for anything else). Measured
/// rotation error against m <= 3 eps (to_quat's <= 1.5 eps plus to_euler's).
/// \param m a rotation matrix (orthonormal, det +1)
/// \param order the convention; an invalid one gives NaN angles
/// \return the canonical angles
template <class T> inline euler<T> to_euler(const mat3<T>& m, const euler_order& order) noexcept {
  return to_euler(to_quat(m), order);
}
/// to_euler of a rotation matrix with the convention by name (see from_euler(e, name)).
/// \param m a rotation matrix (orthonormal, det +1)
/// \param order_name the convention as scipy spells it ("xyz" extrinsic, "XYZ" intrinsic); any other name gives NaN
/// \return to_euler(to_quat(m), parse_euler_order(order_name).value)
template <class T> inline euler<T> to_euler(const mat3<T>& m, std::string_view order_name) noexcept {
  return to_euler(to_quat(m), parse_euler_order(order_name).value);
}

/// to_euler_decomposition for a rotation matrix: to_euler_decomposition(to_quat(m), order, lock_tolerance).
/// \param m a rotation matrix (orthonormal, det +1)
/// \param order the convention; an invalid one gives NaN angles
/// \param lock_tolerance radians of middle angle within which the rotation counts as gimbal-locked
/// \return the canonical angles with the gimbal-lock information
template <class T>
inline euler_decomposition<T> to_euler_decomposition(
    const mat3<T>& m, const euler_order& order, detail::type_identity_t<T> lock_tolerance = euler_lock_tolerance<T>) noexcept {
  return to_euler_decomposition(to_quat(m), order, lock_tolerance);
}
/// to_euler_decomposition with the convention by name (see from_euler(e, name)).
/// \param q the rotation, any finite non-zero quaternion (need not be unit)
/// \param order_name the convention as scipy spells it ("xyz" extrinsic, "XYZ" intrinsic); any other name gives NaN
/// \param lock_tolerance radians of middle angle within which the rotation counts as gimbal-locked
/// \return to_euler_decomposition(q, parse_euler_order(order_name).value, lock_tolerance)
template <class T>
inline euler_decomposition<T> to_euler_decomposition(
    const quat<T>& q, std::string_view order_name, detail::type_identity_t<T> lock_tolerance = euler_lock_tolerance<T>) noexcept {
  return to_euler_decomposition(q, parse_euler_order(order_name).value, lock_tolerance);
}
/// to_euler_decomposition of a rotation matrix with the convention by name (see from_euler(e, name)).
/// \param m a rotation matrix (orthonormal, det +1)
/// \param order_name the convention as scipy spells it ("xyz" extrinsic, "XYZ" intrinsic); any other name gives NaN
/// \param lock_tolerance radians of middle angle within which the rotation counts as gimbal-locked
/// \return to_euler_decomposition(to_quat(m), parse_euler_order(order_name).value, lock_tolerance)
template <class T>
inline euler_decomposition<T> to_euler_decomposition(
    const mat3<T>& m, std::string_view order_name, detail::type_identity_t<T> lock_tolerance = euler_lock_tolerance<T>) noexcept {
  return to_euler_decomposition(to_quat(m), parse_euler_order(order_name).value, lock_tolerance);
}

// ---- continuity-preserving extraction ------------------------------------------------------------

/// The Euler angles of q in convention `order` nearest to `previous`: for animation curves and
/// user interfaces, where consecutive triples must not jump by 2 pi or flip between the two
/// solutions.
///
/// "Nearest" is the Euclidean distance between angle triples, over every triple that describes q:
/// the two solutions (a0, a1, a2) and (a0 + pi, pi - a1, a2 + pi) [Tait-Bryan] or
/// (a0 + pi, -a1, a2 + pi) [proper Euler], each angle shifted by any multiple of 2 pi and, at gimbal
/// lock (lock_distance <= lock_tolerance, as in to_euler_decomposition), the whole line a0 + coupling a2 =
/// coupled_angle (mod 2 pi), of which we take the point nearest to previous:
///
///     d = wrap(coupled - (p0 + c p2)),  a0 = p0 + d/2,  a2 = p2 + c d/2.
///
/// Near (not at) lock, where the exact triples' outer angles carry noise ~eps / lock_distance, the
/// result is moved along the lost combination towards previous by as much as costs <= eps/2 of
/// rotation, so sampled paths that pass within a few eps of lock do not show that noise as jumps.
/// The result need not be canonical: angles accumulate past +-pi as the curve turns. The second
/// solution is formed by atan2 with negated / swapped arguments, not by adding a rounded pi, so it
/// is as accurate as the first; 2 pi shifts use fma and a two-part 2 pi; float works in double.
/// Rotation error: to_euler's plus the final rounding of each returned angle (half an ulp of its
/// magnitude: 1 eps per angle below 4 rad, 2 eps below 8 rad). Measured <= 4 eps while all
/// |angles| < 4 and <= 6 eps below 8 (tests/euler_test.cpp, `Continuity*` and `*Nearest*`).
/// \param q the rotation, any finite non-zero quaternion (need not be unit)
/// \param order the convention; an invalid one gives NaN angles
/// \param previous the angles (radians) to stay nearest to, e.g. the previous sample's
/// \param lock_tolerance radians of middle angle within which the rotation counts as gimbal-locked
/// \return the triple describing q nearest to previous (not necessarily canonical); NaN for a zero or
///         NaN q or an invalid order
template <class T>
inline euler<T> to_euler(const quat<T>& q, const euler_order& order, const euler<T>& previous,
                         detail::type_identity_t<T> lock_tolerance = euler_lock_tolerance<T>) noexcept;

/// Continuity-preserving extraction from a rotation matrix: to_euler(to_quat(m), order, previous).
/// \param m a rotation matrix (orthonormal, det +1)
/// \param order the convention; an invalid one gives NaN angles
/// \param previous the angles (radians) to stay nearest to, e.g. the previous sample's
/// \param lock_tolerance radians of middle angle within which the rotation counts as gimbal-locked
/// \return the triple describing m nearest to previous
template <class T>
inline euler<T> to_euler(const mat3<T>& m, const euler_order& order, const euler<T>& previous,
                         detail::type_identity_t<T> lock_tolerance = euler_lock_tolerance<T>) noexcept {
  return to_euler(to_quat(m), order, previous, lock_tolerance);
}
/// The continuity-preserving extraction with the convention by name (see from_euler(e, name)).
/// \param q the rotation, any finite non-zero quaternion (need not be unit)
/// \param order_name the convention as scipy spells it ("xyz" extrinsic, "XYZ" intrinsic); any other name gives NaN
/// \param previous the angles (radians) to stay nearest to, e.g. the previous sample's
/// \param lock_tolerance radians of middle angle within which the rotation counts as gimbal-locked
/// \return to_euler(q, parse_euler_order(order_name).value, previous, lock_tolerance)
template <class T>
inline euler<T> to_euler(const quat<T>& q, std::string_view order_name, const euler<T>& previous,
                         detail::type_identity_t<T> lock_tolerance = euler_lock_tolerance<T>) noexcept {
  return to_euler(q, parse_euler_order(order_name).value, previous, lock_tolerance);
}
/// The continuity-preserving extraction from a rotation matrix with the convention by name.
/// \param m a rotation matrix (orthonormal, det +1)
/// \param order_name the convention as scipy spells it ("xyz" extrinsic, "XYZ" intrinsic); any other name gives NaN
/// \param previous the angles (radians) to stay nearest to, e.g. the previous sample's
/// \param lock_tolerance radians of middle angle within which the rotation counts as gimbal-locked
/// \return to_euler(to_quat(m), parse_euler_order(order_name).value, previous, lock_tolerance)
template <class T>
inline euler<T> to_euler(const mat3<T>& m, std::string_view order_name, const euler<T>& previous,
                         detail::type_identity_t<T> lock_tolerance = euler_lock_tolerance<T>) noexcept {
  return to_euler(to_quat(m), parse_euler_order(order_name).value, previous, lock_tolerance);
}

// ---- degrees -------------------------------------------------------------------------------------

/// Euler angles in degrees at the edges of a program (user interfaces, file formats, Unity's and
/// Unreal's inspectors): the radian functions with angles.hpp's conversions on the way in and out.
///
///     from_euler_deg(e_deg, order)                 = from_euler(deg_to_rad(e_deg), order)
///     to_euler_deg(q, order)                       = rad_to_deg(to_euler(q, order))
///     to_euler_deg(q, order, previous_deg)         = rad_to_deg(to_euler(q, order, deg_to_rad(previous_deg)))
///
/// (the lock tolerance stays in radians of middle angle, as in to_euler). Each conversion rounds
/// once (the product with pi / 180 or 180 / pi is formed in long double, angles.hpp): <= 1 ulp of
/// the angle in, <= 1 ulp out, on top of the radian functions' errors. Exact where it can be:
/// deg_to_rad(90) == pi_v<T> / 2, deg_to_rad(180) == pi_v<T>, and back, rad_to_deg(+-pi_v<T> / 2) ==
/// +-90 and rad_to_deg(pi_v<T>) == 180 in float, double and long double (checked at compile time in
/// tests/ergonomics_test.cpp). So a gimbal lock built from exactly 90 degrees (or 180, 0 for proper
/// Euler sequences) comes back as exactly 90 (180, 0) with a2 == 0: from_euler of the rounded pi/2
/// lands within the default lock tolerance, to_euler snaps the middle angle to pi_v<T> / 2.
/// Measured against the 113-bit reference (tests/ergonomics_test.cpp, all 24 conventions, outer
/// angles in [-180, 180], the middle one within a degree of neither lock), as rotation error:
/// from_euler_deg <= 6 eps (from_euler's 2.2 plus the three roundings of the angles; measured 2.48
/// float, 2.71 double, 2.72 long double), to_euler_deg <= 6.8 eps (to_euler's 3.4 plus the three
/// roundings, each <= 1.12 eps of a radian for |angle| <= 180 degrees; measured 3.52 / 3.18 / 3.61).
/// The round trip to_euler_deg(from_euler_deg({30, 45, 60})) gives 30, 45, 60 within 6 ulp of each
/// angle in every convention (measured worst 1 ulp float, 3 double, 2 long double).
/// NaN for an invalid order (or name) and for what the radian functions refuse.
/// \param e_deg Euler angles in degrees, angle i about axis i of the sequence
/// \param order the convention; an invalid one gives NaN
/// \return from_euler(deg_to_rad(e_deg), order), the unit quaternion
template <class T> inline quat<T> from_euler_deg(const euler<T>& e_deg, const euler_order& order) noexcept {
  return from_euler(deg_to_rad(e_deg), order);
}
/// from_euler_deg with the convention by name (see from_euler(e, name)); accuracy as from_euler_deg(e_deg, order).
/// \param e_deg Euler angles in degrees, angle i about axis i of the sequence
/// \param order_name the convention as scipy spells it ("xyz" extrinsic, "XYZ" intrinsic); any other name gives NaN
/// \return from_euler(deg_to_rad(e_deg), parse_euler_order(order_name).value)
template <class T> inline quat<T> from_euler_deg(const euler<T>& e_deg, std::string_view order_name) noexcept {
  return from_euler(deg_to_rad(e_deg), parse_euler_order(order_name).value);
}
/// Canonical Euler angles of q in degrees: rad_to_deg(to_euler(q, order)); exact +-90 / 180 at gimbal lock,
/// accuracy at from_euler_deg(e_deg, order).
/// \param q the rotation, any finite non-zero quaternion (need not be unit)
/// \param order the convention; an invalid one gives NaN
/// \return the canonical angles in degrees
template <class T> inline euler<T> to_euler_deg(const quat<T>& q, const euler_order& order) noexcept {
  return rad_to_deg(to_euler(q, order));
}
/// to_euler_deg with the convention by name (see from_euler(e, name)).
/// \param q the rotation, any finite non-zero quaternion (need not be unit)
/// \param order_name the convention as scipy spells it ("xyz" extrinsic, "XYZ" intrinsic); any other name gives NaN
/// \return rad_to_deg(to_euler(q, parse_euler_order(order_name).value))
template <class T> inline euler<T> to_euler_deg(const quat<T>& q, std::string_view order_name) noexcept {
  return rad_to_deg(to_euler(q, parse_euler_order(order_name).value));
}
/// The continuity-preserving to_euler in degrees: rad_to_deg(to_euler(q, order, deg_to_rad(previous_deg),
/// lock_tolerance)) (see from_euler_deg(e_deg, order)).
/// \param q the rotation, any finite non-zero quaternion (need not be unit)
/// \param order the convention; an invalid one gives NaN
/// \param previous_deg the angles (degrees) to stay nearest to, e.g. the previous sample's
/// \param lock_tolerance in radians of middle angle, as in to_euler
/// \return the triple (degrees) describing q nearest to previous_deg
template <class T>
inline euler<T> to_euler_deg(const quat<T>& q, const euler_order& order, const euler<T>& previous_deg,
                             detail::type_identity_t<T> lock_tolerance = euler_lock_tolerance<T>) noexcept {
  return rad_to_deg(to_euler(q, order, deg_to_rad(previous_deg), lock_tolerance));
}
/// The continuity-preserving to_euler_deg with the convention by name (see from_euler(e, name)).
/// \param q the rotation, any finite non-zero quaternion (need not be unit)
/// \param order_name the convention as scipy spells it ("xyz" extrinsic, "XYZ" intrinsic); any other name gives NaN
/// \param previous_deg the angles (degrees) to stay nearest to, e.g. the previous sample's
/// \param lock_tolerance in radians of middle angle, as in to_euler
/// \return rad_to_deg(to_euler(q, parse_euler_order(order_name).value, deg_to_rad(previous_deg), lock_tolerance))
template <class T>
inline euler<T> to_euler_deg(const quat<T>& q, std::string_view order_name, const euler<T>& previous_deg,
                             detail::type_identity_t<T> lock_tolerance = euler_lock_tolerance<T>) noexcept {
  return rad_to_deg(to_euler(q, parse_euler_order(order_name).value, deg_to_rad(previous_deg), lock_tolerance));
}

// ---- names of earlier versions (removed in the next version) ----------------------------------

/// \deprecated Renamed to_mat3(e, order); removed in the next version.
/// \param e Euler angles in radians, angle i about axis i of the sequence
/// \param order the convention; an invalid one gives NaN
/// \return to_mat3(e, order)
template <class T>
[[deprecated("orient: renamed to_mat3(e, order)")]] inline mat3<T> euler_to_mat3(const euler<T>& e,
                                                                                 const euler_order& order) noexcept {
  return to_mat3(e, order);
}
/// \deprecated Renamed to_mat4(e, order); removed in the next version.
/// \param e Euler angles in radians, angle i about axis i of the sequence
/// \param order the convention; an invalid one gives NaN
/// \return to_mat4(e, order)
template <class T>
[[deprecated("orient: renamed to_mat4(e, order)")]] inline mat4<T> euler_to_mat4(const euler<T>& e,
                                                                                 const euler_order& order) noexcept {
  return to_mat4(e, order);
}
/// \deprecated Renamed to_euler_decomposition(q, order, lock_tolerance); removed in the next version.
/// \param q the rotation, any finite non-zero quaternion (need not be unit)
/// \param order the convention; an invalid one gives NaN
/// \param lock_tolerance radians of middle angle within which the rotation counts as gimbal-locked
/// \return to_euler_decomposition(q, order, lock_tolerance)
template <class T>
[[deprecated("orient: renamed to_euler_decomposition")]] inline euler_decomposition<T> to_euler_ex(
    const quat<T>& q, const euler_order& order, detail::type_identity_t<T> lock_tolerance = euler_lock_tolerance<T>) noexcept {
  return to_euler_decomposition(q, order, lock_tolerance);
}
/// \deprecated Renamed to_euler_decomposition(m, order, lock_tolerance); removed in the next version.
/// \param m a rotation matrix (orthonormal, det +1)
/// \param order the convention; an invalid one gives NaN
/// \param lock_tolerance radians of middle angle within which the rotation counts as gimbal-locked
/// \return to_euler_decomposition(m, order, lock_tolerance)
template <class T>
[[deprecated("orient: renamed to_euler_decomposition")]] inline euler_decomposition<T> to_euler_ex(
    const mat3<T>& m, const euler_order& order, detail::type_identity_t<T> lock_tolerance = euler_lock_tolerance<T>) noexcept {
  return to_euler_decomposition(m, order, lock_tolerance);
}

namespace detail {

// ---- conventions ---------------------------------------------------------------------------------

inline constexpr const char* euler_order_names[25] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx",    "xzx", "yxy",
                                                      "yzy", "zxz", "zyz", "XYZ", "XZY", "YXZ", "YZX",    "ZXY", "ZYX",
                                                      "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ", "invalid"};

// ---- Euler -> rotation ---------------------------------------------------------------------------

/// (c + s e_axis) * p: a quaternion times an elementary one on the left, 2 products per component:
///   axis 0: (c w - s x, c x + s w, c y - s z, c z + s y)
///   axis 1: (c w - s y, c x + s z, c y + s w, c z - s x)
///   axis 2: (c w - s z, c x - s y, c y + s x, c z + s w)
/// written as one expression whose second operands are selected by the axis (c y - s z is
/// c y + s (-z), the same rounding). The selects are bit-mask blends (detail::pick): with a constant
/// axis they fold away; with an axis known only at run time (an order read from a file) they are
/// integer operations a loop vectoriser widens, so a loop over from_euler still vectorises, where a
/// switch or a ?: (compiled as branches) would not.
template <class T> ORIENT_FORCE_INLINE quat<T> axis_times(std::size_t axis, T c, T s, const quat<T>& p) noexcept {
  const bool x_axis = axis == 0, y_axis = axis == 1;
  const T on_axis = pick(x_axis, p.x, pick(y_axis, p.y, p.z));
  const T to_x = pick(x_axis, p.w, pick(y_axis, p.z, -p.y));
  const T to_y = pick(x_axis, -p.z, pick(y_axis, p.w, p.x));
  const T to_z = pick(x_axis, p.y, pick(y_axis, -p.x, p.w));
  return {c * p.w - s * on_axis, c * p.x + s * to_x, c * p.y + s * to_y, c * p.z + s * to_z};
}

/// Component `axis` (0 = x, 1 = y, anything else z) of q's vector part, by blends (see axis_times).
template <class T> ORIENT_FORCE_INLINE T axis_component(std::size_t axis, const quat<T>& q) noexcept {
  return pick(axis == 0, q.x, pick(axis == 1, q.y, q.z));
}

/// The |angle| from which from_euler and to_mat3 return NaN: 2^51 for float and double (see
/// half_angle_sincos), none for long double (std::sin / std::cos, exact for every finite angle).
template <class T>
inline constexpr T euler_angle_limit = std::is_same<T, long double>::value ? std::numeric_limits<T>::infinity() : T(0x1p51);

/// sin and cos of a half angle for from_euler: kernels::sincos_bounded, NaN for |h| >= 2^50
/// (euler_angle_limit / 2). Between sincos_domain and 2^50 the reduction n = round(2h/pi) < 2^51
/// still works and loses at most half an ulp of h (kernels.hpp); beyond, ulp(h) >= 1/4 rad and the
/// kernel's result would be arbitrary, so the angles are refused. long double forwards to std::
/// (exact everywhere). Both selects are bit-mask blends (no branch).
template <class T> ORIENT_KERNELS_INLINE kernels::sincos_result<T> half_angle_sincos(T h) noexcept {
  if constexpr (std::is_same<T, long double>::value) {
    return kernels::sincos(h);
  } else {
#if !ORIENT_HAS_AVX
    // Scalar float code (no AVX: the loop would not vectorise anyway): glibc's sinf / cosf are faster
    // than the float kernel, which evaluates in double with bit-mask selects (kernels.hpp, -O2 figures).
    // Both are within 0.5 ulp; the NaN rule below is the same on both paths.
    const kernels::sincos_result<T> sc =
        std::is_same<T, float>::value ? kernels::sincos_result<T>{std::sin(h), std::cos(h)} : kernels::sincos_bounded(h);
#else
    const kernels::sincos_result<T> sc = kernels::sincos_bounded(h);
#endif
    const bool ok = std::fabs(h) < euler_angle_limit<T> / T(2);
    constexpr T nan = std::numeric_limits<T>::quiet_NaN();
    return {detail::pick(ok, sc.sin, nan), detail::pick(ok, sc.cos, nan)};
  }
}

/// The elementary quaternion cos(h) + sin(h) e_axis.
template <class T> ORIENT_FORCE_INLINE quat<T> axis_quat(std::size_t axis, T c, T s) noexcept {
  return {c, pick(axis == 0, s, T(0)), pick(axis == 1, s, T(0)), pick(axis > 1, s, T(0))};
}

// ---- rotation -> Euler ---------------------------------------------------------------------------

/// euler_core's lock slope for the default tolerance, in the working precision: tolerance / 2
/// (tan(tolerance / 2) to far below eps). Shared by to_euler and batch::to_euler.
template <class T>
inline constexpr working_t<T> default_lock_slope = static_cast<working_t<T>>(euler_lock_tolerance<T>) / working_t<T>(2);

/// atan2 of the Euler extraction, in working precision W. F (float accuracy, W = double): the float
/// kernels' atan2 polynomial evaluated in double (relative error 2^-35, kernels.hpp), far below
/// float's eps and cheaper than the double-accuracy kernel. kernels:: (not libm) because they are
/// branch-free and vectorise.
template <class W, bool F> ORIENT_KERNELS_INLINE W euler_atan2(W y, W x) noexcept {
  if constexpr (F)
    return kernels::detail::atan2_d<true>(y, x);
  else
    return kernels::atan2(y, x);
}

/// The square root of the scalar extraction: kernels::detail::loop_sqrt (correctly rounded; no errno
/// call with AVX, so loops vectorise). The batch layer passes its own (batch/elements.hpp).
struct euler_loop_sqrt {
  template <class W> static ORIENT_FORCE_INLINE W sqrt(W x) noexcept { return kernels::detail::loop_sqrt(x); }
};

/// A convention as the extrinsic axis sequence (i, j, k) the extraction works with: intrinsic
/// (i, j, k) is extrinsic (k, j, i) with the angles reversed. Constant when the order is (the batch
/// layer's loops), so every test on it folds away.
struct euler_axes {
  std::size_t i, j, k;
  bool intrinsic;
};
ORIENT_FORCE_INLINE constexpr euler_axes extrinsic_axes(const euler_order& order) noexcept {
  const bool in = order.is_intrinsic();
  return {order.axis(in ? 2 : 0), order.axis(1), order.axis(in ? 0 : 2), in};
}

/// The Bernardes-Viollet coordinates of q for an extrinsic sequence (i, j, k): q in the frame where
/// the sequence is the proper-Euler (i, j, i). Scale-invariant (only ratios are used later).
template <class T> struct hopf_coordinates {
  T A, B, C, D;  // (cos(b/2) cos p, cos(b/2) sin p, sin(b/2) cos m, sin(b/2) sin m) times a scale
  T rab, rcd;    // |(A, B)| and |(C, D)|
  T sign;        // +1 for proper Euler; the Levi-Civita sign of (i, j, k) for Tait-Bryan
  bool tait_bryan;
};

template <class Sqrt, class T>
ORIENT_FORCE_INLINE hopf_coordinates<T> to_hopf(const quat<T>& q, const euler_axes& axes) noexcept {
  // q's components along the sequence's axes, selected (not indexed: a loop over an order known
  // only at run time still vectorises, see axis_times).
  const std::size_t i = axes.i, j = axes.j;
  const std::size_t l = 3 - i - j;  // the axis not in {i, j}
  const T vi = axis_component(i, q), vj = axis_component(j, q), vl = axis_component(l, q);
  const T parity = pick(j == (i + 1) % 3, T(1), T(-1));  // e_i e_j = parity e_l
  hopf_coordinates<T> h{};
  h.tait_bryan = (axes.k != i);
  const bool tb = h.tait_bryan;
  // Proper Euler: (w, v_i, v_j, parity v_l). Tait-Bryan: multiplying by the fixed rotation that
  // turns axis k into axis i (a quarter turn about j) maps the sequence to the proper one; the map
  // is sqrt(2) times orthogonal. Both formed, one picked (blends: no branch on the order).
  h.A = pick(tb, q.w - vj, q.w);
  h.B = pick(tb, vi + parity * vl, vi);
  h.C = pick(tb, vj + q.w, vj);
  h.D = pick(tb, parity * vl - vi, parity * vl);
  h.sign = pick(tb, parity, T(1));
  h.rab = Sqrt::sqrt(h.A * h.A + h.B * h.B);
  h.rcd = Sqrt::sqrt(h.C * h.C + h.D * h.D);
  return h;
}

/// What euler_core finds: the canonical angles (NaN for a zero or NaN q), the coordinates they
/// came from, which lock is nearer and whether q is within the tolerance of it.
template <class T> struct euler_core_result {
  euler<T> angles;
  hopf_coordinates<T> h;
  bool near_zero;  // b = 0 (|CD| <= |AB|) is the nearer lock, else b = pi
  bool lock;
};

/// The one Euler extraction of orient, in working precision T: to_euler, to_euler_decomposition, the
/// continuity-preserving to_euler and batch::to_euler all call it (F: float accuracy in double
/// arithmetic; Sqrt: the square root, see euler_loop_sqrt). Lock test: min(rab, rcd) <=
/// max(rab, rcd) lock_slope, lock_slope = tan(tolerance / 2) (tolerance / 2 for the default, where
/// they agree to far below eps). No branch on the data: the lock case is folded into the same
/// three atan2 by selecting their arguments (at lock, the outer angle that carries the determined
/// combination is atan2 of 2p's or -2m's arguments, the other is 0; the middle angle is the lock
/// value), the zero / NaN quaternion into a final select, so loops over it vectorise.
/// (atan2(-y, x) == -atan2(y, x) exactly, kernels and libm alike, so -2m is atan2 of the negated
/// argument.) Derivation of the angles in docs/euler.md.
template <bool F, class Sqrt, class T>
ORIENT_FORCE_INLINE euler_core_result<T> euler_core(const quat<T>& q, const euler_axes& axes, T lock_slope) noexcept {
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  const bool in = axes.intrinsic;
  const hopf_coordinates<T> h = to_hopf<Sqrt>(q, axes);
  const T A = h.A, B = h.B, C = h.C, D = h.D;
  const bool valid = h.rab + h.rcd > T(0);
  // Which lock is nearer: b = 0 (|CD| small) or b = pi (|AB| small), b the proper-form middle angle.
  const bool near_zero = h.rcd <= h.rab;
  const T small_value = pick(near_zero, h.rcd, h.rab), large = pick(near_zero, h.rab, h.rcd);
  const bool lock = small_value <= large * lock_slope;
  // Middle angle (user's a1; the same in both frames): b - pi/2 = 2 atan2(rcd - rab, rcd + rab)
  // (Tait-Bryan), b = 2 atan2(rcd, rab) (proper).
  // Every choice below that depends on the order is a blend of arguments (detail::pick), not a
  // branch, so a loop over an order known only at run time vectorises like one over a constant.
  const bool tb = h.tait_bryan;
  const T lock_a1 = pick(tb, pick(near_zero, -pi_v<T> / T(2), pi_v<T> / T(2)), pick(near_zero, T(0), pi_v<T>));
  const T free_a1 = T(2) * euler_atan2<T, F>(pick(tb, h.rcd - h.rab, h.rcd), pick(tb, h.rcd + h.rab, h.rab));
  const T a1 = pick(lock, lock_a1, free_a1);
  // Outer angles in the extrinsic proper form: E0 = p - m, E2 = sign (p + m), as products of
  // complex numbers; 2p = arg((A + iB)^2), -2m = arg(conj(C + iD)^2).
  const T y0 = B * C - A * D, x0 = A * C + B * D, y2 = B * C + A * D, x2 = A * C - B * D;
  // Lock arguments: 2p near b = 0; near b = pi, -2m for the extrinsic E0 and 2m for the intrinsic E2
  // (the user's a2 is the one set to 0: E2 extrinsic, E0 intrinsic).
  const T ly = pick(near_zero, T(2) * A * B, pick(in, T(2), T(-2)) * C * D);
  const T lx = pick(near_zero, (A - B) * (A + B), (C - D) * (C + D));
  // At lock the extrinsic form takes E0 from the lock arguments and sets E2 = 0, the intrinsic
  // form the other way round.
  const bool lock0 = lock && !in, lock2 = lock && in;
  const T e0 = pick(lock2, T(0), euler_atan2<T, F>(pick(lock0, ly, y0), pick(lock0, lx, x0)));
  const T e2 = pick(lock0, T(0), h.sign * euler_atan2<T, F>(pick(lock2, ly, y2), pick(lock2, lx, x2)));
  const euler<T> r{pick(in, e2, e0), a1, pick(in, e0, e2)};
  return {{pick(valid, r.a0, nan), pick(valid, r.a1, nan), pick(valid, r.a2, nan)}, h, near_zero, lock};
}

/// euler_core plus the lock report: lock_distance and coupled_angle when `full`, and, when `second`
/// is given and q is not at lock, the other solution.
template <class T, bool F = false>
inline euler_decomposition<T> decompose_in(const quat<T>& q, const euler_order& order, T lock_tolerance, T snap_tolerance,
                                           bool full, euler<T>* second) noexcept {
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  euler_decomposition<T> r{{nan, nan, nan}, false, nan, 1, nan};
  if (!order.valid()) return r;
  // lock distance = 2 atan2(small, large) <= tol  <=>  small <= large tan(tol / 2); the tangent is
  // only evaluated for a non-default tolerance.
  const T half_tol = lock_tolerance / T(2);
  const T lock_slope = lock_tolerance == snap_tolerance ? half_tol : std::tan(std::fmin(half_tol, pi_v<T> / T(4)));
  const euler_axes axes = extrinsic_axes(order);
  const euler_core_result<T> c = euler_core<F, euler_loop_sqrt>(q, axes, lock_slope);
  const hopf_coordinates<T>& h = c.h;
  if (!(h.rab + h.rcd > T(0))) return r;  // zero quaternion (or NaN): NaN angles
  const bool in = axes.intrinsic, near_zero = c.near_zero;
  const T A = h.A, B = h.B, C = h.C, D = h.D;
  r.angles = c.angles;
  r.gimbal_lock = c.lock;
  // Near b = 0: E0 + sign E2 = 2p; near b = pi: E0 - sign E2 = -2m (derivation in docs/euler.md).
  r.coupling = near_zero ? (h.sign > T(0) ? 1 : -1) : (h.sign > T(0) ? -1 : 1);
  const auto two_p = [&] { return euler_atan2<T, F>(T(2) * A * B, (A - B) * (A + B)); };
  const auto two_m = [&] { return euler_atan2<T, F>(T(2) * C * D, (C - D) * (C + D)); };
  if (second && !c.lock) {
    // The other solution: b -> -b flips (C, D), i.e. adds pi to both outer angles; as atan2 of
    // negated arguments it is as exact as the first. Middle: -b (proper) or pi - a1 (Tait-Bryan,
    // = 2 atan2(rcd + rab, rcd - rab) by the same half-angle identity), no rounded pi added.
    const T y0 = B * C - A * D, x0 = A * C + B * D, y2 = B * C + A * D, x2 = A * C - B * D;
    const T s0 = euler_atan2<T, F>(-y0, -x0), s2 = h.sign * euler_atan2<T, F>(-y2, -x2);
    const T s1 = h.tait_bryan ? T(2) * euler_atan2<T, F>(h.rcd + h.rab, h.rcd - h.rab) : -r.angles.a1;
    *second = in ? euler<T>{s2, s1, s0} : euler<T>{s0, s1, s2};
  }
  if (full) {
    const T small_value = near_zero ? h.rcd : h.rab, large = near_zero ? h.rab : h.rcd;
    r.lock_distance = T(2) * euler_atan2<T, F>(small_value, large);
    if (c.lock) {
      r.coupled_angle = r.angles.a0;
    } else {
      const T value = near_zero ? two_p() : -two_m();
      // Intrinsic (U0, U2) = (E2, E0): U0 + sign U2 = sign 2p near b = 0, U0 - sign U2 = sign 2m
      // near b = pi.
      r.coupled_angle = in ? (near_zero ? h.sign * value : -h.sign * value) : value;
    }
  }
  return r;
}

template <class T>
inline euler_decomposition<T> decompose(const quat<T>& q, const euler_order& order, T lock_tolerance, bool full,
                                        euler<T>* second = nullptr) noexcept {
  using W = working_t<T>;
  if constexpr (std::is_same<W, T>::value) {
    return decompose_in<T, false>(q, order, lock_tolerance, euler_lock_tolerance<T>, full, second);
  } else {
    const quat<W> qw{static_cast<W>(q.w), static_cast<W>(q.x), static_cast<W>(q.y), static_cast<W>(q.z)};
    euler<W> second_w{};
    const euler_decomposition<W> d = decompose_in<W, true>(
        qw, order, static_cast<W>(lock_tolerance), static_cast<W>(euler_lock_tolerance<T>), full, second ? &second_w : nullptr);
    const auto narrow = [](const euler<W>& e) {
      return euler<T>{static_cast<T>(e.a0), static_cast<T>(e.a1), static_cast<T>(e.a2)};
    };
    if (second) *second = narrow(second_w);
    return {narrow(d.angles), d.gimbal_lock, static_cast<T>(d.lock_distance), d.coupling, static_cast<T>(d.coupled_angle)};
  }
}

// ---- continuity-preserving extraction ------------------------------------------------------------

/// 2 pi as hi + lo (lo = the rounding error of hi, to long double precision).
template <class T> struct two_pi_parts {
  static constexpr long double exact = 6.283185307179586476925286766559005768L;
  static constexpr T hi = static_cast<T>(exact);
  static constexpr T lo = static_cast<T>(exact - static_cast<long double>(hi));
};

/// x + 2 pi n with n the integer that brings it nearest to p (|result - p| <= pi, up to rounding);
/// exact when n = 0, else one rounding of the result (fma) plus n * 2e-19 relative.
template <class T> inline T unwrap_near(T x, T p) noexcept {
  const T n = std::nearbyint((p - x) / two_pi_parts<T>::hi);
  if (n == T(0)) return x;
  return std::fma(n, two_pi_parts<T>::hi, x + n * two_pi_parts<T>::lo);
}

/// Knuth's TwoSum: a + b = s + err exactly (round to nearest, no overflow).
template <class T> inline T two_sum(T a, T b, T& err) noexcept {
  const T s = a + b;
  const T bb = s - a;
  err = (a - (s - bb)) + (b - bb);
  return s;
}

template <class T> inline T distance_squared(const euler<T>& a, const euler<T>& b) noexcept {
  return square(a.a0 - b.a0) + square(a.a1 - b.a1) + square(a.a2 - b.a2);
}

/// to_euler(q, order, previous) in working precision T (double for float input).
template <class T>
inline euler<T> nearest_euler(const quat<T>& q, const euler_order& order, const euler<T>& p, T lock_tolerance, T snap_tolerance,
                              T budget) noexcept {
  euler<T> second{};
  const euler_decomposition<T> d = decompose_in(q, order, lock_tolerance, snap_tolerance, true, &second);
  if (d.gimbal_lock) {
    // The point of the line a0 + c a2 = coupled (mod 2 pi) nearest to p: move p along (1, c) by
    // half the wrapped gap. The gap is formed with error-free sums, so the only roundings are
    // those of the wrap (<= 1 ulp of pi) and of the two returned angles.
    const T c = T(d.coupling);
    T e1, e2;
    const T s = two_sum(p.a0, c * p.a2, e1);       // p0 + c p2 = s + e1
    const T t = two_sum(d.coupled_angle, -s, e2);  // coupled - s = t + e2
    const T gap = wrap_angle(t) + (e2 - e1);
    return {p.a0 + gap / T(2), unwrap_near(d.angles.a1, p.a1), p.a2 + c * (gap / T(2))};
  }
  const euler<T>& e = d.angles;  // NaN for an invalid order or a zero q, and so is the result
  euler<T> best{unwrap_near(e.a0, p.a0), unwrap_near(e.a1, p.a1), unwrap_near(e.a2, p.a2)};
  const euler<T> other{unwrap_near(second.a0, p.a0), unwrap_near(second.a1, p.a1), unwrap_near(second.a2, p.a2)};
  if (distance_squared(other, p) < distance_squared(best, p)) best = other;
  // Near (not at) lock the outer angles are individually ill-conditioned (noise ~ eps /
  // lock_distance) while the rotation hardly depends on the lost combination: shifting a0 by s and
  // a2 by -c s keeps a0 + c a2 and moves the rotation by 4 sin(lock_distance / 2) |sin(s / 2)|
  // <= lock_distance |s|. Move towards previous along that line as far as it costs at most
  // `budget` radians (half an eps of the caller's type), which absorbs the noise near lock and is
  // negligible (s_max ~ eps / lock_distance) everywhere else.
  const T c = T(d.coupling);
  const T s_opt = ((p.a0 - best.a0) - c * (p.a2 - best.a2)) / T(2);
  const T s_max = budget / d.lock_distance;
  const T shift = std::fmax(-s_max, std::fmin(s_max, s_opt));
  if (shift != T(0)) {
    best.a0 += shift;
    best.a2 -= c * shift;
  }
  return best;
}

}  // namespace detail
}  // namespace ORIENT_ISA_NAMESPACE

// Definitions of the functions declared above.
/// \cond ORIENT_DEFINITIONS

ORIENT_FORCE_INLINE constexpr const char* euler_order::name() const noexcept { return detail::euler_order_names[index()]; }

inline namespace ORIENT_ISA_NAMESPACE {

template <class T> ORIENT_KERNELS_INLINE quat<T> from_euler(const euler<T>& e, const euler_order& order) noexcept {
  // Extrinsic form: the factor applied first is on the right. No branch on the order (an invalid
  // one selects NaN at the end): with an order known only at run time the loop still vectorises.
  const bool in = order.is_intrinsic();
  const std::size_t first = order.axis(in ? 2 : 0), last = order.axis(in ? 0 : 2);
  const T h0 = (in ? e.a2 : e.a0) / T(2), h1 = e.a1 / T(2), h2 = (in ? e.a0 : e.a2) / T(2);
  const kernels::sincos_result<T> c0 = detail::half_angle_sincos(h0), c1 = detail::half_angle_sincos(h1),
                                  c2 = detail::half_angle_sincos(h2);
  quat<T> q = detail::axis_quat(first, c0.cos, c0.sin);
  q = detail::axis_times(order.axis(1), c1.cos, c1.sin, q);
  q = detail::axis_times(last, c2.cos, c2.sin, q);
  const bool valid = order.valid();
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  return {detail::pick(valid, q.w, nan), detail::pick(valid, q.x, nan), detail::pick(valid, q.y, nan),
          detail::pick(valid, q.z, nan)};
}

template <class T> inline mat3<T> to_mat3(const euler<T>& e, const euler_order& order) noexcept {
  constexpr T limit = detail::euler_angle_limit<T>;
  if (!order.valid() || !(std::fabs(e.a0) < limit && std::fabs(e.a1) < limit && std::fabs(e.a2) < limit)) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return mat3<T>{{nan, nan, nan, nan, nan, nan, nan, nan, nan}};
  }
  const mat3<T> r0 = detail::axis_mat3(order.axis(0), std::cos(e.a0), std::sin(e.a0));
  const mat3<T> r1 = detail::axis_mat3(order.axis(1), std::cos(e.a1), std::sin(e.a1));
  const mat3<T> r2 = detail::axis_mat3(order.axis(2), std::cos(e.a2), std::sin(e.a2));
  return order.is_intrinsic() ? r0 * (r1 * r2) : r2 * (r1 * r0);
}

template <class T>
inline euler_decomposition<T> to_euler_decomposition(const quat<T>& q, const euler_order& order,
                                                     detail::type_identity_t<T> lock_tolerance) noexcept {
  return detail::decompose(q, order, lock_tolerance, true);
}

template <class T> ORIENT_KERNELS_INLINE euler<T> to_euler(const quat<T>& q, const euler_order& order) noexcept {
  using W = detail::working_t<T>;
  constexpr W nan = std::numeric_limits<W>::quiet_NaN();
  const quat<W> qw{static_cast<W>(q.w), static_cast<W>(q.x), static_cast<W>(q.y), static_cast<W>(q.z)};
  constexpr W lock_slope = detail::default_lock_slope<T>;
  // Computed for every order (an invalid one has axes 3: arithmetic on them is defined, the result
  // discarded) and NaN selected for an invalid one: no branch, so loops over a run-time order vectorise.
  const euler<W> e =
      detail::euler_core<!std::is_same<W, T>::value, detail::euler_loop_sqrt>(qw, detail::extrinsic_axes(order), lock_slope)
          .angles;
  const bool valid = order.valid();
  return {static_cast<T>(detail::pick(valid, e.a0, nan)), static_cast<T>(detail::pick(valid, e.a1, nan)),
          static_cast<T>(detail::pick(valid, e.a2, nan))};
}

template <class T>
inline euler<T> to_euler(const quat<T>& q, const euler_order& order, const euler<T>& previous,
                         detail::type_identity_t<T> lock_tolerance) noexcept {
  using W = detail::working_t<T>;
  const euler<W> r = detail::nearest_euler(
      quat<W>{static_cast<W>(q.w), static_cast<W>(q.x), static_cast<W>(q.y), static_cast<W>(q.z)}, order,
      euler<W>{static_cast<W>(previous.a0), static_cast<W>(previous.a1), static_cast<W>(previous.a2)},
      static_cast<W>(lock_tolerance), static_cast<W>(euler_lock_tolerance<T>), static_cast<W>(eps_v<T>) / W(2));
  return {static_cast<T>(r.a0), static_cast<T>(r.a1), static_cast<T>(r.a2)};
}

/// \endcond
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
