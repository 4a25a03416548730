/// \file
/// orient: squad, Shoemake's spherical quadrangle interpolation, and a C1 squad spline.
///
/// Shoemake, "Quaternion Calculus and Fast Animation", SIGGRAPH '87 course notes (as given by Watt & Watt
/// 1992, p. 366); complete C1 proofs in Kim, Kim & Shin 1996 and Dam, Koch & Lillholm, DIKU-TR-98/5.
///
///       squad(q1, q2, s1, s2, h) = slerp(slerp(q1, q2, h), slerp(s1, s2, h), 2h(1-h))
///       squad_intermediate(prev, q, next) = q Exp(-(Log(q* prev) + Log(q* next)) / 4)
///
/// (Exp/Log are the full-angle rotation-vector maps, from_rotation_vector / to_rotation_vector; the
/// half-angle quaternion log form exp(-(log(q^-1 prev) + log(q^-1 next))/4) is the same point.)
///
/// Two defects of common implementations are avoided (GLM 0.9.9.8, measured):
/// - GLM's intermediate() returns a zero quaternion for keys at constant angular velocity, where the
///
///       correct intermediate is q itself; here the logarithms are canonical (atan2-based) and the exponential
///       of the zero vector is the identity, so the result is q.
///
/// - GLM's squad() takes the given signs: keys in opposite hemispheres give errors up to pi. Here every
///
///       slerp is shortest-arc and squad_intermediate / squad_spline align the neighbours' hemispheres first,
///       so negating any input leaves every rotation unchanged.
///
/// Bad input (docs/robustness.md): bad key times give valid() == false and NaN (non-finite times are
/// classified by bits, so refused under -ffinite-math-only too); any finite increasing times work,
/// also gaps that overflow (-max, max); keys are not validated: check untrusted keys with
/// checked_keys (curve_support.hpp). NaN t gives NaN.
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

/// squad(q1, q2, s1, s2, h) = slerp(slerp(q1, q2, h), slerp(s1, s2, h), 2h(1-h)), every slerp
/// shortest-arc (so the sign of each argument is irrelevant), then detail::renormalize (the three slerps
/// leave up to ~2.5 eps of norm defect; an already unit result is left bit-for-bit alone). h in [0, 1];
/// returns q1 exactly at h = 0 and q2 (up to sign) exactly at h = 1 for keys unit to 1 eps. s1, s2 are the inner control points (squad_intermediate).
/// \param q1 the key at h = 0, a unit quaternion.
/// \param q2 the key at h = 1, a unit quaternion.
/// \param s1 the inner control point after q1, a unit quaternion (squad_intermediate).
/// \param s2 the inner control point before q2, a unit quaternion (squad_intermediate).
/// \param h the segment parameter, in [0, 1]; converts to T.
/// \return the unit quaternion on the squad segment at h.
template <class T>
inline quat<T> squad(const quat<T>& q1, const quat<T>& q2, const quat<T>& s1, const quat<T>& s2,
                     detail::type_identity_t<T> h) noexcept {
  return detail::renormalize(slerp(slerp(q1, q2, h), slerp(s1, s2, h), T(2) * h * (T(1) - h)));
}

/// Shoemake's inner control point of key q between prev and next:
///
///     s = q Exp(-(Log(q* prev) + Log(q* next)) / 4),
///
/// with canonical logarithms (so prev and next are taken on q's hemisphere whatever their signs). Makes a
/// squad spline through uniformly timed keys C1 at q. For keys at constant angular velocity (next =
/// q (q* prev)^-1) the two logarithms cancel and s = q exactly: no zero quaternion, unlike GLM.
/// \param prev the key before q, a unit quaternion (either sign).
/// \param q the key, a unit quaternion.
/// \param next the key after q, a unit quaternion (either sign).
/// \return the inner control point s, a unit quaternion.
template <class T> inline quat<T> squad_intermediate(const quat<T>& prev, const quat<T>& q, const quat<T>& next) noexcept {
  const quat<T> qc = conjugate(q);
  const vec3<T> r = to_rotation_vector(qc * prev) + to_rotation_vector(qc * next);
  return q * from_rotation_vector(T(-0.25) * r);
}

/// C1 squad spline through keys q_0..q_n at increasing times t_0..t_n.
///
/// Segment i on [t_i, t_{i+1}] is squad(q_i, q_{i+1}, s_i^+, s_{i+1}^-, h), h = (t - t_i)/(t_{i+1} - t_i)
/// (detail::segment_fraction: also for gaps beyond the largest T, from the halved times).
/// One intermediate per key (Shoemake) makes the curve C1 only in h: with unequal gaps the angular
/// velocity jumps at the key by the ratio of the gaps. This spline uses two per key, chosen so that the
/// time derivative is continuous: with r+- = Log(q_i* q_{i+-1}), gaps d- = t_i - t_{i-1}, d+ = t_{i+1} - t_i,
/// the body angular velocity at q_i is the three-point (parabolic) estimate
///
///     v_i = (d- r+ / d+  -  d+ r- / d-) / (d- + d+),
///
/// and Log(q_i* s_i^+) = (v_i d+ - r+)/2, Log(q_i* s_i^-) = -(v_i d- + r-)/2 (both -(r+ + r-)/4, Shoemake's
/// point, for equal gaps). End conditions: s_0^+ = q_0 and s_n^- = q_n (end velocity = the end chord's).
/// Keys are made hemisphere-consistent first. Evaluation outside [t_0, t_n] is clamped. Invalid input
/// gives valid() == false and NaN results. Owns std::vectors (allocated at construction only).
/// Evaluation precomputes the two slerps with fixed end points, q_i to q_{i+1} and s_i^+ to s_{i+1}^-,
/// as angle and orthonormal partner (detail::fixed_arc: two sinc polynomials each, no atan, sqrt or division);
/// the outer slerp, whose ends move with h, is a full slerp. That adds two fixed_arc per segment:
/// float 128 bytes, double 224, long double (x87) 448. The value is within 4 eps of the 113-bit
/// chain, as squad()'s (tests, PrecomputedEvaluationMatchesTheFullChain); the angular velocities
/// run the full chain.
///
/// Evaluation, from the base detail::key_spline_evaluation: evaluate(t), the rotation at time t;
/// body_angular_velocity(t), 2 vec(q* dq/dt) in rad per unit time; angular_velocity(t), the world one,
/// rotate(evaluate(t), body_angular_velocity(t)); all three with t clamped to [t_0, t_n] (NaN stays NaN)
/// and NaN for an invalid spline; and body_angular_velocity_in(i, t), segment i's at t not clamped.
template <class T> class squad_spline : public detail::key_spline_evaluation<squad_spline<T>, T> {
 public:
  /// The scalar type T.
  using value_type = T;
  /// An empty spline, valid() == false.
  squad_spline() = default;
  /// Keys at times 0, 1, 2, ...
  /// \param keys the keys, unit quaternions (at least two; either sign).
  explicit squad_spline(const std::vector<quat<T>>& keys) : squad_spline(detail::uniform_key_times<T>(keys.size()), keys) {}

  /// Keys at the given times.
  /// \param times the key times: finite and strictly increasing, one per key (else valid() == false).
  /// \param keys the keys, unit quaternions (at least two; either sign).
  squad_spline(const std::vector<T>& times, const std::vector<quat<T>>& keys) {
    if (!detail::valid_key_times(times, keys.size())) return;
    times_ = times;
    keys_ = detail::align_hemispheres(keys);
    const std::size_t n = keys_.size() - 1;
    s_out_.resize(n + 1);
    s_in_.resize(n + 1);
    s_out_[0] = keys_[0];
    s_in_[n] = keys_[n];
    s_in_[0] = keys_[0];   // unused
    s_out_[n] = keys_[n];  // unused
    for (std::size_t i = 1; i < n; ++i) {
      // The gaps, halved when their sum overflows (times near -max and max): their ratios are
      // unchanged, and dp v, dm v then take the gap-fraction form below.
      const detail::gap_pair<T> g = detail::neighbour_gaps(times_[i - 1], times_[i], times_[i + 1]);
      const T dm = g.before, dp = g.after;
      const quat<T> qc = conjugate(keys_[i]);
      const vec3<T> rp = to_rotation_vector(qc * keys_[i + 1]);
      const vec3<T> rm = to_rotation_vector(qc * keys_[i - 1]);
      const vec3<T> w = (dm / dp) * rp - (dp / dm) * rm;
      const T sum = dm + dp;
      const vec3<T> v = w / sum;
      // dp v and dm v (rotation vectors of the tangent over a gap: radians). v itself, a speed,
      // overflows when the gaps are tiny (subnormal times) and is subnormal when they are near max:
      // then dp v = (dp / (dm + dp)) w, which is neither.
      vec3<T> dpv = dp * v, dmv = dm * v;
      if (!(sum <= big_gap() && sum >= small_gap() && detail::is_finite(v.x) && detail::is_finite(v.y) &&
            detail::is_finite(v.z))) {
        dpv = (dp / sum) * w;
        dmv = (dm / sum) * w;
      }
      s_out_[i] = keys_[i] * from_rotation_vector(T(0.5) * (dpv - rp));
      s_in_[i] = keys_[i] * from_rotation_vector(T(-0.5) * (dmv + rm));
    }
    arcs_.resize(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
      arcs_[2 * i] = detail::fixed_arc<T>::make(keys_[i], keys_[i + 1]);
      arcs_[2 * i + 1] = detail::fixed_arc<T>::make(s_out_[i], s_in_[i + 1]);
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
  /// The control point s_i^+ after key i: segment i's first inner control point (its second, s_{i+1}^-
  /// before key i+1, is control_before(i + 1)).
  /// \param i the key index, i <= segment_count().
  /// \return s_i^+, the control point after key i (q_n itself for the last key, unused).
  quat<T> control_after(std::size_t i) const noexcept { return s_out_[i]; }
  /// The control point s_i^- before key i: segment i-1's second inner control point.
  /// \param i the key index, i <= segment_count().
  /// \return s_i^-, the control point before key i (q_0 itself for the first key, unused).
  quat<T> control_before(std::size_t i) const noexcept { return s_in_[i]; }

  // evaluate(t), body_angular_velocity(t), angular_velocity(t) (t clamped to [t_0, t_n]) and
  // body_angular_velocity_in(i, t): detail::key_spline_evaluation.

  /// Segment i's formula at time t (not clamped).
  /// \param i the segment index, i < segment_count().
  /// \param t the time (not clamped to the segment's [t_i, t_{i+1}]).
  /// \return the unit quaternion segment i's squad gives at t.
  quat<T> evaluate_in(std::size_t i, T t) const noexcept {
    const T h = detail::segment_fraction(t, times_[i], times_[i + 1]);
    const detail::fixed_arc<T>* a = &arcs_[2 * i];
    return detail::renormalize(detail::slerp_single(a[0].at(h), a[1].at(h), T(2) * h * (T(1) - h)));
  }

 private:
  friend class detail::key_spline_evaluation<squad_spline<T>, T>;
  friend struct detail::curve_internals<squad_spline<T>>;  // batch::evaluate (orient/batch/curves.hpp)
  // Value and body rate of the squad chain, differentiated with detail::slerp_with_rate.
  detail::rotation_rate<T> rate_in(std::size_t i, T t) const noexcept {
    using detail::at_rest;
    using detail::slerp_with_rate;
    const T h = detail::segment_fraction(t, times_[i], times_[i + 1]);
    const auto a = slerp_with_rate(at_rest(keys_[i]), at_rest(keys_[i + 1]), h, T(1));
    const auto b = slerp_with_rate(at_rest(s_out_[i]), at_rest(s_in_[i + 1]), h, T(1));
    auto r = slerp_with_rate(a, b, T(2) * h * (T(1) - h), T(2) - T(4) * h);
    r.omega = detail::per_unit_time(r.omega, times_[i], times_[i + 1]);
    return r;
  }

  // 2^(max_exponent - 4): above this sum of gaps v = w / sum is subnormal for |w| ~ 1, and dp v loses
  // more than eps / 8 absolute (below it, at most that). 2^(8 - max_exponent): below it v can
  // overflow (for |w| > 2^8); the gap-fraction form is then used without forming an infinity, which
  // clang's -ffinite-math-only would make undefined.
  static T big_gap() noexcept { return std::ldexp(T(1), std::numeric_limits<T>::max_exponent - 4); }
  static T small_gap() noexcept { return std::ldexp(T(1), 8 - std::numeric_limits<T>::max_exponent); }

  std::vector<T> times_;
  std::vector<quat<T>> keys_, s_out_, s_in_;
  std::vector<detail::fixed_arc<T>> arcs_;  // per segment: q_i-q_{i+1}, s_i^+-s_{i+1}^-
  bool valid_ = false;
};

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
