// Accuracy measurement shared by the accuracy-contract tests (tests/accuracy_*.cpp) and the
// accuracy-table tool (tools/accuracy/): the named input sets, the 113-bit reference answer of
// every case, and the error metrics in units of the tested type's eps.
//
// One logic for both consumers, so that the table in docs/accuracy.md and the asserted bounds can
// never disagree about what "error" means. A "case" holds the T-valued input exactly as the
// function under test receives it plus the reference answer computed once from that (rounded)
// input, so the error of orient, GLM and Eigen is measured against the same thing.
//
// Error definitions (all divided by eps of T):
//   rotation error   the rotation angle between the result and the reference (ref::rotation_angle,
//                    which normalises both, so a non-unit result is judged as the rotation it
//                    represents; its length is judged separately by unit_error).
//   unit error       | |q| - 1 |.
//   element error    max_ij |M_ij - E_ij| (for unit-scale matrices, absolute = relative).
//   relative error   |r - e| / |e| for vectors and scalars.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <orient/orient.hpp>

#include "mp.hpp"
#include "random.hpp"

namespace ref {

// ---- statistics ---------------------------------------------------------------------------------

/// Collects errors (in eps) and reports the worst and the median. A NaN error counts as +infinity,
/// so a NaN result can never hide inside a "worst" that compares false.
class error_stats {
 public:
  void add(double e) {
    if (orient::detail::is_nan(e)) e = std::numeric_limits<double>::infinity();
    errors_.push_back(e);
  }
  std::size_t count() const { return errors_.size(); }
  double worst() const { return errors_.empty() ? 0.0 : *std::max_element(errors_.begin(), errors_.end()); }
  double median() const {
    if (errors_.empty()) return 0.0;
    std::vector<double> v = errors_;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
  }

 private:
  std::vector<double> errors_;
};

/// A named list of cases; the name says what kind of input it is, for test messages and the table.
template <class Case> struct case_set {
  std::string name;
  std::vector<Case> cases;
};

// ---- more exact reference functions (113-bit) ---------------------------------------------------

template <class T> inline real eps_of() { return real(std::numeric_limits<T>::epsilon()); }

inline vec3 mul(const mat3& a, const vec3& v) {
  return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z, a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
          a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}

/// The exact exponential map: the unit quaternion of the rotation vector r.
inline quat exp_rotation_vector(const vec3& r) {
  const real a = norm(r);
  if (a == 0) return {real(1), real(0), real(0), real(0)};
  const real k = sin(a / 2) / a;
  return {cos(a / 2), k * r.x, k * r.y, k * r.z};
}

/// The exact rotation vector (angle in [0, pi]) of the rotation q / |q|, canonicalised to w >= 0.
inline vec3 rotation_vector(const quat& q) {
  quat u = normalize(q);
  if (u.w < 0) u = -u;
  const vec3 v{u.x, u.y, u.z};
  const real vn = norm(v);
  if (vn == 0) return {real(0), real(0), real(0)};
  return (2 * atan2(vn, u.w) / vn) * v;
}

/// The exact principal power q^t = |q|^t (cos(t phi), sin(t phi) n), q = |q| (cos phi, sin phi n),
/// phi in [0, pi] (not canonicalised, like orient::pow).
inline quat principal_pow(const quat& q, const real& t) {
  const real qn = norm(q);
  const vec3 v{q.x, q.y, q.z};
  const real vn = norm(v);
  const real phi = atan2(vn, q.w);
  const real scale = pow(qn, t);
  if (vn == 0) return {scale * cos(t * phi), real(0), real(0), real(0)};
  const real k = scale * sin(t * phi) / vn;
  return {scale * cos(t * phi), k * v.x, k * v.y, k * v.z};
}

/// The exact principal logarithm (ln|q|, (atan2(|v|, w) / |v|) v) of a q with v != 0.
inline quat principal_log(const quat& q) {
  const vec3 v{q.x, q.y, q.z};
  const real vn = norm(v);
  const real k = atan2(vn, q.w) / vn;
  return {log(norm(q)), k * v.x, k * v.y, k * v.z};
}

inline real max_abs_diff(const mat3& a, const mat3& b) {
  real worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) worst = std::max(worst, real(abs(a.m[i][j] - b.m[i][j])));
  return worst;
}

inline real max_abs_diff(const quat& a, const quat& b) {
  return std::max(std::max(real(abs(a.w - b.w)), real(abs(a.x - b.x))), std::max(real(abs(a.y - b.y)), real(abs(a.z - b.z))));
}

/// An error in eps of T, +infinity for a non-finite result (so it fails every bound).
template <class T> inline double eps_error(const real& error) {
  if (!mp::isfinite(error)) return std::numeric_limits<double>::infinity();
  return in_eps<T>(error);
}

template <class T> inline bool finite(const orient::quat<T>& q) {
  return orient::detail::is_finite(q.w) && orient::detail::is_finite(q.x) && orient::detail::is_finite(q.y) &&
         orient::detail::is_finite(q.z);
}
template <class T> inline bool finite(const orient::vec3<T>& v) {
  return orient::detail::is_finite(v.x) && orient::detail::is_finite(v.y) && orient::detail::is_finite(v.z);
}

// ---- error metrics --------------------------------------------------------------------------------

/// | |q| - 1 | in eps of T.
template <class T> inline double unit_error(const orient::quat<T>& q) {
  if (!finite(q)) return std::numeric_limits<double>::infinity();
  return eps_error<T>(unit_defect(from(q)));
}

/// Rotation angle between the rotation q represents and the exact rotation `expected`, in eps of T.
template <class T> inline double rotation_error(const orient::quat<T>& q, const quat& expected) {
  if (!finite(q) || (q.w == T(0) && q.x == T(0) && q.y == T(0) && q.z == T(0))) return std::numeric_limits<double>::infinity();
  return eps_error<T>(rotation_angle(from(q), expected));
}

/// |r - e| / |e| in eps of T (e != 0).
template <class T> inline double relative_error(const orient::vec3<T>& r, const vec3& e) {
  if (!finite(r)) return std::numeric_limits<double>::infinity();
  return eps_error<T>(norm(from(r) - e) / norm(e));
}

/// max_ij |M_ij - E_ij| in eps of T.
template <class T> inline double element_error(const orient::mat3<T>& m, const mat3& e) {
  for (std::size_t i = 0; i < 9; ++i)
    if (!orient::detail::is_finite(m.elements[i])) return std::numeric_limits<double>::infinity();
  return eps_error<T>(max_abs_diff(from(m), e));
}

// ---- cases: one struct per function, with its reference and its metric ---------------------------

/// to_quat(mat3): reference = the quaternion of the nearest rotation to the GIVEN (rounded) matrix.
template <class T> struct to_quat_case {
  orient::mat3<T> m;
  quat expected;
  static to_quat_case make(const orient::mat3<T>& m) { return {m, to_quat(nearest_rotation(from(m)))}; }
  double error(const orient::quat<T>& q) const { return rotation_error(q, expected); }
};

/// to_mat3(q): reference = the exact rotation matrix of q / |q|.
template <class T> struct to_mat3_case {
  orient::quat<T> q;
  mat3 expected;
  static to_mat3_case make(const orient::quat<T>& q) { return {q, to_mat3(from(q))}; }
  double error(const orient::mat3<T>& m) const { return element_error(m, expected); }
};

/// rotate(q, v): reference = the exact rotation of v by q / |q|; error relative to |v|.
template <class T> struct rotate_case {
  orient::quat<T> q;
  orient::vec3<T> v;
  vec3 expected;
  real v_norm;
  static rotate_case make(const orient::quat<T>& q, const orient::vec3<T>& v) {
    return {q, v, rotate(from(q), from(v)), norm(from(v))};
  }
  double error(const orient::vec3<T>& r) const {
    if (!finite(r)) return std::numeric_limits<double>::infinity();
    return eps_error<T>(norm(from(r) - expected) / v_norm);
  }
};

/// from_two_vectors(a, b) for unit a, b: residual |R(q) a - b| with R(q) evaluated exactly from the
/// returned q (as the rotation q / |q|); q's length is judged by unit_error.
template <class T> struct two_vectors_case {
  orient::vec3<T> a, b;
  static two_vectors_case make(const orient::vec3<T>& a, const orient::vec3<T>& b) { return {a, b}; }
  double residual(const orient::quat<T>& q) const {
    if (!finite(q) || (q.w == T(0) && q.x == T(0) && q.y == T(0) && q.z == T(0))) return std::numeric_limits<double>::infinity();
    return eps_error<T>(norm(rotate(from(q), from(a)) - from(b)));
  }
};

/// to_rotation_vector(q): reference = the exact canonical rotation vector of q / |q|. At w == 0
/// (exactly 180 degrees) both r and -r are correct, and the smaller error counts.
template <class T> struct to_rotation_vector_case {
  orient::quat<T> q;
  vec3 expected;
  static to_rotation_vector_case make(const orient::quat<T>& q) { return {q, rotation_vector(from(q))}; }
  double error(const orient::vec3<T>& r) const {
    const double e = relative_error(r, expected);
    if (q.w != T(0)) return e;
    return std::min(e, relative_error(r, vec3{-expected.x, -expected.y, -expected.z}));
  }
};

/// from_rotation_vector(r): reference = the exact exponential of the given (rounded) r.
template <class T> struct from_rotation_vector_case {
  orient::vec3<T> r;
  quat expected;
  static from_rotation_vector_case make(const orient::vec3<T>& r) { return {r, exp_rotation_vector(from(r))}; }
  double error(const orient::quat<T>& q) const { return rotation_error(q, expected); }
};

/// angle_between(q, p): reference = the exact rotation angle between q / |q| and p / |p|; relative.
template <class T> struct angle_between_case {
  orient::quat<T> q, p;
  real expected;
  static angle_between_case make(const orient::quat<T>& q, const orient::quat<T>& p) {
    return {q, p, rotation_angle(from(q), from(p))};
  }
  double error(T angle) const {
    if (!orient::detail::is_finite(angle)) return std::numeric_limits<double>::infinity();
    return eps_error<T>(abs(real(angle) - expected) / expected);
  }
};

/// from_axis_angle(axis, angle): reference = the exact rotation by `angle` about axis / |axis|.
template <class T> struct from_axis_angle_case {
  orient::vec3<T> axis;
  T angle;
  quat expected;
  static from_axis_angle_case make(const orient::vec3<T>& axis, T angle) {
    return {axis, angle, from_axis_angle(from(axis), real(angle))};
  }
  double error(const orient::quat<T>& q) const { return rotation_error(q, expected); }
};

/// normalize(q) for q of any length: direction error (rotation angle to q itself) and unit error.
template <class T> struct normalize_case {
  orient::quat<T> q;
  static normalize_case make(const orient::quat<T>& q) { return {q}; }
  double error(const orient::quat<T>& n) const { return rotation_error(n, from(q)); }
};

/// nearest_rotation(M) and to_quat_nearest(M) for non-orthonormal M: reference = the exact
/// orthogonal polar factor of the given M and its quaternion.
template <class T> struct nearest_case {
  orient::mat3<T> m;
  mat3 expected;
  quat expected_q;
  static nearest_case make(const orient::mat3<T>& m) {
    const mat3 r = nearest_rotation(from(m));
    return {m, r, to_quat(r)};
  }
  double matrix_error(const orient::mat3<T>& x) const { return element_error(x, expected); }
  double error(const orient::quat<T>& q) const { return rotation_error(q, expected_q); }
};

/// checked_decompose_trs(M) for M = T R S rounded to T. Reference, following the definition of the
/// decomposition on the GIVEN matrix: scale = exact column norms of its upper-left block, rotation
/// = nearest rotation of the columns divided by them, translation = the last column, copied.
template <class T> struct decompose_case {
  orient::mat4<T> m;
  quat expected_q;
  vec3 expected_s;
  static decompose_case make(const orient::mat4<T>& m) {
    mat3 a;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a.m[i][j] = real(m(static_cast<std::size_t>(i), static_cast<std::size_t>(j)));
    real s[3];
    for (int j = 0; j < 3; ++j) {
      s[j] = sqrt(a.m[0][j] * a.m[0][j] + a.m[1][j] * a.m[1][j] + a.m[2][j] * a.m[2][j]);
      for (int i = 0; i < 3; ++i) a.m[i][j] /= s[j];
    }
    return {m, to_quat(nearest_rotation(a)), vec3{s[0], s[1], s[2]}};
  }
  double rotation(const orient::quat<T>& q) const { return rotation_error(q, expected_q); }
  /// max over the axes of |s_i - e_i| / e_i.
  double scale(const orient::vec3<T>& s) const {
    if (!finite(s)) return std::numeric_limits<double>::infinity();
    const vec3 d = from(s) - expected_s;
    return eps_error<T>(
        std::max(std::max(real(abs(d.x) / expected_s.x), real(abs(d.y) / expected_s.y)), real(abs(d.z) / expected_s.z)));
  }
  bool translation_exact(const orient::vec3<T>& t) const { return t.x == m(0, 3) && t.y == m(1, 3) && t.z == m(2, 3); }
};

/// Round trips and powers of the quaternion exponential: exp(log(q)) == q (component error, q of
/// any length); log(q) against the exact principal log, the vector part relative (its length is
/// the half angle) and the scalar part ln|q| absolute (for a q unit to ~1 eps it is an O(eps)
/// number whose relative error means nothing); pow(q, t) against the exact principal power, as a
/// rotation error relative to max(1, |t| angle) (an angle of |t| * 2 pi carries the few-eps
/// relative error of the logarithm scaled up with it), plus the unit error for unit q.
template <class T> struct exp_log_case {
  orient::quat<T> q;
  T t;
  quat expected_log;
  quat expected_pow;
  real q_norm;
  real pow_scale;
  static exp_log_case make(const orient::quat<T>& q, T t) {
    const quat e = from(q);
    const quat l = principal_log(e);
    const real angle = 2 * abs(real(t)) * norm(vec3{l.x, l.y, l.z});
    return {q, t, l, principal_pow(e, real(t)), norm(e), angle > 1 ? angle : real(1)};
  }
  /// max component |exp(log q) - q| / |q|.
  double round_trip_error(const orient::quat<T>& r) const {
    if (!finite(r)) return std::numeric_limits<double>::infinity();
    return eps_error<T>(max_abs_diff(from(r), from(q)) / q_norm);
  }
  /// max(|vec(log) - vec(exact)| / |vec(exact)|, |scalar(log) - ln|q||).
  double log_error(const orient::quat<T>& l) const {
    if (!finite(l)) return std::numeric_limits<double>::infinity();
    const vec3 v{expected_log.x, expected_log.y, expected_log.z};
    const real vector_part = norm(vec3{real(l.x), real(l.y), real(l.z)} - v) / norm(v);
    const real scalar_part = abs(real(l.w) - expected_log.w);
    return eps_error<T>(std::max(vector_part, scalar_part));
  }
  double pow_error(const orient::quat<T>& p) const {
    if (!finite(p)) return std::numeric_limits<double>::infinity();
    return eps_error<T>(rotation_angle(from(p), expected_pow) / pow_scale);
  }
};

// ---- input sets -----------------------------------------------------------------------------------
//
// Every set is deterministic (seeded), also across compilers: each statement draws from the
// generator at most once where C++ leaves the evaluation order of operands unspecified. Names start with "random:" (uniformly drawn inputs) or
// "adversarial:" (chosen values: tiny angles, near and exactly 180 degrees, antipodal vectors, exact
// half turns, ...), so the test log and the table say which is which. `n` is the number of random samples; enumerated sets (exact
// half turns, coordinate axes) have their own size. Inputs are exact 113-bit values rounded once to T.

namespace detail {

inline real log_uniform(rng& r, double lo, double hi) { return real(std::exp(r.uniform(std::log(lo), std::log(hi)))); }

/// A random unit quaternion of T with | |q| - 1 | <= max_defect eps: an exact unit quaternion scaled
/// by 1 + k eps, k uniform in [-defect, defect], rounded to T; samples outside the bound are redrawn.
template <class T> inline orient::quat<T> quat_with_defect(rng& r, const quat& exact, double defect, double max_defect) {
  for (;;) {
    const real k = real(r.uniform(-defect, defect));
    const orient::quat<T> q = to<T>((1 + k * eps_of<T>()) * exact);
    if (unit_defect(from(q)) <= real(max_defect) * eps_of<T>()) return q;
  }
}

/// The 24 rotations of the cube: signed permutation matrices with det +1, exact in every T. They
/// include the identity, the quarter and half turns about the coordinate axes, the half turns about
/// the face diagonals (e.g. (x + y)/sqrt 2) and the third turns about the body diagonals.
inline std::vector<mat3> cube_rotations() {
  std::vector<mat3> out;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  // cppcheck-suppress constVariable ; p is already a reference to const int[3]
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      mat3 m;
      for (auto& row : m.m)
        for (auto& e : row) e = 0;
      for (int i = 0; i < 3; ++i) m.m[i][p[i]] = (signs >> i) & 1 ? -1 : 1;
      if (determinant(m) > 0) out.push_back(m);
    }
  return out;
}

/// A unit vector perpendicular to the unit vector a (exact, random).
inline vec3 random_perpendicular(rng& r, const vec3& a) { return normalize(cross(a, r.unit_vec3())); }

}  // namespace detail

/// Unit quaternions (unit to 2 eps) for to_mat3 and rotate.
template <class T> inline std::vector<case_set<orient::quat<T>>> unit_quat_sets(std::size_t n, std::uint64_t seed = 11) {
  rng r(seed);
  std::vector<case_set<orient::quat<T>>> sets;
  const real e = eps_of<T>();
  {
    case_set<orient::quat<T>> s{"random: uniform rotations, rounded", {}};
    for (std::size_t i = 0; i < n; ++i) s.cases.push_back(r.unit_quat_of<T>());
    sets.push_back(std::move(s));
  }
  {
    case_set<orient::quat<T>> s{"random: uniform rotations, -q (w < 0 half)", {}};
    for (std::size_t i = 0; i < n; ++i) {
      const orient::quat<T> q = r.unit_quat_of<T>();
      s.cases.push_back(q.w < T(0) ? q : -q);
    }
    sets.push_back(std::move(s));
  }
  {
    case_set<orient::quat<T>> s{"random: uniform, |q| off 1 by up to 2 eps", {}};
    for (std::size_t i = 0; i < n; ++i) s.cases.push_back(detail::quat_with_defect<T>(r, r.unit_quat(), 2.0, 2.0));
    sets.push_back(std::move(s));
  }
  {
    case_set<orient::quat<T>> s{"adversarial: angles 1e-12, 1e-10, 1e-8, +-q", {}};
    const double angles[] = {1e-12, 1e-10, 1e-8};
    for (std::size_t i = 0; i < n; ++i) {
      const orient::quat<T> q = to<T>(rotation_by(r, real(angles[i % 3])));
      s.cases.push_back(i % 2 ? -q : q);
    }
    sets.push_back(std::move(s));
  }
  {
    case_set<orient::quat<T>> s{"adversarial: angles pi - 1e-12, pi - 4 eps, pi, +-q, |q| off by up to 2 eps", {}};
    const real angles[] = {pi() - real(1e-12), pi() - 4 * e, pi()};
    for (std::size_t i = 0; i < n; ++i) {
      const orient::quat<T> q = detail::quat_with_defect<T>(r, rotation_by(r, angles[i % 3]), i % 2 ? 2.0 : 0.0, 2.0);
      s.cases.push_back((i / 3) % 2 ? -q : q);
    }
    sets.push_back(std::move(s));
  }
  {
    case_set<orient::quat<T>> s{"adversarial: 24 cube rotations (axis quarter/half turns), +-q", {}};
    for (const mat3& m : detail::cube_rotations()) {
      const orient::quat<T> q = to<T>(to_quat(m));
      s.cases.push_back(q);
      s.cases.push_back(-q);
    }
    sets.push_back(std::move(s));
  }
  return sets;
}

/// to_mat3 cases over unit_quat_sets.
template <class T> inline std::vector<case_set<to_mat3_case<T>>> to_mat3_sets(std::size_t n) {
  std::vector<case_set<to_mat3_case<T>>> out;
  for (auto& s : unit_quat_sets<T>(n, 11)) {
    case_set<to_mat3_case<T>> c{s.name, {}};
    for (const auto& q : s.cases) c.cases.push_back(to_mat3_case<T>::make(q));
    out.push_back(std::move(c));
  }
  return out;
}

/// rotate cases over unit_quat_sets, with vectors of random direction and length 2^[-8, 8], and in
/// the cube-rotation set the coordinate axes and the rotation axis itself.
template <class T> inline std::vector<case_set<rotate_case<T>>> rotate_sets(std::size_t n) {
  rng r(12);
  std::vector<case_set<rotate_case<T>>> out;
  for (auto& s : unit_quat_sets<T>(n, 11)) {
    case_set<rotate_case<T>> c{s.name, {}};
    for (std::size_t i = 0; i < s.cases.size(); ++i) {
      const orient::quat<T> q = s.cases[i];
      const real scale = real(std::ldexp(1.0, static_cast<int>(r.uniform(-8.0, 8.0))));
      orient::vec3<T> v = to<T>(scale * r.unit_vec3());
      if (i % 4 == 3 && (q.x != T(0) || q.y != T(0) || q.z != T(0))) v = q.vec();  // along the axis
      c.cases.push_back(rotate_case<T>::make(q, v));
      if (s.name.find("24 cube") != std::string::npos)
        for (std::size_t k = 0; k < 3; ++k) {
          orient::vec3<T> axis{T(0), T(0), T(0)};
          axis[k] = T(1);
          c.cases.push_back(rotate_case<T>::make(q, axis));
        }
    }
    out.push_back(std::move(c));
  }
  return out;
}

/// to_quat(mat3): rotation matrices rounded to T, and exact ones.
template <class T> inline std::vector<case_set<to_quat_case<T>>> to_quat_sets(std::size_t n) {
  rng r(21);
  std::vector<case_set<to_quat_case<T>>> out;
  const real e = eps_of<T>();
  auto add = [&](const std::string& name, auto&& angle_of) {
    case_set<to_quat_case<T>> s{name, {}};
    for (std::size_t i = 0; i < n; ++i) s.cases.push_back(to_quat_case<T>::make(to<T>(to_mat3(angle_of(i)))));
    out.push_back(std::move(s));
  };
  add("random: uniform rotations, rounded", [&](std::size_t) { return r.unit_quat(); });
  add("adversarial: angles 1e-12, 1e-10, 1e-8", [&](std::size_t i) {
    const double a[] = {1e-12, 1e-10, 1e-8};
    return rotation_by(r, real(a[i % 3]));
  });
  add("adversarial: angles pi - 1e-12, pi - 4 eps, pi - 1e-6", [&](std::size_t i) {
    const real a[] = {pi() - real(1e-12), pi() - 4 * e, pi() - real(1e-6)};
    return rotation_by(r, a[i % 3]);
  });
  add("adversarial: exactly pi, random axis (rounded matrix)", [&](std::size_t) { return rotation_by(r, pi()); });
  {
    case_set<to_quat_case<T>> s{"adversarial: 24 cube rotations (exact, incl. axis half turns)", {}};
    for (const mat3& m : detail::cube_rotations()) s.cases.push_back(to_quat_case<T>::make(to<T>(m)));
    out.push_back(std::move(s));
  }
  return out;
}

/// from_two_vectors(a, b), unit a and b rounded to T.
template <class T> inline std::vector<case_set<two_vectors_case<T>>> two_vectors_sets(std::size_t n) {
  rng r(31);
  std::vector<case_set<two_vectors_case<T>>> out;
  const real e = eps_of<T>();
  auto add_apart = [&](const std::string& name, auto&& angle_of, bool antipodal) {
    case_set<two_vectors_case<T>> s{name, {}};
    for (std::size_t i = 0; i < n; ++i) {
      const vec3 a = r.unit_vec3();
      const real angle = angle_of(i);
      // b at `angle` from a, or at `angle` from -a.
      vec3 b = rotate(from_axis_angle(detail::random_perpendicular(r, a), angle), a);
      if (antipodal) b = real(-1) * b;
      s.cases.push_back(two_vectors_case<T>::make(to<T>(a), to<T>(b)));
    }
    out.push_back(std::move(s));
  };
  {
    case_set<two_vectors_case<T>> s{"random: uniform directions", {}};
    for (std::size_t i = 0; i < n; ++i) {
      const orient::vec3<T> a = r.unit_vec3_of<T>();  // one draw per statement (argument order is unspecified)
      const orient::vec3<T> b = r.unit_vec3_of<T>();
      s.cases.push_back(two_vectors_case<T>::make(a, b));
    }
    out.push_back(std::move(s));
  }
  add_apart(
      "adversarial: nearly parallel: 1e-14 .. 1e-4 rad and 2 eps apart",
      [&](std::size_t i) {
        const real a[] = {real(1e-14), real(1e-12), real(1e-10), real(1e-8), real(1e-6), real(1e-4), 2 * e};
        return a[i % 7];
      },
      false);
  add_apart(
      "adversarial: nearly antipodal: pi - (1e-14 .. 1e-4) and pi - 2 eps",
      [&](std::size_t i) {
        const real a[] = {real(1e-14), real(1e-12), real(1e-10), real(1e-8), real(1e-6), real(1e-4), 2 * e};
        return a[i % 7];
      },
      true);
  {
    case_set<two_vectors_case<T>> s{"adversarial: exactly antipodal b = -a, and a = b", {}};
    for (std::size_t i = 0; i < n; ++i) {
      const orient::vec3<T> a = r.unit_vec3_of<T>();
      s.cases.push_back(two_vectors_case<T>::make(a, i % 8 == 7 ? a : -a));
    }
    out.push_back(std::move(s));
  }
  {
    case_set<two_vectors_case<T>> s{"adversarial: coordinate axes +-e_i to +-e_j (exact)", {}};
    for (std::size_t i = 0; i < 6; ++i)
      for (std::size_t j = 0; j < 6; ++j) {
        orient::vec3<T> a{T(0), T(0), T(0)}, b{T(0), T(0), T(0)};
        a[i % 3] = i < 3 ? T(1) : T(-1);
        b[j % 3] = j < 3 ? T(1) : T(-1);
        s.cases.push_back(two_vectors_case<T>::make(a, b));
      }
    out.push_back(std::move(s));
  }
  return out;
}

/// Quaternions with rotation angles 1e-10 .. pi, for to_rotation_vector.
template <class T> inline std::vector<case_set<to_rotation_vector_case<T>>> to_rotation_vector_sets(std::size_t n) {
  rng r(41);
  std::vector<case_set<to_rotation_vector_case<T>>> out;
  const real e = eps_of<T>();
  auto add = [&](const std::string& name, auto&& quat_of) {
    case_set<to_rotation_vector_case<T>> s{name, {}};
    for (std::size_t i = 0; i < n; ++i) s.cases.push_back(to_rotation_vector_case<T>::make(quat_of(i)));
    out.push_back(std::move(s));
  };
  add("random: uniform rotations, +-q", [&](std::size_t i) {
    const orient::quat<T> q = r.unit_quat_of<T>();
    return i % 2 ? -q : q;
  });
  add("random: angles log-uniform in [1e-10, pi], +-q, |q| off by up to 2 eps", [&](std::size_t i) {
    const orient::quat<T> q = detail::quat_with_defect<T>(r, rotation_by(r, detail::log_uniform(r, 1e-10, 3.14159)), 2.0, 2.0);
    return i % 2 ? -q : q;
  });
  add("adversarial: angles 1e-10, 1e-8, 1e-6, +-q", [&](std::size_t i) {
    const double a[] = {1e-10, 1e-8, 1e-6};
    const orient::quat<T> q = to<T>(rotation_by(r, real(a[i % 3])));
    return (i / 3) % 2 ? -q : q;
  });
  add("adversarial: angles pi - 1e-6, pi - 4 eps, pi, +-q", [&](std::size_t i) {
    const real a[] = {pi() - real(1e-6), pi() - 4 * e, pi()};
    const orient::quat<T> q = to<T>(rotation_by(r, a[i % 3]));
    return (i / 3) % 2 ? -q : q;
  });
  return out;
}

/// Rotation vectors with angles 1e-10 .. pi, rounded to T, for from_rotation_vector.
template <class T> inline std::vector<case_set<from_rotation_vector_case<T>>> from_rotation_vector_sets(std::size_t n) {
  rng r(51);
  std::vector<case_set<from_rotation_vector_case<T>>> out;
  const real e = eps_of<T>();
  auto add = [&](const std::string& name, auto&& angle_of) {
    case_set<from_rotation_vector_case<T>> s{name, {}};
    for (std::size_t i = 0; i < n; ++i) {
      // Separate statements: the order in which operands draw from r must not depend on the compiler.
      const real angle = angle_of(i);
      const vec3 axis = r.unit_vec3();
      s.cases.push_back(from_rotation_vector_case<T>::make(to<T>(angle * axis)));
    }
    out.push_back(std::move(s));
  };
  add("random: angles log-uniform in [1e-10, pi]", [&](std::size_t) { return detail::log_uniform(r, 1e-10, 3.14159); });
  add("random: angles uniform in [0.1, pi]", [&](std::size_t) { return real(r.uniform(0.1, 3.14159)); });
  add("adversarial: angles 1e-10, 1e-8, 1e-4", [&](std::size_t i) {
    const double a[] = {1e-10, 1e-8, 1e-4};
    return real(a[i % 3]);
  });
  add("adversarial: angles pi - 1e-6, pi - 4 eps, pi", [&](std::size_t i) {
    const real a[] = {pi() - real(1e-6), pi() - 4 * e, pi()};
    return a[i % 3];
  });
  return out;
}

/// Pairs of unit quaternions whose rotations are 1e-8 .. pi apart, for angle_between. Pairs whose
/// rounded inputs end up less than 1e-8 apart are dropped (the contract's range).
template <class T> inline std::vector<case_set<angle_between_case<T>>> angle_between_sets(std::size_t n) {
  rng r(61);
  std::vector<case_set<angle_between_case<T>>> out;
  auto add = [&](const std::string& name, auto&& base_of, auto&& angle_of) {
    case_set<angle_between_case<T>> s{name, {}};
    for (std::size_t i = 0; i < n; ++i) {
      const quat q = base_of(i);
      const quat p = q * rotation_by(r, angle_of(i));
      const orient::quat<T> pt = to<T>(p);
      const auto c = angle_between_case<T>::make(to<T>(q), i % 2 ? -pt : pt);
      if (c.expected >= real(1e-8)) s.cases.push_back(c);
    }
    out.push_back(std::move(s));
  };
  const quat identity{real(1), real(0), real(0), real(0)};
  const quat x_half_turn{real(0), real(1), real(0), real(0)};
  add(
      "random: base uniform, angles log-uniform in [1e-8, pi], +-p", [&](std::size_t) { return r.unit_quat(); },
      [&](std::size_t) { return detail::log_uniform(r, 1e-8, 3.14159); });
  add(
      "random: independent uniform pairs", [&](std::size_t) { return r.unit_quat(); },
      [&](std::size_t) { return real(r.uniform(0.0, 3.14159)); });
  add(
      "adversarial: base identity or x half turn (exact), angles 1e-8, 1e-6, 1e-4, +-p",
      [&](std::size_t i) { return (i / 2) % 2 ? x_half_turn : identity; },
      [&](std::size_t i) {
        const double a[] = {1e-8, 1e-6, 1e-4};
        return real(a[i % 3]);
      });
  add(
      "adversarial: random base, angles pi - 1e-8, pi - 1e-4, pi, +-p", [&](std::size_t) { return r.unit_quat(); },
      [&](std::size_t i) {
        const double d[] = {1e-8, 1e-4, 0.0};
        return pi() - real(d[i % 3]);
      });
  return out;
}

/// Unit axes and angles in [-2 pi, 2 pi], tiny and near pi, for from_axis_angle.
template <class T> inline std::vector<case_set<from_axis_angle_case<T>>> from_axis_angle_sets(std::size_t n) {
  rng r(71);
  std::vector<case_set<from_axis_angle_case<T>>> out;
  auto add = [&](const std::string& name, auto&& angle_of) {
    case_set<from_axis_angle_case<T>> s{name, {}};
    for (std::size_t i = 0; i < n; ++i) {
      const orient::vec3<T> axis = r.unit_vec3_of<T>();  // one draw per statement (argument order is unspecified)
      const T angle = static_cast<T>(angle_of(i));
      s.cases.push_back(from_axis_angle_case<T>::make(axis, angle));
    }
    out.push_back(std::move(s));
  };
  add("random: angles uniform in [-2 pi, 2 pi]", [&](std::size_t) { return r.uniform(-6.28, 6.28); });
  add("adversarial: angles 1e-10, 1e-8, 1e-4, and pi, pi - 1e-6 (rounded)", [&](std::size_t i) {
    const double a[] = {1e-10, 1e-8, 1e-4, 3.141592653589793, 3.141591653589793};
    return a[i % 5];
  });
  return out;
}

/// Quaternions of random direction and length 2^[-20, 20], and exact-axis ones, for normalize.
template <class T> inline std::vector<case_set<normalize_case<T>>> normalize_sets(std::size_t n) {
  rng r(81);
  std::vector<case_set<normalize_case<T>>> out;
  {
    case_set<normalize_case<T>> s{"random: direction uniform, length 2^[-20, 20]", {}};
    for (std::size_t i = 0; i < n; ++i) {
      const real scale = real(std::exp2(r.uniform(-20.0, 20.0)));
      s.cases.push_back(normalize_case<T>::make(to<T>(scale * r.unit_quat())));
    }
    out.push_back(std::move(s));
  }
  {
    case_set<normalize_case<T>> s{"random: unit to 2 eps (re-normalising)", {}};
    for (std::size_t i = 0; i < n; ++i)
      s.cases.push_back(normalize_case<T>::make(detail::quat_with_defect<T>(r, r.unit_quat(), 2.0, 2.0)));
    out.push_back(std::move(s));
  }
  return out;
}

/// Noisy and scaled rotation matrices for nearest_rotation / to_quat_nearest: R + sigma N (N
/// standard normal per element) rounded to T, and the uniform scalings 2.5 R and 1e-3 R.
template <class T> inline std::vector<case_set<nearest_case<T>>> nearest_sets(std::size_t n) {
  rng r(91);
  std::vector<case_set<nearest_case<T>>> out;
  const std::pair<double, const char*> noise[] = {{0.0, "random: rotation rounded to T (no noise)"},
                                                  {1e-6, "random: noise sigma = 1e-6"},
                                                  {1e-3, "random: noise sigma = 1e-3"},
                                                  {1e-1, "random: noise sigma = 0.1"}};
  for (const auto& [sigma, name] : noise) {
    case_set<nearest_case<T>> s{name, {}};
    for (std::size_t i = 0; i < n; ++i) {
      mat3 m = to_mat3(r.unit_quat());
      for (auto& row : m.m)
        for (auto& x : row) x += real(sigma * r.normal());
      if (determinant(m) <= 0) continue;
      s.cases.push_back(nearest_case<T>::make(to<T>(m)));
    }
    out.push_back(std::move(s));
  }
  {
    case_set<nearest_case<T>> s{"random: uniform scale 2.5 and 1e-3 of a rotation", {}};
    for (std::size_t i = 0; i < n; ++i) {
      const mat3 m = to_mat3(r.unit_quat());
      mat3 scaled;
      const real k = i % 2 ? real(2.5) : real(1e-3);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) scaled.m[a][b] = k * m.m[a][b];
      s.cases.push_back(nearest_case<T>::make(to<T>(scaled)));
    }
    out.push_back(std::move(s));
  }
  return out;
}

/// M = T R S with random translation in [-100, 100]^3, rotation, and positive scales, rounded to T.
template <class T> inline std::vector<case_set<decompose_case<T>>> decompose_sets(std::size_t n) {
  rng r(101);
  std::vector<case_set<decompose_case<T>>> out;
  auto add = [&](const std::string& name, auto&& rotation_of, auto&& scale_of) {
    case_set<decompose_case<T>> s{name, {}};
    for (std::size_t i = 0; i < n; ++i) {
      const mat3 rot = to_mat3(rotation_of(i));
      const vec3 sc = scale_of(i);
      const real sv[3] = {sc.x, sc.y, sc.z};
      orient::mat4<T> m = orient::mat4<T>::identity();
      for (std::size_t a = 0; a < 3; ++a) {
        for (std::size_t b = 0; b < 3; ++b) m(a, b) = static_cast<T>(rot.m[a][b] * sv[b]);
        m(a, 3) = static_cast<T>(r.uniform(-100.0, 100.0));
      }
      s.cases.push_back(decompose_case<T>::make(m));
    }
    out.push_back(std::move(s));
  };
  add(
      "random: rotation uniform, scales log-uniform in [1e-3, 1e3]", [&](std::size_t) { return r.unit_quat(); },
      [&](std::size_t) {
        return vec3{detail::log_uniform(r, 1e-3, 1e3), detail::log_uniform(r, 1e-3, 1e3), detail::log_uniform(r, 1e-3, 1e3)};
      });
  add(
      "adversarial: exactly pi rotations, unit and uniform scale", [&](std::size_t) { return rotation_by(r, pi()); },
      [&](std::size_t i) {
        const real k = i % 2 ? real(1) : real(7.5);
        return vec3{k, k, k};
      });
  return out;
}

/// Unit quaternions of various angles and lengths, paired with exponents t, for exp/log/pow.
template <class T> inline std::vector<case_set<exp_log_case<T>>> exp_log_sets(std::size_t n) {
  rng r(111);
  std::vector<case_set<exp_log_case<T>>> out;
  auto add = [&](const std::string& name, auto&& quat_of) {
    case_set<exp_log_case<T>> s{name, {}};
    for (std::size_t i = 0; i < n; ++i) {
      const T t = static_cast<T>(r.uniform(-2.0, 2.0));
      s.cases.push_back(exp_log_case<T>::make(quat_of(i), t));
    }
    out.push_back(std::move(s));
  };
  add("random: uniform unit, both signs", [&](std::size_t) { return r.unit_quat_of<T>(); });
  add("random: angles log-uniform in [1e-10, pi], both signs", [&](std::size_t i) {
    const orient::quat<T> q = to<T>(rotation_by(r, detail::log_uniform(r, 1e-10, 3.14159)));
    return i % 2 ? -q : q;
  });
  return out;
}

}  // namespace ref
