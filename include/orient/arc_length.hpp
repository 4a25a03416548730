/// \file
/// orient: constant-angular-speed (arc-length) reparametrisation of a rotation curve.
///
/// The angular speed of a curve q(t) is sigma(t) = |omega(t)| (rad per unit t); its arc length on SO(3)
/// (the total rotation angle swept) is s(t) = integral of sigma from t_0 to t. Evaluating the curve at
/// t(s), the inverse of s(t), turns it at exactly 1 rad per unit s.
///
///       arc_length_parametrization<Curve> a(curve);   // tabulates s at subdivision points
///       a.total_length();  a.length_at(t);  a.parameter_at(s);  a.evaluate(s);
///
/// Method: each curve segment (between consecutive times()) is cut into `subdivisions` equal pieces, each
/// bisected further while the 8-point Gauss-Legendre rule and its two-half version disagree by more than
/// 8 eps (adaptive), and s is tabulated at the pieces' ends by that quadrature of the analytic speed
/// (body_angular_velocity_in). s(t) inside a piece is the 8-point rule over [piece start, t].
/// parameter_at(s) finds the piece by binary search and solves s(t) = s by Newton's method
/// t <- t - (s(t) - s)/sigma(t), safeguarded by bisection on the piece's bracket whenever a step leaves
/// the bracket or sigma vanishes (the failure of plain Newton described by Van Verth & Bishop, "Essential
/// Mathematics for Games", FindParameterByDistance).
///
/// Accuracy: the quadrature error for a piece of length h is O(h^16 sigma^(16)); with the default 4
/// pieces per segment of keys up to ~1.2 rad apart it is below rounding in double (measured: total length
/// agrees with a 2e5-step chord sum to 1e-10 relative, the limit of that check; speed w.r.t. s is 1 to
/// 1e-9 in double, 2e-4 in float by finite differences). Requirements on Curve: value_type, times()
/// (segment boundaries), evaluate(t), body_angular_velocity_in(segment, t). The parametrisation keeps a
/// pointer to the curve, which must outlive it, and owns a std::vector table (allocated at construction).
/// Bad input (docs/robustness.md): t and s outside the range are clamped, NaN gives NaN;
/// subdivisions < 1 is taken as 1 (the minimum: one piece per segment, still bisected adaptively);
/// an invalid curve (fewer than two times) gives an empty table, valid() == false and NaN from
/// total_length, length_at, parameter_at and evaluate; a valid curve whose speed is NaN somewhere (a
/// NaN key) has a NaN length, one whose speed overflows (time gaps in the subnormal range) an
/// infinite length, and parameter_at gives NaN for both. Time gaps beyond the largest T (times -max,
/// max) work: midpoints and half-widths are taken from halved times.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "config.hpp"
#include "quaternion.hpp"
#include "vector.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// The arc-length (constant angular speed) reparametrisation of a rotation curve: evaluate(s) turns at
/// exactly 1 rad per unit s, s being the rotation angle swept since the curve's start.
///
///     arc_length_parametrization<Curve> a(curve);   // tabulates s at subdivision points
///     a.total_length();  a.length_at(t);  a.parameter_at(s);  a.evaluate(s);
///
/// s(t) is the integral of the angular speed |omega(t)|, tabulated by adaptive 8-point Gauss-Legendre
/// quadrature of the analytic speed; parameter_at(s) inverts it by Newton's method safeguarded by
/// bisection. Requirements on Curve: value_type, times() (segment boundaries), evaluate(t),
/// body_angular_velocity_in(segment, t) (bezier_spline, squad_spline and cumulative_bspline have them).
/// The parametrisation keeps a pointer to the curve, which must outlive it, and owns a std::vector table
/// (allocated at construction). t and s outside the range are clamped, NaN gives NaN. Method, measured
/// accuracy and bad input: arc_length.hpp's header comment.
template <class Curve> class arc_length_parametrization {
 public:
  /// The curve's scalar type, Curve::value_type.
  using T = typename Curve::value_type;

  /// Tabulates the arc length of curve.
  /// \param curve the curve to reparametrise; it must outlive this object (a pointer to it is kept). An
  ///   invalid curve (fewer than two times) gives valid() == false.
  /// \param subdivisions the pieces each curve segment is cut into before the adaptive bisection
  ///   (values below 1 are taken as 1).
  explicit arc_length_parametrization(const Curve& curve, int subdivisions = 4) : curve_(&curve) {
    const std::vector<T>& times = curve.times();
    if (times.size() < 2) return;
    // At least one piece per segment: 0 or negative subdivisions are taken as 1 (documented), not as
    // an empty table.
    const std::size_t pieces = static_cast<std::size_t>((std::max)(subdivisions, 1));
    t_.push_back(times.front());
    seg_.push_back(0);
    s_.push_back(T(0));
    for (std::size_t i = 0; i + 1 < times.size(); ++i) {
      for (std::size_t j = 1; j <= pieces; ++j) {
        const T a = t_.back();
        // The convex combination cannot overflow (times[i + 1] - times[i] can: found by
        // fuzz_curves, times +-3e38), and the clamp keeps t_ sorted for the binary searches.
        const T f = static_cast<T>(j) / static_cast<T>(pieces);
        // cppcheck-suppress knownConditionTrueFalse ; false positive: pieces is a run-time count
        const T b = j == pieces ? times[i + 1] : std::fmin(std::fmax(times[i] * (T(1) - f) + times[i + 1] * f, a), times[i + 1]);
        add_piece(i, a, b, integrate(i, a, b), 0);
      }
    }
  }

  /// False for the parametrisation of an invalid curve (fewer than two times): its table is empty
  /// and every result is NaN.
  /// \return whether the table holds the curve's arc length.
  bool valid() const noexcept { return !s_.empty(); }

  /// The total rotation angle swept by the curve over its time range (radians); NaN for an invalid
  /// curve (not 0, which would look like a curve at rest).
  /// \return s at the end of the curve, rad (NaN for a NaN speed somewhere, inf for one that overflows).
  T total_length() const noexcept { return s_.empty() ? nan_value() : s_.back(); }

  /// s(t): the arc length from the start to time t (t clamped to the curve's range).
  /// \param t the curve time (clamped to the curve's range; NaN gives NaN).
  /// \return the rotation angle swept from the start to t, rad.
  T length_at(T t) const noexcept {
    if (s_.empty()) return nan_value();
    if (detail::is_nan(t)) return t;  // NaN in, NaN out (not the length at an end)
    const T tc = t < t_.front() ? t_.front() : (t > t_.back() ? t_.back() : t);
    const std::size_t p = piece_of_time(tc);
    return s_[p] + integrate(seg_[p + 1], t_[p], tc);
  }

  /// t(s): the time at which the arc length reaches s (s clamped to [0, total_length()]).
  /// \param s the arc length, rad (clamped to [0, total_length()]; NaN gives NaN).
  /// \return the curve time t with length_at(t) == s to rounding; NaN when the length is NaN or infinite.
  T parameter_at(T s) const noexcept {
    if (s_.empty()) return nan_value();
    if (detail::is_nan(s)) return s;  // NaN in, NaN out (it used to give the start of the curve)
    // A NaN speed anywhere (a NaN key) makes the cumulative table NaN from there on, and an
    // infinite one (a speed beyond the largest T: time gaps in the subnormal range) makes it
    // infinite: no time can be found, NaN. (Found by fuzz_curves: the binary search over a NaN
    // table returned the end, one past the last piece.) Otherwise s_ is non-decreasing and finite.
    if (!detail::is_finite(s_.back())) return nan_value();
    if (!(s > T(0))) return t_.front();
    if (s >= s_.back()) return t_.back();
    // Piece p with s_[p] <= s < s_[p+1].
    const auto it = std::upper_bound(s_.begin(), s_.end(), s);
    const std::size_t p = static_cast<std::size_t>(it - s_.begin()) - 1;
    const std::size_t seg = seg_[p + 1];
    T lo = t_[p], hi = t_[p + 1];
    const T ds = s_[p + 1] - s_[p];
    // hi / 2 - lo / 2 and lo / 2 + hi / 2 below are (hi - lo) / 2 and (lo + hi) / 2 bit for bit
    // (outside the subnormal range) and cannot overflow (a piece can be wider than the largest T).
    T t = ds > T(0) ? lo + (hi / T(2) - lo / T(2)) * (T(2) * ((s - s_[p]) / ds)) : lo;
    const T tol = T(2) * eps_v<T> * std::fmax(s, T(1));
    for (int it_count = 0; it_count < 60; ++it_count) {
      const T f = s_[p] + integrate(seg, t_[p], t) - s;
      if (std::abs(f) <= tol) break;
      if (f > T(0))
        hi = t;
      else
        lo = t;
      const T sigma = speed(curve_->body_angular_velocity_in(seg, t));
      T next = sigma > T(0) ? t - f / sigma : lo - T(1);
      if (!(next > lo && next < hi)) next = lo / T(2) + hi / T(2);  // bisection fallback
      if (next == t) break;
      t = next;
    }
    return t;
  }

  /// The curve at arc length s: it turns at 1 rad per unit s.
  /// \param s the arc length, rad (clamped to [0, total_length()]).
  /// \return curve.evaluate(parameter_at(s)).
  auto evaluate(T s) const noexcept { return curve_->evaluate(parameter_at(s)); }

 private:
  // 8-point Gauss-Legendre on [a, b] of the speed of segment `seg` (nodes and weights to 25 digits).
  T integrate(std::size_t seg, T a, T b) const noexcept {
    static constexpr long double x[4] = {0.1834346424956498049394761L, 0.5255324099163289858177390L, 0.7966664774136267395915539L,
                                         0.9602898564975362316835609L};
    static constexpr long double w[4] = {0.3626837833783619829651504L, 0.3137066458778872873379622L, 0.2223810344533744705443560L,
                                         0.1012285362903762591525314L};
    if (!(b > a)) return T(0);
    // (a + b) / 2 and (b - a) / 2 without overflow (bit for bit the same outside the subnormal range).
    const T mid = a / T(2) + b / T(2), half = b / T(2) - a / T(2);
    T sum = T(0);
    for (int k = 0; k < 4; ++k) {
      const T dx = half * static_cast<T>(x[k]);
      sum += static_cast<T>(w[k]) *
             (speed(curve_->body_angular_velocity_in(seg, mid - dx)) + speed(curve_->body_angular_velocity_in(seg, mid + dx)));
    }
    return half * sum;
  }

  // Appends [a, b] to the table, bisecting it while the 8-point rule over the whole piece and over its
  // halves differ by more than 8 eps relative (a speed that nearly stops varies on a short scale).
  void add_piece(std::size_t seg, T a, T b, T whole, int depth) {
    const T mid = a / T(2) + b / T(2);
    const T left = integrate(seg, a, mid), right = integrate(seg, mid, b);
    if (depth < 12 && mid > a && mid < b && std::abs(left + right - whole) > T(8) * eps_v<T> * std::fmax(left + right, T(1))) {
      add_piece(seg, a, mid, left, depth + 1);
      add_piece(seg, mid, b, right, depth + 1);
      return;
    }
    s_.push_back(s_.back() + (left + right));
    t_.push_back(b);
    seg_.push_back(seg);
  }

  static T nan_value() noexcept { return std::numeric_limits<T>::quiet_NaN(); }

  // |w|: norm(w) (bit for bit) when the largest component m is within [2 sqrt(min), sqrt(max) / 2],
  // where |w|^2 is a normal finite number; else scaled by m. Angular speeds are rad per unit time, so
  // they scale with 1 / (time scale): the plain |w|^2 underflows for float curves whose keys are 2^64
  // time units apart (speeds below 2^-63), which made their length 0, and overflows for keys 2^-64
  // apart. Decided on m, so that no infinity is formed (undefined under clang's -ffinite-math-only).
  static T speed(const vec3<T>& w) noexcept {
    if (detail::is_nan(w.x) || detail::is_nan(w.y) || detail::is_nan(w.z)) return nan_value();
    const T m = (std::max)(std::abs(w.x), (std::max)(std::abs(w.y), std::abs(w.z)));
    if (m >= T(2) * std::sqrt((std::numeric_limits<T>::min)()) && m <= std::sqrt((std::numeric_limits<T>::max)()) / T(2))
      return norm(w);
    if (!(m > T(0)) || !detail::is_finite(m)) return m;  // 0, or an infinite component
    const vec3<T> u = w / m;
    return m * std::sqrt(dot(u, u));
  }

  std::size_t piece_of_time(T t) const noexcept {
    const auto it = std::upper_bound(t_.begin(), t_.end(), t);
    const std::size_t p = it == t_.begin() ? 0 : static_cast<std::size_t>(it - t_.begin()) - 1;
    return (std::min)(p, t_.size() - 2);
  }

  const Curve* curve_;
  std::vector<T> t_, s_;          // piece boundaries and the arc length there
  std::vector<std::size_t> seg_;  // seg_[p+1]: the curve segment of piece p (seg_[0] unused)
};

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
