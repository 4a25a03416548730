// orient: the batch layer -- the rotation operations over many elements at once, on
// structure-of-arrays views (separate w, x, y, z arrays) or on arrays of orient's own structs
// (namespace orient::batch).
//
// Why: engines rotate thousands of vectors per frame and robotics code converts streams of
// orientations. Each op here is one plain loop whose body is branch-free (selects, not branches) and
// calls no libm function (sqrt is orient's own Newton iteration, sin/cos/atan2 are kernels.hpp's
// *_bounded / branch-free kernels), so GCC and clang vectorise it at -O3 with or without -march; no
// intrinsics, no -march needed for correctness, -march=native (AVX2 / AVX-512) makes it faster.
//
// Views (aggregates, pointer(s) + element count; T is float or double, const T for inputs):
//   span<E>          E* data, size          E = T, quat<T>, vec3<T>, mat3<T>, euler<T> (arrays of structs)
//   quat_view<T>     T *w, *x, *y, *z, size (structure of arrays)
//   vec3_view<T>     T *x, *y, *z, size
//   euler_view<T>    T *a0, *a1, *a2, size
//   mat3_view<T>     T* m[9], size          m[col * 3 + row], the column-major order of mat3::data_
// A mutable view converts to its const view. Every function takes any mix of the matching views:
// e.g. multiply(quat_view<const float>, span<const quat<float>>, quat_view<float>).
//
// Functions (free, noexcept; `out` last; element i of the output is the scalar op on element i of
// the inputs):
//   multiply(a, b, out)              out[i] = a[i] * b[i]            (Hamilton product)
//   rotate(q, v, out)                out[i] = rotate(q, v[i])        one quat<T> q for all vectors
//   rotate(qs, v, out)               out[i] = rotate(qs[i], v[i])    one quaternion per vector
//   to_mat3(q, out)                  quat -> mat3, out a mat3_view or span<mat3<T>>
//   to_quat(m, out)                  mat3 -> quat (w >= 0)
//   normalize(q, out)
//   slerp(a, b, t, out)              t a span<const T>, per element (shortest arc, as orient::slerp)
//   nlerp(a, b, t, out)
//   from_euler(e, order, out)        any of the 24 conventions; `order` is a runtime argument, the
//   to_euler(q, order, out)          dispatch is done once, outside the loop (24 loop instances)
//
// Preconditions, and how they are handled:
//   - Sizes: every view of one call must have the same size. Checked by ORIENT_ASSERT (debug
//     builds); in every build the loop runs over the smallest size, so a mismatch never reads or
//     writes out of bounds. For untrusted views call validate(out, inputs...) first: it returns
//     view_error::size_mismatch / overlap / ok in every build (the ops themselves are unchecked).
//   - Aliasing: an output array may be exactly an input array (same pointer; in-place, e.g.
//     normalize(q, q), or to_euler writing a0..a2 over q's x, y, z), because every element is read
//     completely before it is written; any other overlap of an output with an input, or of two
//     outputs, is undefined (the loops are marked free of loop-carried dependences: GCC ivdep,
//     clang vectorize(assume_safety)). validate() reports it as overlap.
//   - Values: as the scalar ops (unit quaternions, rotation matrices, finite t in [0, 1] for the
//     accuracy statements). NaN elements give NaN in their own output element only. Argument
//     ranges of the bounded kernels: Euler angles |a| <= 2^21 (float) / 2^15 (double); slerp
//     |t| <= 2^18 (float) / 2^12 (double); beyond, results are unspecified (not UB). An invalid
//     euler_order gives NaN everywhere, as the scalar functions do.
//
// Accuracy (tests/batch_test.cpp compares every element with the scalar API, float and double,
// random and adversarial batches): multiply, to_mat3, rotate (per quaternion) use the scalar
// formulas -- they differ from the scalar API only by FMA contraction (<= 2 eps per component).
// normalize / nlerp use a Newton reciprocal square root (<= 2 eps from the scalar result; huge,
// tiny and subnormal quaternions, which the scalar normalize rescales, are finished by that scalar
// normalize in a second pass, see detail::normalize_map);
// to_quat (2 eps), from_euler (4 eps) and slerp (5 eps; one sincos, see slerp_v) use orient's sqrt and kernels instead of
// libm; to_euler's angles describe rotations within 12 eps of the scalar's (near gimbal lock the
// angles themselves are ill-conditioned, so the test compares rotations; at lock the middle angle
// is the same exact lock value). rotate with one quaternion applies its matrix (<= 8 eps |v| from
// the scalar rotate, both
// being within 5 eps of the exact rotation).
//
// Vectorisation, checked per op and type with g++ 12 -O3 -march=native -fopt-info-vec and
// clang++ 14 -O3 -march=native -Rpass=loop-vectorize: every SoA loop vectorises with both
// compilers (GCC: 64-byte vectors on this AVX-512 machine, plus a 32-byte epilogue; all 24
// from_euler / to_euler instances), and so do the arrays-of-structs loops (span<quat<T>> ...),
// except, with GCC, the loops over span<mat3<T>> (to_mat3 into, to_quat from: 9-element access
// groups; use a mat3_view). Three
// things were needed, all written down where they are: mask selects (sel) instead of ternaries
// in the sqrt and the slerp / Euler bodies (GCC threaded the ternaries into control flow), the
// element lambdas forced inline (clang kept the big ones as calls), and one outlined loop per
// Euler convention (GCC left some of 24 inlined loops scalar). The same check at -O3 -mavx2 -mfma
// and at -O3 -mavx: every SoA loop vectorises with both compilers (with GCC that took bitwise &
// instead of && and selects instead of ternaries in to_quat, and a select instead of a
// bool-to-double conversion in kernels::atan2: for AVX2 targets GCC 12 kept those as branches,
// and slerp f64 ran at 75 ns per element instead of 12.5). With no -march (SSE2) GCC 12 leaves
// slerp, to_quat, to_euler and the double normalize / nlerp / from_euler scalar, and at -O2
// (very-cheap cost model) most loops stay scalar -- and then the Newton sqrt and mask selects make them slower
// than the scalar API's loop (docs/batch.md has the -O2 numbers). So without AVX those ops call
// the scalar API per element instead (ORIENT_BATCH_VECTOR_ELEMENTS below): never slower than the
// plain loop. Correct everywhere; fast with -O3 and AVX2 or better.
// Speed (bench/batch_bench.cpp, ns per element, -O3 -march=native): docs/batch.md.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

#include "config.hpp"
#include "euler.hpp"
#include "kernels.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "rotation_matrix.hpp"
#include "slerp.hpp"
#include "vector.hpp"

/// The loop annotation: no loop-carried dependences through memory (see "Aliasing" above). For
/// clang also two vector iterations interleaved: the long element bodies (slerp, the Euler
/// conversions, to_quat) are latency-bound, and clang otherwise runs one vector's dependency chain
/// at a time (clang 14 -O3 -march=native, batch_*/orient, interleaved vs not: slerp f64 1.46x, the
/// Euler and matrix conversions and nlerp 1.1-1.33x, the short arithmetic loops within +-8 %).
/// GCC has no such pragma; there a 32-bit lane type does it for slerp (kernels::detail::sincos_d_lanes32).
/// (platform.hpp's ORIENT_VECTOR_LOOP.)
#define ORIENT_BATCH_LOOP ORIENT_VECTOR_LOOP

#define ORIENT_BATCH_INLINE ORIENT_FORCE_INLINE
/// On the element lambdas: clang 14 otherwise keeps the larger ones (slerp, to_quat) out of line,
/// and a loop with a call does not vectorise.
#define ORIENT_BATCH_LAMBDA ORIENT_FORCE_INLINE_LAMBDA

/// ORIENT_BATCH_VECTOR_ELEMENTS selects the element bodies of to_quat, normalize, nlerp, slerp,
/// from_euler and to_euler: 1 = the branch-free bodies below (orient's Newton sqrt, mask selects,
/// the *_bounded kernels), written so that the loops vectorise; 0 = the scalar API's function per
/// element (orient::to_quat, orient::slerp, ...), except float normalize / nlerp, which keep the
/// vector body (it vectorises with SSE2 too). Default (platform.hpp): 1 when the target has AVX, where
/// those loops vectorise and are 2-10x faster than the scalar loop; 0 otherwise, where GCC keeps
/// most of them scalar and the vector-style bodies are slower than the scalar API's (g++ 12,
/// ns per element, scalar API / vector body at -O3 without -march: to_quat 7.8 / 33, slerp 62 / 86,
/// to_euler 38 / 65 in float; docs/batch.md has the -O2 table). The other ops (multiply, rotate,
/// to_mat3) use the scalar formulas either way. Define it to 0 or 1 before including orient to
/// override; it is part of the ISA namespace's name, so translation units built with different
/// values do not share these inline functions.

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {
namespace batch {

/// true when the batch layer uses its own vectorisable element bodies (ORIENT_BATCH_VECTOR_ELEMENTS).
inline constexpr bool vector_elements = ORIENT_BATCH_VECTOR_ELEMENTS != 0;

// ---- views ---------------------------------------------------------------------------------------

/// A contiguous array of E (E = T, quat<T>, vec3<T>, mat3<T>, euler<T>, or const of those).
template <class E> struct span {
  E* data;
  std::size_t size;
  constexpr E& operator[](std::size_t i) const noexcept { return data[i]; }
  constexpr operator span<const E>() const noexcept { return {data, size}; }
};

/// Quaternions as four arrays w[i] + x[i] i + y[i] j + z[i] k.
template <class T> struct quat_view {
  T* w;
  T* x;
  T* y;
  T* z;
  std::size_t size;
  constexpr operator quat_view<const T>() const noexcept { return {w, x, y, z, size}; }
};

/// Vectors as three arrays.
template <class T> struct vec3_view {
  T* x;
  T* y;
  T* z;
  std::size_t size;
  constexpr operator vec3_view<const T>() const noexcept { return {x, y, z, size}; }
};

/// Euler triples as three arrays (angle i about axis i of the convention's sequence).
template <class T> struct euler_view {
  T* a0;
  T* a1;
  T* a2;
  std::size_t size;
  constexpr operator euler_view<const T>() const noexcept { return {a0, a1, a2, size}; }
};

/// 3x3 matrices as nine arrays, m[col * 3 + row][i] = element (row, col) of matrix i (mat3's
/// column-major order).
template <class T> struct mat3_view {
  T* m[9];
  std::size_t size;
  constexpr operator mat3_view<const T>() const noexcept {
    return {{m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]}, size};
  }
};

/// What validate() found.
enum class view_error {
  ok,
  size_mismatch,  ///< the views of one call do not all have the same size
  overlap,        ///< an output overlaps an input other than exactly, or another output
};

constexpr const char* to_string(view_error e) noexcept {
  switch (e) {
    case view_error::ok:
      return "ok";
    case view_error::size_mismatch:
      return "views of different sizes";
    case view_error::overlap:
      return "output overlaps an input or another output";
  }
  return "unknown view error";
}

namespace detail {

// ---- access to the views: load / store one element ------------------------------------------------

template <class V> struct access;

template <class T> struct access<quat_view<T>> {
  using S = std::remove_const_t<T>;
  using value = quat<S>;
  static constexpr std::size_t arrays = 4;
  ORIENT_BATCH_INLINE static value load(const quat_view<T>& v, std::size_t i) noexcept {
    return {v.w[i], v.x[i], v.y[i], v.z[i]};
  }
  ORIENT_BATCH_INLINE static void store(const quat_view<T>& v, std::size_t i, const value& q) noexcept {
    v.w[i] = q.w;
    v.x[i] = q.x;
    v.y[i] = q.y;
    v.z[i] = q.z;
  }
  static const void* array(const quat_view<T>& v, std::size_t k) noexcept {
    return k == 0 ? v.w : k == 1 ? v.x : k == 2 ? v.y : v.z;
  }
  static constexpr std::size_t element_bytes = sizeof(S);
};

template <class T> struct access<vec3_view<T>> {
  using S = std::remove_const_t<T>;
  using value = vec3<S>;
  static constexpr std::size_t arrays = 3;
  ORIENT_BATCH_INLINE static value load(const vec3_view<T>& v, std::size_t i) noexcept { return {v.x[i], v.y[i], v.z[i]}; }
  ORIENT_BATCH_INLINE static void store(const vec3_view<T>& v, std::size_t i, const value& a) noexcept {
    v.x[i] = a.x;
    v.y[i] = a.y;
    v.z[i] = a.z;
  }
  static const void* array(const vec3_view<T>& v, std::size_t k) noexcept { return k == 0 ? v.x : k == 1 ? v.y : v.z; }
  static constexpr std::size_t element_bytes = sizeof(S);
};

template <class T> struct access<euler_view<T>> {
  using S = std::remove_const_t<T>;
  using value = euler<S>;
  static constexpr std::size_t arrays = 3;
  ORIENT_BATCH_INLINE static value load(const euler_view<T>& v, std::size_t i) noexcept { return {v.a0[i], v.a1[i], v.a2[i]}; }
  ORIENT_BATCH_INLINE static void store(const euler_view<T>& v, std::size_t i, const value& e) noexcept {
    v.a0[i] = e.a0;
    v.a1[i] = e.a1;
    v.a2[i] = e.a2;
  }
  static const void* array(const euler_view<T>& v, std::size_t k) noexcept { return k == 0 ? v.a0 : k == 1 ? v.a1 : v.a2; }
  static constexpr std::size_t element_bytes = sizeof(S);
};

template <class T> struct access<mat3_view<T>> {
  using S = std::remove_const_t<T>;
  using value = mat3<S>;
  static constexpr std::size_t arrays = 9;
  ORIENT_BATCH_INLINE static value load(const mat3_view<T>& v, std::size_t i) noexcept {
    return {{v.m[0][i], v.m[1][i], v.m[2][i], v.m[3][i], v.m[4][i], v.m[5][i], v.m[6][i], v.m[7][i], v.m[8][i]}};
  }
  ORIENT_BATCH_INLINE static void store(const mat3_view<T>& v, std::size_t i, const value& a) noexcept {
    // Written out: GCC 12 at -O2 keeps a k-loop over the nine arrays as an inner loop that reloads
    // each pointer per element (to_mat3 f32 9.3 ns/element vs 4.8 for the scalar loop).
    v.m[0][i] = a.data_[0];
    v.m[1][i] = a.data_[1];
    v.m[2][i] = a.data_[2];
    v.m[3][i] = a.data_[3];
    v.m[4][i] = a.data_[4];
    v.m[5][i] = a.data_[5];
    v.m[6][i] = a.data_[6];
    v.m[7][i] = a.data_[7];
    v.m[8][i] = a.data_[8];
  }
  static const void* array(const mat3_view<T>& v, std::size_t k) noexcept { return v.m[k]; }
  static constexpr std::size_t element_bytes = sizeof(S);
};

/// Arrays of structs: components are copied one by one (GCC vectorises that with interleaving
/// permutes; a whole-struct copy is a memcpy it treats less well).
template <class S> ORIENT_BATCH_INLINE quat<S> copy_of(const quat<S>& q) noexcept { return {q.w, q.x, q.y, q.z}; }
template <class S> ORIENT_BATCH_INLINE vec3<S> copy_of(const vec3<S>& v) noexcept { return {v.x, v.y, v.z}; }
template <class S> ORIENT_BATCH_INLINE euler<S> copy_of(const euler<S>& e) noexcept { return {e.a0, e.a1, e.a2}; }
template <class S> ORIENT_BATCH_INLINE mat3<S> copy_of(const mat3<S>& m) noexcept {
  return {{m.data_[0], m.data_[1], m.data_[2], m.data_[3], m.data_[4], m.data_[5], m.data_[6], m.data_[7], m.data_[8]}};
}
template <class S> ORIENT_BATCH_INLINE void assign(quat<S>& d, const quat<S>& q) noexcept {
  d.w = q.w;
  d.x = q.x;
  d.y = q.y;
  d.z = q.z;
}
template <class S> ORIENT_BATCH_INLINE void assign(vec3<S>& d, const vec3<S>& v) noexcept {
  d.x = v.x;
  d.y = v.y;
  d.z = v.z;
}
template <class S> ORIENT_BATCH_INLINE void assign(euler<S>& d, const euler<S>& e) noexcept {
  d.a0 = e.a0;
  d.a1 = e.a1;
  d.a2 = e.a2;
}
template <class S> ORIENT_BATCH_INLINE void assign(mat3<S>& d, const mat3<S>& m) noexcept {
  d.data_[0] = m.data_[0];
  d.data_[1] = m.data_[1];
  d.data_[2] = m.data_[2];
  d.data_[3] = m.data_[3];
  d.data_[4] = m.data_[4];
  d.data_[5] = m.data_[5];
  d.data_[6] = m.data_[6];
  d.data_[7] = m.data_[7];
  d.data_[8] = m.data_[8];
}
template <class S> ORIENT_BATCH_INLINE S copy_of(const S& s) noexcept { return s; }
template <class S> ORIENT_BATCH_INLINE void assign(S& d, const S& s) noexcept { d = s; }

template <class E> struct access<span<E>> {
  using value = std::remove_const_t<E>;
  static constexpr std::size_t arrays = 1;
  ORIENT_BATCH_INLINE static value load(const span<E>& v, std::size_t i) noexcept { return copy_of(v.data[i]); }
  ORIENT_BATCH_INLINE static void store(const span<E>& v, std::size_t i, const value& a) noexcept {
    static_assert(!std::is_const<E>::value, "an output view must be mutable (span<E>, not span<const E>)");
    assign(v.data[i], a);
  }
  static const void* array(const span<E>& v, std::size_t) noexcept { return v.data; }
  static constexpr std::size_t element_bytes = sizeof(E);
};

template <class V> using value_t = typename access<V>::value;

template <class V, class Expected> inline constexpr bool holds_v = std::is_same<value_t<V>, Expected>::value;

template <class V> constexpr std::size_t size_of(const V& v) noexcept { return v.size; }

/// The number of elements a call processes: the smallest size (asserted equal in debug builds).
template <class Out, class... In> constexpr std::size_t common_size(const Out& out, const In&... in) noexcept {
  std::size_t n = size_of(out);
  bool sizes_agree = true;
  ((sizes_agree = sizes_agree && size_of(in) == n, n = size_of(in) < n ? size_of(in) : n), ...);
  ORIENT_ASSERT(sizes_agree, "orient::batch: all views of one call must have the same size");
  (void)sizes_agree;
  return n;
}

/// The loop itself: out[i] = f(in[i]...), every element read before it is written. Vector = false
/// for element functions that call the scalar API (ORIENT_BATCH_VECTOR_ELEMENTS): a plain loop
/// without the vectorisation pragma, which clang would otherwise report (-Wpass-failed) for a loop
/// with calls and branches it cannot vectorise.
template <bool Vector = true, class F, class Out, class... In> inline void map(F f, const Out& out, const In&... in) noexcept {
  const std::size_t n = common_size(out, in...);
  if constexpr (Vector) {
    ORIENT_BATCH_LOOP
    for (std::size_t i = 0; i < n; ++i) access<Out>::store(out, i, f(access<In>::load(in, i)...));
  } else {
    for (std::size_t i = 0; i < n; ++i) access<Out>::store(out, i, f(access<In>::load(in, i)...));
  }
}

/// map as a function of its own, for the Euler dispatch: with 24 loops inlined into one function
/// GCC 12 left some of them scalar (float from_euler); one loop per function vectorises each.
template <bool Vector = true, class F, class Out, class... In>
ORIENT_NOINLINE void map_outlined(F f, const Out& out, const In&... in) noexcept {
  map<Vector>(f, out, in...);
}

// ---- overlap check (validate) ---------------------------------------------------------------------

struct byte_range {
  std::uintptr_t begin, end;
};

template <class V> void ranges_of(const V& v, std::size_t n, byte_range* r, std::size_t& count) noexcept {
  for (std::size_t k = 0; k < access<V>::arrays; ++k) {
    const std::uintptr_t b = reinterpret_cast<std::uintptr_t>(access<V>::array(v, k));
    r[count++] = {b, b + n * access<V>::element_bytes};
  }
}

inline bool overlaps(const byte_range& a, const byte_range& b) noexcept { return a.begin < b.end && b.begin < a.end; }
inline bool same(const byte_range& a, const byte_range& b) noexcept { return a.begin == b.begin && a.end == b.end; }

// ---- branch-free square root and reciprocal square root -----------------------------------------

template <class T> struct bits_of;
template <> struct bits_of<float> { using type = std::uint32_t; };
template <> struct bits_of<double> { using type = std::uint64_t; };

template <class T> ORIENT_BATCH_INLINE typename bits_of<T>::type to_bits(T v) noexcept {
  typename bits_of<T>::type b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
template <class T> ORIENT_BATCH_INLINE T from_bits(typename bits_of<T>::type b) noexcept {
  T v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

/// Branch-free select c ? a : b by bit masks (kernels.hpp's pick, for float and double). Plain
/// ternaries here let GCC thread the conditions into the caller's (atan2 of a square root
/// became control flow that blocked vectorisation); masks stay data flow.
template <class T> ORIENT_BATCH_INLINE T sel(bool c, T a, T b) noexcept {
  using U = typename bits_of<T>::type;
  const U m = static_cast<U>(U(0) - static_cast<U>(c));
  return from_bits<T>(static_cast<U>((to_bits(a) & m) | (to_bits(b) & static_cast<U>(~m))));
}

/// Constants of the Newton reciprocal square root for T:
///   guess   y0 = bits^-1(magic - bits(x) / 2), relative error < 3.5 % for every normal x (the
///           exponent is halved and negated, the linear interpolation of the significand is off
///           by at most that; Lomont 2003, "Fast inverse square root", gives the constants)
///   steps   y <- y (3/2 - (x/2) y^2): the relative error e goes to ~(3/2) e^2, so
///           3.5e-2 -> 1.8e-3 -> 5e-6 -> 4e-11 -> 2e-21; float needs 3 steps (below its rounding),
///           double 4.
///   tiny    below `tiny` (subnormal range and just above) x is first scaled by 2^(2 s), which
///           the guess needs (subnormal bits are not log-linear), and the result by 2^-s.
template <class T> struct rsqrt_constants;
template <> struct rsqrt_constants<float> {
  static constexpr std::uint32_t magic = 0x5f375a86u;
  static constexpr int steps = 3;
  static constexpr float tiny = 0x1p-100f, up = 0x1p60f, back = 0x1p30f;
};
template <> struct rsqrt_constants<double> {
  static constexpr std::uint64_t magic = 0x5fe6eb50c7b537a9u;
  static constexpr int steps = 4;
  static constexpr double tiny = 0x1p-900, up = 0x1p200, back = 0x1p100;
};

/// The guess and Newton steps of rsqrt_constants for a normal x (1/sqrt(x) to T's rounding), finite
/// for x = 0; no scaling, no special cases.
template <class T> ORIENT_BATCH_INLINE T rsqrt_newton(T x) noexcept {
  using C = rsqrt_constants<T>;
  T y = from_bits<T>(static_cast<typename bits_of<T>::type>(C::magic - (to_bits(x) >> 1)));
  const T h = T(0.5) * x;
  for (int k = 0; k < C::steps; ++k) y = y * (T(1.5) - h * y * y);
  return y;
}

/// 1/sqrt(xs) of the scaled argument xs (x itself, or x 2^(2s) for tiny x), finite for x = 0;
/// no special cases (see rsqrt/sqrt).
template <class T> ORIENT_BATCH_INLINE T rsqrt_scaled(T x, T& xs, bool& tiny) noexcept {
  using C = rsqrt_constants<T>;
  tiny = x < C::tiny;
  xs = sel(tiny, x * C::up, x);
  return rsqrt_newton(xs);
}

/// std::copysign(m, s) for m >= 0 (or NaN) by bit masks: clang 14 does not vectorise the call.
template <class T> ORIENT_BATCH_INLINE T copy_sign(T m, T s) noexcept {
  using U = typename bits_of<T>::type;
  constexpr U sign_bit = U(1) << (sizeof(U) * 8 - 1);
  return from_bits<T>(static_cast<U>((to_bits(m) & ~sign_bit) | (to_bits(s) & sign_bit)));
}

/// 1/sqrt(x): +inf for +-0, 0 for +inf, NaN for x < 0 and NaN (IEEE's 1/sqrt). Branch-free.
/// Error (rsqrt_constants): the Newton steps converge below T's rounding, so the result carries the
/// rounding of the last step only: <= 1.5 ulp (tests/batch_test.cpp checks it against 1/std::sqrt).
template <class T> ORIENT_BATCH_INLINE T rsqrt(T x) noexcept {
  constexpr T inf = std::numeric_limits<T>::infinity();
  T xs;
  bool tiny;
  const T ys = rsqrt_scaled(x, xs, tiny);
  const T y = sel(tiny, ys * rsqrt_constants<T>::back, ys);
  const T r = sel(x == T(0), inf, sel(x == inf, T(0), y));
  return sel(x < T(0), std::numeric_limits<T>::quiet_NaN(), r);
}

/// sqrt(x) = x / sqrt(x), with one Newton correction s + (x - s^2) y/2 of s = x y, done on the
/// scaled argument (so that subnormal x keep full precision): <= 1 ulp. sqrt(+-0) = +-0,
/// sqrt(+inf) = +inf, NaN for x < 0 and NaN. Branch-free. Where subnormals are flushed to zero
/// (FTZ, as -ffast-math sets it), sqrt and rsqrt of x above about 1 / (64 min(T)) are inaccurate
/// (the Newton steps' y^2, near 1 / x, is subnormal); the batch ops only pass them arguments of
/// order |q|^2 <= 16.
template <class T> ORIENT_BATCH_INLINE T sqrt(T x) noexcept {
  constexpr T inf = std::numeric_limits<T>::infinity();
  T xs;
  bool tiny;
  const T y = rsqrt_scaled(x, xs, tiny);  // finite for x = 0, so 0 * y = 0 below
  const T s0 = xs * y;
  const T s1 = s0 + (xs - s0 * s0) * (T(0.5) * y);
  const T s = sel(tiny, s1 * (T(1) / rsqrt_constants<T>::back), s1);  // exact power-of-two scaling
  const T r = sel(x == inf, inf, sel(x == T(0), x, s));
  return sel(x < T(0), std::numeric_limits<T>::quiet_NaN(), r);
}

/// The working type of the Euler extraction (as the scalar to_euler: float is computed in double).
template <class T> using work_t = orient::detail::euler_work_t<T>;

// ---- element functions (the scalar formulas, branch-free) -----------------------------------------

/// nlerp / slerp's b' = sign(a . b) b, canonical(b) when a . b == 0 (detail::same_hemisphere),
/// as one sign factor.
template <class T> ORIENT_BATCH_INLINE quat<T> same_hemisphere_v(const quat<T>& a, const quat<T>& b) noexcept {
  const T d = dot(a, b);
  // Flat selects (a nested ternary chain is control flow GCC does not always if-convert).
  T lead = b.z;
  lead = sel(b.y != T(0), b.y, lead);
  lead = sel(b.x != T(0), b.x, lead);
  lead = sel(b.w != T(0), b.w, lead);
  const T key = sel((d < T(0)) | (d > T(0)), d, lead);
  const T s = sel(key < T(0), T(-1), T(1));
  return s * b;
}

/// The range [below, above] of |c|^2 over which normalize_map uses the Newton reciprocal square
/// root directly: float 2^+-120, double 2^+-1000. Inside it y ~ 1 / |c| and the steps' y^2 and
/// h y^2 are normal numbers, so the result is as accurate as for |c| = 1 (the steps are exact under
/// scaling by an even power of two).
template <class T> struct normalize_range;
template <> struct normalize_range<float> { static constexpr float above = 0x1p120f, below = 0x1p-120f; };
template <> struct normalize_range<double> { static constexpr double above = 0x1p1000, below = 0x1p-1000; };

/// The loop of normalize and nlerp (vector element bodies): out[i] = c / |c| with c = f(in[i]...),
/// by the Newton reciprocal square root of |c|^2 (rsqrt_newton, <= 1.5 ulp). Where |c|^2 leaves
/// normalize_range -- |c|^2 over- or underflowed (huge, tiny, subnormal components), c = 0, or an
/// infinite component -- the loop stores c itself and notes it in an OR-reduced flag; only then a
/// second, scalar pass finishes every stored element that is not unit (|v|^2 outside (1/2, 2): those
/// c, and NaN elements, which stay NaN) with orient::normalize, whose scaled branch gives the unit
/// result (NaN for zero and infinite c). The second pass reads and writes out only, so in-place
/// calls (out == an input, or any exact aliasing validate() accepts) are fine. For the common case
/// the vector loop is all there is: two comparisons and one select per component besides the
/// Newton steps, none of rsqrt's special cases (tiny-argument scaling, zero / inf / negative
/// selects) on the dependency chain; the result equals c * rsqrt(|c|^2) bit for bit for |c|^2 in
/// [2^-100, above] (docs/batch.md has the speed).
template <class F, class Out, class... In> inline void normalize_map(F f, const Out& out, const In&... in) noexcept {
  using S = typename value_t<Out>::value_type;
  using U = typename bits_of<S>::type;
  using R = normalize_range<S>;
  const std::size_t n = common_size(out, in...);
  U outside = 0;
  ORIENT_BATCH_LOOP
  for (std::size_t i = 0; i < n; ++i) {
    // cppcheck-suppress redundantAssignment ; false positive of cppcheck 2.10: f is the callable parameter, called, not assigned
    const quat<S> c = f(access<In>::load(in, i)...);
    const S n2 = dot(c, c);
    const bool keep = (n2 > R::above) | (n2 < R::below);
    const quat<S> r = c * rsqrt_newton(n2);
    access<Out>::store(out, i, quat<S>{sel(keep, c.w, r.w), sel(keep, c.x, r.x), sel(keep, c.y, r.y), sel(keep, c.z, r.z)});
    outside |= static_cast<U>(keep);
  }
  if (outside == 0) return;
  for (std::size_t i = 0; i < n; ++i) {
    const quat<S> v = access<Out>::load(out, i);
    const S v2 = dot(v, v);
    if (!(v2 > S(0.5) && v2 < S(2))) access<Out>::store(out, i, orient::normalize(v));
  }
}

/// to_quat(mat3) with the four magnitudes computed together and the largest-component choice as
/// selects (rotation_matrix.hpp has the derivation).
template <class T> ORIENT_BATCH_INLINE quat<T> to_quat_v(const mat3<T>& m) noexcept {
  const T r00 = m(0, 0), r11 = m(1, 1), r22 = m(2, 2);
  const T wx = m(2, 1) - m(1, 2), wy = m(0, 2) - m(2, 0), wz = m(1, 0) - m(0, 1);
  const T xy = m(1, 0) + m(0, 1), xz = m(0, 2) + m(2, 0), yz = m(2, 1) + m(1, 2);
  const T dw = r00 + r11 + r22, dx = r00 - r11 - r22, dy = r11 - r00 - r22, dz = r22 - r00 - r11;
  const auto magnitude = [](T d, T a, T b, T c) {
    const T big = T(1) + d, small_value = (a * a + b * b + c * c) / (T(3) - d);
    return T(0.5) * sqrt(sel(d > T(0), big, small_value));
  };
  const T w = magnitude(dw, wx, wy, wz), x = magnitude(dx, wx, xy, xz);
  const T y = magnitude(dy, wy, xy, yz), z = magnitude(dz, wz, xz, yz);
  const bool kw = (dw >= dx) & (dw >= dy) & (dw >= dz);
  const bool kx = (!kw) & (dx >= dy) & (dx >= dz);
  const bool ky = (!kw) & (!kx) & (dy >= dz);
  // Bitwise & and selects: GCC 12 keeps && chains and ternaries here as control flow for AVX2
  // targets (the loop then stays scalar; AVX-512's mask registers if-convert them).
  const T sw = sel(kw, T(1), sel(kx, wx, sel(ky, wy, wz)));
  const T sx = sel(kw, wx, sel(kx, T(1), sel(ky, xy, xz)));
  const T sy = sel(kw, wy, sel(kx, xy, sel(ky, T(1), yz)));
  const T sz = sel(kw, wz, sel(kx, xz, sel(ky, yz, T(1))));
  const quat<T> q{copy_sign(w, sw), copy_sign(x, sx), copy_sign(y, sy), copy_sign(z, sz)};
  const T flip = sel(q.w < T(0), T(-1), T(1));
  return flip * q;
}

/// nlerp's quaternion before the normalisation: (1 - t) a + t b', b' = same_hemisphere_v(a, b).
template <class T> ORIENT_BATCH_INLINE quat<T> nlerp_sum_v(const quat<T>& a, const quat<T>& b, T t) noexcept {
  const quat<T> bb = same_hemisphere_v(a, b);
  return (T(1) - t) * a + t * bb;
}

/// atan t for t = tan(A/2) in [0, 1] (b' is in a's hemisphere, so A <= pi/2) and u = t^2:
/// kernels::detail::atan_unit_d / _f (float evaluated in float, twice the lanes of a double
/// evaluation).
template <class T> ORIENT_BATCH_INLINE T slerp_half_angle(T t, T u) noexcept {
  if constexpr (std::is_same<T, float>::value)
    return kernels::detail::atan_unit_f(t, u);
  else
    return kernels::detail::atan_unit_d(t, u);
}

/// sincos(t A) for slerp_v: float evaluated in float (twice the lanes of the double evaluation;
/// |x| <= 2^18 pi/2, absolute error 0.77 eps for |x| <= 3.5, kernels_test); double as
/// kernels::sincos_bounded, with the 32-bit quadrant index (kernels::detail::sincos_d_lanes32, same
/// results: it lets GCC interleave two vectors of the latency-bound loop).
template <class T> ORIENT_BATCH_INLINE kernels::sincos_result<T> slerp_sincos(T x) noexcept {
  if constexpr (std::is_same<T, float>::value)
    return kernels::detail::sincos_in_float(x);
  else
    return kernels::detail::sincos_d_lanes32(x);
}

/// orient::slerp's result r = sin((1-t) A)/sin A a + sin(t A)/sin A b' with one sincos: with
/// nd = |a - b'|, ns = |a + b'| and p = nd ns = sqrt(nd^2 ns^2) (one square root),
///   tan(A/2) = nd / ns = p / ns^2,  tan^2(A/2) = nd^2 / ns^2,  A/2 = atan(tan(A/2))  (slerp_half_angle),
///   sin A = 2 p / (nd^2 + ns^2),  cos A = (ns^2 - nd^2) / (nd^2 + ns^2)
/// exactly in real arithmetic (ns^2 - nd^2 cancels only near A = pi/2, where cot A ~ 0 and its
/// absolute error stays at a few eps; b' is in a's hemisphere, so A <= pi/2 and tan(A/2) <= 1), and
/// with sin((1-t) A) = sin A cos tA - cos A sin tA the weights are
///   s1 = sin(tA) / sin A,  s0 = cos(tA) - cot(A) sin(tA),
/// from one sincos(tA) (slerp_sincos) and one division 1 / (2 p) shared by 1/sin A and cot A.
/// (The scalar slerp takes sinc((1-t) A), sinc(t A) and sinc(A): two kernels and four more
/// divisions.) p = 0 (nd = 0: a == b' to rounding) gives the weights 1 - t, t.
/// The loop is latency-bound (GCC's vector body holds one or two elements' dependency chains), so
/// the formula is chosen for a short chain: the three divisions depend on p or on nothing but the
/// norms and run side by side, and the atan is one polynomial in tan^2 without an octant reduction
/// or a division of its own (kernels::atan2 before). tan(A/2) = nd^2 / p would save the division by
/// ns^2 through 1 / p, and a reciprocal square root the square root, but both measured less
/// accurate (2.1-2.5 eps in the variants measured) and no faster. Measured over 2^20 random pairs (angles from 1e-9 to pi,
/// every 97th exactly 180 degrees, t in [0, 1], q and -q) against long double: 1.71 eps (float)
/// and 1.72 eps (double) per component, 2.5 eps from the scalar slerp. Speed, g++ 12 -O3
/// -march=native (AVX-512), ns per element, scratch A/B: double 6.6 -> 4.5 (this formula and the
/// 32-bit quadrant index), float 2.6 -> 2.1.
template <class T> ORIENT_BATCH_INLINE quat<T> slerp_v(const quat<T>& a, const quat<T>& b, T t) noexcept {
  const quat<T> bb = same_hemisphere_v(a, b);
  const quat<T> d = a - bb, s = a + bb;
  const T nd2 = dot(d, d), ns2 = dot(s, s);
  const T p = sqrt(nd2 * ns2);  // nd ns
  const T angle = T(2) * slerp_half_angle(p / ns2, nd2 / ns2);
  const T u = T(1) - t;
  const T rec = T(1) / (T(2) * p);  // inf for p = 0 (nd = 0): not used then
  const T inv_sin_a = (nd2 + ns2) * rec, cot_a = (ns2 - nd2) * rec;
  const bool zero = p == T(0);
  const auto sc = slerp_sincos(t * angle);
  const T s0 = sel(zero, u, sc.cos - cot_a * sc.sin);
  const T s1 = sel(zero, t, sc.sin * inv_sin_a);
  const quat<T> r = s0 * a + s1 * bb;
  // Bitwise & of the comparisons: && would be control flow that GCC does not if-convert here. As in
  // the scalar slerp, a == b' returns a only for a finite t (t - t == 0): slerp(a, a, NaN) is NaN.
  const bool equal = (a.w == bb.w) & (a.x == bb.x) & (a.y == bb.y) & (a.z == bb.z) & (t - t == T(0));
  return {sel(equal, a.w, r.w), sel(equal, a.x, r.x), sel(equal, a.y, r.y), sel(equal, a.z, r.z)};
}

/// from_euler for the convention euler_orders[I] (axes known at compile time).
template <std::size_t I, class T> ORIENT_BATCH_INLINE quat<T> from_euler_v(const euler<T>& e) noexcept {
  constexpr euler_order order = euler_orders[I];
  constexpr bool in = order.is_intrinsic();
  constexpr std::size_t first = order.axis(in ? 2 : 0), mid = order.axis(1), last = order.axis(in ? 0 : 2);
  const auto c0 = kernels::sincos_bounded((in ? e.a2 : e.a0) / T(2));
  const auto c1 = kernels::sincos_bounded(e.a1 / T(2));
  const auto c2 = kernels::sincos_bounded((in ? e.a0 : e.a2) / T(2));
  quat<T> q = orient::detail::axis_quat(first, c0.cos, c0.sin);
  q = orient::detail::axis_times(mid, c1.cos, c1.sin, q);
  return orient::detail::axis_times(last, c2.cos, c2.sin, q);
}

/// atan2 in the Euler working precision: for float input (W = double) the float-accuracy kernel
/// evaluated in double (its 2^-35 relative error is far below float's rounding), for double the
/// double kernel.
template <class T> ORIENT_BATCH_INLINE work_t<T> euler_atan2(work_t<T> y, work_t<T> x) noexcept {
  if constexpr (std::is_same<T, float>::value)
    return kernels::detail::atan2_d<true>(y, x);
  else
    return kernels::atan2(y, x);
}

/// to_euler (detail::decompose_in with the default lock tolerance, full = false) for the
/// convention euler_orders[I], every choice a select. The scalar's lock branch takes one atan2 of
/// (2AB, (A-B)(A+B)) or (2CD, (C-D)(C+D)); here its arguments are selected into the atan2 that
/// computes the outer angle otherwise, so an element costs three atan2 whether locked or not.
template <std::size_t I, class T> ORIENT_BATCH_INLINE euler<T> to_euler_v(const quat<T>& qt) noexcept {
  using W = work_t<T>;
  constexpr euler_order order = euler_orders[I];
  constexpr bool in = order.is_intrinsic();
  constexpr std::size_t i = order.axis(in ? 2 : 0), j = order.axis(1), k = order.axis(in ? 0 : 2);
  constexpr std::size_t l = 3 - i - j;
  constexpr bool tait_bryan = k != i;
  constexpr W eps = (j == (i + 1) % 3) ? W(1) : W(-1);
  constexpr W sign = tait_bryan ? eps : W(1);
  const W qw = static_cast<W>(qt.w);
  const W v[3] = {static_cast<W>(qt.x), static_cast<W>(qt.y), static_cast<W>(qt.z)};
  W A, B, C, D;
  if constexpr (!tait_bryan) {
    A = qw;
    B = v[i];
    C = v[j];
    D = eps * v[l];
  } else {
    A = qw - v[j];
    B = v[i] + eps * v[l];
    C = v[j] + qw;
    D = eps * v[l] - v[i];
  }
  const W rab = sqrt(A * A + B * B), rcd = sqrt(C * C + D * D);
  const bool valid = rab + rcd > W(0);
  const bool near_zero = rcd <= rab;
  const W small_value = sel(near_zero, rcd, rab), large = sel(near_zero, rab, rcd);
  constexpr W half_tol = static_cast<W>(orient::detail::default_lock_tolerance<T>) / W(2);
  const bool lock = small_value <= large * half_tol;
  constexpr W half_pi = pi_v<W> / W(2);
  const W lock_a1 = tait_bryan ? sel(near_zero, -half_pi, half_pi) : sel(near_zero, W(0), pi_v<W>);
  const W free_a1 = tait_bryan ? W(2) * euler_atan2<T>(rcd - rab, rcd + rab) : W(2) * euler_atan2<T>(rcd, rab);
  const W a1 = sel(lock, lock_a1, free_a1);
  // At lock: 2p = arg((A + iB)^2) near b = 0, 2m = arg((C + iD)^2) near b = pi.
  const W ly = sel(near_zero, W(2) * A * B, W(2) * C * D);
  const W lx = sel(near_zero, (A - B) * (A + B), (C - D) * (C + D));
  const W y0 = B * C - A * D, x0 = A * C + B * D, y2 = B * C + A * D, x2 = A * C - B * D;
  W e0, e2;
  if constexpr (!in) {
    // Extrinsic: E2 = 0 and E0 = 2p (near 0) or -2m (near pi) at lock.
    const W t0 = euler_atan2<T>(sel(lock, ly, y0), sel(lock, lx, x0));
    e0 = sel(lock & (!near_zero), -t0, t0);
    e2 = sel(lock, W(0), sign * euler_atan2<T>(y2, x2));
  } else {
    // Intrinsic: E0 = 0 and E2 = sign 2p (near 0) or sign 2m (near pi) at lock.
    e0 = sel(lock, W(0), euler_atan2<T>(y0, x0));
    e2 = sign * euler_atan2<T>(sel(lock, ly, y2), sel(lock, lx, x2));
  }
  constexpr W nan = std::numeric_limits<W>::quiet_NaN();
  const W u0 = in ? e2 : e0, u2 = in ? e0 : e2;
  return {static_cast<T>(sel(valid, u0, nan)), static_cast<T>(sel(valid, a1, nan)), static_cast<T>(sel(valid, u2, nan))};
}

// ---- element dispatch: the bodies above, or the scalar API (ORIENT_BATCH_VECTOR_ELEMENTS) -------

template <class T> ORIENT_BATCH_INLINE quat<T> to_quat_e(const mat3<T>& m) noexcept {
  if constexpr (vector_elements)
    return to_quat_v(m);
  else
    return orient::to_quat(m);
}
/// normalize and nlerp in float keep the vector body on every target: with SSE2 alone GCC
/// vectorises them (4 lanes), 1.6x (normalize) and 1.1x (nlerp) faster than the scalar loop at -O3
/// and 1.1x / 1.04x at -O2; in double, and for the other ops, the vector body is slower there.
template <class T> inline constexpr bool vector_normalize = vector_elements || std::is_same<T, float>::value;

template <class T> ORIENT_BATCH_INLINE quat<T> slerp_e(const quat<T>& a, const quat<T>& b, T t) noexcept {
  if constexpr (vector_elements)
    return slerp_v(a, b, t);
  else
    return orient::slerp(a, b, t);
}
template <std::size_t I, class T> ORIENT_BATCH_INLINE quat<T> from_euler_e(const euler<T>& e) noexcept {
  if constexpr (vector_elements)
    return from_euler_v<I>(e);
  else
    return orient::from_euler(e, euler_orders[I]);
}
template <std::size_t I, class T> ORIENT_BATCH_INLINE euler<T> to_euler_e(const quat<T>& q) noexcept {
  if constexpr (vector_elements)
    return to_euler_v<I>(q);
  else
    return orient::to_euler(q, euler_orders[I]);
}

/// Calls f(std::integral_constant<std::size_t, order.index()>) once: the convention becomes a
/// template argument, so the loop inside f has no per-element dispatch. false for an invalid order.
template <class F, std::size_t... I> inline bool with_order(const euler_order& order, F&& f, std::index_sequence<I...>) noexcept {
  const std::size_t idx = order.index();
  return ((idx == I ? (f(std::integral_constant<std::size_t, I>{}), true) : false) || ...);
}

template <class Out> inline void fill_nan(const Out& out) noexcept {
  using V = value_t<Out>;
  using S = typename V::value_type;
  constexpr S nan = std::numeric_limits<S>::quiet_NaN();
  V value{};
  if constexpr (std::is_same<V, quat<S>>::value)
    value = {nan, nan, nan, nan};
  else
    value = {nan, nan, nan};
  for (std::size_t i = 0; i < out.size; ++i) access<Out>::store(out, i, value);
}

}  // namespace detail

// ---- validation -----------------------------------------------------------------------------------

/// Checks one call's views: view_error::size_mismatch unless all have out's size; view_error::overlap
/// when an output array overlaps an input array without being exactly it (same start, same size),
/// or overlaps another output array. Pass the output view(s) first, as in the call.
/// Example: if (batch::validate(out, a, b) == batch::view_error::ok) batch::multiply(a, b, out);
template <class Out, class... In> inline view_error validate(const Out& out, const In&... in) noexcept {
  const std::size_t n = out.size;
  if (!((in.size == n) && ...)) return view_error::size_mismatch;
  detail::byte_range outs[9], ins[9 * (sizeof...(In) + 1)];
  std::size_t n_out = 0, n_in = 0;
  detail::ranges_of(out, n, outs, n_out);
  (detail::ranges_of(in, n, ins, n_in), ...);
  if (n == 0) return view_error::ok;
  for (std::size_t a = 0; a < n_out; ++a) {
    for (std::size_t b = a + 1; b < n_out; ++b)
      if (detail::overlaps(outs[a], outs[b])) return view_error::overlap;
    for (std::size_t b = 0; b < n_in; ++b)
      if (detail::overlaps(outs[a], ins[b]) && !detail::same(outs[a], ins[b])) return view_error::overlap;
  }
  return view_error::ok;
}

// ---- operations -----------------------------------------------------------------------------------

/// out[i] = a[i] * b[i], the Hamilton product (quaternion.hpp): 16 multiplications, 12 additions.
template <class A, class B, class Out> inline void multiply(const A& a, const B& b, const Out& out) noexcept {
  using Q = detail::value_t<Out>;
  static_assert(detail::holds_v<A, Q> && detail::holds_v<B, Q>, "multiply: quaternion views of one scalar type");
  detail::map([](const Q& p, const Q& q) ORIENT_BATCH_LAMBDA { return p * q; }, out, a, b);
}

/// out[i] = rotate(q, v[i]) for one quaternion q (non-zero, not necessarily unit): q's rotation
/// matrix R = to_mat3(q) is formed once and applied as R v (9 multiplications, 6 additions).
template <class S, class V, class Out> inline void rotate(const quat<S>& q, const V& v, const Out& out) noexcept {
  static_assert(detail::holds_v<V, vec3<S>> && detail::holds_v<Out, vec3<S>>, "rotate: vector views of q's scalar type");
  const mat3<S> m = to_mat3(q);
  const S m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2), m10 = m(1, 0), m11 = m(1, 1), m12 = m(1, 2), m20 = m(2, 0), m21 = m(2, 1),
          m22 = m(2, 2);
  detail::map(
      [=](const vec3<S>& a) ORIENT_BATCH_LAMBDA {
        return vec3<S>{m00 * a.x + m01 * a.y + m02 * a.z, m10 * a.x + m11 * a.y + m12 * a.z, m20 * a.x + m21 * a.y + m22 * a.z};
      },
      out, v);
}

/// out[i] = rotate(q[i], v[i]), orient::rotate's formula (t = s (u x v), v' = v + w t + u x t,
/// s = 2/|q|^2): one division and 36 multiply/add per element.
/// (Overload resolution picks the one-quaternion rotate above for a quat<S>: it is more specialised.)
template <class Q, class V, class Out> inline void rotate(const Q& q, const V& v, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(detail::holds_v<Q, quat<S>> && detail::holds_v<V, vec3<S>> && detail::holds_v<Out, vec3<S>>,
                "rotate: a quaternion view and vector views of one scalar type");
  detail::map([](const quat<S>& p, const vec3<S>& a) ORIENT_BATCH_LAMBDA { return orient::rotate(p, a); }, out, q, v);
}

/// out[i] = to_mat3(q[i]) (rotation_matrix.hpp: homogeneous diagonal, 1/|q|^2 applied once), to a
/// mat3_view (nine arrays) or a span<mat3<T>>.
template <class Q, class Out> inline void to_mat3(const Q& q, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(detail::holds_v<Q, quat<S>> && detail::holds_v<Out, mat3<S>>, "to_mat3: quaternion view in, matrix view out");
  detail::map([](const quat<S>& p) ORIENT_BATCH_LAMBDA { return orient::to_mat3(p); }, out, q);
}

/// out[i] = to_quat(m[i]) for rotation matrices: the scalar to_quat's method (Sarabandi-Thomas
/// magnitudes, signs from the largest component, w >= 0), with the choice of the largest
/// component made by selects and orient's branch-free sqrt. Same domain as the scalar (use the
/// scalar checked_to_quat for untrusted matrices).
template <class M, class Out> inline void to_quat(const M& m, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(detail::holds_v<M, mat3<S>> && detail::holds_v<Out, quat<S>>, "to_quat: matrix view in, quaternion view out");
  detail::map<vector_elements>([](const mat3<S>& a) ORIENT_BATCH_LAMBDA { return detail::to_quat_e(a); }, out, m);
}

/// out[i] = q[i] / |q[i]| by a Newton reciprocal square root (detail::normalize_map, <= 1.5 ulp);
/// like the scalar normalize, huge, tiny and subnormal quaternions give the unit result (a second,
/// scalar pass over the batch finishes them, only when there are any), a zero quaternion or an
/// infinite component NaN.
template <class Q, class Out> inline void normalize(const Q& q, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(detail::holds_v<Q, quat<S>> && detail::holds_v<Out, quat<S>>, "normalize: quaternion views");
  if constexpr (detail::vector_normalize<S>)
    detail::normalize_map([](const quat<S>& p) ORIENT_BATCH_LAMBDA { return p; }, out, q);
  else
    detail::map<false>([](const quat<S>& p) { return orient::normalize(p); }, out, q);
}

/// out[i] = nlerp(a[i], b[i], t[i]) (shortest arc, slerp.hpp), t a span<const T>; the normalisation
/// as in normalize (so also for a huge t, where (1 - t) a + t b' overflows T when squared).
template <class A, class B, class Tv, class Out> inline void nlerp(const A& a, const B& b, const Tv& t, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(
      detail::holds_v<A, quat<S>> && detail::holds_v<B, quat<S>> && detail::holds_v<Out, quat<S>> && detail::holds_v<Tv, S>,
      "nlerp: quaternion views and a span of parameters of one scalar type");
  if constexpr (detail::vector_normalize<S>)
    detail::normalize_map(
        [](const quat<S>& p, const quat<S>& q, S u) ORIENT_BATCH_LAMBDA { return detail::nlerp_sum_v(p, q, u); }, out, a, b, t);
  else
    detail::map<false>([](const quat<S>& p, const quat<S>& q, S u) { return orient::nlerp(p, q, u); }, out, a, b, t);
}

/// out[i] = slerp(a[i], b[i], t[i]) (shortest arc, as orient::slerp in slerp.hpp; the formula with
/// one sincos(t A) is at detail::slerp_v). A <= pi/2, so |t| <= 2^18 (float) / 2^12 (double) keeps
/// t A inside the sincos kernels' domains (2^18 pi/2, 2^14).
template <class A, class B, class Tv, class Out> inline void slerp(const A& a, const B& b, const Tv& t, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(
      detail::holds_v<A, quat<S>> && detail::holds_v<B, quat<S>> && detail::holds_v<Out, quat<S>> && detail::holds_v<Tv, S>,
      "slerp: quaternion views and a span of parameters of one scalar type");
  detail::map<vector_elements>(
      [](const quat<S>& p, const quat<S>& q, S u) ORIENT_BATCH_LAMBDA { return detail::slerp_e(p, q, u); }, out, a, b, t);
}

/// out[i] = from_euler(e[i], order) (euler.hpp: product of the three elementary half-angle
/// quaternions), sin/cos by kernels::sincos_bounded: |angles| <= 2^21 (float) / 2^15 (double).
/// The convention is dispatched once (24 loop instantiations); an invalid order fills out with NaN.
template <class E, class Out> inline void from_euler(const E& e, const euler_order& order, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(detail::holds_v<E, euler<S>> && detail::holds_v<Out, quat<S>>, "from_euler: Euler view in, quaternion view out");
  const bool done = detail::with_order(
      order,
      [&](auto index) {
        constexpr std::size_t I = decltype(index)::value;
        detail::map_outlined<vector_elements>([](const euler<S>& a) ORIENT_BATCH_LAMBDA { return detail::from_euler_e<I>(a); },
                                              out, e);
      },
      std::make_index_sequence<24>{});
  if (!done) detail::fill_nan(out);
}

/// out[i] = to_euler(q[i], order) (euler.hpp: Bernardes-Viollet with product-of-complex outer
/// angles, canonical ranges, gimbal lock at the default tolerance with a2 = 0), float computed in
/// double as the scalar does, atan2 by orient's kernel. Convention dispatched once; an invalid
/// order fills out with NaN.
template <class Q, class Out> inline void to_euler(const Q& q, const euler_order& order, const Out& out) noexcept {
  using S = typename detail::value_t<Out>::value_type;
  static_assert(detail::holds_v<Q, quat<S>> && detail::holds_v<Out, euler<S>>, "to_euler: quaternion view in, Euler view out");
  const bool done = detail::with_order(
      order,
      [&](auto index) {
        constexpr std::size_t I = decltype(index)::value;
        detail::map_outlined<vector_elements>([](const quat<S>& a) ORIENT_BATCH_LAMBDA { return detail::to_euler_e<I>(a); }, out,
                                              q);
      },
      std::make_index_sequence<24>{});
  if (!done) detail::fill_nan(out);
}

}  // namespace batch
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
