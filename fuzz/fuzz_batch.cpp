// Fuzz target: the batch layer (batch.hpp) on structure-of-arrays views of 1 to 19 elements (lengths
// that are mostly not a multiple of the vector width, so both the vector body and the scalar
// remainder of each loop run). Three properties per op, for float and double:
//   - element independence: element i of a batch call equals the same op on element i alone (a
//     one-element call runs the remainder code), component for component (== or both NaN), on raw
//     fuzzed input of every kind: a NaN or infinity never leaks into a neighbour, and the vector and
//     remainder code compute the same thing;
//   - NaN in, NaN out, per element (batch.hpp's contract: "NaN elements give NaN in their own output
//     element only");
//   - agreement with the scalar API on valid input (unit quaternions, unit vectors, t in [0, 1],
//     moderate angles), to the tolerances derived in tests/batch_test_body.hpp.
// The vector element bodies (batch.hpp's default only with AVX; the fuzz build has no -march): the
// branch-free bodies are the batch layer's own code, the other path calls the scalar API, which the
// other targets fuzz.
#define ORIENT_BATCH_VECTOR_ELEMENTS 1

#include "fuzz_support.hpp"

#include <orient/batch.hpp>

#include <array>
#include <vector>

namespace {

using namespace orient;
using fz::LD;
namespace batch = orient::batch;

/// Structure-of-arrays storage of n elements with K scalar components each.
template <class T, std::size_t K> struct soa {
  std::array<std::vector<T>, K> c;
  explicit soa(std::size_t n) {
    for (auto& v : c) v.assign(n, T(0));
  }
};

template <class T> batch::quat_view<T> view(soa<T, 4>& s) {
  return {s.c[0].data(), s.c[1].data(), s.c[2].data(), s.c[3].data(), s.c[0].size()};
}
template <class T> batch::quat_view<const T> cview(const soa<T, 4>& s, std::size_t i = 0, std::size_t n = ~std::size_t{0}) {
  n = n == ~std::size_t{0} ? s.c[0].size() - i : n;
  return {s.c[0].data() + i, s.c[1].data() + i, s.c[2].data() + i, s.c[3].data() + i, n};
}
template <class T> batch::vec3_view<T> view(soa<T, 3>& s) { return {s.c[0].data(), s.c[1].data(), s.c[2].data(), s.c[0].size()}; }
template <class T> batch::vec3_view<const T> cview3(const soa<T, 3>& s, std::size_t i = 0, std::size_t n = ~std::size_t{0}) {
  n = n == ~std::size_t{0} ? s.c[0].size() - i : n;
  return {s.c[0].data() + i, s.c[1].data() + i, s.c[2].data() + i, n};
}
template <class T> batch::euler_view<T> eview(soa<T, 3>& s) {
  return {s.c[0].data(), s.c[1].data(), s.c[2].data(), s.c[0].size()};
}
template <class T> batch::euler_view<const T> ceview(const soa<T, 3>& s, std::size_t i = 0, std::size_t n = ~std::size_t{0}) {
  n = n == ~std::size_t{0} ? s.c[0].size() - i : n;
  return {s.c[0].data() + i, s.c[1].data() + i, s.c[2].data() + i, n};
}
template <class T> batch::mat3_view<T> view(soa<T, 9>& s) {
  batch::mat3_view<T> v{{}, s.c[0].size()};
  for (std::size_t k = 0; k < 9; ++k) v.m[k] = s.c[k].data();
  return v;
}
template <class T> batch::mat3_view<const T> cview9(const soa<T, 9>& s, std::size_t i = 0, std::size_t n = ~std::size_t{0}) {
  batch::mat3_view<const T> v{{}, n == ~std::size_t{0} ? s.c[0].size() - i : n};
  for (std::size_t k = 0; k < 9; ++k) v.m[k] = s.c[k].data() + i;
  return v;
}

template <class T> quat<T> get(const soa<T, 4>& s, std::size_t i) { return {s.c[0][i], s.c[1][i], s.c[2][i], s.c[3][i]}; }
template <class T> vec3<T> get3(const soa<T, 3>& s, std::size_t i) { return {s.c[0][i], s.c[1][i], s.c[2][i]}; }
template <class T> euler<T> gete(const soa<T, 3>& s, std::size_t i) { return {s.c[0][i], s.c[1][i], s.c[2][i]}; }
template <class T> mat3<T> get9(const soa<T, 9>& s, std::size_t i) {
  mat3<T> m{};
  for (std::size_t k = 0; k < 9; ++k) m.data()[k] = s.c[k][i];
  return m;
}
template <class T> void put(soa<T, 4>& s, std::size_t i, const quat<T>& q) {
  s.c[0][i] = q.w, s.c[1][i] = q.x, s.c[2][i] = q.y, s.c[3][i] = q.z;
}
template <class T> void put3(soa<T, 3>& s, std::size_t i, T a, T b, T c) { s.c[0][i] = a, s.c[1][i] = b, s.c[2][i] = c; }
template <class T> void put9(soa<T, 9>& s, std::size_t i, const mat3<T>& m) {
  for (std::size_t k = 0; k < 9; ++k) s.c[k][i] = m.data()[k];
}

/// Component for component equal, or NaN in both (NaN payloads are not compared).
template <class V> bool same(const V& a, const V& b) {
  const auto x = ft::components(a), y = ft::components(b);
  for (std::size_t k = 0; k < x.size(); ++k)
    if (!(x[k] == y[k] || (std::isnan(x[k]) && std::isnan(y[k])))) return false;
  return true;
}

template <class T, std::size_t K> bool element_nan(const soa<T, K>& s, std::size_t i) {
  for (const auto& v : s.c)
    if (std::isnan(v[i])) return true;
  return false;
}

/// max |a_k - b_k| in units of eps, in long double.
template <class V> LD max_diff_eps(const V& a, const V& b) {
  using T = typename V::value_type;
  const auto x = ft::components(a), y = ft::components(b);
  LD worst = 0;
  for (std::size_t k = 0; k < x.size(); ++k) worst = std::fmax(worst, std::fabs(static_cast<LD>(x[k]) - static_cast<LD>(y[k])));
  return worst / static_cast<LD>(fz::eps<T>);
}
/// min(|a - b|, |a + b|) (tests' rot_dist) in units of eps, in long double.
template <class T> LD rot_dist_eps(const quat<T>& a, const quat<T>& b) {
  const quat<LD> x = fz::widen(a), y = fz::widen(b);
  return std::fmin(norm(x - y), norm(x + y)) / static_cast<LD>(fz::eps<T>);
}

/// The inputs of one run: raw fuzzed values, and valid values derived from them.
template <class T> struct inputs {
  std::size_t n;
  soa<T, 4> a, b, ua, ub;  // raw and unit quaternions
  soa<T, 3> v, uv, e, ue;  // raw and unit vectors, raw and moderate Euler angles
  soa<T, 1> t, ut;         // raw t and t in [0, 1]
  explicit inputs(std::size_t count) : n(count), a(n), b(n), ua(n), ub(n), v(n), uv(n), e(n), ue(n), t(n), ut(n) {}
};

template <class T> T moderate(T x, T fallback) { return std::isfinite(x) && std::fabs(x) <= T(8) ? x : fallback; }

template <class T> inputs<T> read_inputs(fz::input& in, std::size_t n) {
  inputs<T> s(n);
  for (std::size_t i = 0; i < n; ++i) {
    const quat<T> a = in.quat<T>(), b = in.quat<T>();
    put(s.a, i, a);
    put(s.b, i, b);
    const auto ca = checked_normalize(a), cb = checked_normalize(b);
    const quat<T> ua = ca ? ca.value : quat<T>::identity();
    // Every third b is -a or a itself: q and -q, and equal keys.
    const quat<T> ub = i % 3 == 1 ? -ua : (i % 3 == 2 && (i & 4u) ? ua : (cb ? cb.value : quat<T>::identity()));
    put(s.ua, i, ua);
    put(s.ub, i, ub);
    const T t = in.value<T>();
    s.t.c[0][i] = t;
    s.ut.c[0][i] = t >= T(0) && t <= T(1) ? t : T(0.5);
    const vec3<T> v = in.vec3<T>();
    put3(s.v, i, v.x, v.y, v.z);
    const T vv = dot(v, v);
    const vec3<T> uv = std::isfinite(vv) && vv >= std::numeric_limits<T>::min() ? normalize(v) : vec3<T>{T(1), T(0), T(0)};
    put3(s.uv, i, uv.x, uv.y, uv.z);
    const vec3<T> e = in.vec3<T>();
    put3(s.e, i, e.x, e.y, e.z);
    put3(s.ue, i, moderate(e.x, T(0.25)), moderate(e.y, T(-0.5)), moderate(e.z, T(1)));
  }
  return s;
}

template <class T> void run(fz::input& in, std::uint8_t selector) {
  const std::size_t n = 1 + selector % 19;
  const euler_order order = euler_orders[in.byte() % 24u];
  inputs<T> s = read_inputs<T>(in, n);
  const batch::span<const T> t{s.t.c[0].data(), n}, ut{s.ut.c[0].data(), n};
  soa<T, 4> out(n), one(1);
  soa<T, 3> out3(n), one3(1);
  soa<T, 9> out9(n), one9(1);
  const char* ty = fz::type_name<T>();

  // ---- raw input: independence and NaN in -> NaN out -------------------------------------------
  // Quaternion outputs of two quaternion inputs (and t).
  batch::multiply(cview(s.a), cview(s.b), view(out));
  for (std::size_t i = 0; i < n; ++i) {
    batch::multiply(cview(s.a, i, 1), cview(s.b, i, 1), view(one));
    FUZZ_CHECK(same(get(out, i), get(one, 0)), "%s multiply: element %zu of %zu differs alone", ty, i, n);
    FUZZ_CHECK(!(element_nan(s.a, i) || element_nan(s.b, i)) || fz::any_nan(get(out, i)), "%s multiply: NaN in, %zu finite", ty,
               i);
  }
  batch::slerp(cview(s.a), cview(s.b), t, view(out));
  for (std::size_t i = 0; i < n; ++i) {
    batch::slerp(cview(s.a, i, 1), cview(s.b, i, 1), batch::span<const T>{t.data + i, 1}, view(one));
    FUZZ_CHECK(same(get(out, i), get(one, 0)), "%s slerp: element %zu of %zu differs alone", ty, i, n);
    FUZZ_CHECK(!(element_nan(s.a, i) || element_nan(s.b, i) || std::isnan(t.data[i])) || fz::any_nan(get(out, i)),
               "%s slerp: NaN in, %zu finite", ty, i);
  }
  batch::nlerp(cview(s.a), cview(s.b), t, view(out));
  for (std::size_t i = 0; i < n; ++i) {
    batch::nlerp(cview(s.a, i, 1), cview(s.b, i, 1), batch::span<const T>{t.data + i, 1}, view(one));
    FUZZ_CHECK(same(get(out, i), get(one, 0)), "%s nlerp: element %zu of %zu differs alone", ty, i, n);
    FUZZ_CHECK(!(element_nan(s.a, i) || element_nan(s.b, i) || std::isnan(t.data[i])) || fz::any_nan(get(out, i)),
               "%s nlerp: NaN in, %zu finite", ty, i);
  }
  batch::normalize(cview(s.a), view(out));
  for (std::size_t i = 0; i < n; ++i) {
    batch::normalize(cview(s.a, i, 1), view(one));
    FUZZ_CHECK(same(get(out, i), get(one, 0)), "%s normalize: element %zu of %zu differs alone", ty, i, n);
    FUZZ_CHECK(!element_nan(s.a, i) || fz::any_nan(get(out, i)), "%s normalize: NaN in, %zu finite", ty, i);
  }
  // Vectors.
  batch::rotate(cview(s.a), cview3(s.v), view(out3));
  for (std::size_t i = 0; i < n; ++i) {
    batch::rotate(cview(s.a, i, 1), cview3(s.v, i, 1), view(one3));
    FUZZ_CHECK(same(get3(out3, i), get3(one3, 0)), "%s rotate: element %zu of %zu differs alone", ty, i, n);
    FUZZ_CHECK(!(element_nan(s.a, i) || element_nan(s.v, i)) || fz::any_nan(get3(out3, i)), "%s rotate: NaN in, %zu finite", ty,
               i);
  }
  const quat<T> q1 = get(s.a, 0);
  batch::rotate(q1, cview3(s.v), view(out3));
  for (std::size_t i = 0; i < n; ++i) {
    batch::rotate(q1, cview3(s.v, i, 1), view(one3));
    FUZZ_CHECK(same(get3(out3, i), get3(one3, 0)), "%s rotate by one: element %zu of %zu differs alone", ty, i, n);
    FUZZ_CHECK(!(fz::any_nan(q1) || element_nan(s.v, i)) || fz::any_nan(get3(out3, i)), "%s rotate by one: NaN in, %zu finite",
               ty, i);
  }
  // Matrices both ways (to_quat on the raw to_mat3 results, NaN and infinity included).
  batch::to_mat3(cview(s.a), view(out9));
  for (std::size_t i = 0; i < n; ++i) {
    batch::to_mat3(cview(s.a, i, 1), view(one9));
    FUZZ_CHECK(same(get9(out9, i), get9(one9, 0)), "%s to_mat3: element %zu of %zu differs alone", ty, i, n);
    FUZZ_CHECK(!element_nan(s.a, i) || fz::any_nan(get9(out9, i)), "%s to_mat3: NaN in, %zu finite", ty, i);
  }
  const soa<T, 9> mats = out9;
  batch::to_quat(cview9(mats), view(out));
  for (std::size_t i = 0; i < n; ++i) {
    batch::to_quat(cview9(mats, i, 1), view(one));
    FUZZ_CHECK(same(get(out, i), get(one, 0)), "%s to_quat: element %zu of %zu differs alone", ty, i, n);
    FUZZ_CHECK(!element_nan(mats, i) || fz::any_nan(get(out, i)), "%s to_quat: NaN in, %zu finite", ty, i);
  }
  // Euler angles both ways, in the convention the selector picks.
  batch::from_euler(ceview(s.e), order, view(out));
  for (std::size_t i = 0; i < n; ++i) {
    batch::from_euler(ceview(s.e, i, 1), order, view(one));
    FUZZ_CHECK(same(get(out, i), get(one, 0)), "%s from_euler %s: element %zu of %zu differs alone", ty, order.name(), i, n);
    FUZZ_CHECK(!element_nan(s.e, i) || fz::any_nan(get(out, i)), "%s from_euler: NaN in, %zu finite", ty, i);
  }
  batch::to_euler(cview(s.a), order, eview(out3));
  for (std::size_t i = 0; i < n; ++i) {
    batch::to_euler(cview(s.a, i, 1), order, eview(one3));
    FUZZ_CHECK(same(gete(out3, i), gete(one3, 0)), "%s to_euler %s: element %zu of %zu differs alone", ty, order.name(), i, n);
    FUZZ_CHECK(!element_nan(s.a, i) || fz::any_nan(gete(out3, i)), "%s to_euler: NaN in, %zu finite", ty, i);
  }

  // ---- valid input: agreement with the scalar API (tolerances: tests/batch_test_body.hpp) -------
  batch::multiply(cview(s.ua), cview(s.ub), view(out));
  for (std::size_t i = 0; i < n; ++i) {
    const LD err = max_diff_eps(get(out, i), get(s.ua, i) * get(s.ub, i));
    FUZZ_CHECK(err <= 2.0L, "%s multiply: %Lg eps from the scalar product", ty, err);
  }
  batch::normalize(cview(s.ua), view(out));
  for (std::size_t i = 0; i < n; ++i) {
    const LD err = max_diff_eps(get(out, i), normalize(get(s.ua, i)));
    FUZZ_CHECK(err <= 2.0L, "%s normalize: %Lg eps from the scalar", ty, err);
  }
  batch::nlerp(cview(s.ua), cview(s.ub), ut, view(out));
  for (std::size_t i = 0; i < n; ++i) {
    const LD err = max_diff_eps(get(out, i), nlerp(get(s.ua, i), get(s.ub, i), ut.data[i]));
    FUZZ_CHECK(err <= 2.0L, "%s nlerp: %Lg eps from the scalar", ty, err);
  }
  batch::slerp(cview(s.ua), cview(s.ub), ut, view(out));
  for (std::size_t i = 0; i < n; ++i) {
    const LD err = max_diff_eps(get(out, i), slerp(get(s.ua, i), get(s.ub, i), ut.data[i]));
    FUZZ_CHECK(err <= 5.0L, "%s slerp(t = %g): %Lg eps from the scalar", ty, fz::d(ut.data[i]), err);
  }
  batch::rotate(cview(s.ua), cview3(s.uv), view(out3));
  for (std::size_t i = 0; i < n; ++i) {
    const LD err = max_diff_eps(get3(out3, i), rotate(get(s.ua, i), get3(s.uv, i)));
    FUZZ_CHECK(err <= 4.0L, "%s rotate: %Lg eps from the scalar", ty, err);
  }
  const quat<T> u1 = get(s.ua, 0);
  batch::rotate(u1, cview3(s.uv), view(out3));
  for (std::size_t i = 0; i < n; ++i) {
    const LD err = max_diff_eps(get3(out3, i), rotate(u1, get3(s.uv, i)));
    FUZZ_CHECK(err <= 8.0L, "%s rotate by one: %Lg eps from the scalar", ty, err);
  }
  batch::to_mat3(cview(s.ua), view(out9));
  for (std::size_t i = 0; i < n; ++i) {
    const LD err = max_diff_eps(get9(out9, i), to_mat3(get(s.ua, i)));
    FUZZ_CHECK(err <= 2.0L, "%s to_mat3: %Lg eps from the scalar", ty, err);
  }
  soa<T, 9> umats(n);
  for (std::size_t i = 0; i < n; ++i) put9(umats, i, to_mat3(get(s.ua, i)));
  batch::to_quat(cview9(umats), view(out));
  for (std::size_t i = 0; i < n; ++i) {
    const LD err = rot_dist_eps(get(out, i), to_quat(get9(umats, i)));
    FUZZ_CHECK(err <= 2.0L, "%s to_quat: %Lg eps from the scalar", ty, err);
  }
  batch::from_euler(ceview(s.ue), order, view(out));
  for (std::size_t i = 0; i < n; ++i) {
    const LD err = rot_dist_eps(get(out, i), from_euler(gete(s.ue, i), order));
    FUZZ_CHECK(err <= 4.0L, "%s from_euler %s: %Lg eps from the scalar", ty, order.name(), err);
  }
  batch::to_euler(cview(s.ua), order, eview(out3));
  for (std::size_t i = 0; i < n; ++i) {
    const euler<T> scalar = to_euler(get(s.ua, i), order);
    const LD err = rot_dist_eps(from_euler(gete(out3, i), order), from_euler(scalar, order));
    FUZZ_CHECK(err <= 12.0L, "%s to_euler %s: rotations %Lg eps apart", ty, order.name(), err);
  }
}

}  // namespace

FUZZ_TARGET_BOTH_TYPES(run)
