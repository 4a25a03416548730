/// \file
/// orient: Shoemake's Bézier curves on the unit-quaternion sphere.
///
/// Shoemake, "Animating Rotation with Quaternion Curves", SIGGRAPH '85 (Computer Graphics 19(3):245-254):
/// a cubic Bézier segment on the sphere is evaluated by de Casteljau's construction with slerp in place
/// of linear interpolation, and a spline through keys gets its inner control points from the
/// neighbouring keys by the "Double" and "Bisect" constructions.
///
///       reflect_through(p, q)   Shoemake's Double(p, q) = 2 (p . q) q - p, the reflection of p through q
///       bisect(p, q)            Shoemake's Bisect(p, q) = (p + q') / |p + q'|, the midpoint of the short arc
///       bezier_point(...)       one cubic segment, de Casteljau with slerp (6 slerps)
///       bezier_segment<T>       a segment with value and analytic angular velocity
///       bezier_spline<T>        C1 spline through keys at increasing times (Catmull-Rom analogue)
///
/// Continuity: the spline is C1 in time (angular velocity continuous at keys: measured one-sided difference
/// 5-100 eps relative, rounding); the angular acceleration jumps at keys. Keys are interpolated exactly (the de Casteljau
/// chain returns its end points bit-for-bit). Storage: bezier_spline owns std::vectors of its times,
/// keys and control points (the only heap allocation, at construction); evaluation allocates nothing and
/// throws nothing. bezier_spline::evaluate precomputes the first de Casteljau level: its three slerps
/// have fixed end points, so each is stored as angle and orthonormal partner (detail::fixed_arc) and
/// costs two sinc polynomials; levels 2 and 3 are full slerps. That adds three fixed_arc per segment: float
/// 192 bytes, double 336, long double (x87) 672, besides the 3 quaternions per segment of keys and
/// control points. evaluate_with_rate (the angular velocities) runs the full chain.
/// Bad input (docs/robustness.md): bad key times give valid() == false and NaN (non-finite times are
/// classified by bits, so refused under -ffinite-math-only too); any finite increasing times work,
/// also gaps that overflow (-max, max); keys are not validated (a NaN key gives NaN near it): check
/// untrusted keys with checked_keys (curve_support.hpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "config.hpp"
#include "curve_support.hpp"
#include "exp_log.hpp"
#include "quaternion.hpp"
#include "slerp.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// Shoemake's Double(p, q) = 2 (p .\ q) q - p: the reflection of p through q on the great circle through
/// both, i.e.\ slerp_as_given(p, q, 2). Unit for unit p, q (|.|^2 = 1 exactly in real arithmetic).
/// \param p the point to reflect, a unit quaternion.
/// \param q the point to reflect through, a unit quaternion.
/// \return 2 (p . q) q - p.
template <class T> constexpr quat<T> reflect_through(const quat<T>& p, const quat<T>& q) noexcept {
  return (T(2) * dot(p, q)) * q - p;
}

/// Shoemake's Bisect(p, q): the point halfway along the shortest arc, normalize(p + q') with q' the
/// shortest-arc sign of q (= slerp(p, q, 1/2)). Never 0/0 for unit inputs: |p + q'| >= sqrt 2.
/// \param p one end, a unit quaternion.
/// \param q the other end, a unit quaternion (q and -q give the same result).
/// \return the unit quaternion normalize(p + q').
template <class T> inline quat<T> bisect(const quat<T>& p, const quat<T>& q) noexcept {
  return normalize(p + same_hemisphere(p, q));
}

/// The cubic Bézier segment with control points p0..p3 at u in [0, 1] (outside it extrapolates),
/// by de Casteljau's construction with shortest-arc slerp:
///
///     p01 = slerp(p0, p1, u), p12 = slerp(p1, p2, u), p23 = slerp(p2, p3, u),
///     p012 = slerp(p01, p12, u), p123 = slerp(p12, p23, u), result = slerp(p012, p123, u).
///
/// The chain's rounding (up to ~4.5 eps off unit, measured) is removed by detail::renormalize, which
/// leaves an already unit result bit-for-bit alone: returns p0 exactly at u = 0 and p3 (or -p3) exactly
/// at u = 1 (for control points unit to 1 eps). Domain: consecutive control points less than 180
/// degrees apart (rotation angle), as for slerp.
/// \param p0 the first control point, a unit quaternion (the value at u = 0).
/// \param p1 the second control point, a unit quaternion.
/// \param p2 the third control point, a unit quaternion.
/// \param p3 the last control point, a unit quaternion (the value at u = 1, up to sign).
/// \param u the curve parameter, in [0, 1] (outside it extrapolates); converts to T.
/// \return the unit quaternion on the segment at u.
template <class T>
inline quat<T> bezier_point(const quat<T>& p0, const quat<T>& p1, const quat<T>& p2, const quat<T>& p3,
                            detail::type_identity_t<T> u) noexcept {
  const quat<T> p01 = slerp(p0, p1, u), p12 = slerp(p1, p2, u), p23 = slerp(p2, p3, u);
  return detail::renormalize(slerp(slerp(p01, p12, u), slerp(p12, p23, u), u));
}

/// A cubic Bézier segment on the quaternion sphere (control polygon p0, p1, p2, p3), parameter u in [0, 1].
template <class T> struct bezier_segment {
  /// The first control point, a unit quaternion: the value at u = 0.
  quat<T> p0, p1, p2, p3;
  /// \var p1
  /// The second control point, a unit quaternion: the tangent at u = 0 points towards it.
  /// \var p2
  /// The third control point, a unit quaternion: the tangent at u = 1 comes from it.
  /// \var p3
  /// The last control point, a unit quaternion: the value at u = 1 (up to sign).

  /// The value at u: bezier_point(p0, p1, p2, p3, u).
  /// \param u the curve parameter, in [0, 1] (outside it extrapolates).
  /// \return the unit quaternion on the segment at u.
  quat<T> evaluate(T u) const noexcept { return bezier_point(p0, p1, p2, p3, u); }

  /// Value and body angular velocity (rad per unit u) by differentiating the de Casteljau chain
  /// (detail::slerp_with_rate). At u = 0 it is 3 Log(p0* p1), at u = 1 it is 3 Log(p2* p3).
  /// \param u the curve parameter, in [0, 1] (outside it extrapolates).
  /// \return the value q (as evaluate(u)) and the body angular velocity omega, rad per unit u.
  detail::rotation_rate<T> evaluate_with_rate(T u) const noexcept {
    using detail::at_rest;
    using detail::slerp_with_rate;
    const auto a = slerp_with_rate(at_rest(p0), at_rest(p1), u, T(1));
    const auto b = slerp_with_rate(at_rest(p1), at_rest(p2), u, T(1));
    const auto c = slerp_with_rate(at_rest(p2), at_rest(p3), u, T(1));
    return slerp_with_rate(slerp_with_rate(a, b, u, T(1)), slerp_with_rate(b, c, u, T(1)), u, T(1));
  }

  /// Body angular velocity 2 vec(q* dq/du), rad per unit u.
  /// \param u the curve parameter, in [0, 1] (outside it extrapolates).
  /// \return the body angular velocity at u, rad per unit u.
  vec3<T> body_angular_velocity(T u) const noexcept { return evaluate_with_rate(u).omega; }
  /// World angular velocity 2 vec(dq/du q*), rad per unit u.
  /// \param u the curve parameter, in [0, 1] (outside it extrapolates).
  /// \return the world angular velocity at u, rad per unit u.
  vec3<T> angular_velocity(T u) const noexcept {
    const auto r = evaluate_with_rate(u);
    return rotate(r.q, r.omega);
  }
};

/// The inner control points Shoemake's construction gives key q between prev and next:
///
///     abar = Bisect(Double(prev, q), next)           (the tangent direction at q)
///     out  = slerp(q, abar, scale_out)               (control point after q)
///     in   = slerp(q, abar, -scale_in)               (control point before q)
///
/// With keys equally spaced in time the Catmull-Rom-consistent scales are 1/3 and 1/3: Shoemake's paper
/// uses a = abar itself, which makes the tangents 3 times too long for a cubic Bézier (a known
/// pitfall). For keys at times with gaps d_prev, d_next before and after q, the scales are
/// (2/3) d_next / (d_prev + d_next) and (2/3) d_prev / (d_prev + d_next), which keeps the angular
/// velocity continuous at q and reproduces a constant-speed geodesic exactly.
template <class T> struct shoemake_controls { quat<T> in, out; };
/// \var shoemake_controls::in
/// The control point before q, slerp(q, abar, -scale_in).
/// \var shoemake_controls::out
/// The control point after q, slerp(q, abar, scale_out).

/// Shoemake's inner control points of key q between prev and next, as described at shoemake_controls.
/// \param prev the key before q, a unit quaternion.
/// \param q the key, a unit quaternion.
/// \param next the key after q, a unit quaternion.
/// \param scale_in the scale of the control point before q: 1/3 for equally spaced keys,
///   (2/3) d_prev / (d_prev + d_next) for gaps d_prev, d_next before and after q.
/// \param scale_out the scale of the control point after q: 1/3 for equally spaced keys,
///   (2/3) d_next / (d_prev + d_next) for gaps d_prev, d_next before and after q.
/// \return the control points in (before q) and out (after q).

template <class T>
inline shoemake_controls<T> shoemake_control_points(const quat<T>& prev, const quat<T>& q, const quat<T>& next,
                                                    detail::type_identity_t<T> scale_in = T(1) / T(3),
                                                    detail::type_identity_t<T> scale_out = T(1) / T(3)) noexcept {
  const quat<T> qq = q;
  const quat<T> abar = bisect(reflect_through(same_hemisphere(qq, prev), qq), same_hemisphere(qq, next));
  return {slerp(qq, abar, -scale_in), slerp(qq, abar, scale_out)};
}

/// C1 Bézier spline through keys q_0..q_n at increasing times t_0..t_n (Shoemake's construction, the
/// quaternion analogue of a Catmull-Rom spline).
///
/// Construction: keys are made hemisphere-consistent (each flipped to its predecessor's side), so negating
/// any key leaves the rotations unchanged. Interior key i gets shoemake_control_points with the time-
/// weighted scales above; segment i on [t_i, t_{i+1}] is the Bézier (q_i, out_i, in_{i+1}, q_{i+1}) at
/// u = (t - t_i)/(t_{i+1} - t_i) (detail::segment_fraction: also for gaps beyond the largest T, such
/// as times -1e308 and 1e308, where it is computed from the halved times).
/// End conditions ("natural", zero second derivative in the Euclidean limit): out_0 = Bisect(q_0, in_1),
/// in_n = Bisect(q_n, out_{n-1}). With two keys the segment is slerp(q_0, q_1, u) exactly in value.
/// Evaluation at t outside [t_0, t_n] is clamped to the end keys (angular velocity: the end segment's
/// value at the end). Invalid input (fewer than two keys, sizes differ, times not finite and strictly
/// increasing) gives valid() == false and NaN results.
/// Measured (tests/curves_test.cpp): keys exact; unit to 2 eps; great circles reproduced at constant speed.
/// Evaluation: three precomputed slerps (two sinc polynomials each, detail::fixed_arc; per segment float
/// 192 bytes, double 336, long double 672 more than the control points) and three full slerps; against
/// bezier_point of segment(i), the full chain, within 4 eps of the 113-bit chain like it (tests,
/// PrecomputedEvaluationMatchesTheFullChain: random and adversarial keys).
///
/// Evaluation, from the base detail::key_spline_evaluation: evaluate(t), the rotation at time t;
/// body_angular_velocity(t), 2 vec(q* dq/dt) in rad per unit time; angular_velocity(t), the world one,
/// rotate(evaluate(t), body_angular_velocity(t)); all three with t clamped to [t_0, t_n] (NaN stays NaN)
/// and NaN for an invalid spline; and body_angular_velocity_in(i, t), segment i's at t not clamped.
template <class T> class bezier_spline : public detail::key_spline_evaluation<bezier_spline<T>, T> {
 public:
  /// The scalar type T.
  using value_type = T;
  /// An empty spline, valid() == false.
  bezier_spline() = default;

  /// Keys at times 0, 1, 2, ...
  /// \param keys the keys, unit quaternions (at least two; either sign).
  explicit bezier_spline(const std::vector<quat<T>>& keys) : bezier_spline(detail::uniform_key_times<T>(keys.size()), keys) {}

  /// Keys at the given times.
  /// \param times the key times: finite and strictly increasing, one per key (else valid() == false).
  /// \param keys the keys, unit quaternions (at least two; either sign).
  bezier_spline(const std::vector<T>& times, const std::vector<quat<T>>& keys) {
    if (!detail::valid_key_times(times, keys.size())) return;
    times_ = times;
    keys_ = detail::align_hemispheres(keys);
    const std::size_t n = keys_.size() - 1;  // segments
    out_.resize(n);
    in_.resize(n);  // in_[i] is the control point before key i+1
    for (std::size_t i = 1; i < n; ++i) {
      // The gaps, halved when their sum overflows (times near -max and max): only ratios are used.
      const detail::gap_pair<T> g = detail::neighbour_gaps(times_[i - 1], times_[i], times_[i + 1]);
      const T d_prev = g.before, d_next = g.after;
      const T sum = d_prev + d_next;
      const auto c = shoemake_control_points(keys_[i - 1], keys_[i], keys_[i + 1], (T(2) / T(3)) * (d_prev / sum),
                                             (T(2) / T(3)) * (d_next / sum));
      out_[i] = c.out;
      in_[i - 1] = c.in;
    }
    if (n == 1) {
      out_[0] = slerp(keys_[0], keys_[1], T(1) / T(3));
      in_[0] = slerp(keys_[0], keys_[1], T(2) / T(3));
    } else {
      out_[0] = bisect(keys_[0], in_[0]);
      in_[n - 1] = bisect(keys_[n], out_[n - 1]);
    }
    arcs_.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      arcs_[3 * i] = detail::fixed_arc<T>::make(keys_[i], out_[i]);
      arcs_[3 * i + 1] = detail::fixed_arc<T>::make(out_[i], in_[i]);
      arcs_[3 * i + 2] = detail::fixed_arc<T>::make(in_[i], keys_[i + 1]);
    }
    valid_ = true;
  }

  /// Whether the construction succeeded (at least two keys, as many times, finite and strictly increasing).
  /// \return false for invalid input, whose evaluation gives NaN.
  bool valid() const noexcept { return valid_; }
  /// The key times (the segment boundaries).
  /// \return t_0..t_n (empty for an invalid spline).
  const std::vector<T>& times() const noexcept { return times_; }
  /// The hemisphere-aligned keys.
  /// \return q_0..q_n, each on its predecessor's side of the 3-sphere (empty for an invalid spline).
  const std::vector<quat<T>>& keys() const noexcept { return keys_; }
  /// The number of segments.
  /// \return the number of keys minus 1, or 0 for an invalid spline.
  std::size_t segment_count() const noexcept { return valid_ ? keys_.size() - 1 : 0; }

  /// The control polygon of segment i (i < segment_count()).
  /// \param i the segment index, i < segment_count().
  /// \return the segment (q_i, out_i, in_{i+1}, q_{i+1}).
  bezier_segment<T> segment(std::size_t i) const noexcept { return {keys_[i], out_[i], in_[i], keys_[i + 1]}; }

  // evaluate(t), body_angular_velocity(t), angular_velocity(t) (t clamped to [t_0, t_n]) and
  // body_angular_velocity_in(i, t): detail::key_spline_evaluation.

  /// Segment i's formula at time t (not clamped): one-sided values at the keys for continuity checks.
  /// \param i the segment index, i < segment_count().
  /// \param t the time (not clamped to the segment's [t_i, t_{i+1}]).
  /// \return the unit quaternion segment(i) gives at t.
  quat<T> evaluate_in(std::size_t i, T t) const noexcept {
    const T u = detail::segment_fraction(t, times_[i], times_[i + 1]);
    const detail::fixed_arc<T>* a = &arcs_[3 * i];
    const quat<T> p01 = a[0].at(u), p12 = a[1].at(u), p23 = a[2].at(u);
    return detail::renormalize(detail::slerp_single(detail::slerp_single(p01, p12, u), detail::slerp_single(p12, p23, u), u));
  }

 private:
  friend class detail::key_spline_evaluation<bezier_spline<T>, T>;
  friend struct detail::curve_internals<bezier_spline<T>>;  // batch::evaluate (orient/batch/curves.hpp)
  detail::rotation_rate<T> rate_in(std::size_t i, T t) const noexcept {
    auto r = segment(i).evaluate_with_rate(detail::segment_fraction(t, times_[i], times_[i + 1]));
    r.omega = detail::per_unit_time(r.omega, times_[i], times_[i + 1]);
    return r;
  }

  std::vector<T> times_;
  std::vector<quat<T>> keys_, out_, in_;
  std::vector<detail::fixed_arc<T>> arcs_;  // per segment: q_i-out_i, out_i-in_i, in_i-q_{i+1}
  bool valid_ = false;
};

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
