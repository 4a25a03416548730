/// \file
/// orient/batch/curves.hpp: many curves evaluated at one time t (namespace orient::batch), e.g.
/// every joint of a skeleton at the frame time:
///
///       evaluate(curves, t, out)     out[i] = curves[i].evaluate(t)
///
/// curves: a `span<const C>` (views.hpp; a `span<C>` or a `const std::vector<C>&` works too) of
/// C = bezier_spline<T>, squad_spline<T> or cumulative_bspline<T>, one type per call, each curve
/// with its own keys, key count and times (nothing is assumed shared); out: a quaternion view
/// (quat_view<T>, span<quat<T>>, xyzw_view<T>) of the same size (sizes and aliasing as every batch
/// call, views.hpp). noexcept, no allocation: the curves' precomputed segment data are gathered into
/// blocks of 32 curves on the stack (arrays per field, quaternions as small structs), and the
/// per-curve arithmetic runs in loops over a block that vectorise.
///
/// Semantics: those of curves[i].evaluate(t), curve by curve: t clamped to the curve's domain, NaN
/// for an invalid (e.g. default-constructed) curve, NaN for NaN t, the keys themselves at the key
/// times of a converged cumulative_bspline::interpolate() curve (all of these, and the rare paths
/// -- a B-spline span whose cubics are not finite or whose half angles leave the short sincos's
/// range, a segment parameter outside [0, 1] -- by the scalar evaluate itself, so bit for bit).
/// The common path:
///   - segment and local parameter per curve as the scalar evaluate finds them (clamp_time; the
///     segment find_segment returns, from an evenly-spaced guess confirmed by comparisons, else a
///     binary search whose steps are selects; segment_fraction: the same u);
///   - bezier_spline: its three precomputed arcs (detail::fixed_arc::at's formula, as lane code: the
///     same arithmetic), then levels 2 and 3 of de Casteljau's chain and the renormalisation;
///     squad_spline: its two precomputed arcs, then the outer slerp at 2 h (1 - h) and the
///     renormalisation; the t-dependent slerps by the batch slerp (detail::slerp_lanes: one sincos,
///     float evaluated in float, within 5 eps of the scalar slerp, batch/ops.hpp);
///   - cumulative_bspline: the basis from the span's cubics (cumulative_bspline's closed forms, by
///     the same formula, basis_of_parameter), the three elementary rotations
///     and their product with the scalar evaluate's arithmetic (the short sincos), so bit for bit up
///     to FMA contraction; spans whose evaluate runs the recursion (cubics not finite: one gap
///     beyond the largest T) and half angles beyond the short sincos's range (arcs beyond 270
///     degrees) go to the scalar evaluate.
/// Accuracy (tests/batch_curves_test.cpp, against the scalar evaluate and the 113-bit chain):
/// cumulative_bspline bit for bit where both compilations contract alike (asserted without FMA;
/// else within 8 eps: measured 2.8 in float with g++ -mavx2 -mfma, double bit for bit there too;
/// -ffast-math within its bound of 32); bezier_spline and squad_spline within 8 eps of the scalar evaluate (measured 3.2) and
/// within 6 eps of the 113-bit chain of the same control points (measured 3.1; the scalar
/// evaluate's bound there is 4), x4 under fast-math, where a slerp within rounding of 180 degrees
/// may take the other of its two equally short arcs than the scalar evaluate does.
/// Long double, and builds without the vector element bodies (ORIENT_BATCH_VECTOR_ELEMENTS == 0,
/// batch/elements.hpp: no AVX), call the scalar evaluate per curve (the same results, never slower
/// than that loop).
/// Speed (bench/batch_bench.cpp, 64 curves of 64 keys, one t): docs/batch.md, "Curves".
#pragma once

#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

#include "../bezier.hpp"
#include "../bspline.hpp"
#include "../curve_support.hpp"
#include "../detail/fp_bits.hpp"
#include "../detail/lanes.hpp"
#include "../kernels.hpp"
#include "../quaternion.hpp"
#include "../squad.hpp"
#include "elements.hpp"
#include "views.hpp"

namespace orient {
inline namespace ORIENT_ISA_NAMESPACE {
namespace batch {

// ---- curves at one time ---------------------------------------------------------------------------

/// out[i] = curves[i].evaluate(t) for every curve (see the file comment for the semantics, the
/// accuracy and how the work is split).
/// \param curves the curves, a `span<const C>` of bezier_spline<T>, squad_spline<T> or
///   cumulative_bspline<T> (each with its own keys and times; invalid curves give NaN)
/// \param t the time, the same for every curve (clamped to each curve's domain; NaN gives NaN)
/// \param out the output quaternion view (written), of curves.size elements
template <class C, class Out>
inline void evaluate(const span<const C>& curves, orient::detail::type_identity_t<typename C::value_type> t,
                     const Out& out) noexcept;

/// evaluate(span<const C>{curves.data, curves.size}, t, out), for a mutable span.
/// \param curves the curves, a `span<C>`
/// \param t the time, the same for every curve
/// \param out the output quaternion view (written), of curves.size elements
template <class C, class Out>
inline void evaluate(const span<C>& curves, orient::detail::type_identity_t<typename C::value_type> t, const Out& out) noexcept {
  evaluate(span<const C>{curves.data, curves.size}, t, out);
}

/// evaluate(span<const C>{curves.data(), curves.size()}, t, out), for a vector of curves.
/// \param curves the curves
/// \param t the time, the same for every curve
/// \param out the output quaternion view (written), of curves.size() elements
template <class C, class Out>
inline void evaluate(const std::vector<C>& curves, orient::detail::type_identity_t<typename C::value_type> t,
                     const Out& out) noexcept {
  evaluate(span<const C>{curves.data(), curves.size()}, t, out);
}

}  // namespace batch

// The batch layer's access to the curves' precomputed data (orient::detail::curve_internals,
// declared in curve_support.hpp and befriended by the classes): read-only views of their members.

/// bezier_spline's three precomputed arcs per segment (q_i-out_i, out_i-in_i, in_i-q_{i+1}).
template <class T> struct detail::curve_internals<bezier_spline<T>> {
  static const fixed_arc<T>* arcs(const bezier_spline<T>& c) noexcept { return c.arcs_.data(); }
};

/// squad_spline's two precomputed arcs per segment (q_i-q_{i+1}, s_i^+-s_{i+1}^-).
template <class T> struct detail::curve_internals<squad_spline<T>> {
  static const fixed_arc<T>* arcs(const squad_spline<T>& c) noexcept { return c.arcs_.data(); }
};

/// cumulative_bspline's evaluation data: the knots, the span of each segment, the control points,
/// the half angles and axes of the d_j, and the rules of evaluate() (keys at key times, halved knots).
template <class T> struct detail::curve_internals<cumulative_bspline<T>> {
  using curve = cumulative_bspline<T>;
  static const std::vector<T>& knots(const curve& c) noexcept { return c.knots_; }
  static std::size_t span_of(const curve& c, std::size_t i) noexcept { return c.span_[i]; }
  static const quat<T>& control(const curve& c, std::size_t j) noexcept { return c.control_[j]; }
  static T half(const curve& c, std::size_t j) noexcept { return c.half_[j]; }
  static const vec3<T>& axis(const curve& c, std::size_t j) noexcept { return c.axis_[j]; }
  /// Whether evaluate() returns keys at the key times (a converged interpolate() curve).
  static bool returns_keys(const curve& c) noexcept { return !c.keys_.empty() && c.converged_; }
  /// Whether span k's cumulative basis comes from its cubics (else evaluate() runs the recursion).
  static bool cubic_basis(const curve& c, std::size_t k) noexcept { return c.poly_[k - 3].usable(); }
  /// Span k's cubics (cumulative_bspline's span_polynomial): the outer two basis functions' numbers
  /// and the middle one's coefficients of s^0 .. s^3.
  static const T (&ends(const curve& c, std::size_t k) noexcept)[3] { return c.poly_[k - 3].ends; }
  static const T (&middle(const curve& c, std::size_t k) noexcept)[4] { return c.poly_[k - 3].middle; }
  /// evaluate()'s formula for the three basis values at parameter s from those numbers.
  template <class W>
  ORIENT_FORCE_INLINE static typename curve::basis_values basis(W e0, W e1, W e2, W m0, W m1, W m2, W m3, W s) noexcept {
    return curve::basis_of_parameter(e0, e1, e2, m0, m1, m2, m3, s);
  }
  /// Span k's parameter s = ((t - u_k) offset_scale) inverse_length: the two factors.
  static working_t<T> offset_scale(const curve& c, std::size_t k) noexcept { return c.poly_[k - 3].offset_scale; }
  static working_t<T> inverse_length(const curve& c, std::size_t k) noexcept { return c.poly_[k - 3].inverse_length; }
};

namespace batch {
namespace detail {

/// Curves per block: the scratch arrays hold this many lanes (double Bezier: about 15 KiB of stack).
inline constexpr std::size_t curve_block = 32;

/// The segment of times[0..n) (n >= 2, increasing) that holds tc, times[0] <= tc <= times[n-1]:
/// the index find_segment (curve_support.hpp) returns, j = max{j <= n - 2 : times[j] <= tc}. First a
/// guess from the segment's place in the domain, (n - 1) (tc - t_0) / (t_{n-1} - t_0), accepted
/// only where the comparisons with its two knots confirm it (or its neighbour's): one division
/// and two to four loads for evenly spaced times, the common case of sampled animation; otherwise
/// (uneven times, a span that may overflow, a guess that is not finite) a binary search whose
/// steps are selects. Either way exactly j.
template <class T> ORIENT_BATCH_INLINE std::size_t segment_of(const T* times, std::size_t n, T tc) noexcept {
  const std::size_t last = n - 2;  // the last segment
  const T t0 = times[0], tn = times[n - 1];
  if (!orient::detail::span_may_overflow(t0, tn)) {
    const T g = (tc - t0) / (tn - t0) * static_cast<T>(n - 1);
    // Classified by bits and compared before the conversion, so no value outside [0, n - 2] is
    // ever converted (also under -ffinite-math-only, where a subnormal span may divide by zero).
    if (orient::detail::is_finite(g) && g >= T(0) && g < static_cast<T>(n - 1)) {
      std::size_t j = static_cast<std::size_t>(g);
      j = j < last ? j : last;
      // times[j] <= tc and (j == last or tc < times[j + 1]); else try the neighbours.
      if (times[j] <= tc) {
        if (j == last || tc < times[j + 1]) return j;
        if (j + 1 == last || tc < times[j + 2]) return j + 1;
      } else if (j > 0 && times[j - 1] <= tc) {
        return j - 1;
      }
    }
  }
  std::size_t base = 0, len = n;
  while (len > 1) {
    const std::size_t half = len / 2;
    base = times[base + half] <= tc ? base + half : base;
    len -= half;
  }
  return base < last ? base : last;
}

/// The renormalisation of the curves' chains (orient::renormalize) with the select as a mask.
template <class T> ORIENT_BATCH_INLINE quat<T> renormalize_lanes(const quat<T>& q) noexcept {
  const T n2 = dot(q, q);
  const T d = n2 - T(1);
  const bool keep = (d <= T(2) * eps_v<T>)&(d >= -T(2) * eps_v<T>);
  const quat<T> r = q * ((T(3) - n2) / T(2));
  return {pick(keep, q.w, r.w), pick(keep, q.x, r.x), pick(keep, q.y, r.y), pick(keep, q.z, r.z)};
}

/// Quaternions as four arrays of one block.
template <class T> struct quat_lanes {
  T w[curve_block], x[curve_block], y[curve_block], z[curve_block];
  ORIENT_BATCH_INLINE quat<T> get(std::size_t l) const noexcept { return {w[l], x[l], y[l], z[l]}; }
  ORIENT_BATCH_INLINE void set(std::size_t l, const quat<T>& q) noexcept {
    w[l] = q.w;
    x[l] = q.x;
    y[l] = q.y;
    z[l] = q.z;
  }
};

/// One precomputed arc (orient::detail::fixed_arc) per lane: its ends p, r', A and A / sin A, each
/// end a quaternion and the two angles a pair (arrays of small structs: one or two vector stores per
/// field when gathered, which is what the gather's time is, and loads of groups of 4 and 2 that the
/// vectoriser de-interleaves).
template <class T> struct arc_lanes {
  struct angles {
    working_t<T> angle, angle_over_sin;
  };
  quat<T> p[curve_block], r[curve_block];
  angles a[curve_block];
  void set(std::size_t l, const orient::detail::fixed_arc<T>& arc) noexcept {
    p[l] = arc.p;
    r[l] = arc.r;
    a[l] = {arc.angle, arc.angle_over_sin};
  }
  /// A lane that is computed but not used (an invalid curve, the block's tail): the identity.
  void set_idle(std::size_t l) noexcept {
    p[l] = quat<T>::identity();
    r[l] = quat<T>::identity();
    a[l] = {working_t<T>(0), working_t<T>(1)};
  }
  /// fixed_arc::at(t) of lane l for t in [0, 1] (float, double): the same arithmetic, as lane code.
  ORIENT_BATCH_INLINE quat<T> at(std::size_t l, T t) const noexcept {
    using orient::kernels::detail::sinc_taylor;
    constexpr bool is_float = std::is_same<T, float>::value;
    const double td = static_cast<double>(t), ud = 1.0 - td;
    const double an = a[l].angle, q = a[l].angle_over_sin;
    const double s0 = (ud * q) * sinc_taylor<is_float>(ud * an);
    const double s1 = (td * q) * sinc_taylor<is_float>(td * an);
    const quat<T> pl{p[l].w, p[l].x, p[l].y, p[l].z}, rl{r[l].w, r[l].x, r[l].y, r[l].z};
    const auto f = [&](T pi, T ri) { return static_cast<T>(s0 * static_cast<double>(pi) + s1 * static_cast<double>(ri)); };
    const quat<T> v{f(pl.w, rl.w), f(pl.x, rl.x), f(pl.y, rl.y), f(pl.z, rl.z)};
    const bool start = (t == T(0)) | (an == 0.0);
    const bool end = t == T(1);
    const quat<T> s{pick(start, pl.w, v.w), pick(start, pl.x, v.x), pick(start, pl.y, v.y), pick(start, pl.z, v.z)};
    return {pick(end, rl.w, s.w), pick(end, rl.x, s.x), pick(end, rl.y, s.y), pick(end, rl.z, s.z)};
  }
};

/// The indices (into the block) of the curves the scalar evaluate finishes after the block.
struct scalar_lanes {
  std::size_t index[curve_block];
  std::size_t count = 0;
  void add(std::size_t l) noexcept { index[count++] = l; }
};

/// The segment i of each curve of a block at t, and its clamped time tc, as the scalar evaluate
/// finds them (clamp_time, then the segment of find_segment); ok[l] false for an invalid curve and
/// beyond the block's m curves. The searches run in a pass of their own, so that those of several
/// curves (chains of dependent loads) overlap. For the key splines (bezier_spline, squad_spline)
/// fractions() adds the segment parameter u (segment_fraction) and clears ok[l] where it is outside
/// [0, 1], which the scalar evaluate then handles.
template <class T> struct curve_segments {
  std::size_t i[curve_block];
  T tc[curve_block];
  T u[curve_block];
  bool ok[curve_block];
  template <class Curve> void find(const span<const Curve>& curves, std::size_t first, std::size_t m, T t) noexcept {
    for (std::size_t l = 0; l < curve_block; ++l) {
      ok[l] = l < m && curves[first + l].valid();
      i[l] = 0;
      tc[l] = T(0);
      u[l] = T(0);
    }
    // The previous curve's segment is tried first: the joints of one clip share their key times, so
    // it is usually this curve's too (two loads and compares instead of segment_of's division). It
    // is accepted only where it is the segment segment_of returns, j = max{j <= n - 2 : times[j] <= tc}
    // (times increasing: times[j] <= tc < times[j + 1], or j the last segment).
    std::size_t guess = 0;
    for (std::size_t l = 0; l < m; ++l) {
      if (ok[l]) {
        const std::vector<T>& times = curves[first + l].times();
        const T c = orient::detail::clamp_time(times, t);
        const std::size_t last = times.size() - 2;
        tc[l] = c;
        const bool same = guess <= last && times[guess] <= c && (guess == last || c < times[guess + 1]);
        guess = same ? guess : segment_of(times.data(), times.size(), c);
        i[l] = guess;
      }
    }
  }
  template <class Curve> void fractions(const span<const Curve>& curves, std::size_t first, std::size_t m) noexcept {
    for (std::size_t l = 0; l < m; ++l) {
      if (ok[l]) {
        const std::vector<T>& times = curves[first + l].times();
        u[l] = orient::detail::segment_fraction(tc[l], times[i[l]], times[i[l] + 1]);
        ok[l] = (u[l] >= T(0)) & (u[l] <= T(1));
        if (!ok[l]) u[l] = T(0);
      }
    }
  }
};

/// out[first + l] = the scalar evaluate for the lanes in s.
template <class C, class Out>
inline void finish_scalar(const span<const C>& curves, std::size_t first, const scalar_lanes& s, typename C::value_type t,
                          const Out& out) noexcept {
  for (std::size_t k = 0; k < s.count; ++k) {
    const std::size_t i = first + s.index[k];
    access<Out>::store(out, i, curves[i].evaluate(t));
  }
}

/// Lanes [0, m) of res to out[first ..].
template <class T, class Out>
inline void store_block(const quat_lanes<T>& res, std::size_t first, std::size_t m, const Out& out) noexcept {
  for (std::size_t l = 0; l < m; ++l) access<Out>::store(out, first + l, res.get(l));
}

/// The slerp of the curves' t-dependent levels: the batch slerp's element body (slerp_lanes).
template <class T> ORIENT_BATCH_INLINE quat<T> curve_slerp(const quat<T>& a, const quat<T>& b, T t) noexcept {
  return slerp_lanes(a, b, t);
}

/// Curves [first, first + m) of a bezier_spline batch, m <= curve_block.
template <class T, class Out>
inline void evaluate_block(const span<const bezier_spline<T>>& curves, std::size_t first, std::size_t m, T t,
                           const Out& out) noexcept {
  using internals = orient::detail::curve_internals<bezier_spline<T>>;
  arc_lanes<T> a0, a1, a2;
  curve_segments<T> seg;
  seg.find(curves, first, m, t);
  seg.fractions(curves, first, m);
  const T* u = seg.u;
  scalar_lanes rest;
  for (std::size_t l = 0; l < curve_block; ++l) {
    if (seg.ok[l]) {
      const orient::detail::fixed_arc<T>* a = internals::arcs(curves[first + l]) + 3 * seg.i[l];
      a0.set(l, a[0]);
      a1.set(l, a[1]);
      a2.set(l, a[2]);
    } else {
      if (l < m) rest.add(l);
      a0.set_idle(l);
      a1.set_idle(l);
      a2.set_idle(l);
    }
  }
  quat_lanes<T> p01, p12, p23;
  ORIENT_BATCH_LOOP
  for (std::size_t l = 0; l < curve_block; ++l) {
    p01.set(l, a0.at(l, u[l]));
    p12.set(l, a1.at(l, u[l]));
    p23.set(l, a2.at(l, u[l]));
  }
  // One slerp per loop: GCC 12 leaves a loop with two of them scalar (its inner loops are then not
  // all unrolled).
  quat_lanes<T> p012, p123;
  ORIENT_BATCH_LOOP
  for (std::size_t l = 0; l < curve_block; ++l) p012.set(l, curve_slerp(p01.get(l), p12.get(l), u[l]));
  ORIENT_BATCH_LOOP
  for (std::size_t l = 0; l < curve_block; ++l) p123.set(l, curve_slerp(p12.get(l), p23.get(l), u[l]));
  quat_lanes<T> res;
  ORIENT_BATCH_LOOP
  for (std::size_t l = 0; l < curve_block; ++l) res.set(l, renormalize_lanes(curve_slerp(p012.get(l), p123.get(l), u[l])));
  store_block(res, first, m, out);
  finish_scalar(curves, first, rest, t, out);
}

/// Curves [first, first + m) of a squad_spline batch, m <= curve_block.
template <class T, class Out>
inline void evaluate_block(const span<const squad_spline<T>>& curves, std::size_t first, std::size_t m, T t,
                           const Out& out) noexcept {
  using internals = orient::detail::curve_internals<squad_spline<T>>;
  arc_lanes<T> a0, a1;
  curve_segments<T> seg;
  seg.find(curves, first, m, t);
  seg.fractions(curves, first, m);
  const T* h = seg.u;
  scalar_lanes rest;
  for (std::size_t l = 0; l < curve_block; ++l) {
    if (seg.ok[l]) {
      const orient::detail::fixed_arc<T>* a = internals::arcs(curves[first + l]) + 2 * seg.i[l];
      a0.set(l, a[0]);
      a1.set(l, a[1]);
    } else {
      if (l < m) rest.add(l);
      a0.set_idle(l);
      a1.set_idle(l);
    }
  }
  quat_lanes<T> q0, q1;
  ORIENT_BATCH_LOOP
  for (std::size_t l = 0; l < curve_block; ++l) {
    q0.set(l, a0.at(l, h[l]));
    q1.set(l, a1.at(l, h[l]));
  }
  quat_lanes<T> res;
  ORIENT_BATCH_LOOP
  for (std::size_t l = 0; l < curve_block; ++l) {
    const T hl = h[l];
    res.set(l, renormalize_lanes(curve_slerp(q0.get(l), q1.get(l), T(2) * hl * (T(1) - hl))));
  }
  store_block(res, first, m, out);
  finish_scalar(curves, first, rest, t, out);
}

/// Curves [first, first + m) of a cumulative_bspline batch, m <= curve_block.
template <class T, class Out>
inline void evaluate_block(const span<const cumulative_bspline<T>>& curves, std::size_t first, std::size_t m, T t,
                           const Out& out) noexcept {
  using internals = orient::detail::curve_internals<cumulative_bspline<T>>;
  using W = working_t<T>;
  // Gathered per lane, in groups of four where the data allow (one vector store each; the gather's
  // stores are most of its time): the span's cubics (the outer basis functions' three numbers and a
  // zero as one group, the middle one's coefficients as another), its first knot and parameter
  // scale, each factor's half angle and axis as one group (h, x, y, z), the control point p_{k-3}.
  quat<T> cubic[2][curve_block], factor[3][curve_block], base[curve_block];
  T knot[curve_block], tl[curve_block];
  W scale[curve_block], inverse[curve_block];
  scalar_lanes rest;
  curve_segments<T> seg;
  seg.find(curves, first, m, t);
  for (std::size_t l = 0; l < curve_block; ++l) {
    bool lane = seg.ok[l];
    if (lane) {
      const cumulative_bspline<T>& c = curves[first + l];
      const std::vector<T>& breaks = c.times();
      const std::size_t i = seg.i[l];
      const T tc = seg.tc[l];
      const std::size_t k = internals::span_of(c, i);
      lane = internals::cubic_basis(c, k) && !(internals::returns_keys(c) && (tc == breaks[i] || tc == breaks[i + 1]));
      if (lane) {
        const T(&e)[3] = internals::ends(c, k);
        const T(&mc)[4] = internals::middle(c, k);
        cubic[0][l] = {e[0], e[1], e[2], T(0)};
        cubic[1][l] = {mc[0], mc[1], mc[2], mc[3]};
        knot[l] = internals::knots(c)[k];
        scale[l] = internals::offset_scale(c, k);
        inverse[l] = internals::inverse_length(c, k);
        for (std::size_t x = 0; x < 3; ++x) {
          const vec3<T>& v = internals::axis(c, k - 2 + x);
          factor[x][l] = {internals::half(c, k - 2 + x), v.x, v.y, v.z};
        }
        base[l] = internals::control(c, k - 3);
        tl[l] = tc;
      }
    }
    if (!lane) {
      if (l < m) rest.add(l);
      cubic[0][l] = {T(0), T(0), T(0), T(0)};
      cubic[1][l] = {T(0), T(0), T(0), T(0)};
      for (std::size_t x = 0; x < 3; ++x) factor[x][l] = {T(0), T(0), T(0), T(0)};
      knot[l] = T(0);
      scale[l] = W(1);
      inverse[l] = W(1);
      base[l] = quat<T>::identity();
      tl[l] = T(0);
    }
  }
  // The three factors' half angles, from the cubics as cumulative_bspline::evaluate computes them,
  // their sin and cos by the short kernel, and whether every angle is inside that kernel's range
  // (evaluate's choice per curve).
  T angle[3][curve_block];
  quat<T> rotation[3][curve_block];  // the elementary rotations (cos h, sin h axis)
  unsigned outside = 0;
  ORIENT_BATCH_LOOP
  for (std::size_t l = 0; l < curve_block; ++l) {
    const W sp = ((static_cast<W>(tl[l]) - static_cast<W>(knot[l])) * scale[l]) * inverse[l];
    const quat<T>& e = cubic[0][l];
    const quat<T>& mc = cubic[1][l];
    const auto v = internals::basis(static_cast<W>(e.w), static_cast<W>(e.x), static_cast<W>(e.y), static_cast<W>(mc.w),
                                    static_cast<W>(mc.x), static_cast<W>(mc.y), static_cast<W>(mc.z), sp);
    const T h0 = v.first * factor[0][l].w, h1 = v.middle * factor[1][l].w, h2 = v.last * factor[2][l].w;
    angle[0][l] = h0;
    angle[1][l] = h1;
    angle[2][l] = h2;
    const kernels::sincos_result<T> s0 = kernels::detail::sincos_short(h0), s1 = kernels::detail::sincos_short(h1),
                                    s2 = kernels::detail::sincos_short(h2);
    // Every component of each factor group is read here (w above): GCC 12 at -O2 -mavx2 left the
    // product loop scalar while it read only x, y, z of them there (a gap in the group).
    const quat<T>& f0 = factor[0][l];
    const quat<T>& f1 = factor[1][l];
    const quat<T>& f2 = factor[2][l];
    rotation[0][l] = {s0.cos, s0.sin * f0.x, s0.sin * f0.y, s0.sin * f0.z};
    rotation[1][l] = {s1.cos, s1.sin * f1.x, s1.sin * f1.y, s1.sin * f1.z};
    rotation[2][l] = {s2.cos, s2.sin * f2.x, s2.sin * f2.y, s2.sin * f2.z};
    outside |= static_cast<unsigned>(!kernels::detail::sincos_short_covers(h0, h1, h2));
  }
  // Curves with a half angle beyond the short kernel's range (arcs beyond 270 degrees between
  // control points, which only an interpolating fit with very unequal gaps makes) take the scalar
  // evaluate, whose general sincos they need; lanes already there have zero angles.
  if (outside != 0) {
    for (std::size_t l = 0; l < m; ++l)
      if (!kernels::detail::sincos_short_covers(angle[0][l], angle[1][l], angle[2][l])) rest.add(l);
  }
  quat_lanes<T> res;
  ORIENT_BATCH_LOOP
  for (std::size_t l = 0; l < curve_block; ++l) {
    // Built from components, not copied: clang keeps a copied quat<float> as two <2 x float> and
    // then leaves the loop scalar.
    const quat<T>& r0 = rotation[0][l];
    const quat<T>& r1 = rotation[1][l];
    const quat<T>& r2 = rotation[2][l];
    quat<T> q{base[l].w, base[l].x, base[l].y, base[l].z};
    q = q * quat<T>{r0.w, r0.x, r0.y, r0.z};
    q = q * quat<T>{r1.w, r1.x, r1.y, r1.z};
    q = q * quat<T>{r2.w, r2.x, r2.y, r2.z};
    res.set(l, renormalize_lanes(q));
  }
  store_block(res, first, m, out);
  finish_scalar(curves, first, rest, t, out);
}

/// Whether C is one of the curve types batch::evaluate takes.
template <class C> inline constexpr bool batch_curve_v = false;
template <class T> inline constexpr bool batch_curve_v<bezier_spline<T>> = true;
template <class T> inline constexpr bool batch_curve_v<squad_spline<T>> = true;
template <class T> inline constexpr bool batch_curve_v<cumulative_bspline<T>> = true;

}  // namespace detail

// Definitions of the functions declared above.

template <class C, class Out>
inline void evaluate(const span<const C>& curves, orient::detail::type_identity_t<typename C::value_type> t,
                     const Out& out) noexcept {
  using T = typename C::value_type;
  static_assert(detail::batch_curve_v<C>, "evaluate: a span of bezier_spline, squad_spline or cumulative_bspline");
  static_assert(detail::holds_v<Out, quat<T>>, "evaluate: a quaternion view of the curves' scalar type");
  // (not common_size: its unqualified size_of would find orient::detail::size_of by ADL through the
  // curves' base classes)
  ORIENT_ASSERT(out.size == curves.size, "orient::batch: all views of one call must have the same size");
  const std::size_t n = out.size < curves.size ? out.size : curves.size;
  // NaN t (classified by bits, so also under -ffinite-math-only), long double and the scalar
  // element path: the scalar evaluate, curve by curve.
  if constexpr (!std::is_same<T, long double>::value && vector_elements) {
    if (!orient::detail::is_nan(t)) {
      for (std::size_t first = 0; first < n; first += detail::curve_block) {
        const std::size_t m = n - first < detail::curve_block ? n - first : detail::curve_block;
        detail::evaluate_block(curves, first, m, t, out);
      }
      return;
    }
  }
  for (std::size_t i = 0; i < n; ++i) detail::access<Out>::store(out, i, curves[i].evaluate(t));
}

}  // namespace batch
}  // namespace ORIENT_ISA_NAMESPACE
}  // namespace orient
