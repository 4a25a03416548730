/// \file
/// orient: the cumulative cubic B-spline on unit quaternions, a C2 rotation curve.
///
/// Kim, Kim & Shin, "A General Construction Scheme for Unit Quaternion Curves with Simple High Order
/// Derivatives", SIGGRAPH '95 (doi:10.1145/218380.218486): a Euclidean B-spline written in cumulative form
///
///       p(t) = p_0 B~_0(t) + sum_j (p_j - p_{j-1}) B~_j(t),   B~_j = sum_{l >= j} B_l,
///
/// becomes on the rotation group
///
///       q(t) = p_0 prod_j Exp(B~_j(t) d_j),   d_j = Log(p_{j-1}* p_j)   (full-angle rotation vectors).
///
/// On the knot span [u_k, u_{k+1}) only B_{k-3..k} are non-zero, so q(t) = p_{k-3} prod_{j=k-2..k} Exp(B~_j d_j).
/// The curve is C2 (angular velocity and angular acceleration continuous everywhere) and local. Control
/// points are made hemisphere-consistent at construction and d_j is the principal logarithm of the arc
/// between neighbours as stored, so negating control points (or keys) leaves the rotations unchanged.
///
/// Derivatives (Sommer, Usenko, Schubert, Demmel & Cremers, "Efficient Derivative Computation for Cumulative
/// B-Splines on Lie Groups", CVPR 2020): with A_j = Exp(B~_j d_j) and w_j = B~_j' d_j,
///
///       omega^(j) = A_j^T omega^(j-1) + w_j,
///       alpha^(j) = A_j^T alpha^(j-1) + B~_j'' d_j + (A_j^T omega^(j-1)) x w_j,
///
/// body angular velocity and acceleration in rad per unit time (and squared); the world ones are
/// rotate(q, .) of these (for the acceleration because omega x omega = 0).
///
/// Knots may be non-uniform (Cox-de Boor basis with its first two derivatives). Three ways to build one:
///
///       cumulative_bspline::from_knots(knots, control)  approximating, any non-decreasing knots (control.size() + 4)
///       cumulative_bspline::uniform(control, t0, dt)   approximating B-spline with uniform knots (the 1995 paper)
///       cumulative_bspline::interpolate(times, keys)   interpolating: knots at the key times (clamped at the
///           ends), control points solved for so that q(t_i) = q_i, with natural end conditions (angular
///           acceleration 0 at t_0 and t_n). The system is nonlinear and block-tridiagonal (3x3 blocks); it is
///           solved by Newton's method on world-frame corrections p_j <- Exp(delta_j) p_j, Jacobian blocks by
///           central differences, block Thomas elimination and a backtracking line search, from the keys'
///           slerp at the Greville abscissae. Measured: 2-15 iterations; 297 of 300 random key sets (2-16 keys
///           0.05-1.5 rad apart, gap ratios up to 10) converge to rounding level, the 3 others (gap ratios
///           5.7-8.5 with 1.5 rad steps) stop at a residual of 0.02-0.09 rad with converged() == false.
///           At exactly the key times evaluate() returns the keys (see evaluate_state).
///
/// Why this C2 scheme: it has closed-form value, angular velocity and acceleration (cheap, O(1) per
/// evaluation), is C2 by construction for any knot spacing, and is local; scipy's RotationSpline (also C2)
/// needs a global solve with Jacobian corrections and has no closed form for the acceleration's continuity.
///
/// Storage: owns std::vectors (knots, control points, d_j), allocated at construction; evaluation
/// allocates nothing and throws nothing. Invalid input gives valid() == false and NaN results.
/// Bad input (docs/robustness.md): bad times / knots (not finite, by bits, so also under
/// -ffinite-math-only) or fewer than 4 control points give valid() == false, error() == bad_times and
/// NaN; interpolate() also refuses NaN, infinite and zero keys (error() not_finite / zero_norm, see
/// there); non-unit keys are not refused: check untrusted keys with checked_keys (curve_support.hpp).
/// Time scales: any finite increasing times, from subnormal gaps to the range -max .. max (the
/// basis then works on halved knots); angular velocities and accelerations beyond the largest T
/// overflow (inf or NaN), as their true values do.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "config.hpp"
#include "curve_support.hpp"
#include "exp_log.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "slerp.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// The cumulative cubic B-spline on unit quaternions (Kim, Kim & Shin, SIGGRAPH '95), a C2 rotation curve:
/// angular velocity and angular acceleration are continuous everywhere, and the curve is local.
///
///     q(t) = p_0 prod_j Exp(B~_j(t) d_j),   d_j = Log(p_{j-1}* p_j)   (full-angle rotation vectors)
///
/// Three ways to build one: from_knots(knots, control) and uniform(control, t0, dt), approximating curves
/// that do not pass through their control points, and interpolate(times, keys), the curve through keys
/// at given times (natural end conditions, control points solved for by Newton's method; converged() and
/// residual() tell how well it fits). Evaluation: evaluate(t) for the value alone, evaluate_state(t) for
/// the value with the body angular velocity and acceleration, t clamped to the domain. Invalid input
/// gives valid() == false, error() says why, and NaN results. The derivation, the derivatives (Sommer et
/// al., CVPR 2020) and the measured convergence of interpolate() are in bspline.hpp's header comment.
template <class T> class cumulative_bspline {
 public:
  /// The scalar type T.
  using value_type = T;
  /// Value, body angular velocity and body angular acceleration at one time.
  struct state {
    /// The rotation, a unit quaternion.
    quat<T> q;
    vec3<T> omega;  ///< body angular velocity, rad / time
    vec3<T> alpha;  ///< body angular acceleration, rad / time^2
  };

  /// An empty curve: valid() == false, error() == bad_times.
  cumulative_bspline() = default;

  /// General form, from knots and control points (an approximating curve: it does not pass through
  /// the control points): knots.size() == control.size() + 4, knots non-decreasing,
  /// control.size() >= 4; the domain is [knots[3], knots[control.size()]]. Anything else gives a
  /// curve with valid() == false. For a curve through keys at given times, use interpolate().
  /// \param knots the knots, non-decreasing and finite, control.size() + 4 of them.
  /// \param control the control points, unit quaternions (at least 4; either sign).
  /// \return the curve on [knots[3], knots[control.size()]] (valid() == false for refused input).
  static cumulative_bspline from_knots(std::vector<T> knots, std::vector<quat<T>> control) {
    cumulative_bspline c;
    c.init(std::move(knots), std::move(control));
    return c;
  }
  /// The constructor of earlier versions, from_knots(knots, control) by another name. Deprecated
  /// because cumulative_bspline(times, keys), written like bezier_spline(times, keys) and
  /// squad_spline(times, keys), which pass through their keys, compiled and built an invalid curve.
  /// \param knots the knots, non-decreasing and finite, control.size() + 4 of them.
  /// \param control the control points, unit quaternions (at least 4; either sign).
  [[deprecated(
      "orient: cumulative_bspline(knots, control) is cumulative_bspline::from_knots(knots, control); "
      "for a curve through keys at given times use cumulative_bspline::interpolate(times, keys)")]] cumulative_bspline(std::
                                                                                                                           vector<
                                                                                                                               T>
                                                                                                                               knots,
                                                                                                                       std::vector<
                                                                                                                           quat<
                                                                                                                               T>>
                                                                                                                           control) {
    init(std::move(knots), std::move(control));
  }

  /// Approximating cubic B-spline with uniform knots t0 + (i - 3) dt (Kim, Kim & Shin's uniform case):
  /// domain [t0, t0 + (control.size() - 3) dt], segment j uses control points j..j+3.
  /// \param control the control points, unit quaternions (at least 4; either sign).
  /// \param t0 the start of the domain.
  /// \param dt the knot spacing.
  /// \return the curve (valid() == false for refused input, as from_knots).
  static cumulative_bspline uniform(std::vector<quat<T>> control, T t0 = T(0), T dt = T(1)) {
    std::vector<T> knot_times(control.size() + 4);
    for (std::size_t i = 0; i < knot_times.size(); ++i) knot_times[i] = t0 + (static_cast<T>(i) - T(3)) * dt;
    return from_knots(std::move(knot_times), std::move(control));
  }

  /// Interpolating C2 curve through keys at strictly increasing times (see the class comment).
  /// Refused (valid() == false, NaN results, error() says why): bad times (bad_times, as the other
  /// curves), and a key that is not a rotation at all, NaN or infinite (not_finite) or zero
  /// (zero_norm): the fit is global, so such a key would make the whole curve NaN, or, before this
  /// check, a curve that reported converged() with residual 0. Non-unit keys are a precondition, as
  /// for the other curves (checked_keys reports them). Times at any scale: the fit runs on the times
  /// divided by a power of two that brings the mean gap near 1 when it is outside 2^-16 .. 2^17
  /// (exact scaling, so it is the same fit), and the curve keeps the given times.
  /// \param times the key times: finite and strictly increasing, one per key.
  /// \param keys the keys, unit quaternions (either sign; NaN, infinite and zero keys are refused).
  /// \param max_iterations the largest number of Newton iterations.
  /// \return the curve through the keys; converged() says whether the fit reached rounding level.
  static cumulative_bspline interpolate(const std::vector<T>& times, const std::vector<quat<T>>& keys, int max_iterations = 30) {
    cumulative_bspline c;
    if (!detail::valid_key_times(times, keys.size())) return c;  // error() == bad_times
    for (const quat<T>& k : keys) {
      const status s = detail::key_status(k);
      if (s != status::ok) {
        c.error_ = s;
        return c;
      }
    }
    const std::vector<quat<T>> q = detail::align_hemispheres(keys);
    const int e = fit_time_exponent(times);
    if (e != 0) {
      std::vector<T> scaled(times.size());
      for (std::size_t i = 0; i < times.size(); ++i) scaled[i] = std::ldexp(times[i], -e);
      // Scaling down can merge times far below the span into one (gap ratios beyond 2^e): then the
      // fit runs on the given times (and reports what it reaches).
      if (detail::valid_key_times(scaled, q.size())) {
        c = fit(scaled, q, max_iterations);
        if (c.valid_ && !c.set_knots(clamped_knots(times))) c.valid_ = false;
      } else {
        c = fit(times, q, max_iterations);
      }
    } else {
      c = fit(times, q, max_iterations);
    }
    if (!c.valid_) {
      c.error_ = status::bad_times;
      return c;
    }
    c.residual_ = c.key_residual(times, q);  // of the formula: keys_ is still empty here
    c.keys_ = q;
    // NaN residual (never for finite keys; kept as a guard): not converged, in every build.
    c.converged_ = !detail::is_nan(c.residual_) && c.residual_ <= T(64) * eps_v<T>;
    return c;
  }
  /// Whether the curve was built: false for refused input (then error() says why), whose evaluation gives NaN.
  /// \return true for a usable curve.
  bool valid() const noexcept { return valid_; }
  /// Why valid() is false: bad_times (times or knots refused, fewer than four control points, a
  /// default-constructed curve), not_finite or zero_norm (interpolate() refused a key); ok for a
  /// valid curve. Whether a valid interpolate() curve fits its keys is converged().
  /// \return ok, bad_times, not_finite or zero_norm.
  status error() const noexcept { return error_; }
  /// For interpolate(): whether Newton's iteration reached rounding level (max key error <= 64 eps).
  /// \return true when the fit's residual() is at most 64 eps; false for a curve not fitted.
  bool converged() const noexcept { return converged_; }
  /// For interpolate(): the largest rotation angle between the fitted formula at a key time and the key;
  /// NaN for a curve that was not fitted (refused input, uniform(), the knot constructor).
  /// \return the largest key error of the fit, rad.
  T residual() const noexcept { return residual_; }
  /// For interpolate(): the number of Newton iterations the fit took.
  /// \return the iteration count (0 for a curve that was not fitted).
  int iterations() const noexcept { return iterations_; }

  /// The distinct knots in the domain: the segment boundaries (the key times for interpolate()).
  /// \return the segment boundaries, increasing.
  const std::vector<T>& times() const noexcept { return breaks_; }
  /// The knots, with their repetitions (control_points().size() + 4 of them).
  /// \return the knot vector.
  const std::vector<T>& knots() const noexcept { return knots_; }
  /// The control points p_j (hemisphere-aligned; for interpolate(), the fitted ones).
  /// \return the control points, unit quaternions.
  const std::vector<quat<T>>& control_points() const noexcept { return control_; }
  /// The number of segments (knot spans of positive length in the domain).
  /// \return times().size() - 1, or 0 for an invalid curve.
  std::size_t segment_count() const noexcept { return valid_ ? breaks_.size() - 1 : 0; }

  /// Value, body angular velocity and acceleration at t (clamped to the domain).
  /// For interpolate() curves, evaluation exactly at a key time returns the (hemisphere-aligned) key
  /// itself; the fitted formula there (state_in) differs from it by the fit's residual, rounding level
  /// for converged fits (measured <= 7.5 eps float, 5 eps double over 2658 random keys), and the angular
  /// velocity and acceleration are the formula's.
  /// \param t the time, clamped to the domain.
  /// \return the rotation q, the body angular velocity omega (rad / time) and the body angular
  ///   acceleration alpha (rad / time^2) at t; NaN for an invalid curve.
  state evaluate_state(T t) const noexcept {
    if (!valid_) return nan_state();
    const T tc = detail::clamp_time(breaks_, t);
    const std::size_t i = detail::find_segment(breaks_, tc);
    state s = state_in(i, tc);
    if (!keys_.empty() && converged_) {
      if (tc == breaks_[i])
        s.q = keys_[i];
      else if (tc == breaks_[i + 1])
        s.q = keys_[i + 1];
    }
    return s;
  }
  /// The value alone (evaluate_state(t).q, without the derivatives): the basis values by Cox-de Boor
  /// and three elementary rotations (cos(c |d_j| / 2), sin(c |d_j| / 2) d_j / |d_j|) from the axes
  /// and half angles of the d_j, kept beside them since construction: one sincos each, no square
  /// root, no division but the basis' own. The same rotation as evaluate_state(t).q up to rounding.
  /// \param t the time, clamped to the domain.
  /// \return the rotation at t, a unit quaternion; NaN for an invalid curve.
  quat<T> evaluate(T t) const noexcept {
    if (!valid_) return detail::nan_quat<T>();
    const T tc = detail::clamp_time(breaks_, t);
    const std::size_t i = detail::find_segment(breaks_, tc);
    if (!keys_.empty() && converged_) {
      if (tc == breaks_[i]) return keys_[i];
      if (tc == breaks_[i + 1]) return keys_[i + 1];
    }
    return value_in_span(span_[i], tc);
  }
  /// Body angular velocity 2 vec(q* dq/dt) at t: evaluate_state(t).omega.
  /// \param t the time, clamped to the domain.
  /// \return the body angular velocity, rad / time; NaN for an invalid curve.
  vec3<T> body_angular_velocity(T t) const noexcept { return evaluate_state(t).omega; }
  /// Body angular acceleration at t: evaluate_state(t).alpha.
  /// \param t the time, clamped to the domain.
  /// \return the body angular acceleration, rad / time^2; NaN for an invalid curve.
  vec3<T> body_angular_acceleration(T t) const noexcept { return evaluate_state(t).alpha; }
  /// World angular velocity at t: rotate(q, omega) of evaluate_state(t).
  /// \param t the time, clamped to the domain.
  /// \return the world angular velocity, rad / time; NaN for an invalid curve.
  vec3<T> angular_velocity(T t) const noexcept {
    const state s = evaluate_state(t);
    return rotate(s.q, s.omega);
  }
  /// World angular acceleration at t: rotate(q, alpha) of evaluate_state(t).
  /// \param t the time, clamped to the domain.
  /// \return the world angular acceleration, rad / time^2; NaN for an invalid curve.
  vec3<T> angular_acceleration(T t) const noexcept {
    const state s = evaluate_state(t);
    return rotate(s.q, s.alpha);
  }

  /// Segment i's polynomial pieces at time t (not clamped): one-sided values at the segment boundaries.
  /// \param i the segment index, i < segment_count().
  /// \param t the time (not clamped to the segment).
  /// \return the value, body angular velocity and acceleration of segment i's formula at t.
  state state_in(std::size_t i, T t) const noexcept { return state_in_span(span_[i], t); }
  /// Segment i's value at time t (not clamped): state_in(i, t).q up to rounding.
  /// \param i the segment index, i < segment_count().
  /// \param t the time (not clamped to the segment).
  /// \return the rotation segment i's formula gives at t.
  quat<T> evaluate_in(std::size_t i, T t) const noexcept { return value_in_span(span_[i], t); }
  /// Segment i's body angular velocity at time t (not clamped): state_in(i, t).omega.
  /// \param i the segment index, i < segment_count().
  /// \param t the time (not clamped to the segment).
  /// \return the body angular velocity, rad / time.
  vec3<T> body_angular_velocity_in(std::size_t i, T t) const noexcept { return state_in(i, t).omega; }
  /// Segment i's body angular acceleration at time t (not clamped): state_in(i, t).alpha.
  /// \param i the segment index, i < segment_count().
  /// \param t the time (not clamped to the segment).
  /// \return the body angular acceleration, rad / time^2.
  vec3<T> body_angular_acceleration_in(std::size_t i, T t) const noexcept { return state_in(i, t).alpha; }

 private:
  friend struct detail::curve_internals<cumulative_bspline<T>>;  // batch::evaluate (orient/batch/curves.hpp)
  // The knots of interpolate(): the times, the end ones repeated three more times (clamped).
  static std::vector<T> clamped_knots(const std::vector<T>& times) {
    std::vector<T> knot_times;
    knot_times.reserve(times.size() + 6);
    for (int i = 0; i < 3; ++i) knot_times.push_back(times.front());
    for (const T t : times) knot_times.push_back(t);
    for (int i = 0; i < 3; ++i) knot_times.push_back(times.back());
    return knot_times;
  }

  // The exponent e by which interpolate() scales the times (t 2^-e) before fitting: 0 when the mean
  // gap is within 2^-16 .. 2^17, else its binary exponent. The Newton system mixes key rows
  // (radians) and acceleration rows scaled by gap^2, with a merit that has gap^4: at mean gaps far
  // from 1 these over- or underflow (float gaps of 1e10: no step was ever accepted).
  static int fit_time_exponent(const std::vector<T>& times) noexcept {
    const bool wide = detail::span_may_overflow(times.front(), times.back());
    const T span = wide ? detail::halved_span(times.front(), times.back()) : times.back() - times.front();
    const int e = (wide ? 1 : 0) + std::ilogb(span) - std::ilogb(static_cast<T>(times.size() - 1));
    return e < -16 || e > 16 ? e : 0;
  }

  // The Newton fit of interpolate() on valid times and aligned keys q: control points and
  // iterations (residual, keys and convergence are interpolate()'s).
  static cumulative_bspline fit(const std::vector<T>& times, const std::vector<quat<T>>& q, int max_iterations) {
    cumulative_bspline c;
    const std::size_t n = q.size() - 1;  // number of intervals
    const std::vector<T> knot_times = clamped_knots(times);
    // Initial control points: the keys' piecewise slerp at the Greville abscissae.
    std::vector<quat<T>> p(n + 3);
    for (std::size_t j = 0; j < p.size(); ++j) {
      const T xi = (knot_times[j + 1] + knot_times[j + 2] + knot_times[j + 3]) / T(3);
      const std::size_t s = detail::find_segment(times, xi);
      p[j] = slerp(q[s], q[s + 1], (xi - times[s]) / (times[s + 1] - times[s]));
    }
    p.front() = q.front();
    p.back() = q.back();
    c.init(knot_times, p);
    if (!c.valid_) return c;

    // Unknowns: world-frame corrections x_c of the control points p_{c+1}, c = 0..n (p_0 = q_0 and
    // p_{n+2} = q_n are fixed by the clamped knots). Equations: row 0 alpha(t_0) = 0, rows 1..n-1
    // q(t_i) = q_i, row n alpha(t_n) = 0. Row r involves only p_r, p_{r+1}, p_{r+2}: block-tridiagonal
    // with 3x3 blocks. Newton's method with the blocks by central differences (error ~eps^(2/3), so the
    // convergence is linear with that rate: 2-4 iterations from the Greville start for keys up to
    // 1.2 rad apart), block Thomas elimination, best iterate kept.
    const std::size_t m = n + 1;
    const T alpha_scale0 = (times[1] - times[0]) * (times[1] - times[0]);
    const T alpha_scale1 = (times[n] - times[n - 1]) * (times[n] - times[n - 1]);
    // Row r's quantity: world rotation vector from `base` (key rows), or world angular acceleration.
    const auto row_value = [&](const cumulative_bspline& cc, std::size_t r, const quat<T>& base) -> vec3<T> {
      if (r == 0) {
        const state s = cc.state_in_span(3, times.front());
        return rotate(s.q, s.alpha);
      }
      if (r == n) {
        const state s = cc.state_in_span(cc.control_.size() - 1, times.back());
        return rotate(s.q, s.alpha);
      }
      return to_rotation_vector(cc.state_in_span(r + 3, times[r]).q * conjugate(base));
    };
    // Merit for the line search: the sum of squared residuals, acceleration rows scaled by gap^2 to
    // radians.
    const auto residuals = [&](const cumulative_bspline& cc, std::vector<vec3<T>>& b) -> T {
      T merit = T(0);
      for (std::size_t r = 0; r <= n; ++r) {
        if (r == 0 || r == n) {
          b[r] = -row_value(cc, r, q[r]);
          const T w = r == 0 ? alpha_scale0 : alpha_scale1;
          merit += w * w * dot(b[r], b[r]);
        } else {
          b[r] = to_rotation_vector(q[r] * conjugate(cc.state_in_span(r + 3, times[r]).q));
          merit += dot(b[r], b[r]);
        }
      }
      return merit;
    };
    std::vector<vec3<T>> b(m), y(m), x(m), b_trial(m);
    std::vector<mat3<T>> lo(m), di(m), up(m), dp(m);
    std::vector<quat<T>> current(m);
    T merit = residuals(c, b);
    std::vector<quat<T>> base;
    const T h = std::cbrt(eps_v<T>);
    for (int it = 1; it <= max_iterations && merit > T(0); ++it) {
      for (std::size_t r = 0; r <= n; ++r)
        current[r] = r == 0 || r == n ? quat<T>::identity() : c.state_in_span(r + 3, times[r]).q;
      for (std::size_t r = 0; r <= n; ++r) lo[r] = di[r] = up[r] = mat3<T>{};
      for (std::size_t col = 0; col < m; ++col) {
        const std::size_t j = col + 1;
        const quat<T> saved = c.control_[j];
        for (std::size_t a = 0; a < 3; ++a) {
          vec3<T> e{T(0), T(0), T(0)};
          e[a] = h;
          vec3<T> plus[3] = {}, minus[3] = {};
          for (int sgn = 0; sgn < 2; ++sgn) {
            c.control_[j] = from_rotation_vector(sgn == 0 ? e : -e) * saved;
            c.update_log(j);
            for (std::size_t rr = 0; rr < 3; ++rr) {
              const std::size_t r = col + rr;  // rows col-1, col, col+1 -> index rr = r - col + 1
              if (r == 0 || r > n + 1) continue;
              const vec3<T> v = row_value(c, r - 1, current[r - 1]);
              (sgn == 0 ? plus : minus)[rr] = v;
            }
          }
          c.control_[j] = saved;
          c.update_log(j);
          for (std::size_t rr = 0; rr < 3; ++rr) {
            const std::size_t r = col + rr;
            if (r == 0 || r > n + 1) continue;
            const vec3<T> dcol = (plus[rr] - minus[rr]) / (T(2) * h);
            // cppcheck-suppress constVariable ; blk is written through blk(row, col) below
            mat3<T>& blk = rr == 0 ? up[r - 1] : (rr == 1 ? di[r - 1] : lo[r - 1]);
            blk(0, a) = dcol.x;
            blk(1, a) = dcol.y;
            blk(2, a) = dcol.z;
          }
        }
      }
      // Block Thomas elimination: dp_r = di_r - lo_r dp_{r-1}^-1 up_{r-1}.
      dp[0] = di[0];
      y[0] = b[0];
      for (std::size_t r = 1; r < m; ++r) {
        const mat3<T> f = lo[r] * inverse(dp[r - 1]);
        dp[r] = di[r] - f * up[r - 1];
        y[r] = b[r] - f * y[r - 1];
      }
      x[m - 1] = inverse(dp[m - 1]) * y[m - 1];
      for (std::size_t r = m - 1; r-- > 0;) x[r] = inverse(dp[r]) * (y[r] - up[r] * x[r + 1]);
      // Backtracking line search on the merit: full Newton steps overshoot when keys are far apart or
      // the gaps very unequal; a step that no fraction of improves means rounding level is reached.
      base = c.control_;
      bool accepted = false;
      T lambda = T(1);
      for (int halving = 0; halving < 12 && !accepted; ++halving, lambda /= T(2)) {
        for (std::size_t col = 0; col < m; ++col)
          c.control_[col + 1] = normalize(from_rotation_vector(lambda * x[col]) * base[col + 1]);
        c.update_logs();
        const T trial = residuals(c, b_trial);
        if (trial < merit) {
          merit = trial;
          b.swap(b_trial);
          accepted = true;
        }
      }
      if (!accepted) {
        c.control_ = base;
        c.update_logs();
        break;
      }
      c.iterations_ = it;
    }
    return c;
  }

  struct basis {
    T n[4], d1[4], d2[4];  // B_{k-3+i}(t) and its first two derivatives, i = 0..3
  };

  void init(std::vector<T> knots, std::vector<quat<T>> control) {
    valid_ = false;
    error_ = status::bad_times;
    if (control.size() < 4 || knots.size() != control.size() + 4) return;
    control_ = detail::align_hemispheres(control);
    if (!set_knots(std::move(knots))) return;
    update_logs();
    valid_ = true;
    error_ = status::ok;
  }

  // Sets the knots for the control_.size() control points (knots, breaks_, span_, halved_), or
  // returns false (times() empty) when they are not finite (classified by bits: also under
  // -ffinite-math-only) and non-decreasing with a non-empty domain.
  bool set_knots(std::vector<T> knots) {
    breaks_.clear();
    span_.clear();
    const std::size_t last = control_.size();  // domain [knots[3], knots[last]]
    if (last < 4 || knots.size() != last + 4) return false;
    for (std::size_t i = 0; i < knots.size(); ++i) {
      if (!detail::is_finite(knots[i])) return false;
      if (i > 0 && knots[i] < knots[i - 1]) return false;
    }
    knots_ = std::move(knots);
    for (std::size_t k = 3; k < last; ++k) {
      if (knots_[k + 1] > knots_[k]) {
        if (breaks_.empty()) breaks_.push_back(knots_[k]);
        breaks_.push_back(knots_[k + 1]);
        span_.push_back(k);
      }
    }
    if (span_.empty()) {
      breaks_.clear();
      return false;
    }
    // Knot differences (and t - knot inside the domain) overflow only when the whole range does.
    halved_ = detail::span_may_overflow(knots_.front(), knots_.back());
    return true;
  }

  T key_residual(const std::vector<T>& times, const std::vector<quat<T>>& q) const noexcept {
    T res = T(0);
    for (std::size_t i = 0; i < q.size(); ++i) {
      const T tc = detail::clamp_time(breaks_, times[i]);
      const T a = angle_between(state_in(detail::find_segment(breaks_, tc), tc).q, q[i]);
      if (detail::is_nan(a)) return a;  // std::fmax would drop it and report the other keys' error
      res = std::fmax(res, a);
    }
    return res;
  }

  // d_j = 2 vec(log(p_{j-1}* p_j)) with the principal (not canonicalised) logarithm: the rotation
  // vector of the 4D arc between the control points as stored, of angle up to 2 pi. Control points are
  // kept hemisphere-consistent (aligned at construction, then moved continuously by the fit), so this
  // equals the canonical logarithm except where an interpolating fit genuinely needs more than 180
  // degrees between neighbouring control points (very unequal gaps), where canonicalising would make the
  // curve jump.
  static vec3<T> arc_vector(const quat<T>& g) noexcept {
    const vec3<T> v = g.vec();
    const T vn = norm(v);
    if (vn == T(0)) return g.w < T(0) ? vec3<T>{T(2) * pi_v<T>, T(0), T(0)} : vec3<T>{T(0), T(0), T(0)};
    return (T(2) * std::atan2(vn, g.w) / vn) * v;
  }

  // d_j = the arc vector from p_{j-1} to p_j, with its unit axis and half angle (evaluate's factors).
  void set_log(std::size_t j) {
    const vec3<T> d = arc_vector(conjugate(control_[j - 1]) * control_[j]);
    const T angle = norm(d);
    d_[j] = d;
    half_[j] = angle / T(2);
    axis_[j] = angle > T(0) ? d / angle : vec3<T>{T(0), T(0), T(0)};
  }

  void update_log(std::size_t j) {
    if (j >= 1) set_log(j);
    if (j + 1 < control_.size()) set_log(j + 1);
  }

  void update_logs() {
    d_.assign(control_.size(), vec3<T>{T(0), T(0), T(0)});
    axis_.assign(control_.size(), vec3<T>{T(0), T(0), T(0)});
    half_.assign(control_.size(), T(0));
    for (std::size_t j = 1; j < control_.size(); ++j) set_log(j);
  }

  // The basis on span k at t. When the knot range overflows (knots near -max and max) the knot
  // differences would too: the basis is then that of the halved knots at t / 2 (the same values:
  // they depend on ratios of differences only) with the derivatives divided by 2 and 4.
  basis basis_at(std::size_t k, T t) const noexcept {
    if (halved_) return basis_at_halved(k, t);  // out of line: keeps the common path as it was
    return basis_from(k, t, [&](std::size_t i) { return knots_[i]; });
  }
  ORIENT_NOINLINE basis basis_at_halved(std::size_t k, T t) const noexcept {
    basis b = basis_from(k, detail::halve(t), [&](std::size_t i) { return detail::halve(knots_[i]); });
    for (std::size_t x = 0; x < 4; ++x) {
      b.d1[x] *= T(0.5);
      b.d2[x] *= T(0.25);
    }
    return b;
  }

  // Cox-de Boor recursion for the cubic basis on span k (u(k) <= t < u(k+1), u(i) the knots) with first
  // and second derivatives; terms over zero-length knot intervals are 0 (their basis functions vanish).
  static T basis_ratio(T num, T den) noexcept { return den > T(0) ? num / den : T(0); }
  // The Cox-de Boor table: nb[p][x] is the degree-p basis function i = x + k - 3 at t.
  template <class Knot> static void cox_de_boor(std::size_t k, T t, const Knot& u, T (&nb)[4][5]) noexcept {
    nb[0][3] = T(1);
    for (std::size_t p = 1; p <= 3; ++p)
      for (std::size_t i = k - p; i <= k; ++i) {
        const std::size_t x = i + 3 - k;
        nb[p][x] = basis_ratio(t - u(i), u(i + p) - u(i)) * nb[p - 1][x] +
                   basis_ratio(u(i + p + 1) - t, u(i + p + 1) - u(i + 1)) * nb[p - 1][x + 1];
      }
  }
  template <class Knot> static basis basis_from(std::size_t k, T t, const Knot& u) noexcept {
    const auto ratio = [](T num, T den) { return basis_ratio(num, den); };
    T nb[4][5] = {};
    cox_de_boor(k, t, u, nb);
    T d2q[5] = {};  // first derivative of the quadratic basis
    for (std::size_t i = k - 3; i <= k; ++i) {
      const std::size_t x = i + 3 - k;
      d2q[x] = T(2) * (ratio(nb[1][x], u(i + 2) - u(i)) - ratio(nb[1][x + 1], u(i + 3) - u(i + 1)));
    }
    basis b{};
    for (std::size_t i = k - 3; i <= k; ++i) {
      const std::size_t x = i + 3 - k;
      b.n[x] = nb[3][x];
      b.d1[x] = T(3) * (ratio(nb[2][x], u(i + 3) - u(i)) - ratio(nb[2][x + 1], u(i + 4) - u(i + 1)));
      b.d2[x] = T(3) * (ratio(d2q[x], u(i + 3) - u(i)) - ratio(d2q[x + 1], u(i + 4) - u(i + 1)));
    }
    return b;
  }

  state state_in_span(std::size_t k, T t) const noexcept {
    const basis b = basis_at(k, t);
    // Cumulative basis B~_j = sum_{l >= j} B_l for j = k-2 .. k (index x = j - (k-3) = 1..3).
    T c[4], c1[4], c2[4];
    c[3] = b.n[3];
    c1[3] = b.d1[3];
    c2[3] = b.d2[3];
    for (int x = 2; x >= 1; --x) {
      c[x] = c[x + 1] + b.n[x];
      c1[x] = c1[x + 1] + b.d1[x];
      c2[x] = c2[x + 1] + b.d2[x];
    }
    state s{control_[k - 3], {T(0), T(0), T(0)}, {T(0), T(0), T(0)}};
    for (std::size_t x = 1; x <= 3; ++x) {
      const vec3<T>& d = d_[k - 3 + x];
      const quat<T> a = from_rotation_vector(c[x] * d);
      const quat<T> ac = conjugate(a);
      const vec3<T> w = c1[x] * d;
      const vec3<T> prev = rotate(ac, s.omega);
      s.alpha = rotate(ac, s.alpha) + c2[x] * d + cross(prev, w);
      s.omega = prev + w;
      s.q = s.q * a;
    }
    s.q = detail::renormalize(s.q);
    return s;
  }

  // q(t) on span k, the value only (evaluate): p_{k-3} prod_{j=k-2..k} Exp(B~_j d_j), each factor from
  // d_j's axis and half angle. The basis values are those of basis_at (halved knots included).
  quat<T> value_in_span(std::size_t k, T t) const noexcept {
    T nb[4][5] = {};
    if (halved_)
      cox_de_boor(
          k, detail::halve(t), [&](std::size_t i) { return detail::halve(knots_[i]); }, nb);
    else
      cox_de_boor(
          k, t, [&](std::size_t i) { return knots_[i]; }, nb);
    const T c3 = nb[3][3], c2 = c3 + nb[3][2], c1 = c2 + nb[3][1];  // cumulative basis B~_{k-2..k}
    const T c[3] = {c1, c2, c3};
    quat<T> q = control_[k - 3];
    for (std::size_t x = 0; x < 3; ++x) {
      const std::size_t j = k - 2 + x;
      const kernels::sincos_result<T> sc = kernels::sincos(c[x] * half_[j]);
      q = q * make_quat(sc.cos, sc.sin * axis_[j]);
    }
    return detail::renormalize(q);
  }

  static state nan_state() noexcept { return {detail::nan_quat<T>(), detail::nan_vec3<T>(), detail::nan_vec3<T>()}; }

  std::vector<T> knots_, breaks_;
  std::vector<std::size_t> span_;
  std::vector<quat<T>> control_;
  std::vector<quat<T>> keys_;  // interpolate(): the aligned keys, returned at exactly the key times
  std::vector<vec3<T>> d_;
  std::vector<vec3<T>> axis_;                         // d_j / |d_j| (0 for d_j = 0)
  std::vector<T> half_;                               // |d_j| / 2
  T residual_ = std::numeric_limits<T>::quiet_NaN();  // NaN unless interpolate() fitted
  int iterations_ = 0;
  status error_ = status::bad_times;
  bool converged_ = false;
  bool halved_ = false;  // the knot range overflows: basis_at works on halved knots
  bool valid_ = false;
};

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
