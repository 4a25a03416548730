/// \file
/// orient: results of the checked entry points.
///
/// The unchecked functions (to_quat, normalize, ...) are fast and assume valid input; their
/// behaviour on invalid input is documented (mostly NaN out), never undefined. The checked_*
/// functions validate untrusted data (matrices and quaternions read from files or the network) and
/// say why they refuse it. A checked<V> converts to true when the value is valid.
/// The full list (docs/robustness.md): checked_unit, checked_normalize (quaternion.hpp),
/// checked_from_axis_angle (exp_log.hpp), checked_from_two_vectors (two_vectors.hpp), checked_inverse
/// (matrix.hpp), checked_to_quat, checked_to_quat_nearest (rotation_matrix.hpp), checked_decompose_trs
/// (transform.hpp), parse_euler_order (euler.hpp), checked_keys (curve_support.hpp).
#pragma once

#include "config.hpp"

namespace orient {

/// Why a checked entry point refused its input (status::ok when it did not).
enum class status {
  ok,               ///< no error: the input was accepted
  not_finite,       ///< an input component is NaN or infinite
  zero_norm,        ///< a quaternion or vector of zero (or underflowing) length
  not_unit,         ///< a quaternion or axis farther from unit length than the tolerance
  not_orthonormal,  ///< a matrix farther from orthonormal than the tolerance
  reflection,       ///< a matrix with negative determinant: a reflection, not a rotation
  singular,         ///< a matrix with (numerically) zero determinant
  not_affine,       ///< a 4x4 matrix whose last row is not (0 0 0 1)
  unknown_name,     ///< a convention or other name that could not be parsed
  bad_times,        ///< curve keys: fewer than two, count differs from the times, or times not finite and strictly increasing
  out_of_domain,    ///< an argument outside the function's domain (a projection's z_near == z_far, aspect <= 0, ...)
  not_unique,  ///< the answer is not unique (a mean of rotations with tied eigenvalues, vectors too few or collinear to fix a rotation); the value returned is one of the answers, as the function documents
};

inline namespace ORIENT_ISA_NAMESPACE {

/// A short English description of s, for error messages.
/// \param s a status
/// \return a static, null-terminated string ("unknown status" for a value outside the enumeration)
constexpr const char* to_string(status s) noexcept {
  switch (s) {
    case status::ok:
      return "ok";
    case status::not_finite:
      return "not finite (NaN or infinity)";
    case status::zero_norm:
      return "zero length";
    case status::not_unit:
      return "not unit length";
    case status::not_orthonormal:
      return "not orthonormal";
    case status::reflection:
      return "reflection (negative determinant)";
    case status::singular:
      return "singular matrix";
    case status::not_affine:
      return "not affine (last row is not 0 0 0 1)";
    case status::unknown_name:
      return "unknown name";
    case status::bad_times:
      return "bad key times (fewer than two, or not finite and strictly increasing)";
    case status::out_of_domain:
      return "an argument outside the function's domain";
    case status::not_unique:
      return "the answer is not unique";
  }
  return "unknown status";
}

}  // namespace ORIENT_ISA_NAMESPACE

/// A value with the status of the check that produced it. `value` is meaningful only when
/// `error == status::ok` (it is NaN-filled otherwise, so that it cannot pass for a valid result).
template <class V> struct checked {
  V value;       ///< the result; meaningful only when `error == status::ok` (NaN-filled otherwise)
  status error;  ///< status::ok, or why the input was refused

  /// Whether the value is valid, for `if (auto r = checked_...(...))`.
  /// \return `error == status::ok`
  ORIENT_FORCE_INLINE constexpr explicit operator bool() const noexcept { return error == status::ok; }
  /// Whether the value is valid.
  /// \return `error == status::ok`
  ORIENT_FORCE_INLINE constexpr bool ok() const noexcept { return error == status::ok; }
};

}  // namespace orient
