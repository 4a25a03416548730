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
///           solved by Newton's method on world-frame corrections p_j <- Exp(delta_j) p_j, with the blocks in
///           closed form (products of SO(3) left Jacobians, Jl(c d) Jl(d)^-1, Sola, Deray & Atchuthan 2018:
///           detail::bspline_key_row, detail::bspline_span_derivatives), block Thomas elimination (O(n)) and a
///           backtracking line search, from the keys' slerp at the Greville abscissae improved by one linear
///           pre-solve (the same system with the arcs neglected: scalar collocation weights). It stops at
///           rounding level: every row within 2 eps, a step from within 16 eps gaining less than 4x, or a full
///           step reaching 8 eps whose quadratic remainder (K estimated from the step before) is below eps.
///           Measured (docs/performance.md, "Curves", one run per setting, 2026-12-25 14:14 UTC,
///           orient_bench's bspline_interpolate, CPU time): on a 2000-key motion-capture clip (120 Hz,
///           keys 0.3-4.6 degrees apart, 1e-3 rad noise) 1 (float) / 2-3 (double) Newton iterations,
///           0.76 / 1.17 ms at g++ -O2, 0.70 / 1.08 at -O2 -mavx2 -mfma, 0.59 / 0.95 at -O3 -march=native
///           (clang++ 0.57-0.65 / 1.07-1.33), against 167 / 221 ms for the central-difference fit it
///           replaces (12 / 16 iterations): 166-233x in double. Run alone in a process, on this VM, a fit
///           also pays for the fresh memory pages it touches (1.9-2.4 ms in double, docs/interpolation.md).
///           0.75-2.3x the time of a bezier_spline or squad_spline construction on the same keys. A
///           1000-key clip converges within 5 iterations in every type (bspline_fit_test). Random key sets
///           (2-16 keys 0.05-1.5 rad apart, gap ratios up to 10, 300 sets): 0-12 iterations, mostly 2-5; 296
///           converge to rounding level (the central-difference fit: the same 296), the 4 others stop at a
///           residual of 0.01-0.08 rad with converged() == false. Time and memory O(n).
///           At exactly the key times evaluate() returns the keys (see evaluate_state).
///
/// Why this C2 scheme: it has closed-form value, angular velocity and acceleration (cheap, O(1) per
/// evaluation), is C2 by construction for any knot spacing, and is local; scipy's RotationSpline (also C2)
/// needs a global solve with Jacobian corrections and has no closed form for the acceleration's continuity.
///
/// Storage: owns std::vectors (knots, control points, the d_j as axes and half angles, seven numbers
/// of the basis per knot span; 192 bytes per key in double for interpolate()), allocated at
/// construction; evaluation allocates nothing and throws nothing. Invalid input gives valid() == false
/// and NaN results. Bad input (docs/robustness.md): bad times / knots (not finite, by bits, so also under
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
#include <type_traits>
#include <utility>
#include <vector>

#include "config.hpp"
#include "curve_support.hpp"
#include "exp_log.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "rotation_matrix.hpp"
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
    std::vector<quat<T>> q = detail::align_hemispheres(keys);
    const int e = fit_time_exponent(times);
    if (e != 0) {
      std::vector<T> scaled(times.size());
      for (std::size_t i = 0; i < times.size(); ++i) scaled[i] = std::ldexp(times[i], -e);
      // Scaling down can merge times far below the span into one (gap ratios beyond 2^e): then the
      // fit runs on the given times (and reports what it reaches).
      if (detail::valid_key_times(scaled, q.size())) {
        c = fit(scaled, q, max_iterations);
        if (c.valid_ && !c.set_knots(clamped_knots(times))) c.valid_ = false;
        // The fit measured its residual at the scaled times: measure it again at the given ones.
        if (c.valid_) c.residual_ = c.key_residual(times, q);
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
    c.keys_ = std::move(q);  // residual(): set by the fit (the formula at the keys)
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
  /// For interpolate(): the number of Newton iterations the fit took (the linear pre-solve of its start
  /// not counted).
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
  /// itself; the fitted formula there (evaluate_in, and state_in to rounding) differs from it by the
  /// fit's residual, rounding level for converged fits (measured <= 3.8 eps on curves_test's key sets,
  /// <= 7.1 eps on its harder ones with gap ratios up to 10), and the angular velocity and acceleration
  /// are the formula's.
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
  /// The value alone (evaluate_state(t).q, without the derivatives): the cumulative basis from
  /// closed forms of Cox-de Boor's recursion per segment, derived from the knots at construction in
  /// wider precision (seven numbers per segment; long double runs the recursion itself), and three
  /// elementary rotations (cos(c |d_j| / 2), sin(c |d_j| / 2) d_j / |d_j|) from the axes and half
  /// angles of the d_j, kept beside them since construction: one sincos each (with one fixed
  /// reduction step where every half angle is within [-pi/4, 3pi/4], i.e. inside the segment for
  /// rotations up to 270 degrees between control points), no square root, no division. The same
  /// rotation as evaluate_state(t).q up to rounding (both within 7 eps of the 113-bit formula,
  /// measured; the test asserts 8). Cost: 40 ns (g++ -O2, double, 64 random control points; 88 ns
  /// with the recursion and the general sincos), 32 ns at -O2 -mavx2 -mfma.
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
  // iterations (residual, keys and convergence are interpolate()'s). Defined after the detail block.
  static cumulative_bspline fit(const std::vector<T>& times, const std::vector<quat<T>>& q, int max_iterations);

  struct basis {
    T n[4], d1[4], d2[4];  // B_{k-3+i}(t) and its first two derivatives, i = 0..3
  };

  // The cumulative basis B~_{k-2}, B~_{k-1}, B~_k on span k as cubics in s = (t - u_k) / (u_{k+1} - u_k),
  // from closed forms of Cox-de Boor's recursion (polynomial_of_span) derived once per span in
  // arc_wide_t<T> (double for float, long double for double), so that evaluate() needs a few
  // multiply-adds instead of the recursion's ten divisions (~300 instructions of the ~1000 of an
  // evaluation, g++ -O2 double). Seven numbers per span (72 bytes with the parameter's scale, double):
  //   B~_{k-2} = ends[0] + ends[1] (1 - (1 - s)^3)   (ends[0] = 1 - A, ends[1] = A)
  //   B~_{k-1} = middle[0] + middle[1] s + middle[2] s^2 + middle[3] s^3
  //   B~_k     = ends[2] s^3
  // (basis_of_parameter evaluates them). Used where the wide type has more digits than T (not for
  // long double) and the numbers are finite; elsewhere the recursion. The coefficients are at most
  // 1, 3 (middle's sum of magnitudes at most 3 + 2) and 1, which bounds the evaluation's error on s
  // in [0, 1]. Measured against the 113-bit formula: as accurate as evaluate_state's recursion
  // (tests/curves_test.cpp, BsplineValueMatchesThe113BitFormula).
  struct span_polynomial {
    T ends[3];
    T middle[4];
    detail::working_t<T> offset_scale;    // 1, or 2^600 / 2^-600 where 1 / (u_{k+1} - u_k) is not normal
    detail::working_t<T> inverse_length;  // 1 / (offset_scale (u_{k+1} - u_k)); 0: unusable (the recursion instead)
    bool usable() const noexcept { return inverse_length != detail::working_t<T>(0); }
  };
  // The three cumulative basis values at parameter s (span_polynomial's formulas), each evaluated in
  // W (the working precision: double for float) and rounded once; the one formula of evaluate() and
  // batch::evaluate, which must agree bit for bit.
  struct basis_values {
    T first, middle, last;
  };
  template <class W>
  ORIENT_FORCE_INLINE static basis_values basis_of_parameter(W e0, W e1, W e2, W m0, W m1, W m2, W m3, W s) noexcept {
    const W rise = s * (W(3) + s * (s - W(3)));  // 1 - (1 - s)^3
    return {static_cast<T>(e0 + e1 * rise), static_cast<T>(((m3 * s + m2) * s + m1) * s + m0),
            static_cast<T>(e2 * ((s * s) * s))};
  }

  // span_polynomial for span k (u_k < u_{k+1}).
  span_polynomial polynomial_of_span(std::size_t k) const noexcept {
    using Wd = detail::arc_wide_t<T>;
    span_polynomial out{};  // inverse_length 0: unusable
    if (std::numeric_limits<Wd>::digits <= std::numeric_limits<T>::digits) return out;
    // Closed forms of the recursion on span k, with the knots relative to u_k: a = u_k - u_{k-2},
    // b = u_k - u_{k-1}, h = u_{k+1} - u_k > 0, c = u_{k+2} - u_k, d = u_{k+3} - u_k. Every
    // denominator has h as a term, so repeated knots need no special case:
    //   B~_{k-2} = 1 - A (1 - s)^3,                      A = h^2 / ((h + a)(h + b))
    //   B~_{k-1} = (b^2 + 3hb s + 3h^2 s^2) / E - h^2 (h + b + c) / (E c) s^3,   E = (b + c)(h + b)
    //   B~_k     = h^2 / (c d) s^3
    // (B~_{k-2} = 1 - N_{k-3}; B~_{k-1} = N_{k-1} + N_k, in which the two N_k^2 terms sum to N_k^2).
    // Differences and ratios only: knots scaled by a power of two give the same bits.
    const auto u = [&](std::size_t i) { return static_cast<Wd>(knots_[i]); };
    const Wd uk = u(k), h = u(k + 1) - uk, a = uk - u(k - 2), b = uk - u(k - 1);
    const Wd c = u(k + 2) - uk, d = u(k + 3) - uk, hh = h * h;
    const Wd A = hh / ((h + a) * (h + b)), E = (b + c) * (h + b);
    out.ends[0] = static_cast<T>(Wd(1) - A);
    out.ends[1] = static_cast<T>(A);
    out.ends[2] = static_cast<T>(hh / (c * d));
    out.middle[0] = static_cast<T>(b * b / E);
    out.middle[1] = static_cast<T>(Wd(3) * h * b / E);
    out.middle[2] = static_cast<T>(Wd(3) * hh / E);
    out.middle[3] = static_cast<T>(-(hh * (h + b + c)) / (E * c));
    // s = (t - u_k) / h as (t - u_k) times a rounded 1 / h: the same bits for knots scaled by any power
    // of two (a curve at other time units), as the recursion's are (tests/robustness_interp_test.cpp
    // asserts it). Where 1 / h would overflow (subnormal gaps, double) or be subnormal (gaps beyond
    // 2^1022) both are scaled by 2^600 or 2^-600 first: exact, as t - u_k lies between 0 and h.
    using Wk = detail::working_t<T>;
    const Wk hk = static_cast<Wk>(knots_[k + 1]) - static_cast<Wk>(knots_[k]);
    const Wk normal_edge = Wk(4) / (std::numeric_limits<Wk>::max)();  // 1 / h normal for h in [edge, 1 / min]
    const Wk scale = hk < normal_edge ? Wk(0x1p600) : (hk > Wk(1) / normal_edge ? Wk(0x1p-600) : Wk(1));
    const Wk inverse = Wk(1) / (hk * scale);
    // Knots near -max and max (halved_): the wide type's range holds their differences (x87 long double,
    // double for float); where it does not, the numbers are not finite and the recursion stays.
    // A gap that itself overflows (knots -0.75 max and 0.75 max) keeps the recursion on halved knots.
    bool finite = detail::is_finite(hk) && detail::is_finite(inverse);
    for (std::size_t e = 0; e < 3; ++e) finite = finite && detail::is_finite(out.ends[e]);
    for (std::size_t e = 0; e < 4; ++e) finite = finite && detail::is_finite(out.middle[e]);
    out.offset_scale = scale;
    out.inverse_length = finite ? inverse : Wk(0);
    return out;
  }

  void init(std::vector<T> knots, std::vector<quat<T>> control) {
    valid_ = false;
    error_ = status::bad_times;
    if (control.size() < 4 || knots.size() != control.size() + 4) return;
    align_hemispheres(control.data(), control.data() + control.size());  // in place: no copy
    control_ = std::move(control);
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
    breaks_.reserve(last - 2);
    span_.reserve(last - 3);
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
    poly_.assign(last - 3, span_polynomial{});
    for (const std::size_t k : span_) poly_[k - 3] = polynomial_of_span(k);
    return true;
  }

  T key_residual(const std::vector<T>& times, const std::vector<quat<T>>& q) const noexcept {
    T res = T(0);
    // The key times are the breaks (clamped knots at strictly increasing times): key i is in
    // segment i (the last key at the end of the last segment), no search needed.
    const bool at_breaks = breaks_.size() == q.size();
    for (std::size_t i = 0; i < q.size(); ++i) {
      const T tc = detail::clamp_time(breaks_, times[i]);
      const std::size_t seg = at_breaks ? (i + 1 < q.size() ? i : i - 1) : detail::find_segment(breaks_, tc);
      const T a = angle_between(value_in_span(span_[seg], tc), q[i]);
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
    // libm's atan2: here faster than kernels::atan2 and atan2_first_quadrant (update_logs of 2000
    // arcs, g++ 12 -O2: 44 us against 55 us inlined and 121 us out of line; glibc picks an FMA body).
    return (T(2) * std::atan2(vn, g.w) / vn) * v;
  }

  // The arc vector d_j from p_{j-1} to p_j, as its unit axis and half angle (evaluate's factors).
  void set_log(std::size_t j) {
    const vec3<T> d = arc_vector(conjugate(control_[j - 1]) * control_[j]);
    const T angle = norm(d);
    half_[j] = angle / T(2);
    axis_[j] = angle > T(0) ? d / angle : vec3<T>{T(0), T(0), T(0)};
  }
  // d_j from its axis and half angle (within an ulp of arc_vector's: not stored, see key_basis in fit).
  vec3<T> arc_of(std::size_t j) const noexcept { return (T(2) * half_[j]) * axis_[j]; }

  void update_logs() {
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
      const vec3<T> d = arc_of(k - 3 + x);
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

  // The cumulative basis B~_{k-2..k} on span k at t, as value_in_span uses it: from the span's closed
  // forms (span_polynomial) where usable, else by the recursion (halved knots included).
  void cumulative_basis(std::size_t k, T t, T (&c)[3]) const noexcept {
    const span_polynomial& poly = poly_[k - 3];
    if (poly.usable()) {
      // In the working precision (float: double, rounded once), s = (t - u_k) / (u_{k+1} - u_k)
      // (exact power-of-two scaling, see polynomial_of_span).
      using Wk = detail::working_t<T>;
      const Wk sp = ((static_cast<Wk>(t) - static_cast<Wk>(knots_[k])) * poly.offset_scale) * poly.inverse_length;
      const auto w = [](T x) { return static_cast<Wk>(x); };
      const basis_values v = basis_of_parameter(w(poly.ends[0]), w(poly.ends[1]), w(poly.ends[2]), w(poly.middle[0]),
                                                w(poly.middle[1]), w(poly.middle[2]), w(poly.middle[3]), sp);
      c[0] = v.first;
      c[1] = v.middle;
      c[2] = v.last;
    } else {
      T nb[4][5] = {};
      if (halved_)
        cox_de_boor(
            k, detail::halve(t), [&](std::size_t i) { return detail::halve(knots_[i]); }, nb);
      else
        cox_de_boor(
            k, t, [&](std::size_t i) { return knots_[i]; }, nb);
      c[2] = nb[3][3];
      c[1] = c[2] + nb[3][2];
      c[0] = c[1] + nb[3][1];
    }
  }

  // q(t) on span k, the value only (evaluate): p_{k-3} prod_{j=k-2..k} Exp(B~_j d_j), each factor from
  // d_j's axis and half angle. The basis values are those of basis_at (halved knots included).
  quat<T> value_in_span(std::size_t k, T t) const noexcept {
    T c[3];
    cumulative_basis(k, t, c);
    // The three factors' sincos, written out (arrays and loops here cost g++ -O2 -mavx2 -mfma 40 %).
    const T a0 = c[0] * half_[k - 2], a1 = c[1] * half_[k - 1], a2 = c[2] * half_[k];
    kernels::sincos_result<T> s0, s1, s2;
    if (kernels::detail::sincos_short_covers(a0, a1, a2)) {
      // Inside the segment with rotations between control points up to 270 degrees: the short kernel.
      s0 = kernels::detail::sincos_short(a0);
      s1 = kernels::detail::sincos_short(a1);
      s2 = kernels::detail::sincos_short(a2);
    } else {  // longer arcs, extrapolation (evaluate_in outside the segment), NaN; long double
      s0 = kernels::sincos(a0);
      s1 = kernels::sincos(a1);
      s2 = kernels::sincos(a2);
    }
    const quat<T> q = ((control_[k - 3] * make_quat(s0.cos, s0.sin * axis_[k - 2])) * make_quat(s1.cos, s1.sin * axis_[k - 1])) *
                      make_quat(s2.cos, s2.sin * axis_[k]);
    return detail::renormalize(q);
  }

  static state nan_state() noexcept { return {detail::nan_quat<T>(), detail::nan_vec3<T>(), detail::nan_vec3<T>()}; }

  std::vector<T> knots_, breaks_;
  std::vector<std::size_t> span_;
  std::vector<span_polynomial> poly_;  // poly_[k - 3]: span k's cumulative basis (set_knots)
  std::vector<quat<T>> control_;
  std::vector<quat<T>> keys_;                         // interpolate(): the aligned keys, returned at exactly the key times
  std::vector<vec3<T>> axis_;                         // d_j / |d_j| (0 for d_j = 0): arc_of(j)
  std::vector<T> half_;                               // |d_j| / 2
  T residual_ = std::numeric_limits<T>::quiet_NaN();  // NaN unless interpolate() fitted
  int iterations_ = 0;
  status error_ = status::bad_times;
  bool converged_ = false;
  bool halved_ = false;  // the knot range overflows: basis_at works on halved knots
  bool valid_ = false;
};

namespace detail {

/// to_rotation_vector(g) for the fit's residuals, which are mostly small rotations: for |v| <= 2^-7 |w|
/// (angles below 0.016 rad) by the series 2 atan(x) / x = 2 (1 - x^2/3 + x^4/5 - x^6/7 + x^8/9) with
/// x = |v| / |w| (truncation below 2^-70 relative), no square root and no arctangent; else
/// to_rotation_vector itself. Within an ulp or two of it.
/// \param g a unit quaternion.
/// \return the rotation vector of g, angle in [0, pi].
template <class T> inline vec3<T> small_rotation_vector(const quat<T>& g) noexcept {
  const T w = g.w < T(0) ? -g.w : g.w;
  const vec3<T> v = g.w < T(0) ? -g.vec() : g.vec();
  const T v2 = dot(v, v);
  if (!(v2 <= T(0x1p-14) * w * w)) return to_rotation_vector(g);  // also NaN
  const T inv = T(1) / w, x2 = v2 * inv * inv;
  const T series = T(1) - x2 * (T(1) / T(3) - x2 * (T(1) / T(5) - x2 * (T(1) / T(7) - x2 * (T(1) / T(9)))));
  return (T(2) * inv * series) * v;
}

/// Derivatives of one knot span of a cumulative cubic B-spline, q(t) = p_0 Exp(c_0 d_0) Exp(c_1 d_1)
/// Exp(c_2 d_2) with d_x = Log(p_x* p_{x+1}), with respect to world-frame corrections p_i <- Exp(delta_i) p_i
/// of its four control points (p_0 .. p_3 are the span's p_{k-3} .. p_k): the Jacobian blocks of
/// cumulative_bspline::interpolate()'s Newton system.
template <class T> struct bspline_span_jacobian {
  /// value[i]: the world rotation vector of q's change per unit delta_i (dq q* = value[i] delta_i, to first order).
  mat3<T> value[4];
  /// accel[i]: the change of the world angular acceleration rotate(q, alpha) per unit delta_i (zero
  /// unless requested).
  mat3<T> accel[4];
  /// The world angular acceleration rotate(q, alpha) itself (zero unless requested).
  vec3<T> alpha;
};

/// The three blocks of an interior key row of interpolate()'s Newton system: q(t_r) = p_0 Exp(c_0 d_0)
/// Exp(c_1 d_1) (the span's third factor is the identity at its first knot) depends on the control
/// points p_0, p_1, p_2 (p_r, p_{r+1}, p_{r+2}); lo, di and up are its derivatives with respect to their
/// world-frame corrections (bspline_span_jacobian::value[0..2]).
template <class T> struct bspline_key_blocks {
  mat3<T> lo;  ///< d q / d delta_0
  mat3<T> di;  ///< d q / d delta_1
  mat3<T> up;  ///< d q / d delta_2
};

/// One arc d = Log(p* p') between neighbouring control points as the Jacobian blocks use it.
template <class T> struct bspline_arc {
  vec3<T> axis;                 ///< the unit axis in the world frame, rotate(p, d / |d|) (zero for d = 0)
  T half;                       ///< |d| / 2
  kernels::sincos_result<T> h;  ///< sincos(half)
  T b2;                         ///< Jl(d)^-1's coefficient of [axis]x^2, 1 - half cot(half) (0 for d = 0)
};

/// The arc from p to the next control point, given d's body axis (in p's frame) and half angle.
/// \param p the first control point of the arc.
/// \param axis d / |d| (zero for d = 0).
/// \param half |d| / 2 (at most pi; pi has no inverse Jacobian and gives infinite blocks).
/// \return the arc's world axis, half angle, its sincos and Jl(d)^-1's second coefficient.
template <class T> inline bspline_arc<T> make_bspline_arc(const quat<T>& p, const vec3<T>& axis, T half) noexcept {
  // half <= pi / 2 for the stored arcs (shortest, at most pi): the short kernel's range.
  const bool short_range = kernels::detail::sincos_short_covers(half);
  const kernels::sincos_result<T> h = short_range ? kernels::detail::sincos_short(half) : kernels::sincos(half);
  return {rotate(p, axis), half, h, half > T(0) ? T(1) - half * h.cos / h.sin : T(0)};
}

/// The matrix a I + b [u]x + c [u]x^2 for a unit (or zero) vector u, with [u]x^2 = u u^T - I: a function
/// of the rotation generator [u]x, as the SO(3) Jacobians are.
/// \param u the unit axis (or zero, giving (a - c) I).
/// \param a the coefficient of I.
/// \param b the coefficient of [u]x.
/// \param c the coefficient of [u]x^2.
/// \return a I + b [u]x + c (u u^T - I).
template <class T> inline mat3<T> axis_polynomial(const vec3<T>& u, T a, T b, T c) noexcept {
  const T d = a - c;
  return mat3<T>::from_rows(d + c * u.x * u.x, c * u.x * u.y - b * u.z, c * u.x * u.z + b * u.y,  //
                            c * u.y * u.x + b * u.z, d + c * u.y * u.y, c * u.y * u.z - b * u.x,  //
                            c * u.z * u.x - b * u.y, c * u.z * u.y + b * u.x, d + c * u.z * u.z);
}

/// The cross-product matrix [v]x (so that [v]x w = v x w).
/// \param v the vector.
/// \return [v]x.
template <class T> inline mat3<T> cross_matrix(const vec3<T>& v) noexcept {
  return mat3<T>::from_rows(T(0), -v.z, v.y, v.z, T(0), -v.x, -v.y, v.x, T(0));
}

/// The left Jacobian of SO(3) and its inverse (Sola, Deray & Atchuthan, "A micro Lie theory for state
/// estimation in robotics", 2018, the SO(3) appendix), with t = |phi| and u = phi / t:
///
///     Jl(phi) = I + (1 - cos t) / t^2 [phi]x + (t - sin t) / t^3 [phi]x^2,
///     Jl(phi)^-1 = I - [phi]x / 2 + (1 / t^2 - (1 + cos t) / (2 t sin t)) [phi]x^2,
///
/// both polynomials in [u]x; so is G = Jl(c phi) Jl(phi)^-1 = I + g1 [u]x + g2 [u]x^2 (with [u]x^3 = -[u]x
/// and [u]x^4 = -[u]x^2), which moves a B-spline factor Exp(c d) when d moves: the coefficients g1, g2
/// of G for the arc and factor c, given f = sincos(c half). Absolute errors of a few eps (1 - sin x / x
/// loses relative accuracy for small x, not absolute).
/// \param c the cumulative basis value of the factor.
/// \param arc the arc (half angle and Jl^-1's coefficient b2).
/// \param f sincos(c arc.half).
/// \param g1 set to G's coefficient of [u]x.
/// \param g2 set to G's coefficient of [u]x^2.
template <class T>
inline void jl_ratio(T c, const bspline_arc<T>& arc, const kernels::sincos_result<T>& f, T& g1, T& g2) noexcept {
  const T psi = T(2) * c * arc.half;
  const T inv = psi > T(0) ? T(1) / psi : T(0);
  // Jl(c phi) = I + a1 [u]x + a2 [u]x^2; Jl(phi)^-1 = I + b1 [u]x + b2 [u]x^2.
  const T a1 = T(2) * f.sin * f.sin * inv;
  const T a2 = psi > T(0) ? T(1) - T(2) * f.sin * f.cos * inv : T(0);
  const T b1 = -arc.half, b2 = arc.b2;
  g1 = a1 + b1 - a1 * b2 - a2 * b1;
  g2 = a2 + b2 + a1 * b1 - a2 * b2;
}

/// bspline_span_derivatives' value blocks for an interior key row, q(t_r) = p_r Exp(c_0 d_0) Exp(c_1 d_1)
/// (the third factor is the identity at the span's first knot): with M_x = c_x R(P_x) Jl(c_x d_x)
/// Jl(d_x)^-1 R(p_x)^T as there, lo = I - M_0, di = M_0 - M_1, up = M_1, where R(P_0 p_0*) = I and
/// R(P_1 p_1*) is the rotation by 2 (c_0 - 1) |d_0| / 2 about d_0's world axis. The fit's inner loop.
/// \param arc0 the arc d_0 from p_r to p_{r+1} (make_bspline_arc).
/// \param arc1 the arc d_1 from p_{r+1} to p_{r+2}.
/// \param c0 the cumulative basis of factor 0 at the key time.
/// \param c1 the cumulative basis of factor 1 at the key time.
/// \return the blocks lo, di, up.
template <class T>
inline bspline_key_blocks<T> bspline_key_row(const bspline_arc<T>& arc0, const bspline_arc<T>& arc1, T c0, T c1) noexcept {
  const T a0 = c0 * arc0.half, a1 = c1 * arc1.half;
  const bool short_range = kernels::detail::sincos_short_covers(a0, a1, T(0));
  const kernels::sincos_result<T> f0 = short_range ? kernels::detail::sincos_short(a0) : kernels::sincos(a0);
  const kernels::sincos_result<T> f1 = short_range ? kernels::detail::sincos_short(a1) : kernels::sincos(a1);
  T g01, g02, g11, g12;
  jl_ratio(c0, arc0, f0, g01, g02);
  jl_ratio(c1, arc1, f1, g11, g12);
  const mat3<T> m0 = c0 * axis_polynomial(arc0.axis, T(1), g01, g02);
  // (cos, sin) of (c0 - 1) half0 by the difference formulas.
  const kernels::sincos_result<T>& h0 = arc0.h;
  const quat<T> back = make_quat(f0.cos * h0.cos + f0.sin * h0.sin, (f0.sin * h0.cos - f0.cos * h0.sin) * arc0.axis);
  const mat3<T> m1 = c1 * (to_mat3(back) * axis_polynomial(arc1.axis, T(1), g11, g12));
  return {mat3<T>::identity() - m0, m0 - m1, m1};
}

/// The span's derivatives (see bspline_span_jacobian), in closed form: with P_x = p_0 Exp(c_0 d_0) ...
/// Exp(c_{x-1} d_{x-1}), d_x moves by Jl(d_x)^-1 R(p_x)^T (delta_{x+1} - delta_x) (jl_ratio's Jl), factor x
/// then moves q (on the left, in the world frame) by M_x = c_x R(P_x) Jl(c_x d_x) Jl(d_x)^-1 R(p_x)^T times
/// that difference, so value = [I - M_0, M_0 - M_1, M_1 - M_2, M_2]. The acceleration is rotate(q, alpha)
/// = sum_x c''_x v_x + c'_x w_x x v_x with v_x = R(P_x) d_x and w_x = sum_{y<x} c'_y v_y (Sommer et al.'s
/// recursion in the world frame); its derivative follows from dv_x = -[v_x]x dP_x + R(P_x) Jl(d_x)^-1
/// R(p_x)^T (delta_{x+1} - delta_x). Arcs of 2 pi (where Jl^-1 is singular) give infinite or NaN blocks.
/// \param p the span's control points p_{k-3} .. p_k (unit quaternions, as stored).
/// \param d the arcs d_{k-2} .. d_k, d_x = Log(p_x* p_{x+1}) as the curve stores it (full-angle rotation vectors).
/// \param c the cumulative basis B~_{k-2..k}(t).
/// \param c1 its first derivatives at t.
/// \param c2 its second derivatives at t.
/// \param with_acceleration whether to compute alpha and accel (else they are zero).
/// \return the Jacobian blocks.
template <class T>
bspline_span_jacobian<T> bspline_span_derivatives(const quat<T> (&p)[4], const vec3<T> (&d)[3], const T (&c)[3], const T (&c1)[3],
                                                  const T (&c2)[3], bool with_acceleration) noexcept {
  bspline_span_jacobian<T> out{};
  const mat3<T> zero{};
  mat3<T> dp[4] = {mat3<T>::identity(), zero, zero, zero};  // world change of P_x per delta_i
  mat3<T> dv[3][4] = {};                                    // world change of v_x per delta_i
  vec3<T> v[3] = {};
  quat<T> prefix = p[0];  // P_x
  for (std::size_t x = 0; x < 3; ++x) {
    if (c[x] == T(0) && !with_acceleration) continue;  // factor x is the identity: M_x = 0
    const T theta = norm(d[x]);
    const vec3<T> u = theta > T(0) ? d[x] / theta : vec3<T>{T(0), T(0), T(0)};
    const bspline_arc<T> arc = make_bspline_arc(p[x], u, theta / T(2));
    const kernels::sincos_result<T> f = kernels::sincos(c[x] * arc.half);
    T g1, g2;
    jl_ratio(c[x], arc, f, g1, g2);
    // R(P_x) G R(p_x)^T = R(P_x p_x*) G_world, G_world the same polynomial in the world axis.
    const mat3<T> to_prefix = x == 0 ? mat3<T>::identity() : to_mat3(prefix * conjugate(p[x]));
    const mat3<T> mx = c[x] * (to_prefix * axis_polynomial(arc.axis, T(1), g1, g2));
    if (with_acceleration) {
      v[x] = rotate(prefix, d[x]);
      const mat3<T> nx = to_prefix * axis_polynomial(arc.axis, T(1), -arc.half, arc.b2);
      const mat3<T> vx = cross_matrix(v[x]);
      for (std::size_t i = 0; i <= x; ++i) dv[x][i] = T(-1) * (vx * dp[i]);
      dv[x][x] = dv[x][x] - nx;
      dv[x][x + 1] = nx;
    }
    dp[x] = dp[x] - mx;
    dp[x + 1] = dp[x + 1] + mx;
    prefix = prefix * make_quat(f.cos, f.sin * u);
  }
  for (std::size_t i = 0; i < 4; ++i) out.value[i] = dp[i];
  if (with_acceleration) {
    vec3<T> omega{T(0), T(0), T(0)};
    for (std::size_t x = 0; x < 3; ++x) omega = omega + c1[x] * v[x];
    vec3<T> before{T(0), T(0), T(0)};  // w_x
    for (std::size_t x = 0; x < 3; ++x) {
      out.alpha = out.alpha + c2[x] * v[x] + c1[x] * cross(before, v[x]);
      // d alpha / d v_x = c''_x I + c'_x [2 w_x + c'_x v_x - omega]x
      const mat3<T> weight = c2[x] * mat3<T>::identity() + c1[x] * cross_matrix(T(2) * before + c1[x] * v[x] - omega);
      for (std::size_t i = 0; i <= x + 1; ++i) out.accel[i] = out.accel[i] + weight * dv[x][i];
      before = before + c1[x] * v[x];
    }
  }
  return out;
}

}  // namespace detail

// Definitions of the functions declared above.

template <class T>
cumulative_bspline<T> cumulative_bspline<T>::fit(const std::vector<T>& times, const std::vector<quat<T>>& q, int max_iterations) {
  cumulative_bspline c;
  const std::size_t n = q.size() - 1;  // number of intervals
  std::vector<T> knot_times = clamped_knots(times);
  // Initial control points: the keys' piecewise slerp at the Greville abscissae (increasing: the
  // segment search walks forward; a Greville abscissa at a key time, as for uniform times, is the key).
  std::vector<quat<T>> p(n + 3);
  for (std::size_t j = 0, s = 0; j < p.size(); ++j) {
    const T xi = (knot_times[j + 1] + knot_times[j + 2] + knot_times[j + 3]) / T(3);
    while (s + 2 < times.size() && times[s + 1] <= xi) ++s;
    p[j] = xi == times[s] ? q[s] : slerp(q[s], q[s + 1], (xi - times[s]) / (times[s + 1] - times[s]));
  }
  p.front() = q.front();
  p.back() = q.back();
  c.init(std::move(knot_times), std::move(p));
  if (!c.valid_) return c;

  // Unknowns: world-frame corrections x_c of the control points p_{c+1}, c = 0..n (p_0 = q_0 and
  // p_{n+2} = q_n are fixed by the clamped knots). Equations: row 0 alpha(t_0) = 0, rows 1..n-1
  // q(t_i) = q_i, row n alpha(t_n) = 0. Row r involves only p_r, p_{r+1}, p_{r+2}: block-tridiagonal
  // with 3x3 blocks in closed form (detail::bspline_key_row, detail::bspline_span_derivatives at the
  // ends), solved by block Thomas elimination.
  const std::size_t m = n + 1;
  // The end rows' spans and cumulative bases with derivatives; the key rows' cumulative bases
  // B~_{r+1}(t_r), B~_{r+2}(t_r) (the knots do not move: computed once).
  struct end_basis {
    std::size_t k;
    T c[3], c1[3], c2[3];
  };
  end_basis ends[2];
  for (std::size_t e = 0; e < 2; ++e) {
    const std::size_t k = e == 0 ? 3 : n + 2;
    const basis b = c.basis_at(k, e == 0 ? times[0] : times[n]);
    // As in state_in_span: B~_j = sum_{l >= j} B_l for j = k-2 .. k.
    end_basis& eb = ends[e];
    eb.k = k;
    eb.c[2] = b.n[3];
    eb.c1[2] = b.d1[3];
    eb.c2[2] = b.d2[3];
    for (std::size_t x = 2; x-- > 0;) {
      eb.c[x] = eb.c[x + 1] + b.n[x + 1];
      eb.c1[x] = eb.c1[x + 1] + b.d1[x + 1];
      eb.c2[x] = eb.c2[x + 1] + b.d2[x + 1];
    }
  }
  // Key row r's cumulative bases B~_{r+1}(t_r), B~_{r+2}(t_r), as value_in_span computes them (span
  // k = r + 3 at its first knot). Read where needed, not stored: every 4 KB page a fit touches
  // afresh costs (docs/interpolation.md).
  struct key_basis_t {
    T first, second;
  };
  const auto key_basis = [&c, &times](std::size_t r) -> key_basis_t {
    T kb[3];
    c.cumulative_basis(r + 3, times[r], kb);  // at s = 0 the closed forms give their constant terms exactly
    return {kb[0], kb[1]};
  };
  const T alpha_scale0 = (times[1] - times[0]) * (times[1] - times[0]);
  const T alpha_scale1 = (times[n] - times[n - 1]) * (times[n] - times[n - 1]);
  // Residuals b (the right-hand side: the key error as a world rotation vector, minus the world
  // acceleration at the ends), their merit (sum of squares, acceleration rows scaled by gap^2 to
  // radians) and the largest scaled row error. The key rows' formula is value_in_span's (the same
  // operations, without the third factor, which is the identity at the span's first knot).
  struct merit_t {
    T sum, worst, keys;  // keys: the largest key row error, rad
  };
  const auto residuals = [&](const cumulative_bspline& cc, std::vector<vec3<T>>& b) -> merit_t {
    T sum = T(0), worst2 = T(0), keys2 = T(0);
    for (std::size_t e = 0; e < 2; ++e) {
      const std::size_t r = e == 0 ? 0 : n;
      const state s = cc.state_in_span(ends[e].k, times[r]);
      b[r] = -rotate(s.q, s.alpha);
      const T w = e == 0 ? alpha_scale0 : alpha_scale1;
      const T e2 = w * w * dot(b[r], b[r]);
      sum += e2;
      worst2 = e2 > worst2 ? e2 : worst2;
    }
    for (std::size_t r = 1; r < n; ++r) {
      const std::size_t j = r + 1;  // the factors' arcs d_j and d_{j+1}
      // value_in_span's kernels: the short one where both half angles are in its range (the third
      // factor's, 0, always is), so that the key rows are exactly evaluate_in's formula at the key.
      const key_basis_t kb = key_basis(r);
      const T a0 = kb.first * cc.half_[j], a1 = kb.second * cc.half_[j + 1];
      const bool short_range = kernels::detail::sincos_short_covers(a0, a1, T(0));
      const kernels::sincos_result<T> s0 = short_range ? kernels::detail::sincos_short(a0) : kernels::sincos(a0);
      const kernels::sincos_result<T> s1 = short_range ? kernels::detail::sincos_short(a1) : kernels::sincos(a1);
      const quat<T> value = detail::renormalize(cc.control_[r] * make_quat(s0.cos, s0.sin * cc.axis_[j]) *
                                                make_quat(s1.cos, s1.sin * cc.axis_[j + 1]));
      b[r] = detail::small_rotation_vector(q[r] * conjugate(value));
      const T e2 = dot(b[r], b[r]);
      sum += e2;
      keys2 = e2 > keys2 ? e2 : keys2;
    }
    worst2 = keys2 > worst2 ? keys2 : worst2;
    // NaN (never for finite keys) compares false above: make it the merit's, which then never improves.
    return {sum, std::sqrt(worst2) + (sum - sum), std::sqrt(keys2) + (sum - sum)};
  };
  // b: the residuals; u: the eliminated upper blocks dp_r^-1 up_r; x: dp_r^-1 (b_r - lo_r x_{r-1}) in the
  // forward sweep, then the step.
  std::vector<vec3<T>> b(m), x(m);
  std::vector<mat3<T>> u(m);
  std::vector<quat<T>> base;
  merit_t merit = residuals(c, b);
  // Applies the step lambda x to the control points kept in base and evaluates the residuals.
  const auto try_step = [&](T lambda) -> merit_t {
    for (std::size_t col = 0; col < m; ++col)
      c.control_[col + 1] = normalize(from_rotation_vector(lambda * x[col]) * base[col + 1]);
    c.update_logs();
    return residuals(c, b);
  };
  // The better start: one step of the same system with the arcs neglected, each block its scalar
  // collocation weight (B_l(t_r) in the key rows, B_l''(t) in the acceleration rows) times I: a linear
  // solve in the control points' tangent spaces, by Thomas elimination on scalars. It removes most of
  // the Greville start's error (on the motion-capture clip 2.7e-3 rad, the keys' noise amplified in the
  // control points, to 8e-5), at the cost of one residual evaluation; kept only if it improves.
  T worst_before_last = std::numeric_limits<T>::quiet_NaN();  // the row error before the previous step
  if (merit.sum > T(0)) {
    for (std::size_t r = 0; r <= n; ++r) {
      T lo, di, up;
      if (r == 0 || r == n) {  // alpha ~ sum_x c''_x (delta_{x+1} - delta_x): the span's points 1, 2
        const end_basis& e = ends[r == 0 ? 0 : 1];
        const T w1 = e.c2[0] - e.c2[1], w2 = e.c2[1] - e.c2[2];
        lo = r == 0 ? T(0) : w1;
        di = r == 0 ? w1 : w2;
        up = r == 0 ? w2 : T(0);
      } else {
        const key_basis_t kb = key_basis(r);
        lo = T(1) - kb.first;
        di = kb.first - kb.second;
        up = kb.second;
      }
      vec3<T> rhs = b[r];
      if (r > 0) {  // the eliminated upper weight of row r - 1 is kept in u[r - 1]'s first element
        di -= lo * u[r - 1].elements[0];
        rhs = rhs - lo * x[r - 1];
      }
      u[r].elements[0] = up / di;
      x[r] = rhs / di;
    }
    for (std::size_t r = m - 1; r-- > 0;) x[r] = x[r] - u[r].elements[0] * x[r + 1];
    base = c.control_;
    const merit_t trial = try_step(T(1));
    if (trial.sum < merit.sum) {
      worst_before_last = merit.worst;
      merit = trial;
    } else {
      c.control_ = base;
      c.update_logs();
      merit = residuals(c, b);
    }
  }
  for (int it = 1; it <= max_iterations && merit.sum > T(0); ++it) {
    // Block Thomas elimination, row by row as the blocks are formed: dp_r = di_r - lo_r u_{r-1}.
    detail::bspline_arc<T> arc0{}, arc1{};  // the key row's arcs d_{r+1}, d_{r+2}
    if (n >= 2) arc1 = detail::make_bspline_arc(c.control_[1], c.axis_[2], c.half_[2]);
    for (std::size_t r = 0; r <= n; ++r) {
      mat3<T> lo{}, di, up{};
      if (r == 0 || r == n) {
        const end_basis& e = ends[r == 0 ? 0 : 1];
        const std::size_t k = e.k;
        const quat<T> pp[4] = {c.control_[k - 3], c.control_[k - 2], c.control_[k - 1], c.control_[k]};
        const vec3<T> dd[3] = {c.arc_of(k - 2), c.arc_of(k - 1), c.arc_of(k)};
        const detail::bspline_span_jacobian<T> jac = detail::bspline_span_derivatives(pp, dd, e.c, e.c1, e.c2, true);
        // Row 0: p_1, p_2 are the span's control points 1, 2; row n: p_n, p_{n+1} likewise (the
        // others are fixed or, at t_n, do not enter).
        if (r == 0) {
          di = jac.accel[1];
          up = jac.accel[2];
        } else {
          lo = jac.accel[1];
          di = jac.accel[2];
        }
      } else {
        const std::size_t j = r + 1;
        arc0 = arc1;
        arc1 = detail::make_bspline_arc(c.control_[j], c.axis_[j + 1], c.half_[j + 1]);
        const key_basis_t kb = key_basis(r);
        const detail::bspline_key_blocks<T> blk = detail::bspline_key_row(arc0, arc1, kb.first, kb.second);
        lo = blk.lo;
        di = blk.di;
        up = blk.up;
      }
      vec3<T> rhs = b[r];
      if (r > 0) {
        di = di - lo * u[r - 1];
        rhs = rhs - lo * x[r - 1];
      }
      const mat3<T> dinv = inverse(di);
      u[r] = dinv * up;
      x[r] = dinv * rhs;
    }
    for (std::size_t r = m - 1; r-- > 0;) x[r] = x[r] - u[r] * x[r + 1];
    // Backtracking line search on the merit: full Newton steps overshoot when keys are far apart or
    // the gaps very unequal; a step that no fraction of improves means rounding level is reached.
    // At rounding level (every row within 16 eps) only the full step is tried: a smaller one would
    // only reshuffle the rounding.
    base = c.control_;
    const bool at_floor = merit.worst <= T(16) * eps_v<T>;
    const int halvings = at_floor ? 1 : 12;
    bool accepted = false;
    T lambda = T(1);
    merit_t trial{};
    for (int halving = 0; halving < halvings; ++halving, lambda /= T(2)) {
      trial = try_step(lambda);
      if (trial.sum < merit.sum) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      c.control_ = base;
      c.update_logs();
      break;
    }
    const merit_t before = merit;
    merit = trial;
    c.iterations_ = it;
    // Stop at rounding level: once every row is within 2 eps; once a step from within 16 eps no
    // longer gains a factor 4 in the merit; or when this full step brought every row within 8 eps and
    // its quadratic remainder K e^2 (e the row error before it, K estimated from the previous step as
    // e / e_before^2, an overestimate when that step was the linear pre-solve or damped) is below eps,
    // so that a further step would find only rounding. Measured: the step that reaches rounding level
    // leaves 2-14 eps; the settled test lets the motion-capture clip stop there and makes
    // the others take one more step from the floor, which leaves about a third of it.
    const T e = before.worst;
    const bool settled =
        lambda == T(1) && merit.worst <= T(8) * eps_v<T> && e * e * e <= eps_v<T> * worst_before_last * worst_before_last;
    if (merit.worst <= T(2) * eps_v<T> || (at_floor && merit.sum > before.sum / T(4)) || settled) break;
    worst_before_last = e;
  }
  // The largest key error of the final control points: the key rows' (as residuals computed them),
  // and the two end keys' (p_0 = q_0 is kept; at t_n the formula's three factors meet q_n).
  const T last = angle_between(c.value_in_span(n + 2, times[n]), q[n]);
  c.residual_ = merit.keys > last || detail::is_nan(merit.keys) ? merit.keys : last;
  return c;
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
