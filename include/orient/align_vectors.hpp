/// \file
/// orient: the rotation that best aligns pairs of vectors (Wahba's problem: attitude from vector
/// observations, sensor fusion of gravity and magnetic field, aligning directions of two frames).
///
///       align_vectors(a, b)            {rotation, rmsd, error}: the rotation R minimising
///       align_vectors(a, b, weights)   sum_i w_i |a_i - R b_i|^2, so rotate(rotation, b_i) ~ a_i
///
/// Problem (G. Wahba, "A least squares estimate of satellite attitude", SIAM Review 7(3), 1965): for
/// pairs (a_i, b_i) of vectors and weights w_i >= 0, the rotation R that maps the b_i onto the a_i best:
///
///       minimise sum_i w_i |a_i - R b_i|^2  <=>  maximise sum_i w_i a_i . (R b_i) = trace(R B^T),
///       B = sum_i w_i a_i b_i^T.
///
/// The vectors are used as given (not normalised): a longer pair weighs more, as in the sum (normalise
/// them, or put 1 / (|a_i| |b_i|) into the weights, for pure directions). rotation maps b onto a, the
/// convention of scipy's Rotation.align_vectors(a, b) and of orient's from_two_vectors(b, a).
/// Method: Davenport's q-method (P. B. Davenport 1968; F. L. Markley and D. Mortari, "Quaternion
/// attitude estimation using vector observations", J. Astronautical Sciences 48(2-3), 2000): with
/// orient's active Hamilton rotation R(q), trace(R(q) B^T) = q^T K q for the symmetric 4x4
///
///       K = [ sigma  z^T            ]   sigma = trace B,  S = B + B^T,
///           [ z      S - sigma I    ]   z = (B_32 - B_23, B_13 - B_31, B_21 - B_12),
///
/// so the optimal q is the unit eigenvector of K's largest eigenvalue, computed by orient's Jacobi
/// solver (detail/symmetric_eigen4.hpp, the one mean.hpp uses). Why the q-method and not Markley's
/// SVD method or the nearest rotation of B: the result is a unit quaternion, so always a proper rotation
/// (det +1, never a reflection, no sign correction of the SVD's determinant needed), one eigensolver
/// serves mean and align_vectors, and a rank-2 B (two observations: gravity and magnetic field) needs
/// no special case; the nearest-rotation-of-B trick (checked_to_quat_nearest(B)) reports `singular`
/// there, since B = sum of two rank-one terms has det B = 0. K's eigenvalues are +-s1 +- s2 +- s3'
/// (s1 >= s2 >= s3 B's singular values, s3' = sign(det B) s3; Markley and Mortari): lambda_1 =
/// s1 + s2 + s3', lambda_1 - lambda_2 = 2 (s2 + s3') (the conditioning), lambda_1 + lambda_3 = 2 s2.
/// Range: a, b and the weights are each scaled by a power of two (exact) to a largest component in
/// [1, 2), and B is accumulated in working_t<T> (double for float); so 1e-30 or 1e30 inputs work, and
/// scaling a, b or the weights by a power of two gives the same rotation bit for bit. (Components
/// below ~min / eps of W relative to the largest of their range, e.g. a 1e-320 pair beside a unit
/// one in double, are subnormal after scaling and carry an absolute rounding of W's denorm_min.)
/// Sign: rotation.w >= 0 (for w == 0 the first non-zero of x, y, z is positive), as mean's.
/// rmsd = sqrt(sum w_i |a_i - R b_i|^2 / sum w_i), computed directly from the residuals of the
/// returned rotation (no cancellation of lambda_1 against the vectors' lengths), in working_t<T> with a
/// common power-of-two scale. scipy's align_vectors returns rssd = sqrt(sum w_i |a_i - R b_i|^2) (the
/// root of the weighted sum): rssd = rmsd sqrt(sum w_i); for unit weights rmsd = rssd / sqrt(n).
/// rmsd does not change when every weight is scaled, rssd does.
/// Not unique (status::not_unique): when lambda_1 - lambda_2 <= tol, tol = 32 (n + 4) eps_W s with
/// s = sum w_i |a_i| |b_i| >= lambda_1 (B's elements carry up to (n + 1) eps_W s
/// of rounding, K's up to four of them, K's 2-norm error four times that, and each of the two
/// eigenvalues may be off by it): the optimum is a set of rotations. Two cases:
///
///   - B of rank <= 1 (lambda_1 + lambda_3 <= tol: s2 = 0): one pair, or every a_i or every b_i along
///     one line (collinear, including antiparallel pairs): the rotation about that line is free. The
///     value is the minimal rotation: from_two_vectors(y, x) for B = s1 x y^T (x the largest column of B,
///     y = B^T x), the shortest arc taking b's line onto a's, as scipy returns (with a warning); for one
///     pair (a, b) it is from_two_vectors(b, a).
///   - s2 = -s3' > 0 (det B < 0: reflected sets, e.g. a_i = -b_i for three independent b_i): several
///     rotations are equally good; the value is the solver's first top eigenvector (a rotation of the
///     optimal loss, with the canonical sign).
/// Two or more pairs not all collinear in both a and b (rank B >= 2, det B >= 0) fix the rotation
/// uniquely: status ok.
/// Domain (docs/robustness.md): a and b contiguous ranges (std::vector, std::array, C arrays,
/// orient::batch::span) of vec3<T>, weights any contiguous range of numbers, all of the same size.
/// Statuses (rotation and rmsd NaN unless ok or not_unique): not_finite for a NaN or infinite component
/// or weight (bit classification, also under -ffast-math); out_of_domain for a negative weight or sizes
/// that differ; zero_norm when nothing is left to align: no pairs, all weights zero, or every pair with
/// positive weight has a zero vector (B == 0). Pairs with a zero vector or a zero weight are otherwise
/// ignored for the rotation (they add nothing to B); a zero-vector pair of positive weight still counts
/// in rmsd's sums, as the definition says.
/// Accuracy (tests/align_vectors_test.cpp; rotation angle against the exact optimum of the same
/// inputs, the top eigenvector of the exact K in 113-bit arithmetic; in eps of T):
/// g = (lambda_1 - lambda_2) / lambda_1 in (0, 1] is the conditioning (2 (s2 + s3') / lambda_1; for
/// noisy data lambda_1 is replaced by s, the scale of B's rounding); n pairs:
///
///                                                  bound                measured  float   double  long double
///       noise-free, n = 2..21 random vectors         (see below)          g >= 1/2    0.79    5.68    5.73
///         error / bound                                                             0.53    0.39    0.44
///       noisy (1e-6 to 0.5), n = 2..31, error / bound                               0.51    0.46    0.43
///       two pairs against TRIAD (bisector frames), error / bound                    0.11    0.32    0.36
///       gravity + magnetic field (weights 1, 100, g >= 0.086)                       0.75    30.7    38.3
///       one pair: against the exact minimal rotation, error x cos(angle / 2)        0.49    1.50    1.33
///       rmsd, absolute, in eps of max |a_i| (noisy data)                            0.19    0.78    0.87
///
/// Bound: float 1.5 + 1e-8 / g (B and K in double: the final rounding), double and long double
/// 4 + (n + 8) / (2 g) (a priori 2 (n + 8) / g: K's rounding over the gap, twice for the rotation
/// angle). The gravity + field case has g = 0.086 (gravity dominates lambda_1): 30 eps is its
/// conditioning, 0.28 of the bound. The recovered rotation of noise-free data differs from the truth
/// by that plus the rounding of the inputs over g. -ffast-math (g++ -O2, clang++ -O3 -march=native):
/// within 4x of the bound; measured in double 5.68 and 5.18 eps (noise-free, g >= 1/2).
/// Cost: two passes over the pairs (validation, then nine products per pair), one 4x4
/// eigen-decomposition (3 to 6 Jacobi sweeps), one more pass for rmsd.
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
#include "mean.hpp"
#include "quaternion.hpp"
#include "two_vectors.hpp"
#include "vector.hpp"

namespace orient {

/// The result of align_vectors: rotate(rotation, b_i) ~ a_i (rotation maps b onto a),
/// rmsd = sqrt(sum w_i |a_i - R b_i|^2 / sum w_i), and the status (ok, not_unique: rotation is one
/// of the optimal rotations, as align_vectors documents; otherwise rotation and rmsd are NaN).
template <class T> struct align_result {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  /// The rotation R mapping b onto a (rotation.w >= 0); NaN unless error is ok or not_unique.
  quat<T> rotation;
  /// sqrt(sum w_i |a_i - R b_i|^2 / sum w_i) of the returned rotation; NaN unless error is ok or not_unique.
  T rmsd;
  /// ok, not_unique (rotation is one of the optimal rotations), not_finite, out_of_domain or zero_norm.
  status error;

  /// True when error == status::ok (not for not_unique).
  /// \return error == status::ok.
  constexpr explicit operator bool() const noexcept { return error == status::ok; }
  /// \return error == status::ok (false for not_unique).
  constexpr bool ok() const noexcept { return error == status::ok; }
};

inline namespace ORIENT_ISA_NAMESPACE {

/// The rotation minimising sum |a_i - R b_i|^2 over the pairs of the contiguous ranges a and b of
/// `vec3<T>` (Davenport's q-method), its rmsd, and a status. See the file comment of align_vectors.hpp
/// (method, statuses, measured accuracy) and docs/estimation.md.
/// \param a the target vectors a_i: a contiguous range of `vec3<T>` (std::vector, std::array, C array,
///   batch::span), used as given (not normalised).
/// \param b the vectors b_i to rotate onto the a_i, a contiguous range of `vec3<T>` of a's size.
/// \return {rotation, rmsd, error}: rotate(rotation, b_i) ~ a_i.
template <class ARange, class BRange>
inline align_result<typename detail::range_element_t<ARange>::value_type> align_vectors(const ARange& a,
                                                                                        const BRange& b) noexcept;

/// The rotation minimising sum w_i |a_i - R b_i|^2 (weights: a contiguous range of non-negative
/// finite numbers, one per pair), its rmsd sqrt(sum w_i |a_i - R b_i|^2 / sum w_i), and a status.
/// \param a the target vectors a_i: a contiguous range of `vec3<T>` (std::vector, std::array, C array,
///   batch::span), used as given (not normalised).
/// \param b the vectors b_i to rotate onto the a_i, a contiguous range of `vec3<T>` of a's size.
/// \param weights the weights w_i >= 0, finite, a contiguous range of numbers of a's size.
/// \return {rotation, rmsd, error}: rotate(rotation, b_i) ~ a_i.
template <class ARange, class BRange, class WRange>
inline align_result<typename detail::range_element_t<ARange>::value_type> align_vectors(const ARange& a, const BRange& b,
                                                                                        const WRange& weights) noexcept;

namespace detail {

template <class T> inline T max_abs3(const vec3<T>& v) noexcept {
  return std::fmax(std::fmax(std::abs(v.x), std::abs(v.y)), std::abs(v.z));
}
template <class W, class T> inline vec3<W> scaled3(const vec3<T>& v, int e) noexcept {
  return {std::ldexp(static_cast<W>(v.x), -e), std::ldexp(static_cast<W>(v.y), -e), std::ldexp(static_cast<W>(v.z), -e)};
}

template <class T> inline align_result<T> align_failure(status s) noexcept {
  return {nan_quat<T>(), std::numeric_limits<T>::quiet_NaN(), s};
}

/// Wahba's problem for the pairs a(i), b(i), i in [0, n) (accessors returning vec3 of T or of a
/// wider type; align_points passes centred points in the working precision), weights w[0..n)
/// (w == nullptr: all 1). The result's scalar type is T.
template <class T, class A, class GetA, class GetB>
inline align_result<T> wahba(const GetA& a, const GetB& b, std::size_t n, const A* w) noexcept {
  using W = working_t<T>;
  bool finite = true, negative = false;
  W amax = W(0), bmax = W(0), wmax = W(0);
  for (std::size_t i = 0; i < n; ++i) {
    finite = finite && all_finite(a(i)) && all_finite(b(i));
    W wi = W(1);
    if (w != nullptr) {
      finite = finite && weight_finite(w[i]);
      negative = negative || weight_negative(w[i]);
      wi = static_cast<W>(w[i]);
    }
    if (wi > W(0)) {
      wmax = std::fmax(wmax, wi);
      amax = std::fmax(amax, static_cast<W>(max_abs3(a(i))));
      bmax = std::fmax(bmax, static_cast<W>(max_abs3(b(i))));
    }
  }
  if (!finite) return align_failure<T>(status::not_finite);
  if (negative) return align_failure<T>(status::out_of_domain);
  if (!(wmax > W(0)) || !(amax > W(0)) || !(bmax > W(0))) return align_failure<T>(status::zero_norm);
  const int ea = std::ilogb(amax), eb = std::ilogb(bmax), ew = std::ilogb(wmax);
  W m[3][3] = {};  // B = sum w a b^T, scaled
  W s = W(0);      // sum w |a| |b|, the scale of B's rounding
  std::size_t terms = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const W wi = w == nullptr ? std::ldexp(W(1), -ew) : std::ldexp(static_cast<W>(w[i]), -ew);
    if (!(wi > W(0))) continue;
    ++terms;
    const vec3<W> ai = scaled3<W>(a(i), ea), bi = scaled3<W>(b(i), eb);
    const W av[3] = {ai.x, ai.y, ai.z}, bv[3] = {bi.x, bi.y, bi.z};
    for (int r = 0; r < 3; ++r) {
      const W war = wi * av[r];
      for (int c = 0; c < 3; ++c) m[r][c] += war * bv[c];
    }
    // |a| |b| as one square root of the product of the squares (each in [0, 12) after scaling: no
    // overflow; an underflow of a tiny pair's product only drops a term below eps of the others).
    s += wi * std::sqrt(dot(ai, ai) * dot(bi, bi));
  }
  W bm = W(0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) bm = std::fmax(bm, std::abs(m[r][c]));
  if (!(bm > W(0))) return align_failure<T>(status::zero_norm);
  // B (and s with it) scaled by 2^-eB to a largest element in [1, 2): B can be far below the scales
  // of a and b when their largest components are in different pairs (a_1 b_1^T with a tiny b_1 and
  // a_2 b_2^T with a tiny a_2), and then B^T x below (rank-one branch) underflowed to zero, a NaN
  // rotation (found by fuzz/fuzz_estimation). s may overflow to infinity when B is below
  // ~max / s: B is then rounding noise of the sums, every rotation tied (not_unique).
  const int eb_scale = std::ilogb(bm);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[r][c] = std::ldexp(m[r][c], -eb_scale);
  s = std::ldexp(s, -eb_scale);
  const W sigma = m[0][0] + m[1][1] + m[2][2];
  const W k[4][4] = {{sigma, m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]},
                     {m[2][1] - m[1][2], W(2) * m[0][0] - sigma, m[0][1] + m[1][0], m[0][2] + m[2][0]},
                     {m[0][2] - m[2][0], m[0][1] + m[1][0], W(2) * m[1][1] - sigma, m[1][2] + m[2][1]},
                     {m[1][0] - m[0][1], m[0][2] + m[2][0], m[1][2] + m[2][1], W(2) * m[2][2] - sigma}};
  const W tolerance = W(32) * (static_cast<W>(terms) + W(4)) * std::numeric_limits<W>::epsilon() * s;
  const top_eigenvector<W> top = top_unit_eigenvector(k, tolerance);
  quat<W> q = top.q;
  if (top.tied && !(top.values[0] + top.values[2] > tolerance)) {
    // Rank <= 1: B = s1 x y^T. x along B's largest column, y = B^T x: the minimal rotation y -> x.
    int best = 0;
    W best2 = W(-1);
    for (int c = 0; c < 3; ++c) {
      const W c2 = m[0][c] * m[0][c] + m[1][c] * m[1][c] + m[2][c] * m[2][c];
      if (c2 > best2) {
        best2 = c2;
        best = c;
      }
    }
    const vec3<W> x{m[0][best], m[1][best], m[2][best]};
    const vec3<W> y{m[0][0] * x.x + m[1][0] * x.y + m[2][0] * x.z, m[0][1] * x.x + m[1][1] * x.y + m[2][1] * x.z,
                    m[0][2] * x.x + m[1][2] * x.y + m[2][2] * x.z};
    q = from_two_vectors(y, x);
    const bool negate =
        q.w < W(0) || (q.w == W(0) && (q.x < W(0) || (q.x == W(0) && (q.y < W(0) || (q.y == W(0) && q.z < W(0))))));
    if (negate) q = -q;
  }
  const quat<T> rotation = cast_quat<T>(q);
  // rmsd from the residuals of the returned rotation, a and b at one common scale 2^e.
  const quat<W> rw{static_cast<W>(rotation.w), static_cast<W>(rotation.x), static_cast<W>(rotation.y),
                   static_cast<W>(rotation.z)};
  const int e = ea > eb ? ea : eb;
  W sum = W(0), wsum = W(0);
  for (std::size_t i = 0; i < n; ++i) {
    const W wi = w == nullptr ? std::ldexp(W(1), -ew) : std::ldexp(static_cast<W>(w[i]), -ew);
    if (!(wi > W(0))) continue;
    const vec3<W> d = scaled3<W>(a(i), e) - rotate(rw, scaled3<W>(b(i), e));
    sum += wi * dot(d, d);
    wsum += wi;
  }
  const T rmsd = static_cast<T>(std::ldexp(std::sqrt(sum / wsum), e));
  return {rotation, rmsd, top.tied ? status::not_unique : status::ok};
}

template <class R> inline void check_vec3_range() noexcept {
  using E = range_element_t<R>;
  static_assert(std::is_same_v<E, vec3<typename E::value_type>>,
                "orient::align_vectors: a and b must be contiguous ranges of orient::vec3<T>");
}

}  // namespace detail

// Definitions of the functions declared above.

template <class ARange, class BRange>
inline align_result<typename detail::range_element_t<ARange>::value_type> align_vectors(const ARange& a,
                                                                                        const BRange& b) noexcept {
  detail::check_vec3_range<ARange>();
  detail::check_vec3_range<BRange>();
  using T = typename detail::range_element_t<ARange>::value_type;
  static_assert(std::is_same_v<detail::range_element_t<BRange>, vec3<T>>,
                "orient::align_vectors: a and b must have the same scalar type");
  if (detail::size_of(a) != detail::size_of(b)) return detail::align_failure<T>(status::out_of_domain);
  const vec3<T>* pa = detail::data_of(a);
  const vec3<T>* pb = detail::data_of(b);
  return detail::wahba<T, T>([pa](std::size_t i) { return pa[i]; }, [pb](std::size_t i) { return pb[i]; }, detail::size_of(a),
                             static_cast<const T*>(nullptr));
}

template <class ARange, class BRange, class WRange>
inline align_result<typename detail::range_element_t<ARange>::value_type> align_vectors(const ARange& a, const BRange& b,
                                                                                        const WRange& weights) noexcept {
  detail::check_vec3_range<ARange>();
  detail::check_vec3_range<BRange>();
  using T = typename detail::range_element_t<ARange>::value_type;
  static_assert(std::is_same_v<detail::range_element_t<BRange>, vec3<T>>,
                "orient::align_vectors: a and b must have the same scalar type");
  using A = detail::range_element_t<WRange>;
  if (detail::size_of(a) != detail::size_of(b) || detail::size_of(weights) != detail::size_of(a))
    return detail::align_failure<T>(status::out_of_domain);
  const vec3<T>* pa = detail::data_of(a);
  const vec3<T>* pb = detail::data_of(b);
  return detail::wahba<T, A>([pa](std::size_t i) { return pa[i]; }, [pb](std::size_t i) { return pb[i]; }, detail::size_of(a),
                             detail::data_of(weights));
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
