// Fuzz target: Euler angles (euler.hpp): from_euler, to_mat3, to_euler, to_euler_decomposition and the
// continuity to_euler(q, order, previous) for all 24 conventions (and invalid orders built from raw
// bytes), plus parse_euler_order on raw strings.
#include <string_view>

#include "fuzz_support.hpp"

namespace {

using namespace orient;
using fz::d;
using fz::LD;

template <class T> void run(fz::input& in, std::uint8_t selector) {
  const T E = fz::eps<T>;
  // parse_euler_order on a raw string of 0..7 bytes: ok exactly for the 24 names, round trip.
  {
    char buf[8];
    const std::size_t len = selector % 8;
    for (std::size_t i = 0; i < len; ++i) buf[i] = static_cast<char>(in.byte());
    const std::string_view name(buf, len);
    const auto p = parse_euler_order(name);
    bool known = false;
    for (const euler_order& o : euler_orders) known = known || name == std::string_view(o.name());
    FUZZ_CHECK(p.ok() == known, "parse_euler_order(\"%.*s\") ok = %d", static_cast<int>(len), buf, static_cast<int>(p.ok()));
    if (p) FUZZ_CHECK(name == std::string_view(p.value.name()) && p.value.valid(), "parse round trip");
  }
  const std::uint8_t ob = in.byte();
  const bool invalid_order = (ob & 0xe0u) == 0xe0u;
  const euler_order order =
      invalid_order ? euler_order(in.byte(), in.byte(), in.byte(), static_cast<euler_frame>(in.byte())) : euler_orders[ob % 24];
  FUZZ_CHECK(order.index() <= 24 && (order.index() == 24) == !order.valid(), "euler_order index %zu", order.index());

  const euler<T> e{in.value<T>(), in.value<T>(), in.value<T>()};
  const euler<T> prev{in.value<T>(), in.value<T>(), in.value<T>()};
  const quat<T> q = in.unit_quat<T>();

  if (!order.valid()) {
    FUZZ_CHECK(fz::all_nan(from_euler(e, order)), "from_euler with an invalid order");
    const euler<T> a = to_euler(q, order);
    FUZZ_CHECK(std::isnan(a.a0) && std::isnan(a.a1) && std::isnan(a.a2), "to_euler with an invalid order");
    return;
  }
  // from_euler: finite angles below 2^51 -> unit (doc 1.3 eps measured; 3 eps: three sparse
  // products of sin/cos rounded to 1 ulp). From 2^51 on (a half angle's ulp >= 1/4 rad, so its sine
  // means nothing) and for non-finite angles the documented result is NaN (euler.hpp,
  // detail::half_angle_sincos).
  const quat<T> fe = from_euler(e, order);
  const LD amax =
      std::fmax(std::fabs(static_cast<LD>(e.a0)), std::fmax(std::fabs(static_cast<LD>(e.a1)), std::fabs(static_cast<LD>(e.a2))));
  const bool finite_angles = std::isfinite(e.a0) && std::isfinite(e.a1) && std::isfinite(e.a2);
  if (finite_angles && amax < 0x1p51L) {
    FUZZ_CHECK(fz::finite(fe) && fz::unit_error(fe) <= 3.0L, "%s %s: from_euler unit %Lg eps", fz::type_name<T>(), order.name(),
               fz::unit_error(fe));
    // to_mat3 equals to_mat3(from_euler) up to rounding: both a few eps per element when
    // the angles are moderate (sin/cos of large angles are exact either way, but the halving in
    // from_euler vs the full angle in to_mat3 differ by eps |a| of phase).
    const mat3<T> m = to_mat3(e, order), mq = to_mat3(fe);
    LD worst = 0;
    for (std::size_t i = 0; i < 9; ++i)
      worst = std::fmax(worst, std::fabs(static_cast<LD>(m.data()[i]) - static_cast<LD>(mq.data()[i])));
    FUZZ_CHECK(worst <= (8.0L + 4.0L * amax) * static_cast<LD>(E), "%s %s: to_mat3 vs to_mat3(from_euler) %Lg eps",
               fz::type_name<T>(), order.name(), worst / static_cast<LD>(E));
  } else {
    FUZZ_CHECK(fz::all_nan(fe), "%s: from_euler of a non-finite angle or one >= 2^51 is not NaN (%g %g %g)", fz::type_name<T>(),
               d(e.a0), d(e.a1), d(e.a2));
  }

  // to_euler of a unit q: canonical ranges, and the angles describe q: to_euler <= 3.4 eps,
  // from_euler <= 2.2 eps, q's own unit error: 8 eps.
  const euler_decomposition<T> x = to_euler_decomposition(q, order);
  const euler<T> a = x.angles;
  const T pi = pi_v<T>;
  FUZZ_CHECK(std::fabs(a.a0) <= pi && std::fabs(a.a2) <= pi, "%s %s: outer angles out of range %g %g", fz::type_name<T>(),
             order.name(), d(a.a0), d(a.a2));
  if (order.is_tait_bryan())
    FUZZ_CHECK(std::fabs(a.a1) <= pi / T(2), "%s %s: middle angle %g", fz::type_name<T>(), order.name(), d(a.a1));
  else
    FUZZ_CHECK(a.a1 >= T(0) && a.a1 <= pi, "%s %s: middle angle %g", fz::type_name<T>(), order.name(), d(a.a1));
  const LD err = fz::angle_error(from_euler(a, order), q);
  FUZZ_CHECK(err <= 8.0L, "%s %s: from_euler(to_euler(q)) off by %Lg eps (q %g %g %g %g)", fz::type_name<T>(), order.name(), err,
             d(q.w), d(q.x), d(q.y), d(q.z));
  // q and -q give identical angles (doc), except that an angle exactly at the branch cut may come
  // out as pi for one and -pi for the other (found: q = (-0, 1, 0, 0) in xyz gives a0 = pi, -q
  // gives -pi; atan2 of signed zeros). Both are in the documented closed range [-pi, pi].
  const euler<T> an = to_euler(-q, order);
  const auto same = [&](T u, T v) { return u == v || (std::fabs(u) == pi && v == -u); };
  FUZZ_CHECK(to_euler(q, order) == a && same(an.a0, a.a0) && an.a1 == a.a1 && same(an.a2, a.a2),
             "%s %s: to_euler(q) = (%.9g %.9g %.9g), to_euler(-q) = (%.9g %.9g %.9g), q = (%a %a %a %a)", fz::type_name<T>(),
             order.name(), d(a.a0), d(a.a1), d(a.a2), d(an.a0), d(an.a1), d(an.a2), d(q.w), d(q.x), d(q.y), d(q.z));
  FUZZ_CHECK(x.lock_distance >= T(0) && x.lock_distance <= pi / T(2) * (T(1) + E) && (x.coupling == 1 || x.coupling == -1),
             "%s: lock_distance %g coupling %d", fz::type_name<T>(), d(x.lock_distance), x.coupling);
  if (x.gimbal_lock)
    FUZZ_CHECK(a.a2 == T(0) && a.a0 == x.coupled_angle, "%s %s: at lock a2 = %g, a0 %g vs coupled %g", fz::type_name<T>(),
               order.name(), d(a.a2), d(a.a0), d(x.coupled_angle));

  // From the rotation matrix: to_euler(to_quat(m)) -- to_mat3 1.65 eps per element, to_quat
  // 1.5 eps, to_euler 3.4 eps, from_euler 2.2 eps: 12 eps.
  {
    const mat3<T> m = to_mat3(q);
    const LD em = fz::angle_error(from_euler(to_euler(m, order), order), q);
    FUZZ_CHECK(em <= 12.0L && to_euler_decomposition(m, order).angles == to_euler(m, order),
               "%s %s: to_euler(mat3) off by %Lg eps", fz::type_name<T>(), order.name(), em);
  }
  // A caller's lock tolerance in [0, pi/2]: lock reported exactly when lock_distance <= it (up to the
  // tangent's rounding), and snapping costs at most the tolerance in rotation (doc): 8 eps + tol.
  {
    const T tol = std::fabs(prev.a1);
    if (tol <= pi / T(2)) {
      const euler_decomposition<T> y = to_euler_decomposition(q, order, tol);
      const LD ey = fz::angle_error(from_euler(y.angles, order), q);
      FUZZ_CHECK(ey <= 8.0L + 2.0L * static_cast<LD>(tol) / static_cast<LD>(E),
                 "%s %s: lock tolerance %g: rotation off by %Lg eps", fz::type_name<T>(), order.name(), d(tol), ey);
      if (y.gimbal_lock)
        FUZZ_CHECK(y.angles.a2 == T(0), "%s %s: lock with a2 = %g", fz::type_name<T>(), order.name(), d(y.angles.a2));
    }
  }
  // wrap_angle (angles.hpp): in [-pi, pi], x itself for |x| <= pi, congruent to x mod 2 pi
  // (Cody-Waite, about one ulp of the result, plus |k| times the two-part 2 pi's residual
  // 2^-(2 digits) relative, for |x| < 2^20).
  {
    const T ax = e.a0;
    const T w = wrap_angle(ax);
    if (std::isfinite(ax)) {
      FUZZ_CHECK(std::fabs(w) <= pi && (std::fabs(ax) > pi || w == ax), "%s: wrap_angle(%g) = %g", fz::type_name<T>(), d(ax),
                 d(w));
      if (std::fabs(ax) < T(1048576)) {
        // Reference atan2l(sinl x, cosl x): libm's sinl/cosl reduce with a many-digit pi, unlike
        // x - k 2pi in long double, whose rounded 2pi is off by k * 3e-19 (found: x = -131071.8,
        // k = -20861, a false 12-eps report).
        const LD two_pi = 6.283185307179586476925286766559005768L;
        const LD k = std::nearbyint(static_cast<LD>(ax) / two_pi);
        const LD ref = std::atan2(std::sin(static_cast<LD>(ax)), std::cos(static_cast<LD>(ax)));
        LD diff = std::fabs(static_cast<LD>(w) - ref);
        diff = std::fmin(diff, std::fabs(diff - two_pi));  // +-pi are the same point
        FUZZ_CHECK(diff <= 4.0L * static_cast<LD>(E) * (1.0L + std::fabs(k) * static_cast<LD>(E)),
                   "%s: wrap_angle(%.17g) = %.17g off by %Lg", fz::type_name<T>(), d(ax), d(w), diff);
      }
    } else {
      FUZZ_CHECK(std::isnan(w), "%s: wrap_angle(%g) = %g", fz::type_name<T>(), d(ax), d(w));
    }
  }

  // Continuity extraction: finite previous with |angles| < 1e6 -> the result describes q to
  // (8 + 4 max|angle|) eps (doc: to_euler's + half an ulp of each returned angle's magnitude), and
  // each angle is within pi + 1/4 (the near-lock shift <= budget / lock_distance <= 1/4) of previous.
  const LD pmax = std::fmax(std::fabs(static_cast<LD>(prev.a0)),
                            std::fmax(std::fabs(static_cast<LD>(prev.a1)), std::fabs(static_cast<LD>(prev.a2))));
  const euler<T> c = to_euler(q, order, prev);
  if (std::isfinite(prev.a0) && std::isfinite(prev.a1) && std::isfinite(prev.a2) && pmax < 1e6L) {  // (fmax drops NaN)
    const LD cmax = std::fmax(std::fabs(static_cast<LD>(c.a0)),
                              std::fmax(std::fabs(static_cast<LD>(c.a1)), std::fabs(static_cast<LD>(c.a2))));
    const LD cerr = fz::angle_error(from_euler(c, order), q);
    FUZZ_CHECK(cerr <= 8.0L + 4.0L * cmax, "%s %s: continuity result (%g %g %g) from previous (%g %g %g) off by %Lg eps",
               fz::type_name<T>(), order.name(), d(c.a0), d(c.a1), d(c.a2), d(prev.a0), d(prev.a1), d(prev.a2), cerr);
    const LD lim = static_cast<LD>(pi) + 0.25L + 8.0L * static_cast<LD>(E) * (1.0L + pmax);
    for (std::size_t i = 0; i < 3; ++i)
      FUZZ_CHECK(std::fabs(static_cast<LD>(c[i]) - static_cast<LD>(prev[i])) <= lim,
                 "%s %s: continuity angle %zu moved %Lg from previous", fz::type_name<T>(), order.name(), i,
                 std::fabs(static_cast<LD>(c[i]) - static_cast<LD>(prev[i])));
  }
  if (std::isnan(prev.a0) || std::isnan(prev.a1) || std::isnan(prev.a2))
    FUZZ_CHECK(std::isnan(c.a0) || std::isnan(c.a1) || std::isnan(c.a2), "%s: NaN previous, finite result", fz::type_name<T>());
  // NaN or zero q -> NaN angles.
  const quat<T> bad = in.quat<T>();
  if (fz::any_nan(bad) || bad == quat<T>{}) {
    const euler<T> b = to_euler(bad, order);
    FUZZ_CHECK(std::isnan(b.a0) || std::isnan(b.a1) || std::isnan(b.a2), "%s %s: NaN or zero q gave finite angles",
               fz::type_name<T>(), order.name());
  }
}

}  // namespace

FUZZ_TARGET_BOTH_TYPES(run)
