// Fuzz target: axis-angle, rotation vectors, exp, log and pow (exp_log.hpp).
#include "fuzz_support.hpp"

namespace {

using namespace orient;
using fz::d;
using fz::LD;

template <class T> LD rel_error(const orient::vec3<T>& r, const orient::vec3<LD>& ref) {
  const LD rn = norm(ref);
  return rn == 0.0L ? norm(fz::widen(r)) : norm(fz::widen(r) - ref) / rn;
}

template <class T> void run(fz::input& in, std::uint8_t /*selector*/) {
  using L = std::numeric_limits<T>;
  const T E = fz::eps<T>;
  const LD El = static_cast<LD>(E);
  const quat<T> raw = in.quat<T>();
  const quat<T> unit = in.unit_quat<T>();
  const orient::vec3<T> r = in.vec3<T>();
  const T angle = in.value<T>(), t = in.value<T>();

  // ---- from_rotation_vector ----
  const quat<T> fr = from_rotation_vector(r);
  if (fz::finite(r) && std::isfinite(dot(r, r))) {
    // Doc: <= 3 eps for angles 1e-10 .. pi, unit ~1.1 eps. The angle |r| itself is rounded
    // (<= 1.5 eps relative), which for large angles is a rotation error of 1.5 eps |r|: tolerance
    // (4 + 2 |r|) eps for the rotation, 4 eps for unit length (sincos 1 ulp each, k r 2 eps).
    const orient::vec3<LD> rl = fz::widen(r);
    const LD a = norm(rl);
    const quat<LD> ref = make_quat(std::cos(a / 2), (a == 0.0L ? 0.5L : std::sin(a / 2) / a) * rl);
    const LD ue = fz::unit_error(fr), ae = fz::angle_error(fr, ref);
    FUZZ_CHECK(fz::finite(fr) && ue <= 4.0L && ae <= 4.0L + 2.0L * a,
               "%s: from_rotation_vector(%g %g %g): unit %Lg eps, angle %Lg eps", fz::type_name<T>(), d(r.x), d(r.y), d(r.z), ue,
               ae);
  } else {
    FUZZ_CHECK(fz::any_nan(fr), "%s: from_rotation_vector of a non-finite or overflowing r is finite", fz::type_name<T>());
  }

  // ---- to_rotation_vector / to_axis_angle / log on unit and raw q ----
  for (const quat<T>& q : {unit, raw}) {
    const orient::vec3<T> v = q.vec();
    const T v2 = dot(v, v);
    const bool zero = q == quat<T>{};
    const orient::vec3<T> rv = to_rotation_vector(q);
    const axis_angle<T> aa = to_axis_angle(q);
    if (!fz::finite(q) || zero) {
      // Contract: NaN out, never the identity (no rotation is described).
      FUZZ_CHECK(fz::any_nan(rv), "%s: to_rotation_vector(%g %g %g %g) is finite (%g %g %g)", fz::type_name<T>(), d(q.w), d(q.x),
                 d(q.y), d(q.z), d(rv.x), d(rv.y), d(rv.z));
      FUZZ_CHECK(fz::any_nan(aa.axis) || std::isnan(aa.angle), "%s: to_axis_angle(%g %g %g %g) = axis (%g %g %g) angle %g",
                 fz::type_name<T>(), d(q.w), d(q.x), d(q.y), d(q.z), d(aa.axis.x), d(aa.axis.y), d(aa.axis.z), d(aa.angle));
      continue;
    }
    // Checked where |q| does not overflow and |v|^2 is 0 or a normal number (documented: norm()
    // is not overflow-protected; subnormal |v|^2 is looked at separately below).
    if (!std::isfinite(norm_squared(q)) || !(v == orient::vec3<T>{} || v2 >= L::min())) continue;
    const quat<LD> ql = fz::widen(q);
    const quat<LD> c = ql.w < 0 ? -ql : ql;
    const LD vn = norm(c.vec());
    const LD ang = vn == 0.0L ? 0.0L : 2.0L * std::atan2(vn, c.w);
    const orient::vec3<LD> ref = vn == 0.0L ? (2.0L / c.w) * c.vec() : (ang / vn) * c.vec();
    // Doc: <= 2 eps relative (measured 1.24); a-priori vn 1 eps, atan2 1.5 ulp, the scaling 1.5:
    // 4 eps.
    const LD re = rel_error(rv, ref);
    FUZZ_CHECK(re <= 4.0L * El, "%s: to_rotation_vector(%g %g %g %g) relative error %Lg eps", fz::type_name<T>(), d(q.w), d(q.x),
               d(q.y), d(q.z), re / El);
    FUZZ_CHECK(aa.angle >= T(0) && aa.angle <= pi_v<T> * (T(1) + T(4) * E), "%s: to_axis_angle angle %g outside [0, pi]",
               fz::type_name<T>(), d(aa.angle));
    FUZZ_CHECK(std::fabs(static_cast<LD>(aa.angle) - ang) <= 4.0L * El * ang, "%s: to_axis_angle angle error",
               fz::type_name<T>());
    // The axis is unit to 2 eps (v / |v|: 1.5 eps a priori), also for the identity's (1, 0, 0).
    const LD axe = fz::unit_error(aa.axis);
    FUZZ_CHECK(axe <= 2.0L, "%s: to_axis_angle(%g %g %g %g) axis unit error %Lg eps", fz::type_name<T>(), d(q.w), d(q.x), d(q.y),
               d(q.z), axe);
    // Round trip on unit q: from_axis_angle(to_axis_angle(q)) is q as a rotation: to_axis_angle's
    // 4 eps relative of an angle <= pi, from_axis_angle's 1.5 eps + the axis' 2 eps: 4 pi + 4 < 17.
    if (&q == &unit) {
      const quat<T> back = from_axis_angle(aa.axis, aa.angle);
      const LD ae = fz::angle_error(back, q);
      FUZZ_CHECK(ae <= 17.0L, "%s: from_axis_angle(to_axis_angle(q)) off by %Lg eps", fz::type_name<T>(), ae);
      // exp(log(q)) == q (libm exp/log/atan2/sin/cos, a few eps each): 8 eps in angle and length.
      const quat<T> el = orient::exp(orient::log(q));
      FUZZ_CHECK(fz::angle_error(el, q) <= 8.0L && fz::unit_error(el) <= 8.0L, "%s: exp(log(q)) off: angle %Lg eps, unit %Lg eps",
                 fz::type_name<T>(), fz::angle_error(el, q), fz::unit_error(el));
      // pow(q, t), |t| <= 8: unit; the length is e^(t ln|q|) with ln|q| ~ 3 eps: (4 + 4 |t|) eps.
      if (std::fabs(t) <= T(8)) {
        const quat<T> pw = orient::pow(q, t);
        const LD pe = fz::unit_error(pw);
        FUZZ_CHECK(fz::finite(pw) && pe <= 4.0L + 4.0L * std::fabs(static_cast<LD>(t)), "%s: pow(q, %g) unit error %Lg eps",
                   fz::type_name<T>(), d(t), pe);
      }
    }
  }
  // The vector part's |v|^2 is subnormal or underflows to 0 while v != 0: the axis must still be a
  // unit vector (or NaN), never a vector of another length.
  {
    const orient::vec3<T> v = unit.vec();
    const T v2 = dot(v, v);
    if (v2 < L::min() && !(v == orient::vec3<T>{})) {
      const axis_angle<T> aa = to_axis_angle(unit);
      FUZZ_CHECK(fz::any_nan(aa.axis) || fz::unit_error(aa.axis) <= 2.0L, "%s: tiny-angle axis (%g %g %g) not unit: %Lg eps",
                 fz::type_name<T>(), d(aa.axis.x), d(aa.axis.y), d(aa.axis.z), fz::unit_error(aa.axis));
    }
  }

  // ---- from_axis_angle: unit axis (normalised fuzz vector), any angle ----
  if (std::isfinite(dot(r, r)) && dot(r, r) >= L::min()) {
    const orient::vec3<T> axis = normalize(r);
    const quat<T> q = from_axis_angle(axis, angle);
    if (std::isfinite(angle)) {
      // 1.5 eps + the axis' deviation from unit (<= 1.5 eps): 4 eps.
      FUZZ_CHECK(fz::finite(q) && fz::unit_error(q) <= 4.0L, "%s: from_axis_angle(unit axis, %g) unit error %Lg eps",
                 fz::type_name<T>(), d(angle), fz::unit_error(q));
    } else {
      FUZZ_CHECK(fz::any_nan(q), "%s: from_axis_angle with angle %g is finite", fz::type_name<T>(), d(angle));
    }
  }
  if (std::isnan(t)) FUZZ_CHECK(fz::any_nan(orient::pow(unit, t)), "%s: pow(q, NaN) is not NaN", fz::type_name<T>());
}

}  // namespace

FUZZ_TARGET_BOTH_TYPES(run)
