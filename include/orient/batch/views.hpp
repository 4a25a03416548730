/// \file
/// orient/batch/views.hpp: the views the batch layer (orient/batch.hpp) reads and writes, and how
/// one element is loaded from and stored into each (namespace orient::batch).
///
/// Views (aggregates, pointer(s) + element count; T is float or double, const T for inputs):
///
///       span<E>          E* data, size          E = T, quat<T>, vec3<T>, mat3<T>, euler<T> (arrays of structs)
///       quat_view<T>     T *w, *x, *y, *z, size (structure of arrays)
///       vec3_view<T>     T *x, *y, *z, size
///       euler_view<T>    T *a0, *a1, *a2, size
///       mat3_view<T>     T* m[9], size          m[col * 3 + row], the column-major order of mat3::elements
///       xyzw_view<T>     T* data, size          quaternions interleaved x, y, z, w (glTF, GPU buffers, the
///                                               memory order of GLM's, Eigen's, DirectXMath's, Unity's and
///                                               Unreal's quaternions); span<quat<T>> is interleaved w, x, y, z
///
/// A mutable view converts to its const view. Every batch function takes any mix of the matching
/// views: e.g. multiply(quat_view<const float>, span<const quat<float>>, quat_view<float>).
///
/// Preconditions of every batch call (orient/batch/validation.hpp checks them on request):
///
///   - Sizes: every view of one call must have the same size. Checked by ORIENT_ASSERT (debug
///     builds); in every build the loop runs over the smallest size, so a mismatch never reads or
///     writes out of bounds.
///   - Aliasing: an output array may be exactly an input array (same pointer; in-place, e.g.
///     normalize(q, q), or to_euler writing a0..a2 over q's x, y, z), because every element is read
///     completely before it is written; any other overlap of an output with an input, or of two
///     outputs, is undefined (the loops are marked free of loop-carried dependences:
///     ORIENT_BATCH_LOOP). validate() reports it as view_error::overlap.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "../config.hpp"
#include "../euler.hpp"
#include "../matrix.hpp"
#include "../quaternion.hpp"
#include "../vector.hpp"

/// The loop annotation: no loop-carried dependences through memory (see "Aliasing" above). For
/// clang also two vector iterations interleaved: the long element bodies (slerp, the Euler
/// conversions, to_quat) are latency-bound, and clang otherwise runs one vector's dependency chain
/// at a time (clang 14 -O3 -march=native, batch_*/orient, interleaved vs not: slerp f64 1.46x, the
/// Euler and matrix conversions and nlerp 1.1-1.33x, the short arithmetic loops within +-8 %).
/// GCC has no such pragma; there a 32-bit lane type does it for slerp (kernels::detail::sincos_d_lanes32).
/// (platform.hpp's ORIENT_VECTOR_LOOP.)
#define ORIENT_BATCH_LOOP ORIENT_VECTOR_LOOP

/// The batch layer's element functions are forced inline into the loops that call them, so that
/// each loop body is one straight-line block the vectoriser can widen.
#define ORIENT_BATCH_INLINE ORIENT_FORCE_INLINE
/// On the element lambdas: clang 14 otherwise keeps the larger ones (slerp, to_quat) out of line,
/// and a loop with a call does not vectorise.
#define ORIENT_BATCH_LAMBDA ORIENT_FORCE_INLINE_LAMBDA

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {
/// The batch layer: orient's operations over arrays (structure-of-arrays views and arrays of structs),
/// written so that the loops vectorise (orient/batch.hpp, docs/batch.md).
namespace batch {

// ---- views ---------------------------------------------------------------------------------------

/// A contiguous array of E (E = T, quat<T>, vec3<T>, mat3<T>, euler<T>, or const of those).
template <class E> struct span {
  /// The first element.
  E* data;
  /// The number of elements.
  std::size_t size;
  /// Element i (not bounds-checked).
  /// \param i the index, < size
  /// \return data[i]
  constexpr E& operator[](std::size_t i) const noexcept { return data[i]; }
  /// The same array as a const view.
  /// \return a `span<const E>` over the same array and size
  constexpr operator span<const E>() const noexcept { return {data, size}; }
};

/// Quaternions as four arrays w[i] + x[i] i + y[i] j + z[i] k.
template <class T> struct quat_view {
  /// The scalar parts w[i].
  T* w;
  /// The x components.
  T* x;
  /// The y components.
  T* y;
  /// The z components.
  T* z;
  /// The number of quaternions (the length of each array).
  std::size_t size;
  /// The same arrays as a const view.
  /// \return a `quat_view<const T>` over the same arrays and size
  constexpr operator quat_view<const T>() const noexcept { return {w, x, y, z, size}; }
};

/// Vectors as three arrays.
template <class T> struct vec3_view {
  /// The x components.
  T* x;
  /// The y components.
  T* y;
  /// The z components.
  T* z;
  /// The number of vectors (the length of each array).
  std::size_t size;
  /// The same arrays as a const view.
  /// \return a `vec3_view<const T>` over the same arrays and size
  constexpr operator vec3_view<const T>() const noexcept { return {x, y, z, size}; }
};

/// Euler triples as three arrays (angle i about axis i of the convention's sequence).
template <class T> struct euler_view {
  /// The first angles (about the sequence's first axis), radians.
  T* a0;
  /// The second angles, radians.
  T* a1;
  /// The third angles, radians.
  T* a2;
  /// The number of triples (the length of each array).
  std::size_t size;
  /// The same arrays as a const view.
  /// \return an `euler_view<const T>` over the same arrays and size
  constexpr operator euler_view<const T>() const noexcept { return {a0, a1, a2, size}; }
};

/// 3x3 matrices as nine arrays, m[col * 3 + row][i] = element (row, col) of matrix i (mat3's
/// column-major order).
template <class T> struct mat3_view {
  /// The nine arrays: m[col * 3 + row][i] is element (row, col) of matrix i.
  T* m[9];
  /// The number of matrices (the length of each array).
  std::size_t size;
  /// The same arrays as a const view.
  /// \return a `mat3_view<const T>` over the same arrays and size
  constexpr operator mat3_view<const T>() const noexcept {
    return {{m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]}, size};
  }
};

/// Quaternions interleaved in x, y, z, w order: quaternion i is data[4 i + 3] + data[4 i] i +
/// data[4 i + 1] j + data[4 i + 2] k (orient::load_xyzw / store_xyzw, quaternion.hpp, per element).
/// size counts quaternions (the array holds 4 size T). Input or output of every batch operation on
/// quaternions, in any mix with the other views; the values are exactly those of the same
/// quaternions in a span<quat<T>> (components are only copied), so every batch result is the same.
/// In place is allowed as for the other views: an xyzw_view output over exactly an xyzw_view (or a
/// span<quat<T>>) input's array (normalize(v, v)); validate() sees it as one array of 16 (double:
/// 32) bytes per element.
template <class T> struct xyzw_view {
  /// The array of 4 size T: x, y, z, w of quaternion 0, then of quaternion 1, ...
  T* data;
  /// The number of quaternions.
  std::size_t size;
  /// The same array as a const view.
  /// \return an `xyzw_view<const T>` over the same array and size
  constexpr operator xyzw_view<const T>() const noexcept { return {data, size}; }
};

/// What validate() found.
enum class view_error {
  /// the views are valid: same size, no overlap other than exact
  ok,
  size_mismatch,  ///< the views of one call do not all have the same size
  overlap,        ///< an output overlaps an input other than exactly, or another output
};

/// A short English description of e: "ok", "views of different sizes", "output overlaps an input or
/// another output"; "unknown view error" for a value outside the enumeration.
/// \param e the result of validate()
/// \return a static string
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
    v.m[0][i] = a.elements[0];
    v.m[1][i] = a.elements[1];
    v.m[2][i] = a.elements[2];
    v.m[3][i] = a.elements[3];
    v.m[4][i] = a.elements[4];
    v.m[5][i] = a.elements[5];
    v.m[6][i] = a.elements[6];
    v.m[7][i] = a.elements[7];
    v.m[8][i] = a.elements[8];
  }
  static const void* array(const mat3_view<T>& v, std::size_t k) noexcept { return v.m[k]; }
  static constexpr std::size_t element_bytes = sizeof(S);
};

template <class T> struct access<xyzw_view<T>> {
  using S = std::remove_const_t<T>;
  using value = quat<S>;
  static constexpr std::size_t arrays = 1;
  ORIENT_BATCH_INLINE static value load(const xyzw_view<T>& v, std::size_t i) noexcept {
    const T* p = v.data + 4 * i;
    return {p[3], p[0], p[1], p[2]};
  }
  ORIENT_BATCH_INLINE static void store(const xyzw_view<T>& v, std::size_t i, const value& q) noexcept {
    static_assert(!std::is_const<T>::value, "an output view must be mutable (xyzw_view<T>, not xyzw_view<const T>)");
    T* p = v.data + 4 * i;
    p[0] = q.x;
    p[1] = q.y;
    p[2] = q.z;
    p[3] = q.w;
  }
  static const void* array(const xyzw_view<T>& v, std::size_t) noexcept { return v.data; }
  static constexpr std::size_t element_bytes = 4 * sizeof(S);
};

/// Arrays of structs: components are copied one by one (GCC vectorises that with interleaving
/// permutes; a whole-struct copy is a memcpy it treats less well).
template <class S> ORIENT_BATCH_INLINE quat<S> copy_of(const quat<S>& q) noexcept { return {q.w, q.x, q.y, q.z}; }
template <class S> ORIENT_BATCH_INLINE vec3<S> copy_of(const vec3<S>& v) noexcept { return {v.x, v.y, v.z}; }
template <class S> ORIENT_BATCH_INLINE euler<S> copy_of(const euler<S>& e) noexcept { return {e.a0, e.a1, e.a2}; }
template <class S> ORIENT_BATCH_INLINE mat3<S> copy_of(const mat3<S>& m) noexcept {
  return {{m.elements[0], m.elements[1], m.elements[2], m.elements[3], m.elements[4], m.elements[5], m.elements[6], m.elements[7],
           m.elements[8]}};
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
  d.elements[0] = m.elements[0];
  d.elements[1] = m.elements[1];
  d.elements[2] = m.elements[2];
  d.elements[3] = m.elements[3];
  d.elements[4] = m.elements[4];
  d.elements[5] = m.elements[5];
  d.elements[6] = m.elements[6];
  d.elements[7] = m.elements[7];
  d.elements[8] = m.elements[8];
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

}  // namespace detail
}  // namespace batch
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
