// Fuzz target: rotate(q, v) (quaternion.hpp) against a long double reference, for unit and
// non-unit q, and its NaN contract.
#include "fuzz_support.hpp"

namespace {

using namespace orient;
using fz::d;
using fz::LD;

/// R(q) v in long double from the exact real formula (valid for any non-zero q).
orient::vec3<LD> reference_rotate(const quat<LD>& q, const orient::vec3<LD>& v) { return to_mat3(q) * v; }

template <class T> void check_against_reference(const quat<T>& q, const orient::vec3<T>& v, const char* what) {
  using L = std::numeric_limits<T>;
  const orient::vec3<T> r = rotate(q, v);
  const orient::vec3<LD> ref = reference_rotate(fz::widen(q), fz::widen(v));
  const LD vn = std::sqrt(dot(fz::widen(v), fz::widen(v)));
  const LD err = norm(fz::widen(r) - ref);
  // Doc: <= 5 eps relative to |v| (measured, q unit to 2 eps). Tolerance 8 eps |v|: the a-priori
  // count (cross product 2u per component, s u, w t and u x t 3u more, the final sums 2u, times
  // |u| <= 1 factors) is ~7 eps; plus the absolute rounding of subnormal intermediates: t = s u x v
  // is ~|v| / |q|, so where it underflows its error (denorm_min / 2 per component) comes back
  // multiplied by |u| ~ |q| in u x t, and cross(u, v)'s by s = 2 / |q|^2 -- a documented consequence of the formula for non-unit q
  // (found by this fuzzer: |q| = 5e10, |v| = 3e-43 in float), not an inaccuracy for unit q.
  const LD qn = std::sqrt(dot(fz::widen(q), fz::widen(q)));
  const LD tol = 8.0L * static_cast<LD>(fz::eps<T>) * vn + 16.0L * static_cast<LD>(L::denorm_min()) * (1.0L + qn + 2.0L / qn);
  FUZZ_CHECK(fz::finite(r) && err <= tol, "%s %s: rotate error %Lg eps |v| (q %g %g %g %g, v %g %g %g)", fz::type_name<T>(), what,
             err / (vn * static_cast<LD>(fz::eps<T>)), d(q.w), d(q.x), d(q.y), d(q.z), d(v.x), d(v.y), d(v.z));
}

template <class T> void run(fz::input& in, std::uint8_t /*selector*/) {
  using L = std::numeric_limits<T>;
  const quat<T> raw = in.quat<T>();
  const quat<T> unit = in.unit_quat<T>();
  const orient::vec3<T> v = in.vec3<T>();

  // v within range: no product of the computation can overflow (|s u x v| <= 2 |v|, ... <= 8 |v|).
  const LD vmax =
      std::fmax(std::fabs(static_cast<LD>(v.x)), std::fmax(std::fabs(static_cast<LD>(v.y)), std::fabs(static_cast<LD>(v.z))));
  const bool v_ok = fz::finite(v) && vmax <= static_cast<LD>(L::max()) / 16.0L;
  if (v_ok) check_against_reference(unit, v, "unit q");

  // Non-unit q: exact in real arithmetic for any non-zero q (the 2/|q|^2 factor). Checked where
  // |q|^2 and 1/|q|^2 are normal and |q| |v| cannot overflow.
  const T n2 = norm_squared(raw);
  if (v_ok && fz::finite(raw) && n2 >= L::min() / fz::eps<T> && n2 <= L::max() * fz::eps<T> &&
      std::sqrt(static_cast<LD>(n2)) * vmax <= static_cast<LD>(L::max()) / 16.0L &&
      vmax / std::sqrt(static_cast<LD>(n2)) <=
          static_cast<LD>(L::max()) / 16.0L)  // t ~ 2 |v| / |q| (found: |q| 3e-7, |v| 1e34 in float)
    check_against_reference(raw, v, "raw q");

  // Contract: NaN / infinity in q or v, or a zero q: the result is not finite (never a
  // finite-looking vector).
  const bool zero = raw == quat<T>{};
  if (!fz::finite(raw) || zero || !fz::finite(v)) {
    const orient::vec3<T> r = rotate(raw, v);
    FUZZ_CHECK(!fz::finite(r), "%s: rotate of a non-finite input or zero q is finite (%g %g %g)", fz::type_name<T>(), d(r.x),
               d(r.y), d(r.z));
  }
}

}  // namespace

FUZZ_TARGET_BOTH_TYPES(run)
