// Fuzz target: slerp, slerp_as_given, nlerp, slerp_fast (slerp.hpp) against long double
// references, with their sign invariance and NaN contract.
#include "fuzz_support.hpp"

namespace {

using namespace orient;
using fz::d;
using fz::LD;

/// The slerp formula in long double with libm (the reference of slerp_as_given).
quat<LD> slerp_ref(const quat<LD>& a, const quat<LD>& b, LD t) {
  if (a == b) return a;
  const LD A = 2.0L * std::atan2(norm(a - b), norm(a + b));
  const auto sinc = [](LD x) { return x == 0.0L ? 1.0L : std::sin(x) / x; };
  return ((1.0L - t) * sinc((1.0L - t) * A) / sinc(A)) * a + (t * sinc(t * A) / sinc(A)) * b;
}

template <class T> void run(fz::input& in, std::uint8_t /*selector*/) {
  const quat<T> a = in.unit_quat<T>(), b = in.unit_quat<T>();
  const T t = in.value<T>();
  const quat<T> ra = in.quat<T>();  // raw, for the NaN contract

  if (std::isfinite(t)) {
    const quat<T> s = slerp(a, b, t);
    const quat<T> bb = detail::same_hemisphere(a, b);
    const quat<LD> ref = slerp_ref(fz::widen(a), fz::widen(bb), static_cast<LD>(t));
    const LD at = std::fabs(static_cast<LD>(t));
    // Doc: t in [0, 1]: <= 2.5 eps rotation, unit 2 eps: tolerances 4 / 3 eps. Outside, the 4D angle
    // A's own error (<= 2 eps relative, A <= pi/2) is multiplied by |t| and doubled in rotation
    // angle: (4 + 8 |t|) eps (found: t = -pi, 16.6 eps; and t = 3, 10.4 eps, which broke a flat
    // 10 eps once allowed for t in [-1, 3], a sampled figure rather than a bound); the phases (1-t)A
    // and tA are rounded independently, so the length drifts by ~eps |t| A: (4 + 4 |t|) eps.
    const LD tol = (t >= T(0) && t <= T(1)) ? 4.0L : 4.0L + 8.0L * at;
    const LD utol = (t >= T(0) && t <= T(1)) ? 3.0L : 4.0L + 4.0L * at;
    if (at < 1e6L) {
      FUZZ_CHECK(fz::finite(s) && fz::angle_error(s, ref) <= tol && fz::unit_error(s) <= utol,
                 "%s: slerp(t = %g): angle %Lg eps, unit %Lg eps", fz::type_name<T>(), d(t), fz::angle_error(s, ref),
                 fz::unit_error(s));
    }
    // Exactly sign-invariant and exact at the ends.
    FUZZ_CHECK(slerp(a, -b, t) == s || fz::any_nan(s), "%s: slerp(a, -b, t) != slerp(a, b, t)", fz::type_name<T>());
    FUZZ_CHECK(slerp(a, b, T(0)) == a && slerp(a, b, T(1)) == bb, "%s: slerp endpoints not exact", fz::type_name<T>());
    if (t >= T(0) && t <= T(1)) {
      const quat<T> n = nlerp(a, b, t), f = slerp_fast(a, b, t);
      // nlerp: unit 1.5 eps doc -> 3 eps (normalize's a-priori bound). slerp_fast: <= 3 eps of
      // rotation vs slerp, unit 2 eps (doc) -> 5 and 3 eps.
      FUZZ_CHECK(fz::finite(n) && fz::unit_error(n) <= 3.0L, "%s: nlerp unit %Lg eps", fz::type_name<T>(), fz::unit_error(n));
      FUZZ_CHECK(fz::finite(f) && fz::angle_error(f, ref) <= 5.0L && fz::unit_error(f) <= 3.0L,
                 "%s: slerp_fast(t = %g): angle %Lg eps, unit %Lg eps", fz::type_name<T>(), d(t), fz::angle_error(f, ref),
                 fz::unit_error(f));
      FUZZ_CHECK(nlerp(a, -b, t) == n && slerp_fast(a, -b, t) == f, "%s: nlerp / slerp_fast not sign-invariant",
                 fz::type_name<T>());
      FUZZ_CHECK(slerp_fast(a, b, T(0)) == a && slerp_fast(a, b, T(1)) == bb, "%s: slerp_fast endpoints", fz::type_name<T>());
    }
    // slerp_as_given on the long arc: A up to pi; ill-conditioned as A -> pi (error eps / (pi - A)),
    // checked for unit only (4 eps doc on the long arc up to pi/2 + 0.5; here 4 + 4|t| + the
    // conditioning term).
    const quat<T> g = slerp_as_given(a, b, t);
    if (at <= 1.0L) {
      const LD A = 2.0L * std::atan2(norm(fz::widen(a) - fz::widen(b)), norm(fz::widen(a) + fz::widen(b)));
      const LD cond = 1.0L / std::fmax(std::sin(A), static_cast<LD>(fz::eps<T>));
      FUZZ_CHECK(!fz::finite(g) || fz::unit_error(g) <= 8.0L * cond, "%s: slerp_as_given unit %Lg eps (A = %Lg)",
                 fz::type_name<T>(), fz::unit_error(g), A);
    }
  }
  // NaN / infinity anywhere -> NaN out (a == b with t NaN included).
  if (!std::isfinite(t)) {
    FUZZ_CHECK(fz::any_nan(slerp(a, b, t)) && fz::any_nan(slerp(a, a, t)) && fz::any_nan(slerp_as_given(a, b, t)),
               "%s: slerp with t = %g is not NaN", fz::type_name<T>(), d(t));
    if (std::isnan(t))
      FUZZ_CHECK(fz::any_nan(nlerp(a, b, t)) && fz::any_nan(slerp_fast(a, b, t)), "%s: nlerp/slerp_fast(t = NaN)",
                 fz::type_name<T>());
  }
  if (fz::any_nan(ra)) {
    FUZZ_CHECK(fz::any_nan(slerp(ra, b, T(0.5))) && fz::any_nan(slerp(a, ra, T(0.5))) && fz::any_nan(nlerp(ra, b, T(0.5))) &&
                   fz::any_nan(slerp_fast(a, ra, T(0.5))),
               "%s: NaN quaternion in, finite out", fz::type_name<T>());
  }
}

}  // namespace

FUZZ_TARGET_BOTH_TYPES(run)
