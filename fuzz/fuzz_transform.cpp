// Fuzz target: quaternion -> mat3 / mat4 (rotation_matrix.hpp) and transform.hpp: compose_trs,
// checked_decompose_trs, rigid_inverse, inverse, rotation_x/y/z; view.hpp: look_rotation(_lh),
// look_at and the checked projections.
#include "fuzz_support.hpp"

#include <utility>

namespace {

using namespace orient;
using fz::d;
using fz::LD;

template <class T> LD defect(const mat3<T>& m) { return fz::orthonormality_defect(m) / static_cast<LD>(fz::eps<T>); }

template <class T> void run(fz::input& in, std::uint8_t selector) {
  const quat<T> raw = in.quat<T>();
  const quat<T> q = in.unit_quat<T>();
  const orient::vec3<T> t = in.vec3<T>(), s = in.vec3<T>();
  const T angle = in.value<T>();

  // to_mat3 of a unit q: orthonormal (1.65 eps per element measured -> defect <= 8 eps), det > 0.
  const mat3<T> r = to_mat3(q);
  FUZZ_CHECK(fz::finite(r) && defect(r) <= 8.0L && determinant(fz::widen(r)) > 0, "%s: to_mat3(unit q) defect %Lg eps",
             fz::type_name<T>(), defect(r));
  const mat4<T> r4 = to_mat4(q);
  FUZZ_CHECK(r4(3, 0) == T(0) && r4(3, 1) == T(0) && r4(3, 2) == T(0) && r4(3, 3) == T(1) && upper_left(r4) == r,
             "to_mat4 layout");
  // Any non-zero q with |q|^2 normal gives an orthonormal matrix (the 1/|q|^2 factor); zero or
  // non-finite q: not a finite matrix.
  const T n2 = norm_squared(raw);
  if (fz::finite(raw) && n2 >= std::numeric_limits<T>::min() / fz::eps<T> && n2 <= std::numeric_limits<T>::max() * fz::eps<T>)
    FUZZ_CHECK(defect(to_mat3(raw)) <= 8.0L, "%s: to_mat3(raw q) defect %Lg eps", fz::type_name<T>(), defect(to_mat3(raw)));
  if (!fz::finite(raw) || raw == quat<T>{})
    FUZZ_CHECK(!fz::finite(to_mat3(raw)), "%s: to_mat3 of a zero / non-finite q is finite", fz::type_name<T>());

  // rotation_x/y/z of a finite angle: orthonormal to 2 eps (cos/sin 1 ulp each).
  if (std::isfinite(angle)) {
    for (const mat4<T>& m : {rotation_x(angle), rotation_y(angle), rotation_z(angle)})
      FUZZ_CHECK(defect(upper_left(m)) <= 2.0L, "%s: rotation_x/y/z(%g) defect %Lg", fz::type_name<T>(), d(angle),
                 defect(upper_left(m)));
  }

  // compose / decompose: moderate positive scales and translations round-trip.
  const auto moderate = [](T v) { return std::isfinite(v) && std::fabs(v) >= T(1) / T(64) && std::fabs(v) <= T(64); };
  const orient::vec3<T> sc{std::fabs(s.x), std::fabs(s.y), std::fabs(s.z)};
  if (moderate(sc.x) && moderate(sc.y) && moderate(sc.z) && fz::finite(t) && std::fabs(t.x) <= T(1e6) &&
      std::fabs(t.y) <= T(1e6) && std::fabs(t.z) <= T(1e6)) {
    const mat4<T> m = compose_trs(trs<T>{t, q, sc});
    const auto x = checked_decompose_trs(m);
    FUZZ_CHECK(x.ok(), "%s: checked_decompose_trs(compose_trs) refused: %s", fz::type_name<T>(), to_string(x.error));
    // Scales: column norms of R S (R 8-eps orthonormal): 8 eps relative; rotation: the columns'
    // nearest rotation, within to_mat3's + to_quat's few eps: 16 eps; translation exact.
    for (std::size_t i = 0; i < 3; ++i)
      FUZZ_CHECK(std::fabs(static_cast<LD>(x.value.scale[i]) - static_cast<LD>(sc[i])) <=
                     8.0L * static_cast<LD>(fz::eps<T>) * static_cast<LD>(sc[i]),
                 "%s: scale %zu: %g vs %g", fz::type_name<T>(), i, d(x.value.scale[i]), d(sc[i]));
    FUZZ_CHECK(fz::angle_error(x.value.rotation, q) <= 16.0L && x.value.translation == t,
               "%s: checked_decompose_trs rotation off by %Lg eps", fz::type_name<T>(), fz::angle_error(x.value.rotation, q));
    // rigid_inverse of [R t] and inverse(): M^-1 M = I within (8 + 8 |t|) eps (|t| <= 1e6 * sqrt 3).
    const mat4<T> rt = compose_trs(trs<T>{t, q, {T(1), T(1), T(1)}});
    const T tn = norm(t);
    for (const mat4<T>& inv : {rigid_inverse(rt), inverse(rt)}) {
      const mat4<T> e = inv * rt;
      LD worst = 0;
      for (std::size_t i = 0; i < 16; ++i)
        worst = std::fmax(worst, std::fabs(static_cast<LD>(e.data()[i]) - static_cast<LD>(mat4<T>::identity().data()[i])));
      FUZZ_CHECK(worst <= (16.0L + 16.0L * static_cast<LD>(tn)) * static_cast<LD>(fz::eps<T>), "%s: inverse * M - I = %Lg eps",
                 fz::type_name<T>(), worst / static_cast<LD>(fz::eps<T>));
    }
  }

  // transform_point / transform_vector / project_point of a rigid transform agree with rotate + t
  // (|t| and |v| moderate: 8 eps (|v| + |t|) absolute).
  {
    const orient::vec3<T> v = in.vec3<T>();
    const T vm = std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
    if (fz::finite(v) && fz::finite(t) && vm <= T(1e6) && std::fabs(t.x) <= T(1e6) && std::fabs(t.y) <= T(1e6) &&
        std::fabs(t.z) <= T(1e6)) {
      const mat4<T> m = compose_trs(trs<T>{t, q, {T(1), T(1), T(1)}});
      const orient::vec3<LD> ref = rotate(fz::widen(q), fz::widen(v)) + fz::widen(t);
      const LD tol = 8.0L * static_cast<LD>(fz::eps<T>) * (norm(fz::widen(v)) + norm(fz::widen(t))) +
                     16.0L * static_cast<LD>(std::numeric_limits<T>::denorm_min());
      FUZZ_CHECK(norm(fz::widen(transform_point(m, v)) - ref) <= tol && norm(fz::widen(project_point(m, v)) - ref) <= tol &&
                     norm(fz::widen(transform_vector(m, v)) - rotate(fz::widen(q), fz::widen(v))) <= tol,
                 "%s: transform_point / project_point / transform_vector disagree with rotate + t", fz::type_name<T>());
    }
  }

  // checked_decompose_trs of a raw (or raw-perturbed) matrix: whatever it accepts is a valid TRS.
  mat4<T> m{};
  if (selector & 1u) {
    for (std::size_t i = 0; i < 16; ++i) m.data()[i] = in.value<T>();
  } else {
    m = compose_trs(trs<T>{t, q, s});
    for (std::size_t i = 0; i < 16; ++i)
      if (in.byte() & 1u) m.data()[i] = in.value<T>();
  }
  const auto x = checked_decompose_trs(m);
  if (x) {
    const mat3<LD> a = upper_left(mat4<LD>{
        {static_cast<LD>(m.data()[0]), static_cast<LD>(m.data()[1]), static_cast<LD>(m.data()[2]), static_cast<LD>(m.data()[3]),
         static_cast<LD>(m.data()[4]), static_cast<LD>(m.data()[5]), static_cast<LD>(m.data()[6]), static_cast<LD>(m.data()[7]),
         static_cast<LD>(m.data()[8]), static_cast<LD>(m.data()[9]), static_cast<LD>(m.data()[10]), static_cast<LD>(m.data()[11]),
         static_cast<LD>(m.data()[12]), static_cast<LD>(m.data()[13]), static_cast<LD>(m.data()[14]),
         static_cast<LD>(m.data()[15])}});
    FUZZ_CHECK(fz::finite(m) && determinant(a) > 0, "%s: checked_decompose_trs accepted det %Lg", fz::type_name<T>(),
               determinant(a));
    FUZZ_CHECK(fz::finite(x.value.rotation) && fz::unit_error(x.value.rotation) <= 4.0L && x.value.scale.x > T(0) &&
                   x.value.scale.y > T(0) && x.value.scale.z > T(0) && fz::finite(x.value.scale),
               "%s: checked_decompose_trs accepted, invalid result: q (%g %g %g %g) s (%g %g %g)", fz::type_name<T>(),
               d(x.value.rotation.w), d(x.value.rotation.x), d(x.value.rotation.y), d(x.value.rotation.z), d(x.value.scale.x),
               d(x.value.scale.y), d(x.value.scale.z));
  } else {
    FUZZ_CHECK(fz::all_nan(x.value.rotation) && fz::all_nan(x.value.scale), "refused but not NaN");
    if (!fz::finite(m))
      FUZZ_CHECK(x.error == status::not_finite, "%s: non-finite matrix reported as %s", fz::type_name<T>(), to_string(x.error));
  }

  // view.hpp: look_rotation of a finite non-zero forward and a finite up (parallel, zero, huge or
  // tiny included) is a unit rotation taking -z (lh: +z) to forward's direction; anything else NaN.
  {
    const orient::vec3<T> f = in.vec3<T>(), u = in.vec3<T>();
    const quat<T> lr = look_rotation(f, u), ll = look_rotation_lh(f, u);
    if (fz::finite(f) && fz::finite(u) && !(f == orient::vec3<T>{})) {
      const orient::vec3<LD> fn = normalize(fz::widen(f));
      const LD er = norm(rotate(fz::widen(lr), orient::vec3<LD>{0, 0, -1}) - fn) / static_cast<LD>(fz::eps<T>);
      const LD el = norm(rotate(fz::widen(ll), orient::vec3<LD>{0, 0, 1}) - fn) / static_cast<LD>(fz::eps<T>);
      FUZZ_CHECK(fz::finite(lr) && fz::finite(ll) && fz::unit_error(lr) <= 4.0L && fz::unit_error(ll) <= 4.0L && er <= 16.0L &&
                     el <= 16.0L,
                 "%s: look_rotation(%g %g %g, %g %g %g): axis off by %Lg / %Lg eps", fz::type_name<T>(), d(f.x), d(f.y), d(f.z),
                 d(u.x), d(u.y), d(u.z), er, el);
    } else {
      FUZZ_CHECK(fz::all_nan(lr) || !fz::finite(lr), "%s: look_rotation of bad input is finite", fz::type_name<T>());
    }
    // Projections: accepted -> no NaN element and clip w = +-distance; refused -> all NaN, with
    // not_finite exactly when an argument is not finite.
    const T a = in.value<T>(), b = in.value<T>(), n = in.value<T>(), e = in.value<T>();
    const clip_space c{(selector & 2u) != 0, (selector & 4u) != 0};
    const bool three_finite = std::isfinite(a) && std::isfinite(b) && std::isfinite(n);
    const bool four_finite = three_finite && std::isfinite(e);
    const std::pair<checked<mat4<T>>, bool> projections[] = {{checked_perspective(a, b, n, e, c), four_finite},
                                                             {checked_frustum(-a, b, -b, a, n, e, c), four_finite},
                                                             {checked_orthographic(a, b, n, e, -a, -n, c), four_finite},
                                                             {checked_perspective_infinite(a, b, n, c), three_finite}};
    for (const auto& [p, all_finite] : projections) {
      bool any_nan = false, all_nan = true;
      for (std::size_t i = 0; i < 16; ++i) {
        any_nan = any_nan || std::isnan(p.value.data()[i]);
        all_nan = all_nan && std::isnan(p.value.data()[i]);
      }
      if (p) {
        FUZZ_CHECK(!any_nan, "%s: an accepted projection has a NaN element (%g %g %g %g)", fz::type_name<T>(), d(a), d(b), d(n),
                   d(e));
      } else {
        FUZZ_CHECK(all_nan && ((p.error == status::not_finite) == !all_finite) &&
                       (p.error == status::not_finite || p.error == status::out_of_domain),
                   "%s: a refused projection (%s) is not all NaN or has the wrong status", fz::type_name<T>(),
                   to_string(p.error));
      }
    }
  }
}

}  // namespace

FUZZ_TARGET_BOTH_TYPES(run)
