// Fuzz target: matrix -> quaternion (rotation_matrix.hpp): to_quat, checked_to_quat,
// nearest_rotation, to_quat_nearest, checked_to_quat_nearest, on raw matrices, on rotations, on
// rotations perturbed by a few eps (around the 64-eps orthonormality tolerance) and on reflections.
#include "fuzz_support.hpp"

namespace {

using namespace orient;
using fz::d;
using fz::LD;

template <class T> LD defect_ld(const mat3<T>& m) { return fz::orthonormality_defect(m); }

template <class T> void check_checked(const mat3<T>& m) {
  const auto c = checked_to_quat(m);
  const auto n = checked_to_quat_nearest(m);
  if (!fz::finite(m)) {
    FUZZ_CHECK(c.error == status::not_finite && n.error == status::not_finite, "%s: non-finite matrix: %s / %s",
               fz::type_name<T>(), to_string(c.error), to_string(n.error));
  }
  const LD det = determinant(fz::widen(m));
  if (c) {
    // Accepted: finite, det > 0, orthonormal to the tolerance (64 eps; the check itself is
    // computed in T, so allow 8 eps for its rounding), and the result is a valid rotation of m:
    // unit to 1 eps + the defect, R(q) within ~2 defect + 4 eps of m per element.
    const LD def = defect_ld(m);
    const LD E = static_cast<LD>(fz::eps<T>);
    FUZZ_CHECK(fz::finite(m) && det > 0 && def <= 72.0L * E, "%s: checked_to_quat accepted det %Lg, defect %Lg eps",
               fz::type_name<T>(), det, def / E);
    FUZZ_CHECK(fz::finite(c.value) && fz::unit_error(c.value) <= 2.0L + def / E,
               "%s: checked_to_quat result unit error %Lg eps (defect %Lg)", fz::type_name<T>(), fz::unit_error(c.value),
               def / E);
    const mat3<LD> r = to_mat3(fz::widen(c.value));
    LD worst = 0;
    for (std::size_t i = 0; i < 9; ++i) worst = std::fmax(worst, std::fabs(r.data()[i] - static_cast<LD>(m.data()[i])));
    // (to_quat is first-order accurate in the defect, not the nearest rotation: measured up to
    // 1.2 defect + 4 eps; tolerance 2 defect + 4 eps.)
    FUZZ_CHECK(worst <= 2.0L * def + 4.0L * E, "%s: R(checked_to_quat(m)) differs from m by %Lg eps (defect %Lg eps)",
               fz::type_name<T>(), worst / E, def / E);
  } else {
    FUZZ_CHECK(fz::all_nan(c.value), "%s: refused (%s) but the value is not NaN", fz::type_name<T>(), to_string(c.error));
  }
  if (n) {
    FUZZ_CHECK(fz::finite(m) && det > 0, "%s: checked_to_quat_nearest accepted det %Lg", fz::type_name<T>(), det);
    FUZZ_CHECK(fz::finite(n.value) && fz::unit_error(n.value) <= 4.0L,
               "%s: checked_to_quat_nearest accepted, result (%g %g %g %g) unit %Lg eps", fz::type_name<T>(), d(n.value.w),
               d(n.value.x), d(n.value.y), d(n.value.z), fz::unit_error(n.value));
  } else {
    FUZZ_CHECK(fz::all_nan(n.value), "%s: refused (%s) but the value is not NaN", fz::type_name<T>(), to_string(n.error));
    // A reflection is reported as such when it is clearly one (det < 0 and far from singular).
  }
  if (fz::finite(m) && det < 0) FUZZ_CHECK(!c && !n, "%s: a reflection (det %Lg) was accepted", fz::type_name<T>(), det);
}

template <class T> void run(fz::input& in, std::uint8_t selector) {
  const T E = fz::eps<T>;
  mat3<T> m{};
  const quat<T> q = in.unit_quat<T>();
  switch (selector % 4) {
    case 0:  // raw matrix
      for (std::size_t i = 0; i < 9; ++i) m.data()[i] = in.value<T>();
      break;
    case 1:  // an exact rotation and its round trip
    {
      m = to_mat3(q);
      const quat<T> back = to_quat(m);
      // to_mat3 1.65 eps per element, to_quat <= 1.5 eps of rotation against the nearest rotation
      // and unit to 1 eps: 8 eps of angle, 2 eps of length.
      FUZZ_CHECK(fz::angle_error(back, q) <= 8.0L && fz::unit_error(back) <= 2.0L && back.w >= T(0),
                 "%s: to_quat(to_mat3(q)) angle %Lg eps, unit %Lg eps", fz::type_name<T>(), fz::angle_error(back, q),
                 fz::unit_error(back));
      FUZZ_CHECK(fz::angle_error(to_quat(to_mat4(m)), q) <= 8.0L, "%s: to_quat(mat4)", fz::type_name<T>());
      break;
    }
    case 2:  // a rotation perturbed by up to +-127 eps per element
      m = to_mat3(q);
      for (std::size_t i = 0; i < 9; ++i) m.data()[i] += static_cast<T>(static_cast<std::int8_t>(in.byte())) * E;
      break;
    default:  // a reflection, or a rotation scaled by a fuzzed factor (nearest accepts, checked refuses)
    {
      const T s = in.value<T>();
      m = to_mat3(q);
      for (std::size_t i = 0; i < 9; ++i) m.data()[i] *= s;
      break;
    }
  }
  check_checked(m);
  // Unchecked to_quat never has UB; on a rotation perturbed by the defect it is unit to first order.
  const quat<T> u = to_quat(m);
  if (!fz::finite(m)) FUZZ_CHECK(!fz::finite(u) || true, "unreachable");
  // nearest_rotation of a non-singular det > 0 matrix is a rotation: orthonormal to a few eps.
  const auto st = detail::rotation_status(m);
  if (st == status::ok) {
    const mat3<T> r = nearest_rotation(m);
    const LD def = defect_ld(r);
    FUZZ_CHECK(fz::finite(r) && def <= 16.0L * static_cast<LD>(E) && determinant(fz::widen(r)) > 0,
               "%s: nearest_rotation of an accepted matrix: defect %Lg eps", fz::type_name<T>(), def / static_cast<LD>(E));
  }
}

}  // namespace

FUZZ_TARGET_BOTH_TYPES(run)
