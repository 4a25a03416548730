/// \file
/// orient: the rigid (or similarity) transform that best aligns two point sets: registration of
/// markers, scans, poses of a rigid body seen in two frames.
///
///       align_points(a, b)                  {rotation, translation, scale = 1, rmsd, error}: a_i ~ R b_i + t
///       align_points(a, b, weights)
///       align_points_scaled(a, b)           the same with a uniform scale: a_i ~ s R b_i + t
///       align_points_scaled(a, b, weights)
///
/// Problem: for points a_i, b_i (pairs in the same order) and weights w_i >= 0, minimise
///
///       sum_i w_i |a_i - (s R b_i + t)|^2      over rotations R, translations t (and scales s > 0).
///
/// Method (W. Kabsch, "A solution for the best rotation to relate two sets of vectors", Acta Cryst.
/// A32, 1976; S. Umeyama, "Least-squares estimation of transformation parameters between two point
/// patterns", IEEE PAMI 13(4), 1991): the optimal t makes the weighted centroids meet, so with
/// c_a = sum w a / sum w, c_b likewise, and the centred points a'_i = a_i - c_a, b'_i = b_i - c_b,
///
///       R = align_vectors(a', b', w).rotation   (Wahba's problem on the centred points, Davenport's
///                                                q-method: always a proper rotation, never a reflection)
///       s = max(0, sum w a' . (R b') / sum w |b'|^2)   (align_points_scaled; 1 for align_points)
///       t = c_a - s R c_b
///       rmsd = sqrt(sum w |a_i - (s R b_i + t)|^2 / sum w) = sqrt(sum w |a'_i - s R b'_i|^2 / sum w).
///
/// The centroids and centred points are formed in working_t<T> (double for float) after scaling each
/// set by a power of two (exact), so points far from the origin relative to their spread (1000 +- 1 in
/// float) keep their spread's digits, and 1e-30 or 1e30 coordinates work; a and b may have unrelated
/// scales (the scale s then carries the ratio). The rotation has align_vectors' sign (w >= 0).
/// Not unique (status::not_unique): the rotation about a line is free when the centred points of a or
/// of b are collinear (all on one line through the centroid: two points, or more on a line), and
/// align_vectors' minimal rotation is returned, with t and s fitted to it; every rotation is equally
/// good when all points of a, or all of b, coincide (one point, or n copies of one): then rotation is
/// the identity, s is 1 (align_points) or, for align_points_scaled, 1 when the b points coincide and
/// 0 when only the a points do (s R b' = 0 is then the optimum), and t = c_a - s R c_b. Reflected sets
/// (b a mirror image of a) give the proper rotation of least loss (not_unique when tied), never the
/// reflection that would fit them.
/// Statuses (rotation, translation, scale and rmsd NaN unless ok or not_unique): not_finite for a NaN
/// or infinite coordinate or weight (bit classification, also under -ffast-math); out_of_domain for a
/// negative weight or sizes that differ; zero_norm for no points or all weights zero.
/// Accuracy (tests/align_points_test.cpp: 150 random clouds of 3-20 points, centred within 3 of the
/// origin with a spread of 1, moved by random rotations, translations up to 10 and scales 1/4 .. 4,
/// rounded once; against the exact optimum of the rounded inputs, 113-bit): the rotation within
/// align_vectors' bound for the centred problem with the inputs' rounding kappa = sum |a||b| /
/// sum |a'||b'| times larger (4 + (n + 8) kappa / (2 g) eps; float 1.5 + 1e-8 kappa / g, all in
/// double), the scale to 2 + 2 (n + 4) kappa eps relative, the translation to the sum of those
/// relative to |c_a| + s |c_b|. Measured worst, float / double / long double: rotation 0.68 / 20.6 /
/// 8.98 eps (0.07 of the bound: large kappa, not the solver), scale 0.46 / 2.76 / 2.47 eps,
/// translation 0.35 / 6.56 / 2.60 eps. Cost: three passes over the points (validation, centroids,
/// then align_vectors' two and one for the scale and rmsd).
/// Domain: a and b contiguous ranges (std::vector, std::array, C arrays, orient::batch::span) of
/// vec3<T>, weights any contiguous range of numbers, all of the same size.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "align_vectors.hpp"
#include "checked.hpp"
#include "config.hpp"
#include "detail/fp_bits.hpp"
#include "detail/ranges.hpp"
#include "mean.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {

/// The result of align_points / align_points_scaled: a_i ~ scale * rotate(rotation, b_i) + translation,
/// rmsd the weighted root-mean-square residual, error the status (ok; not_unique: one of the
/// optimal transforms, as align_points documents; otherwise every member but error is NaN).
template <class T> struct point_alignment {
  ORIENT_REQUIRE_FLOATING_POINT(T);
  /// The rotation R (with align_vectors' sign, w >= 0); NaN unless error is ok or not_unique.
  quat<T> rotation;
  /// The translation t = c_a - s R c_b; NaN unless error is ok or not_unique.
  vec3<T> translation;
  /// The uniform scale s >= 0 (1 for align_points); NaN unless error is ok or not_unique.
  T scale;
  /// sqrt(sum w |a_i - (s R b_i + t)|^2 / sum w); NaN unless error is ok or not_unique.
  T rmsd;
  /// ok, not_unique (one of the optimal transforms), not_finite, out_of_domain or zero_norm.
  status error;

  /// True when error == status::ok (not for not_unique).
  /// \return error == status::ok.
  constexpr explicit operator bool() const noexcept { return error == status::ok; }
  /// \return error == status::ok (false for not_unique).
  constexpr bool ok() const noexcept { return error == status::ok; }
};

inline namespace ORIENT_ISA_NAMESPACE {

/// The rigid transform (rotation, translation) minimising sum |a_i - (R b_i + t)|^2 (Kabsch), its
/// rmsd and a status; scale is 1. See the file comment of align_points.hpp (method, not_unique cases,
/// statuses, measured accuracy) and docs/estimation.md.
/// \param a the target points a_i: a contiguous range of `vec3<T>` (std::vector, std::array, C array,
///   batch::span).
/// \param b the points b_i to move onto the a_i (in the same order), a contiguous range of `vec3<T>` of
///   a's size.
/// \return {rotation, translation, scale = 1, rmsd, error}: a_i ~ rotate(rotation, b_i) + translation.
template <class ARange, class BRange>
inline point_alignment<typename detail::range_element_t<ARange>::value_type> align_points(const ARange& a,
                                                                                          const BRange& b) noexcept;
/// align_points(a, b) with weights: the rigid transform minimising sum w_i |a_i - (R b_i + t)|^2, w_i >= 0 (a
/// contiguous range of numbers, one per pair).
/// \param a the target points a_i: a contiguous range of `vec3<T>` (std::vector, std::array, C array,
///   batch::span).
/// \param b the points b_i to move onto the a_i (in the same order), a contiguous range of `vec3<T>` of
///   a's size.
/// \param weights the weights w_i >= 0, finite, a contiguous range of numbers of a's size.
/// \return {rotation, translation, scale = 1, rmsd, error}: a_i ~ rotate(rotation, b_i) + translation.
template <class ARange, class BRange, class WRange>
inline point_alignment<typename detail::range_element_t<ARange>::value_type> align_points(const ARange& a, const BRange& b,
                                                                                          const WRange& weights) noexcept;

/// The similarity transform (uniform scale, rotation, translation) minimising
/// sum |a_i - (s R b_i + t)|^2 (Umeyama), its rmsd and a status. See the file comment of
/// align_points.hpp and docs/estimation.md.
/// \param a the target points a_i: a contiguous range of `vec3<T>` (std::vector, std::array, C array,
///   batch::span).
/// \param b the points b_i to move onto the a_i (in the same order), a contiguous range of `vec3<T>` of
///   a's size.
/// \return {rotation, translation, scale, rmsd, error}: a_i ~ scale rotate(rotation, b_i) + translation.
template <class ARange, class BRange>
inline point_alignment<typename detail::range_element_t<ARange>::value_type> align_points_scaled(const ARange& a,
                                                                                                 const BRange& b) noexcept;
/// align_points_scaled(a, b) with weights: the similarity transform minimising sum w_i |a_i - (s R b_i + t)|^2,
/// w_i >= 0.
/// \param a the target points a_i: a contiguous range of `vec3<T>` (std::vector, std::array, C array,
///   batch::span).
/// \param b the points b_i to move onto the a_i (in the same order), a contiguous range of `vec3<T>` of
///   a's size.
/// \param weights the weights w_i >= 0, finite, a contiguous range of numbers of a's size.
/// \return {rotation, translation, scale, rmsd, error}: a_i ~ scale rotate(rotation, b_i) + translation.
template <class ARange, class BRange, class WRange>
inline point_alignment<typename detail::range_element_t<ARange>::value_type> align_points_scaled(const ARange& a, const BRange& b,
                                                                                                 const WRange& weights) noexcept;

namespace detail {

template <class T> inline point_alignment<T> points_failure(status s) noexcept {
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  return {nan_quat<T>(), {nan, nan, nan}, nan, nan, s};
}

/// The scale exponent of a point set: ilogb of the largest |coordinate| of a positively weighted
/// point (0 when there is none). Weights as wahba reads them (nullptr: all 1).
template <class W, class T, class A> inline int points_exponent(const vec3<T>* p, std::size_t n, const A* w) noexcept {
  W m = W(0);
  for (std::size_t i = 0; i < n; ++i)
    if (w == nullptr || static_cast<W>(w[i]) > W(0)) m = std::fmax(m, static_cast<W>(max_abs3(p[i])));
  return m > W(0) ? std::ilogb(m) : 0;
}
/// The weighted centroid of p[0..n) times 2^-e, in W; the weights already validated (finite, not
/// negative, positive sum) and scaled by 2^-ew.
template <class W, class T, class A>
inline vec3<W> centroid_scaled(const vec3<T>* p, std::size_t n, const A* w, int ew, int e) noexcept {
  vec3<W> sum{W(0), W(0), W(0)};
  W wsum = W(0);
  for (std::size_t i = 0; i < n; ++i) {
    const W wi = w == nullptr ? W(1) : std::ldexp(static_cast<W>(w[i]), -ew);
    if (!(wi > W(0))) continue;
    sum = sum + wi * scaled3<W>(p[i], e);
    wsum += wi;
  }
  return sum / wsum;
}

/// Kabsch / Umeyama for a[0..n), b[0..n), weights w (nullptr: all 1); Scaled: fit s too.
template <class T, bool Scaled, class A>
inline point_alignment<T> fit_points(const vec3<T>* a, const vec3<T>* b, std::size_t n, const A* w) noexcept {
  using W = working_t<T>;
  bool finite = true, negative = false;
  W wmax = W(0);
  for (std::size_t i = 0; i < n; ++i) {
    finite = finite && all_finite(a[i]) && all_finite(b[i]);
    if (w != nullptr) {
      finite = finite && weight_finite(w[i]);
      negative = negative || weight_negative(w[i]);
      wmax = std::fmax(wmax, static_cast<W>(w[i]));
    }
  }
  if (w == nullptr && n > 0) wmax = W(1);
  if (!finite) return points_failure<T>(status::not_finite);
  if (negative) return points_failure<T>(status::out_of_domain);
  if (!(wmax > W(0))) return points_failure<T>(status::zero_norm);
  const int ew = std::ilogb(wmax);
  // Each set at its own scale 2^-e (the scaled fit, whose s carries their ratio); the rigid fit at
  // one common scale, the larger, since there a R b' is compared with a' directly (at their own
  // scales the ratio 2^(eb - ea) could overflow: a at 1e-300, b at 1e300 gave NaN, fuzz_estimation).
  int ea = points_exponent<W, T, A>(a, n, w), eb = points_exponent<W, T, A>(b, n, w);
  if constexpr (!Scaled) ea = eb = ea > eb ? ea : eb;
  const vec3<W> cac = centroid_scaled<W, T, A>(a, n, w, ew, ea), cbc = centroid_scaled<W, T, A>(b, n, w, ew, eb);
  // The centred points at their sets' scales (a' 2^-ea, b' 2^-eb), for Wahba's problem and the sums.
  // Zero-weight points are left out (zero vectors): they do not count, and at the other points' scale
  // their coordinates could overflow (a huge point of weight 0 gave not_finite: fuzz_estimation).
  const auto counts = [&](std::size_t i) { return w == nullptr || static_cast<W>(w[i]) > W(0); };
  const auto ac = [&](std::size_t i) { return counts(i) ? scaled3<W>(a[i], ea) - cac : vec3<W>{W(0), W(0), W(0)}; };
  const auto bc = [&](std::size_t i) { return counts(i) ? scaled3<W>(b[i], eb) - cbc : vec3<W>{W(0), W(0), W(0)}; };
  const align_result<W> r = wahba<W, A>(ac, bc, n, w);
  quat<W> q = r.rotation;
  status s = r.error;
  // Sums over the positively weighted pairs (weights scaled by 2^-ew), in the scaled coordinates.
  W wsum = W(0), bb = W(0), ab = W(0);
  if (s == status::zero_norm) {  // the a' or the b' all zero: every rotation is optimal
    q = quat<W>{W(1), W(0), W(0), W(0)};
    s = status::not_unique;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const W wi = w == nullptr ? W(1) : std::ldexp(static_cast<W>(w[i]), -ew);
    if (!(wi > W(0))) continue;
    const vec3<W> rb = rotate(q, bc(i));
    wsum += wi;
    bb += wi * dot(rb, rb);
    ab += wi * dot(ac(i), rb);
  }
  // The scale in the scaled coordinates: a' 2^-ea ~ sigma R b' 2^-eb, so s = sigma 2^(ea - eb).
  // Rigid: s = 1, sigma = 2^(eb - ea). Scaled: the optimum max(ab / bb, 0), 1 when the b' are all zero.
  W sigma = std::ldexp(W(1), eb - ea);
  // ab = lambda_1 >= 0 at the optimum; rounding (or a tied set's chosen rotation) can leave it
  // slightly negative, and the best s >= 0 is then 0 (a negative s would be a point reflection).
  if constexpr (Scaled) sigma = bb > W(0) ? std::fmax(ab / bb, W(0)) : sigma;
  const W scale = Scaled ? std::ldexp(sigma, ea - eb) : W(1);
  // x - k y per component, with 0 for k y where y is 0: k may be infinite (a scale beyond T's range,
  // when the b points nearly coincide), and 0 inf would be NaN.
  const auto minus_scaled = [](const vec3<W>& x, W k, const vec3<W>& y) {
    const auto one = [k](W xi, W yi) { return yi == W(0) ? xi : xi - k * yi; };
    return vec3<W>{one(x.x, y.x), one(x.y, y.y), one(x.z, y.z)};
  };
  W sum = W(0);
  for (std::size_t i = 0; i < n; ++i) {
    const W wi = w == nullptr ? W(1) : std::ldexp(static_cast<W>(w[i]), -ew);
    if (!(wi > W(0))) continue;
    const vec3<W> d = minus_scaled(ac(i), sigma, rotate(q, bc(i)));
    sum += wi * dot(d, d);
  }
  // t = c_a - s R c_b = (cac - sigma R cbc) 2^ea.
  const vec3<W> t = minus_scaled(cac, sigma, rotate(q, cbc));
  const vec3<W> t_full{std::ldexp(t.x, ea), std::ldexp(t.y, ea), std::ldexp(t.z, ea)};
  const W rmsd = std::ldexp(std::sqrt(sum / wsum), ea);
  return {cast_quat<T>(q),
          {static_cast<T>(t_full.x), static_cast<T>(t_full.y), static_cast<T>(t_full.z)},
          static_cast<T>(scale),
          static_cast<T>(rmsd),
          s};
}

template <class T, bool Scaled, class ARange, class BRange>
inline point_alignment<T> fit_point_ranges(const ARange& a, const BRange& b) noexcept {
  check_vec3_range<ARange>();
  check_vec3_range<BRange>();
  static_assert(std::is_same_v<range_element_t<BRange>, vec3<T>>, "orient::align_points: a and b must have the same scalar type");
  if (size_of(a) != size_of(b)) return points_failure<T>(status::out_of_domain);
  return fit_points<T, Scaled, T>(data_of(a), data_of(b), size_of(a), static_cast<const T*>(nullptr));
}

template <class T, bool Scaled, class ARange, class BRange, class WRange>
inline point_alignment<T> fit_point_ranges(const ARange& a, const BRange& b, const WRange& weights) noexcept {
  check_vec3_range<ARange>();
  check_vec3_range<BRange>();
  static_assert(std::is_same_v<range_element_t<BRange>, vec3<T>>, "orient::align_points: a and b must have the same scalar type");
  if (size_of(a) != size_of(b) || size_of(weights) != size_of(a)) return points_failure<T>(status::out_of_domain);
  return fit_points<T, Scaled, range_element_t<WRange>>(data_of(a), data_of(b), size_of(a), data_of(weights));
}

}  // namespace detail

// Definitions of the functions declared above.

template <class ARange, class BRange>
inline point_alignment<typename detail::range_element_t<ARange>::value_type> align_points(const ARange& a,
                                                                                          const BRange& b) noexcept {
  return detail::fit_point_ranges<typename detail::range_element_t<ARange>::value_type, false>(a, b);
}
template <class ARange, class BRange, class WRange>
inline point_alignment<typename detail::range_element_t<ARange>::value_type> align_points(const ARange& a, const BRange& b,
                                                                                          const WRange& weights) noexcept {
  return detail::fit_point_ranges<typename detail::range_element_t<ARange>::value_type, false>(a, b, weights);
}
template <class ARange, class BRange>
inline point_alignment<typename detail::range_element_t<ARange>::value_type> align_points_scaled(const ARange& a,
                                                                                                 const BRange& b) noexcept {
  return detail::fit_point_ranges<typename detail::range_element_t<ARange>::value_type, true>(a, b);
}
template <class ARange, class BRange, class WRange>
inline point_alignment<typename detail::range_element_t<ARange>::value_type> align_points_scaled(const ARange& a, const BRange& b,
                                                                                                 const WRange& weights) noexcept {
  return detail::fit_point_ranges<typename detail::range_element_t<ARange>::value_type, true>(a, b, weights);
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
