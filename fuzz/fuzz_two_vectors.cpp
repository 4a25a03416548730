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

  // any_perpendicular of n = normalize(a) (unit to ~1.4 eps). Bounds derived in two_vectors.hpp,
  // u = eps / 2, against long double (exact for float products, 2^-11 eps for double ones):
  // - perpendicular: p . n = 0 is an identity of the formula, so only its three roundings remain:
  //   |p . n| <= u (|x| |z| + 3 |x| y^2 / (1 + |z|)) + O(u^2) <= 0.578 eps (z = 0, x = 1 / sqrt 3).
  //   Checked at 0.6 eps. (Duff's original form failed a 3-eps bound here at 3.03 eps:
  //   repro-perp-cancellation, n = (1, -5.9e-4, 4.9e-6) in double.)
  // - length: |p|^2 = |n|^2 + (|n|^2 - 1) y^2 k^2 (k = 1 / (1 + |z|)) exactly, which the check
  //   takes from long double, plus rounding u (p.x |z| + 4 p.x y^2 k + 3 p.y^2) <= 2 eps.
  if (std::isfinite(dot(a, a)) && dot(a, a) >= L::min()) {
    const orient::vec3<T> n = normalize(a);
    const orient::vec3<T> p = any_perpendicular(n);
    const orient::vec3<LD> nl = fz::widen(n);
    const LD n2 = dot(nl, nl), k = 1.0L / (1.0L + std::fabs(nl.z));
    const LD predicted = std::sqrt(n2 + (n2 - 1.0L) * nl.y * nl.y * k * k);
    const LD pe = std::fabs(std::sqrt(norm2_ld(p)) - predicted) / static_cast<LD>(fz::eps<T>);
    const LD pd = std::fabs(dot(fz::widen(p), nl)) / static_cast<LD>(fz::eps<T>);
    FUZZ_CHECK(pe <= 2.0L && pd <= 0.6L,
               "%s: any_perpendicular(%a %a %a) = (%a %a %a): length error %Lg eps (|n| - 1 = %Lg eps), dot %Lg eps",
               fz::type_name<T>(), d(n.x), d(n.y), d(n.z), d(p.x), d(p.y), d(p.z), pe,
               (std::sqrt(n2) - 1.0L) / static_cast<LD>(fz::eps<T>), pd);
  }
}

}  // namespace

FUZZ_TARGET_BOTH_TYPES(run)
