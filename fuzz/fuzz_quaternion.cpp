// Fuzz target: quaternion algebra (quaternion.hpp): normalize, checked_normalize, conjugate,
// inverse, canonical, the Hamilton product, angle_between and same_rotation, on raw and unit input.
#include "fuzz_support.hpp"

namespace {

using namespace orient;
using fz::d;
using fz::LD;

template <class T> bool is_zero(const quat<T>& q) { return q.w == T(0) && q.x == T(0) && q.y == T(0) && q.z == T(0); }

template <class T> void check_normalize(const quat<T>& q) {
  const auto c = checked_normalize(q);
  const quat<T> n = normalize(q);
  if (!fz::finite(q)) {
    // Contract: not_finite, and a NaN-filled value that cannot pass for a rotation.
    FUZZ_CHECK(c.error == status::not_finite && fz::all_nan(c.value), "%s: status %s", fz::type_name<T>(), to_string(c.error));
    FUZZ_CHECK(fz::any_nan(n), "%s: normalize of a non-finite q is finite (%g %g %g %g)", fz::type_name<T>(), d(n.w), d(n.x),
               d(n.y), d(n.z));
    return;
  }
  if (is_zero(q)) {
    FUZZ_CHECK(c.error == status::zero_norm && fz::all_nan(c.value), "%s: status %s", fz::type_name<T>(), to_string(c.error));
    FUZZ_CHECK(fz::all_nan(n), "%s: normalize(0) is not NaN", fz::type_name<T>());  // documented: 0 * inf
    return;
  }
  // Every other finite q is accepted (scaled first when |q|^2 over- or underflows).
  FUZZ_CHECK(c.ok() && fz::finite(c.value), "%s: checked_normalize refused finite non-zero q (%g %g %g %g): %s",
             fz::type_name<T>(), d(q.w), d(q.x), d(q.y), d(q.z), to_string(c.error));
  // A-priori bound (u = eps/2): |q|^2 carries <= 4u (4 squares, 3 sums), its sqrt 2u + u, the
  // reciprocal u, each product u: 5u; the pre-scaling q / m adds u: |r| - 1 <= 6u = 3 eps. The
  // direction moves by the per-component roundings only (<= 2u each): angle <= 2 eps. (The doc's
  // 1.5 eps is a measured value; this is the guaranteed one.)
  const LD ue = fz::unit_error(c.value), ae = fz::angle_error(c.value, q);
  FUZZ_CHECK(ue <= 3.0L && ae <= 2.0L, "%s: checked_normalize(%g %g %g %g) unit error %Lg eps, angle %Lg eps", fz::type_name<T>(),
             d(q.w), d(q.x), d(q.y), d(q.z), ue, ae);
  const T n2 = norm_squared(q);
  if (std::isfinite(n2) && n2 >= std::numeric_limits<T>::min()) {
    // Same path, so bit-identical.
    FUZZ_CHECK(n == c.value, "%s: normalize and checked_normalize differ in range", fz::type_name<T>());
  }
}

template <class T> void run(fz::input& in, std::uint8_t /*selector*/) {
  const quat<T> q = in.quat<T>(), p = in.quat<T>();
  check_normalize(q);

  // Exact operations.
  const quat<T> cq = conjugate(q);
  if (fz::finite(q))
    FUZZ_CHECK(cq.w == q.w && cq.x == -q.x && cq.y == -q.y && cq.z == -q.z && conjugate(cq) == q, "conjugate is not exact");
  const quat<T> k = canonical(q);
  if (fz::finite(q) && !is_zero(q)) {
    FUZZ_CHECK(k == q || k == -q, "canonical is not +-q");
    const T lead = k.w != T(0) ? k.w : (k.x != T(0) ? k.x : (k.y != T(0) ? k.y : k.z));
    FUZZ_CHECK(lead > T(0), "canonical(q) has a non-positive leading component %g", d(lead));
    FUZZ_CHECK(canonical(-q) == k, "canonical(-q) != canonical(q)");
  }

  // inverse: q^-1 q = 1 where |q|^2 and 1/|q|^2 are comfortably inside T's range. Each component
  // of the product is a 4-term sum of terms a_i b_j / |q|^2 bounded by 1 in sum: <= 8 eps.
  const T n2 = norm_squared(q);
  if (fz::finite(q) && n2 >= std::numeric_limits<T>::min() / fz::eps<T> && n2 <= std::numeric_limits<T>::max() * fz::eps<T>) {
    const quat<T> e = inverse(q) * q;
    const T tol = T(8) * fz::eps<T>;
    FUZZ_CHECK(std::fabs(e.w - T(1)) <= tol && std::fabs(e.x) <= tol && std::fabs(e.y) <= tol && std::fabs(e.z) <= tol,
               "%s: inverse(q) q = (%g %g %g %g)", fz::type_name<T>(), d(e.w), d(e.x), d(e.y), d(e.z));
  }

  // Unit inputs.
  const auto cqn = checked_normalize(q), cpn = checked_normalize(p);
  if (cqn && cpn) {
    const quat<T> a = cqn.value, b = cpn.value;
    // Product of unit quaternions: each component's error <= 4u sum |a_i b_j| <= 2 eps, so the
    // error vector is <= 4 eps; with both inputs unit to 3 eps the product is unit to 10 eps.
    const quat<T> ab = a * b;
    const LD ue = fz::unit_error(ab), ae = fz::angle_error(ab, fz::widen(a) * fz::widen(b));
    FUZZ_CHECK(ue <= 10.0L && ae <= 4.0L, "%s: product unit error %Lg eps, angle %Lg eps", fz::type_name<T>(), ue, ae);

    // angle_between: in [0, pi], exact zero for q vs +-q, <= 4 eps relative (doc, 1e-8 .. pi) --
    // here 4 eps relative plus half an ulp of pi absolute for the final rounding near pi.
    const T ang = angle_between(a, b);
    const LD ref = angle_between(fz::widen(a), fz::widen(b));
    // Not clamped to pi: for inputs unit only to a few eps, |a - b'| may exceed |a + b'| by that much
    // at 180 degrees, and 4 atan2 then lands a few ulps above pi -- inside the 4-eps relative bound.
    FUZZ_CHECK(ang >= T(0) && ang <= pi_v<T> * (T(1) + T(4) * fz::eps<T>), "%s: angle_between out of [0, pi]: %.17g",
               fz::type_name<T>(), d(ang));
    if (ref >= 1e-8L) {
      const LD err = std::fabs(static_cast<LD>(ang) - ref);
      FUZZ_CHECK(err <= 4.0L * static_cast<LD>(fz::eps<T>) * ref, "%s: angle_between error %Lg eps relative (angle %Lg)",
                 fz::type_name<T>(), err / ref / static_cast<LD>(fz::eps<T>), ref);
    }
    FUZZ_CHECK(angle_between(a, a) == T(0) && angle_between(a, -a) == T(0), "angle_between(q, +-q) != 0");
    FUZZ_CHECK(same_rotation(a, -a) && same_rotation(b, b), "same_rotation(q, -q) is false");
  }

  // NaN or infinity in -> NaN out for the angle. A zero quaternion is no rotation either: it
  // must not compare as "the same rotation" as anything.
  if (!fz::finite(q) || !fz::finite(p) || is_zero(q) || is_zero(p)) {
    const T ang = angle_between(q, p);
    FUZZ_CHECK(std::isnan(ang), "%s: angle_between of a non-finite or zero input is %g", fz::type_name<T>(), d(ang));
    FUZZ_CHECK(!same_rotation(q, p), "same_rotation accepted a non-finite or zero input");
  }
  if (fz::any_nan(q) || fz::any_nan(p)) FUZZ_CHECK(fz::any_nan(q * p), "NaN in the product's input, none out");
}

}  // namespace

FUZZ_TARGET_BOTH_TYPES(run)
