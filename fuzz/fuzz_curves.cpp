// Fuzz target: the quaternion curves built from fuzzed keys and times -- bezier_spline,
// squad_spline, cumulative_bspline (uniform and interpolate) -- and arc_length_parametrization.
#include <vector>

#include "fuzz_support.hpp"

namespace {

using namespace orient;
using fz::d;
using fz::LD;

/// Invalid curves give NaN; valid ones give NaN (extreme time gaps overflow) or a unit quaternion.
/// For keys unit to 3 eps and "tame" times (gaps within a factor 1e3 of each other, |t| < 1e6)
/// the result must be finite: unit to 8 eps (doc: bezier 2 eps, squad and bspline renormalised to
/// ~1.5 eps; the chains add a few eps before renormalising, which is O(defect^2)).
template <class T, class Curve>
void check_curve(const Curve& c, bool valid, bool tame, const std::vector<T>& probes, const char* what) {
  FUZZ_CHECK(c.valid() == valid, "%s %s: valid() = %d, expected %d", fz::type_name<T>(), what, static_cast<int>(c.valid()),
             static_cast<int>(valid));
  for (const T t : probes) {
    const quat<T> q = c.evaluate(t);
    if (!valid || std::isnan(t)) {
      if (!valid)
        FUZZ_CHECK(fz::all_nan(q) && fz::all_nan(c.angular_velocity(t)), "%s %s: invalid curve evaluates to a number",
                   fz::type_name<T>(), what);
      continue;
    }
    if (tame || !fz::any_nan(q))
      FUZZ_CHECK(fz::finite(q) && fz::unit_error(q) <= 8.0L, "%s %s: evaluate(%g) = (%g %g %g %g), unit %Lg eps",
                 fz::type_name<T>(), what, d(t), d(q.w), d(q.x), d(q.y), d(q.z), fz::unit_error(q));
    // Angular velocity: finite for tame curves (the analytic rates of the de Casteljau / squad /
    // cumulative chains), never finite-looking for an invalid curve.
    const orient::vec3<T> w = c.angular_velocity(t), wb = c.body_angular_velocity(t);
    if (tame)
      FUZZ_CHECK(fz::finite(w) && fz::finite(wb), "%s %s: angular velocity at %g not finite", fz::type_name<T>(), what, d(t));
  }
}

template <class T> void run(fz::input& in, std::uint8_t selector) {
  const std::size_t n = 2 + selector % 5;  // 2..6 keys
  std::vector<quat<T>> keys(n);
  for (auto& k : keys) k = in.unit_quat<T>();
  std::vector<T> times(n);
  const bool fuzzed_times = (selector >> 3) & 1u;
  for (std::size_t i = 0; i < n; ++i) times[i] = fuzzed_times ? in.value<T>() : static_cast<T>(i);
  bool valid = true, tame = true;
  for (std::size_t i = 0; i < n; ++i) {
    valid = valid && std::isfinite(times[i]) && (i == 0 || times[i] > times[i - 1]);
    tame = tame && std::fabs(times[i]) < T(1e6);
  }
  // Consecutive keys within pi - 1e-3 of rotation angle: bezier_point's documented domain is
  // "consecutive control points less than 180 degrees apart". (Found: keys exactly 180 degrees
  // apart give a continuous value but an analytic angular velocity 3x too small on that segment,
  // and squad's value jumps there -- the arc between antipodal rotations is undetermined.)
  for (std::size_t i = 1; i < n; ++i) tame = tame && angle_between(keys[i - 1], keys[i]) <= pi_v<T> - T(1e-3);
  if (valid) {
    T gmin = std::numeric_limits<T>::max(), gmax = T(0);
    for (std::size_t i = 1; i < n; ++i)
      gmin = std::fmin(gmin, times[i] - times[i - 1]), gmax = std::fmax(gmax, times[i] - times[i - 1]);
    tame = tame && gmax <= T(1000) * gmin && gmin >= T(1e-3);
  }
  std::vector<T> probes;
  for (int i = 0; i < 3; ++i) probes.push_back(in.value<T>());
  if (valid) probes.push_back((times.front() + times.back()) / T(2));

  const bezier_spline<T> bz(times, keys);
  check_curve(bz, valid, tame, probes, "bezier");
  const squad_spline<T> sq(times, keys);
  check_curve(sq, valid, tame, probes, "squad");
  if (valid && tame) {
    // Keys are interpolated: at t_i the curves give key i (to a few eps: exactly for keys unit to
    // 1 eps, ours are unit to 3).
    for (std::size_t i = 0; i < n; ++i) {
      FUZZ_CHECK(
          fz::angle_error(bz.evaluate(times[i]), keys[i]) <= 8.0L && fz::angle_error(sq.evaluate(times[i]), keys[i]) <= 8.0L,
          "%s: key %zu not interpolated: bezier %Lg eps, squad %Lg eps", fz::type_name<T>(), i,
          fz::angle_error(bz.evaluate(times[i]), keys[i]), fz::angle_error(sq.evaluate(times[i]), keys[i]));
    }
  }
  if (n >= 4) {
    const auto ub = cumulative_bspline<T>::uniform(keys, T(0), T(1));
    check_curve(ub, true, true, probes, "bspline uniform");
  }
  if ((selector >> 4) & 1u) {
    // interpolate (Newton fit, the expensive one): only a few iterations, the contract is the same.
    const auto ib = cumulative_bspline<T>::interpolate(times, keys, 4);
    check_curve(ib, valid, false, probes, "bspline interpolate");
    if (ib.valid() && ib.converged())
      FUZZ_CHECK(ib.residual() <= T(64) * fz::eps<T>, "%s: converged with residual %g", fz::type_name<T>(), d(ib.residual()));
  }

  // Arc length on the Bezier spline: finite for tame curves, at least the geodesic distance
  // between the end keys (a curve is never shorter than the shortest arc; quadrature relative
  // error allowance 1e-3), parameter_at inside the time range and inverse to length_at.
  if (!((selector >> 5) & 1u)) return;
  const arc_length_parametrization<bezier_spline<T>> al(bz);
  const T total = al.total_length();
  // Documented (arc_length.hpp): an invalid curve gives an invalid parametrisation and NaN from
  // every query (not 0, which would look like a curve at rest).
  FUZZ_CHECK(al.valid() == valid, "%s: arc length valid() = %d, curve valid %d", fz::type_name<T>(), static_cast<int>(al.valid()),
             static_cast<int>(valid));
  if (!valid) {
    FUZZ_CHECK(std::isnan(total), "%s: arc length of an invalid curve %g", fz::type_name<T>(), d(total));
    for (const T s : probes)
      FUZZ_CHECK(std::isnan(al.parameter_at(s)) && std::isnan(al.length_at(s)),
                 "%s: invalid curve: parameter_at(%g) = %g, length_at = %g", fz::type_name<T>(), d(s), d(al.parameter_at(s)),
                 d(al.length_at(s)));
    return;
  }
  for (const T s : probes) {
    const T t = al.parameter_at(s);  // must not read out of bounds (libstdc++ assertions on)
    if (std::isfinite(total) && !std::isnan(s))
      FUZZ_CHECK(t >= times.front() && t <= times.back(), "%s: parameter_at(%g) = %g outside", fz::type_name<T>(), d(s), d(t));
    // Documented: a NaN (NaN key) or infinite (speed overflow) total length has no parameter: NaN.
    if (!std::isfinite(total))
      FUZZ_CHECK(std::isnan(t), "%s: total length %g, parameter_at(%g) = %g", fz::type_name<T>(), d(total), d(s), d(t));
  }
  if (tame) {
    const LD geo = angle_between(fz::widen(keys.front()), fz::widen(keys.back()));
    FUZZ_CHECK(std::isfinite(total) && static_cast<LD>(total) >= geo * (1.0L - 1e-3L) - 16.0L * static_cast<LD>(fz::eps<T>),
               "%s: arc length %g shorter than the geodesic %Lg", fz::type_name<T>(), d(total), geo);
  }
}

}  // namespace

FUZZ_TARGET_BOTH_TYPES(run)
