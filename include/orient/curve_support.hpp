/// \file
/// orient: shared machinery of the quaternion curves (bezier.hpp, squad.hpp, bspline.hpp).
///
/// - key-time validation and segment lookup for keys at increasing times;
/// - align_hemispheres (public): a key sequence made hemisphere-consistent in place (each key flipped to the
///
///       side of its predecessor);
///
/// - the right Jacobian of SO(3) and its inverse, applied to a vector, with small-angle series;
/// - slerp with rates: the value and the body angular velocity of r(u) = slerp(p(u), q(u), w(u)) when
///
///       p and q move, which makes the angular velocity of de Casteljau / squad chains analytic.
///
/// Conventions: rotation vectors are full-angle (angle * axis, as to_rotation_vector). The body angular
/// velocity of a curve q(t) is omega_b = 2 vec(q* dq/dt); the world (spatial) one is omega = 2 vec(dq/dt q*)
/// = rotate(q, omega_b). Both are in radians per unit of the curve parameter.
/// Bad input: checked_keys() validates curve input (times and keys) before construction; see
/// docs/robustness.md.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

#include "config.hpp"
#include "exp_log.hpp"
#include "quaternion.hpp"
#include "slerp.hpp"
#include "vector.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {

/// Makes the keys [first, last) hemisphere-consistent, in place: each key after the first is replaced
/// by same_hemisphere(previous, key) (slerp.hpp), previous being the already aligned key before it,
/// so that consecutive keys have dot products >= 0 and every slerp, nlerp or curve between
/// neighbours takes the short way (the keys' rotations do not change: each key is kept or negated,
/// bit for bit). The first key is left as it is. A key exactly 180 degrees from its predecessor
/// (dot == 0) becomes canonical(key), whatever the predecessor's sign (same_hemisphere's tie rule).
/// So negating any input key other than the first changes nothing, and negating the first negates
/// the keys before the first such 180-degree neighbour and none from it on. The curves
/// (bezier_spline, squad_spline, cumulative_bspline) do this to their keys at construction. An
/// empty or one-key range is unchanged.
/// \param first the first key of the range (kept as it is).
/// \param last one past the last key of the range.
template <class T> constexpr void align_hemispheres(quat<T>* first, quat<T>* last) noexcept {
  if (first == last) return;
  for (quat<T>* p = first + 1; p != last; ++p) *p = same_hemisphere(*(p - 1), *p);
}
/// align_hemispheres over a whole vector of keys, in place.
/// \param keys the keys, aligned in place (the first is kept as it is).
template <class T> inline void align_hemispheres(std::vector<quat<T>>& keys) noexcept {
  align_hemispheres(keys.data(), keys.data() + keys.size());
}

namespace detail {

/// The key times 0, 1, ..., n-1 of a spline whose keys are given without times (uniform spacing).
template <class T> inline std::vector<T> uniform_key_times(std::size_t n) {
  std::vector<T> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<T>(i);
  return t;
}

/// True when times has at least two entries, all finite and strictly increasing, and keys has as many.
/// Finiteness is classified by bits (detail::is_finite), so infinite and NaN times are refused under
/// -ffinite-math-only too.
template <class T> inline bool valid_key_times(const std::vector<T>& times, std::size_t key_count) noexcept {
  if (times.size() < 2 || times.size() != key_count) return false;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!is_finite(times[i])) return false;
    if (i > 0 && !(times[i] > times[i - 1])) return false;
  }
  return true;
}

/// Whether key q names a rotation at all: not_finite when a component is NaN or infinite (by bits,
/// so also under -ffinite-math-only), zero_norm when |q|^2 == 0 (zero, or underflowing), else ok.
/// Non-unit keys are ok here (checked_keys' tolerance test is separate).
template <class T> inline status key_status(const quat<T>& q) noexcept {
  if (!(is_finite(q.w) && is_finite(q.x) && is_finite(q.y) && is_finite(q.z))) return status::not_finite;
  if (norm_squared(q) == T(0)) return status::zero_norm;
  return status::ok;
}

/// x / 2 by std::ldexp: exact outside the subnormal range, and opaque to reassociation, so that
/// -ffast-math cannot fold halve(a) - halve(b) back into (a - b) / 2, which overflows (GCC does
/// that for 0.5 * a - 0.5 * b). Used on the rare paths only.
template <class T> inline T halve(T x) noexcept { return std::ldexp(x, -1); }

/// (t1 - t0) / 2 as t1 / 2 - t0 / 2: never overflows for finite t0, t1 (|t1 / 2 - t0 / 2| <= max),
/// and equals the halved difference bit for bit wherever t1 - t0 itself overflows (then |t0| and
/// |t1| are far above the subnormal range, so the halvings are exact).
template <class T> inline T halved_span(T t0, T t1) noexcept { return halve(t1) - halve(t0); }

/// Whether t1 - t0 (finite t0 <= t1) may round to infinity, decided without computing it: t0 < 0 and
/// t1 >= max + t0 (which cannot overflow for t0 < 0). Exact: when it is false, t1 - t0 <= max. Not an
/// is_finite test of the difference, because under clang's -ffinite-math-only an operation that
/// overflows is itself undefined (its result is poison, and a branch on it may go either way).
template <class T> inline bool span_may_overflow(T t0, T t1) noexcept {
  return t0 < T(0) && t1 >= (std::numeric_limits<T>::max)() + t0;
}

/// The segment-local parameter u = (t - t0) / (t1 - t0) of a segment with finite t0 < t1.
/// When t1 - t0 overflows (t0 < 0 < t1, both near max) it is computed from halved_span: u is then
/// exactly 0 at t0, 1 at t1 and the same as for the times scaled by 1/2 in between, instead of NaN
/// at t1 (inf / inf) and 0 elsewhere (finite / inf). The common path is the plain formula.
template <class T> ORIENT_NOINLINE T segment_fraction_wide(T t, T t0, T t1) noexcept {
  return halved_span(t0, t) / halved_span(t0, t1);
}
template <class T> inline T segment_fraction(T t, T t0, T t1) noexcept {
  if (!span_may_overflow(t0, t1)) return (t - t0) / (t1 - t0);
  return segment_fraction_wide(t, t0, t1);  // out of line: keeps the common path as it was
}

/// A rate per unit u of the segment [t0, t1] converted to per unit time: v / (t1 - t0), by the
/// halved times when t1 - t0 overflows (as segment_fraction).
template <class T> ORIENT_NOINLINE vec3<T> per_unit_time_wide(const vec3<T>& v, T t0, T t1) noexcept {
  return (T(0.5) * v) / halved_span(t0, t1);
}
template <class T> inline vec3<T> per_unit_time(const vec3<T>& v, T t0, T t1) noexcept {
  if (!span_may_overflow(t0, t1)) return v / (t1 - t0);
  return per_unit_time_wide(v, t0, t1);
}

/// The gaps t1 - t0 and t2 - t1 of three increasing finite times, both halved when their sum
/// t2 - t0 overflows (ratios of the gaps, which is all the curves' constructions use, are unchanged).
template <class T> struct gap_pair { T before, after; };
template <class T> ORIENT_NOINLINE gap_pair<T> neighbour_gaps_wide(T t0, T t1, T t2) noexcept {
  return {halved_span(t0, t1), halved_span(t1, t2)};
}
template <class T> inline gap_pair<T> neighbour_gaps(T t0, T t1, T t2) noexcept {
  if (!span_may_overflow(t0, t2)) return {t1 - t0, t2 - t1};
  return neighbour_gaps_wide(t0, t1, t2);
}

/// The segment i with times[i] <= t < times[i+1] (i = n-2 for t >= times[n-1], 0 for t < times[0]),
/// by binary search. times must be increasing with n >= 2 entries.
template <class T> inline std::size_t find_segment(const std::vector<T>& times, T t) noexcept {
  const std::size_t n = times.size();
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  std::size_t i = it == times.begin() ? 0 : static_cast<std::size_t>(it - times.begin()) - 1;
  return (std::min)(i, n - 2);
}

/// t clamped to [times.front(), times.back()] (NaN stays NaN).
template <class T> inline T clamp_time(const std::vector<T>& times, T t) noexcept {
  return t < times.front() ? times.front() : (t > times.back() ? times.back() : t);
}

/// A hemisphere-aligned copy of keys (orient::align_hemispheres, the curves' constructors use it).
template <class T> inline std::vector<quat<T>> align_hemispheres(const std::vector<quat<T>>& keys) {
  std::vector<quat<T>> out(keys);
  ::orient::align_hemispheres(out.data(), out.data() + out.size());
  return out;
}

/// (theta - sin theta) / theta^3, by its series below 0.25 (the direct form loses ~6 eps/theta^2).
template <class T> inline T jac_k2(T th) noexcept {
  if (th < T(0.25)) {
    const T x = th * th;
    return T(1) / T(6) - x * (T(1) / T(120) - x * (T(1) / T(5040) - x * (T(1) / T(362880) - x / T(39916800))));
  }
  return (th - std::sin(th)) / (th * th * th);
}

/// (1 - (theta/2) cot(theta/2)) / theta^2, by its series below 0.25. Pole at theta = 2 pi (callers pass
/// canonical logarithms, theta <= pi).
template <class T> inline T jac_kinv(T th) noexcept {
  if (th < T(0.25)) {
    const T x = th * th;
    return T(1) / T(12) + x * (T(1) / T(720) + x * (T(1) / T(30240) + x * (T(1) / T(1209600) + x / T(47900160))));
  }
  const T h = th / T(2);
  return (T(1) - h * std::cos(h) / std::sin(h)) / (th * th);
}

/// J_r(theta) v = v - k1 theta x v + k2 theta x (theta x v), k1 = (1 - cos theta)/theta^2 =
/// (sinc(theta/2))^2 / 2, k2 = (theta - sin theta)/theta^3: the body angular velocity of Exp(theta(u))
/// is J_r(theta) dtheta/du.
template <class T> inline vec3<T> right_jacobian_apply(const vec3<T>& theta, const vec3<T>& v) noexcept {
  const T th = norm(theta);
  const T s = sinc(th / T(2));
  const T k1 = s * s / T(2);
  const T k2 = jac_k2(th);
  const vec3<T> c = cross(theta, v);
  return v - k1 * c + k2 * cross(theta, c);
}

/// J_r(theta)^-1 v = v + (1/2) theta x v + k theta x (theta x v), k = (1 - (theta/2) cot(theta/2))/theta^2.
template <class T> inline vec3<T> right_jacobian_inverse_apply(const vec3<T>& theta, const vec3<T>& v) noexcept {
  const T th = norm(theta);
  const vec3<T> c = cross(theta, v);
  return v + T(0.5) * c + jac_kinv(th) * cross(theta, c);
}

/// A point of a curve and its body angular velocity (rad per unit parameter).
template <class T> struct rotation_rate {
  quat<T> q;
  vec3<T> omega;  // body frame: 2 vec(q* dq/du)
};

template <class T> inline rotation_rate<T> at_rest(const quat<T>& q) noexcept { return {q, {T(0), T(0), T(0)}}; }

/// r(u) = slerp(p(u), q(u), w(u)) (shortest arc) and its body angular velocity, given those of p and q
/// and w' = dw/du. With g = p* q, theta = Log(g) (canonical), r = p Exp(w theta):
///   omega_g     = omega_q - R(g)^T omega_p
///   theta'      = J_r(theta)^-1 omega_g
///   V = w theta, V' = w' theta + w theta'
///   omega_r     = R(Exp V)^T omega_p + J_r(V) V'
/// The value is computed by slerp itself (so it is as accurate as slerp), the rate by the formulas.
template <class T>
inline rotation_rate<T> slerp_with_rate(const rotation_rate<T>& p, const rotation_rate<T>& q, T w, T w_dot) noexcept {
  const quat<T> g = conjugate(p.q) * q.q;
  const vec3<T> theta = to_rotation_vector(g);
  const vec3<T> omega_g = q.omega - rotate(conjugate(g), p.omega);
  const vec3<T> theta_dot = right_jacobian_inverse_apply(theta, omega_g);
  const vec3<T> v = w * theta;
  const vec3<T> v_dot = w_dot * theta + w * theta_dot;
  const quat<T> e = from_rotation_vector(v);
  return {slerp(p.q, q.q, w), rotate(conjugate(e), p.omega) + right_jacobian_apply(v, v_dot)};
}

/// The wider precision of fixed_arc's construction: double for float, long double for double and
/// long double (on targets where long double is double, the same precision: A and u are then
/// rounded twice, still within an ulp).
template <class T> using arc_wide_t = std::conditional_t<std::is_same<T, float>::value, double, long double>;

/// (internal) Read access to a curve's precomputed evaluation data for the batch layer: the curve
/// classes (bezier_spline, squad_spline, cumulative_bspline) make it a friend, and
/// orient/batch/curves.hpp defines one specialisation per class (batch::evaluate gathers each
/// curve's segment data through it). Declared only here; it changes nothing in the scalar code.
template <class Curve> struct curve_internals;

/// A shortest-arc slerp with fixed end points, precomputed: r' = same_hemisphere(p, r) (the end
/// slerp(p, r, 1) returns), A the 4D angle from p to r' (at most pi/2), A / sin A, and u the unit
/// vector orthogonal to p in the plane of p and r' (towards r'). For t in [0, 1] (float, double) the
/// point is (1 - t) (A / sin A) sinc((1 - t) A) p + t (A / sin A) sinc(t A) r' in double, by two
/// independent sinc polynomials without range reduction (kernels::detail::sinc_taylor) and no atan,
/// sqrt or division, rounded once to T; otherwise (long double, t outside [0, 1], NaN t)
/// cos(t A) p + sin(t A) u by slerp_sincos, which extrapolates as slerp does. Construction in
/// arc_wide_t<T>: d = r' - p (no cancellation for close points), A = 2 atan2(|d|, |p + r'|),
/// u = normalize(d - (p . d) p) (Gram-Schmidt of the nearly orthogonal d: accurate also for tiny
/// arcs, 1e-8 rad and below). p == r' (A = 0) gives p for every finite t, as slerp(p, p, t).
/// Endpoints: p bit for bit at t = 0 and r' at t = 1 (selects), as slerp. NaN: a NaN or infinite p
/// or r (classified by bits) makes p, u, r', A and A / sin A NaN, so every t gives NaN as slerp does;
/// NaN t gives NaN; |t A| beyond slerp_argument_limit gives NaN (slerp's extrapolation rule).
/// Size: three quaternions and two working_t<T> (float 64 bytes, double 112, x87 long double 224).
template <class T> struct fixed_arc {
  /// The start point p (the value at t = 0).
  quat<T> p;
  /// The unit partner u, orthogonal to p towards r'.
  quat<T> u;
  /// The end point r' = same_hemisphere(p, r) (the value at t = 1).
  quat<T> r;
  /// The 4D angle A from p to r', in [0, pi/2] (NaN for a non-finite p or r).
  working_t<T> angle;
  /// A / sin A (1 for A = 0; NaN for a non-finite p or r).
  working_t<T> angle_over_sin;

  /// Precomputes the arc from p to r.
  /// \param from the start point p, a unit quaternion.
  /// \param to the end point, a unit quaternion (either sign: r' = same_hemisphere(p, to)).
  /// \return the precomputed arc.
  static fixed_arc make(const quat<T>& from, const quat<T>& to) noexcept {
    using Wd = arc_wide_t<T>;
    const quat<T> to_s = same_hemisphere(from, to);
    const Wd pw = static_cast<Wd>(from.w), px = static_cast<Wd>(from.x), py = static_cast<Wd>(from.y),
             pz = static_cast<Wd>(from.z);
    const Wd rw = static_cast<Wd>(to_s.w), rx = static_cast<Wd>(to_s.x), ry = static_cast<Wd>(to_s.y),
             rz = static_cast<Wd>(to_s.z);
    const Wd dw = rw - pw, dx = rx - px, dy = ry - py, dz = rz - pz;
    const Wd sw = rw + pw, sx = rx + px, sy = ry + py, sz = rz + pz;
    const Wd nd = std::sqrt((dw * dw + dx * dx) + (dy * dy + dz * dz));
    const Wd ns = std::sqrt((sw * sw + sx * sx) + (sy * sy + sz * sz));
    const Wd a = Wd(2) * std::atan2(nd, ns);
    const Wd pd = (pw * dw + px * dx) + (py * dy + pz * dz);
    const Wd uw = dw - pd * pw, ux = dx - pd * px, uy = dy - pd * py, uz = dz - pd * pz;
    const Wd nu = std::sqrt((uw * uw + ux * ux) + (uy * uy + uz * uz));
    fixed_arc arc;
    arc.p = from;
    arc.r = to_s;
    arc.angle = static_cast<working_t<T>>(a);
    arc.angle_over_sin = a > Wd(0) ? static_cast<working_t<T>>(a / std::sin(a)) : working_t<T>(1);
    if (nu > Wd(0)) {
      arc.u = {static_cast<T>(uw / nu), static_cast<T>(ux / nu), static_cast<T>(uy / nu), static_cast<T>(uz / nu)};
    } else {
      arc.u = {T(0), T(0), T(0), T(0)};  // p == r' (or d parallel to p: not for unit keys)
    }
    if (!(all_finite(from) && all_finite(to))) {  // by bits: also under -ffinite-math-only
      arc.angle = std::numeric_limits<working_t<T>>::quiet_NaN();
      arc.angle_over_sin = arc.angle;
      arc.p = nan_quat<T>();
      arc.r = nan_quat<T>();
      arc.u = nan_quat<T>();
    }
    return arc;
  }

  /// The point at t: slerp(p, r, t). For t in [0, 1] (the curves' segments), for float and double,
  /// (sin((1 - t) A) p + sin(t A) r') / sin A by two sinc polynomials (kernels::detail::sinc_taylor,
  /// no range reduction: t A <= A <= pi/2) and the precomputed A / sin A, in double, rounded once to T;
  /// otherwise (long double, t outside [0, 1] or NaN) cos(t A) p + sin(t A) u by slerp_sincos, which
  /// extrapolates as slerp does (NaN beyond slerp_argument_limit).
  /// \param t the parameter (0 at p, 1 at r').
  /// \return the point on the arc; p exactly at t = 0, r' exactly at t = 1.
  ORIENT_KERNELS_INLINE quat<T> at(T t) const noexcept {
    quat<T> q;
    if constexpr (!std::is_same<T, long double>::value) {
      if ((t >= T(0)) & (t <= T(1))) {
        using kernels::detail::sinc_taylor;
        constexpr bool is_float = std::is_same<T, float>::value;
        const double td = static_cast<double>(t), ud = 1.0 - td;
        const double s0 = (ud * angle_over_sin) * sinc_taylor<is_float>(ud * angle);
        const double s1 = (td * angle_over_sin) * sinc_taylor<is_float>(td * angle);
        const auto f = [&](T pi, T ri) { return static_cast<T>(s0 * static_cast<double>(pi) + s1 * static_cast<double>(ri)); };
        q = {f(p.w, r.w), f(p.x, r.x), f(p.y, r.y), f(p.z, r.z)};
        const bool start = (t == T(0)) | (angle == 0.0);  // p == r': p for every t, as slerp
        q = {pick(start, p.w, q.w), pick(start, p.x, q.x), pick(start, p.y, q.y), pick(start, p.z, q.z)};
      } else {
        q = extrapolated(t);
      }
    } else {
      q = extrapolated(t);
    }
    const bool end = t == T(1);
    return {pick(end, r.w, q.w), pick(end, r.x, q.x), pick(end, r.y, q.y), pick(end, r.z, q.z)};
  }

 private:
  /// cos(t A) p + sin(t A) u by slerp_sincos: any t (NaN beyond slerp_argument_limit, NaN t NaN).
  ORIENT_KERNELS_INLINE quat<T> extrapolated(T t) const noexcept {
    using W = working_t<T>;
    const kernels::sincos_result<W> sc = slerp_sincos<T>(static_cast<W>(t) * angle);
    const auto f = [&](T pi, T ui) { return static_cast<T>(sc.cos * static_cast<W>(pi) + sc.sin * static_cast<W>(ui)); };
    return {f(p.w, u.w), f(p.x, u.x), f(p.y, u.y), f(p.z, u.z)};
  }
};

/// The renormalisation of the curves' de Casteljau / squad chains: orient::renormalize (quaternion.hpp).
using ::orient::renormalize;

/// The time-domain evaluation shared by the key splines (bezier_spline, squad_spline), as a CRTP
/// base: Curve provides valid(), times() (the key times), evaluate_in(i, t) and rate_in(i, t)
/// (segment i's value, and value with body rate, at an unclamped time t; rate_in may be private
/// with this base a friend). All three functions give NaN for an invalid curve and clamp t to
/// [t_0, t_n] (NaN stays NaN).
template <class Curve, class T> class key_spline_evaluation {
 public:
  /// The rotation at time t.
  quat<T> evaluate(T t) const noexcept {
    const Curve& c = curve();
    if (!c.valid()) return nan_quat<T>();
    const T tc = clamp_time(c.times(), t);
    return c.evaluate_in(find_segment(c.times(), tc), tc);
  }
  /// Body angular velocity 2 vec(q* dq/dt) at t, rad per unit time.
  vec3<T> body_angular_velocity(T t) const noexcept {
    const Curve& c = curve();
    if (!c.valid()) return nan_vec3<T>();
    const T tc = clamp_time(c.times(), t);
    return c.rate_in(find_segment(c.times(), tc), tc).omega;
  }
  /// World angular velocity at t: rotate(evaluate(t), body_angular_velocity(t)).
  vec3<T> angular_velocity(T t) const noexcept {
    const Curve& c = curve();
    if (!c.valid()) return nan_vec3<T>();
    const T tc = clamp_time(c.times(), t);
    const rotation_rate<T> r = c.rate_in(find_segment(c.times(), tc), tc);
    return rotate(r.q, r.omega);
  }
  /// Segment i's body angular velocity at time t (not clamped): one-sided values at the keys.
  vec3<T> body_angular_velocity_in(std::size_t i, T t) const noexcept { return curve().rate_in(i, t).omega; }

 private:
  const Curve& curve() const noexcept { return static_cast<const Curve&>(*this); }
};

}  // namespace detail
/// Validates the input of a curve constructor (bezier_spline, squad_spline,
/// cumulative_bspline::interpolate) before building it. The constructors check only the times
/// (valid() == false for bad times); keys are used as given, so a NaN key gives NaN near it and a
/// non-unit or zero key a curve that is not unit. This check refuses, in order: bad_times (fewer than
/// two keys, counts differ, times not finite and strictly increasing), then for the first offending
/// key what checked_unit(key, tolerance) refuses (not_finite, zero_norm, not_unit). value is the index
/// of the offending key (keys.size() when ok, or when the times are at fault).
/// Non-finite times and keys are classified by bits, so they are refused in every build, also
/// under -ffinite-math-only.
/// \param times the key times, to be finite and strictly increasing, one per key.
/// \param keys the keys, to be unit quaternions.
/// \param tolerance the tolerance of checked_unit for each key (default 64 eps of T).
/// \return the index of the first offending key (keys.size() when ok or when the times are at fault), with
///   status ok, bad_times, or what checked_unit refuses for that key (not_finite, zero_norm, not_unit).
template <class T>
inline checked<std::size_t> checked_keys(const std::vector<T>& times, const std::vector<quat<T>>& keys,
                                         detail::type_identity_t<T> tolerance = T(64) * eps_v<T>) noexcept {
  if (!detail::valid_key_times(times, keys.size())) return {keys.size(), status::bad_times};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    status s = detail::key_status(keys[i]);
    if (s == status::ok) s = checked_unit(keys[i], tolerance).error;
    if (s != status::ok) return {i, s};
  }
  return {keys.size(), status::ok};
}

}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
