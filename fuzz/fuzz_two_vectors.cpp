// Fuzz target: from_two_vectors and any_perpendicular (two_vectors.hpp).
#include "fuzz_support.hpp"

namespace {

using namespace orient;
using fz::d;
using fz::LD;

template <class T> LD norm2_ld(const orient::vec3<T>& v) { return dot(fz::widen(v), fz::widen(v)); }

template <class T> void run(fz::input& in, std::uint8_t /*selector*/) {
  using L = std::numeric_limits<T>;
  const orient::vec3<T> a = in.vec3<T>(), b = in.vec3<T>();
  const quat<T> q = from_two_vectors(a, b);
  const bool zero_a = a == orient::vec3<T>{}, zero_b = b == orient::vec3<T>{};

  // Contract: a zero or non-finite input gives NaN.
  if (!fz::finite(a) || !fz::finite(b) || zero_a || zero_b) {
    FUZZ_CHECK(fz::any_nan(q), "%s: from_two_vectors of a zero or non-finite input is (%g %g %g %g)", fz::type_name<T>(), d(q.w),
               d(q.x), d(q.y), d(q.z));
    return;
  }
  // Every other input: NaN (|a|^2 overflows or underflows in T: documented, norm() is not
  // overflow-protected) or a valid result. Checked as valid where |a|^2 and |b|^2 are normal
  // numbers of T (the domain where normalising by 1 / sqrt(|a|^2) is accurate).
  const bool in_range = [&] {
    const T a2 = dot(a, a), b2 = dot(b, b);
    return std::isfinite(a2) && std::isfinite(b2) && a2 >= L::min() && b2 >= L::min();
  }();
  if (!in_range && fz::any_nan(q)) return;
  // Doc: unit to 2 eps, direction residual |R a^ - b^| <= 3 eps (measured on unit inputs).
  // Tolerances: unit 3 eps (the final normalize's a-priori bound); residual 8 eps against a^, b^
  // normalised in long double: 4 eps for unit inputs, plus the length deviation of inputs that are
  // used as given (|v|^2 within 4 eps of 1, so |v| within 2 eps), which the half-way vector or
  // any_perpendicular pass on once each: 4 + 2 + 2. (Found: a = (1 - eps/2, 4e-41, 1.8e-12)
  // against -x, the half-turn fallback, residual 4.00001 eps.)
  const LD ue = fz::unit_error(q);
  const orient::vec3<LD> ah = fz::widen(a) / std::sqrt(norm2_ld(a)), bh = fz::widen(b) / std::sqrt(norm2_ld(b));
  const LD res = norm(rotate(fz::widen(q), ah) - bh) / static_cast<LD>(fz::eps<T>);
  FUZZ_CHECK(fz::finite(q) && ue <= 3.0L && res <= 8.0L,
             "%s: from_two_vectors(%g %g %g, %g %g %g) = (%g %g %g %g): unit error %Lg eps, residual %Lg eps", fz::type_name<T>(),
             d(a.x), d(a.y), d(a.z), d(b.x), d(b.y), d(b.z), d(q.w), d(q.x), d(q.y), d(q.z), ue, res);

  // any_perpendicular of a unit vector: unit, and perpendicular, each to 3 eps (a handful of
  // roundings on values bounded by 2).
  if (std::isfinite(dot(a, a)) && dot(a, a) >= L::min()) {
    const orient::vec3<T> n = normalize(a);
    const orient::vec3<T> p = any_perpendicular(n);
    const LD pe = fz::unit_error(p), pd = std::fabs(dot(fz::widen(p), fz::widen(n))) / static_cast<LD>(fz::eps<T>);
    FUZZ_CHECK(pe <= 3.0L && pd <= 3.0L, "%s: any_perpendicular(%g %g %g): unit error %Lg eps, dot %Lg eps", fz::type_name<T>(),
               d(n.x), d(n.y), d(n.z), pe, pd);
  }
}

}  // namespace

FUZZ_TARGET_BOTH_TYPES(run)
