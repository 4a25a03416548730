/// \file
/// orient: the mean of rotations given as quaternions (averaging orientation samples, poses of a
/// rigid body from several sensors, key frames).
///
///       mean(quats)                      the chordal L2 mean of the rotations, a unit quaternion, w >= 0
///       mean(quats, weights)             the same, weighted (weights >= 0)
///       checked_mean(quats[, weights])   the same with a status: not_finite, zero_norm, out_of_domain,
///                                        not_unique (see "Ties")
///
/// Definition (Markley, Cheng, Crassidis, Oshman, "Averaging Quaternions", J. Guidance, Control, and
/// Dynamics 30(4), 2007): the mean is the rotation R minimising sum_i w_i |R - R_i|_F^2 (the chordal,
/// Frobenius distance of the rotation matrices), equivalently the unit quaternion q maximising
///
///       q^T M q,   M = sum_i w_i u_i u_i^T,   u_i = q_i / |q_i|,
///
/// the eigenvector of M's largest eigenvalue. u_i u_i^T is the same for q_i and -q_i, so the mean does
/// not depend on the inputs' signs (bit for bit: the products are the same), and no input needs to be
/// flipped to a common hemisphere first (the failure of averaging the components). For rotations
/// within a small spread the chordal mean agrees with the geodesic (Karcher) mean to third order in
/// the spread (Markley et al., section III); it is also scipy's Rotation.mean.
/// Method: M accumulated in working_t<T> (double for float, so the float result is rounded once) from
/// the normalised inputs (normalize(): any finite non-zero length, also 1e-30 and 1e30, is accepted;
/// only the direction matters) and the weights scaled by a power of two (exact, so integer weights are
/// exactly repetition when the products are: weight 2 is exactly the input twice), then the
/// eigen-decomposition of M by orient's cyclic Jacobi solver (detail/symmetric_eigen4.hpp).
/// Sign: the result has w >= 0 (for w == 0, the first non-zero of x, y, z is positive): the canonical
/// representative, the same for every choice of the inputs' signs and independent of their order to
/// rounding. (Flip it to the hemisphere of a reference p with `dot(m, p) < 0 ? -m : m` if continuity
/// with p matters.)
/// Ties (status::not_unique): when M's two largest eigenvalues are equal to within the rounding of M's
/// computation, lambda_1 - lambda_2 <= 8 (n + 4) eps_W trace(M) (n the number of inputs with positive
/// weight, eps_W the epsilon of working_t<T>: each element of M is a sum of n products, off by at most
/// (n + 3) eps_W trace(M), so the 2-norm of M's error is below 4 (n + 3) eps_W trace(M), the
/// eigensolver adds 4 eps_W trace(M), and each of the two eigenvalues may be off by that), the mean is
/// not determined: every unit vector of the top eigenspace is a maximiser, e.g. for two rotations 180
/// degrees apart with equal weights (q and q (0, a): every rotation on the geodesic between them at
/// equal distance) or for 1, i, j, k. The value then is the unit eigenvector that the solver returns
/// first for the largest eigenvalue (one of the maximisers, deterministic, with the canonical sign);
/// mean() returns it too. Float inputs 180 degrees apart to float rounding are not tied in double: the
/// mean of those exact float values is determined, and returned with status ok.
/// Domain (docs/robustness.md): quats any contiguous range of quat<T> (std::vector, std::array, a C
/// array, orient::batch::span), weights a contiguous range of any arithmetic type, of the same size.
/// checked_mean reports: not_finite for a NaN or infinite component or weight (bit classification,
/// valid under -ffast-math); out_of_domain for a negative weight or a size mismatch; zero_norm for an
/// empty range, a zero quaternion, or all weights zero. mean returns NaN (all components) for each of
/// these, and the tie's value for not_unique.
/// Accuracy (tests/mean_test.cpp, rotation angle against the eigenvector of the exact M of the same
/// inputs in 113-bit arithmetic, in eps of T; g = (lambda_1 - lambda_2) / trace(M) in (0, 1] is the
/// conditioning, 1 for identical inputs, -> 0 towards a tie; n inputs):
///
///                                             bound                measured  float   double  long double
///       random clusters, n = 2..41            (asserted, see below)            0.70    5.13    6.50   (g >= 1/2)
///         error x g                                                             0.70    4.36    4.85
///       n = 2000, spread 1 radian                                              0.39    3.20    4.67
///       one input (the input itself)                                           0.58    2.45    2.50
///       two inputs (the slerp midpoint)                                        0.5 x   0.5 x   0.47 x the bound
///
/// Bound: float 1.5 + 1e-8 / g (M in double: the final rounding), double and long double
/// 4 + (n + 8) / (2 g); a priori (worst-case sums) 2 (4 (n + 3) + 4) / g. The error grows with n
/// only as the rounding of M's n-term sums does (typically like sqrt(n)). Slerp's midpoint
/// slerp(a, b, 1/2) is the mean of {a, b} (exact identity), the mean of c exp(+-v_j) (perpendicular
/// v_j, |v_j| < 90 degrees) is c, mean(p q_i) = p mean(q_i) and mean(q_i p) = mean(q_i) p, all to these
/// bounds (tests/mean_test.cpp). -ffast-math (g++ -O2, clang++ -O3 -march=native): within 4x of the
/// bound (docs/robustness.md); measured in double 5.63 and 3.81 eps for the clusters with g >= 1/2.
/// Cost: two passes over the inputs (validation, then ten products per input), then one 4x4
/// eigen-decomposition (3 to 6 Jacobi sweeps).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "checked.hpp"
#include "config.hpp"
#include "detail/fp_bits.hpp"
#include "detail/lanes.hpp"
#include "detail/ranges.hpp"
#include "detail/symmetric_eigen4.hpp"
#include "quaternion.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// The chordal L2 mean of the rotations quats (a contiguous range of quat<T> of any non-zero finite
/// lengths): the unit eigenvector of the largest eigenvalue of sum q_i q_i^T / |q_i|^2, with w >= 0.
/// NaN for an empty range or a zero or non-finite input; for tied eigenvalues one of the maximisers.
/// See the file comment of mean.hpp (definition, ties, measured accuracy) and docs/estimation.md.
/// \param quats the rotations: a contiguous range of `quat<T>` (std::vector, std::array, C array,
///   batch::span), any non-zero finite lengths, either sign.
/// \return the mean rotation, a unit quaternion with w >= 0; NaN for bad input.
template <class Range> inline quat<typename detail::range_element_t<Range>::value_type> mean(const Range& quats) noexcept;

/// The weighted chordal L2 mean: the eigenvector of sum w_i q_i q_i^T / |q_i|^2 (weights a contiguous
/// range of non-negative finite numbers, one per quaternion). NaN for a negative or non-finite
/// weight, all weights zero, or a size mismatch, besides the cases of mean(quats).
/// \param quats the rotations: a contiguous range of `quat<T>` (std::vector, std::array, C array,
///   batch::span), any non-zero finite lengths, either sign.
/// \param weights the weights w_i >= 0, finite, a contiguous range of any arithmetic type of quats' size.
/// \return the weighted mean rotation, a unit quaternion with w >= 0; NaN for bad input.
template <class Range, class WRange>
inline quat<typename detail::range_element_t<Range>::value_type> mean(const Range& quats, const WRange& weights) noexcept;

/// mean(quats) with a status: not_finite, zero_norm (empty, zero quaternion), not_unique (tied
/// eigenvalues: the value is mean()'s, one of the maximisers), else ok. NaN value unless ok or
/// not_unique.
/// \param quats the rotations: a contiguous range of `quat<T>` (std::vector, std::array, C array,
///   batch::span), any non-zero finite lengths, either sign.
/// \return the mean (as mean(quats)) and its status.
template <class Range>
inline checked<quat<typename detail::range_element_t<Range>::value_type>> checked_mean(const Range& quats) noexcept;

/// mean(quats, weights) with a status: also out_of_domain (negative weight, size mismatch) and
/// zero_norm (all weights zero).
/// \param quats the rotations: a contiguous range of `quat<T>` (std::vector, std::array, C array,
///   batch::span), any non-zero finite lengths, either sign.
/// \param weights the weights w_i >= 0, finite, a contiguous range of any arithmetic type of quats' size.
/// \return the weighted mean (as mean(quats, weights)) and its status.
template <class Range, class WRange>
inline checked<quat<typename detail::range_element_t<Range>::value_type>> checked_mean(const Range& quats,
                                                                                       const WRange& weights) noexcept;

namespace detail {

/// A weight's finiteness (integers always are).
template <class A> inline bool weight_finite(A x) noexcept {
  if constexpr (std::is_floating_point_v<A>) {
    return is_finite(x);
  } else {
    static_assert(std::is_arithmetic_v<A>, "orient::mean: weights must be numbers");
    return true;
  }
}

/// Whether a weight is negative (false for NaN, -0 and unsigned types).
template <class A> inline bool weight_negative(A x) noexcept {
  if constexpr (std::is_signed_v<A>) {
    return x < A(0);
  } else {
    return false;
  }
}

/// The unit quaternion of largest q^T M q among the eigenvectors of the symmetric M (upper triangle
/// m[i][j], i <= j) with the canonical sign (w >= 0, else the first non-zero component positive), and
/// whether the two largest eigenvalues tie to within tie_tolerance.
template <class W> struct top_eigenvector {
  quat<W> q;
  W values[4];
  bool tied;
};
template <class W> inline top_eigenvector<W> top_unit_eigenvector(const W (&m)[4][4], W tie_tolerance) noexcept {
  const symmetric_eigen4_result<W> e = symmetric_eigen4(m);
  quat<W> q = normalize(quat<W>{e.vectors[0][0], e.vectors[0][1], e.vectors[0][2], e.vectors[0][3]});
  const bool negate = q.w < W(0) || (q.w == W(0) && (q.x < W(0) || (q.x == W(0) && (q.y < W(0) || (q.y == W(0) && q.z < W(0))))));
  if (negate) q = -q;
  return {q, {e.values[0], e.values[1], e.values[2], e.values[3]}, !(e.values[0] - e.values[1] > tie_tolerance)};
}

template <class T> inline quat<T> cast_quat(const quat<working_t<T>>& q) noexcept {
  return {static_cast<T>(q.w), static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z)};
}

/// The weighted chordal mean of q[0..n) with weights w[0..n) (w == nullptr: all 1).
template <class T, class A> inline checked<quat<T>> chordal_mean(const quat<T>* q, std::size_t n, const A* w) noexcept {
  using W = working_t<T>;
  bool finite = true, negative = false, zero = n == 0;
  W wmax = W(0);
  for (std::size_t i = 0; i < n; ++i) {
    finite = finite && all_finite(q[i]);
    zero = zero || q[i] == quat<T>{};
    if (w != nullptr) {
      finite = finite && weight_finite(w[i]);
      negative = negative || weight_negative(w[i]);
      wmax = std::fmax(wmax, static_cast<W>(w[i]));
    }
  }
  if (w == nullptr) wmax = W(1);
  if (!finite) return {nan_quat<T>(), status::not_finite};
  if (negative) return {nan_quat<T>(), status::out_of_domain};
  if (zero || !(wmax > W(0))) return {nan_quat<T>(), status::zero_norm};
  // Weights scaled by 2^-e (exact), so that the largest is in [1, 2): huge or tiny weights cannot
  // over- or underflow M.
  const int e = std::ilogb(wmax);
  W m[4][4] = {};
  std::size_t terms = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const W wi = w == nullptr ? W(1) : std::ldexp(static_cast<W>(w[i]), -e);
    if (!(wi > W(0))) continue;
    ++terms;
    const quat<W> u =
        normalize(quat<W>{static_cast<W>(q[i].w), static_cast<W>(q[i].x), static_cast<W>(q[i].y), static_cast<W>(q[i].z)});
    const W c[4] = {u.w, u.x, u.y, u.z};
    for (int r = 0; r < 4; ++r) {
      const W wc = wi * c[r];
      for (int s = r; s < 4; ++s) m[r][s] += wc * c[s];
    }
  }
  const W trace = m[0][0] + m[1][1] + m[2][2] + m[3][3];
  const W tolerance = W(8) * (static_cast<W>(terms) + W(4)) * std::numeric_limits<W>::epsilon() * trace;
  const top_eigenvector<W> top = top_unit_eigenvector(m, tolerance);
  return {cast_quat<T>(top.q), top.tied ? status::not_unique : status::ok};
}

template <class Range> using range_quat_t = quat<typename range_element_t<Range>::value_type>;

template <class Range> inline void check_quat_range() noexcept {
  using E = range_element_t<Range>;
  static_assert(std::is_same_v<E, quat<typename E::value_type>>,
                "orient::mean: quats must be a contiguous range of orient::quat<T>");
}

}  // namespace detail

// Definitions of the functions declared above.

template <class Range>
inline checked<quat<typename detail::range_element_t<Range>::value_type>> checked_mean(const Range& quats) noexcept {
  detail::check_quat_range<Range>();
  using T = typename detail::range_element_t<Range>::value_type;
  return detail::chordal_mean<T, T>(detail::data_of(quats), detail::size_of(quats), nullptr);
}

template <class Range, class WRange>
inline checked<quat<typename detail::range_element_t<Range>::value_type>> checked_mean(const Range& quats,
                                                                                       const WRange& weights) noexcept {
  detail::check_quat_range<Range>();
  using T = typename detail::range_element_t<Range>::value_type;
  using A = detail::range_element_t<WRange>;
  if (detail::size_of(weights) != detail::size_of(quats)) return {detail::nan_quat<T>(), status::out_of_domain};
  return detail::chordal_mean<T, A>(detail::data_of(quats), detail::size_of(quats), detail::data_of(weights));
}

template <class Range> inline quat<typename detail::range_element_t<Range>::value_type> mean(const Range& quats) noexcept {
  return checked_mean(quats).value;
}

template <class Range, class WRange>
inline quat<typename detail::range_element_t<Range>::value_type> mean(const Range& quats, const WRange& weights) noexcept {
  return checked_mean(quats, weights).value;
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
