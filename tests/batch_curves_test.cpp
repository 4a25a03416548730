// Tests of orient/batch/curves.hpp: batch::evaluate(curves, t, out) against curves[i].evaluate(t)
// for every curve, typed over float, double and long double: many curves with different key
// counts and times, default-constructed (invalid) curves mixed in, t before, inside, at the knots
// of, and after each curve's domain, NaN t, empty input, batch sizes around the block of 32,
// structure-of-arrays and array-of-structs outputs, and the adversarial keys of the curves tests
// (180-degree segments, identical keys, tiny segments). Bezier and squad splines are also compared
// with the 113-bit chain of the same control points, as tests/curves_test.cpp compares the scalar
// evaluate. The vector element bodies are forced (as tests/batch_test.cpp does), so the lane code
// is what is tested, in a build without -march too.
#define ORIENT_BATCH_VECTOR_ELEMENTS 1
#include <gtest/gtest.h>

#include <orient/orient.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "curve_keys.hpp"
#include "fp_mode.hpp"
#include "matchers.hpp"
#include "reference/mp.hpp"
#include "reference/random.hpp"
#include "reference/slerp_ref.hpp"
#include "scalar_names.hpp"

namespace {

namespace batch = orient::batch;
using orient::quat;

template <class T> class BatchCurves : public ::testing::Test {};
using Types = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(BatchCurves, Types, ft::ScalarNames);

// Keys: random walks and the adversarial sequences of tests/curves_test.cpp (tests/curve_keys.hpp).
using curve_keys::adversarial_keys;
using curve_keys::key_set;
using curve_keys::random_keys;

// The key sets of one batch: 2 .. 64 keys, uniform and uneven gaps, different start times (so the
// domains differ), the adversarial sets, and an empty slot (a default-constructed curve) every 7th.
template <class T> std::vector<key_set<T>> batch_key_sets(ref::rng& r, std::size_t count) {
  std::vector<key_set<T>> sets;
  for (std::size_t c = 0; c < count; ++c) {
    if (c % 7 == 3) {
      sets.push_back({});  // invalid curve
    } else if (c % 5 == 2) {
      sets.push_back(adversarial_keys<T>(r, static_cast<int>(c % 8)));
    } else {
      const std::size_t n = c % 11 == 0 ? 64 : 2 + (c * 7) % 19;
      sets.push_back(random_keys<T>(r, n, c % 2 == 0, static_cast<T>(static_cast<double>(c % 4) - 1.5)));
    }
  }
  return sets;
}

template <class C> struct maker;
template <class T> struct maker<orient::bezier_spline<T>> {
  static orient::bezier_spline<T> make(const key_set<T>& k, std::size_t) {
    return k.keys.empty() ? orient::bezier_spline<T>{} : orient::bezier_spline<T>(k.times, k.keys);
  }
};
template <class T> struct maker<orient::squad_spline<T>> {
  static orient::squad_spline<T> make(const key_set<T>& k, std::size_t) {
    return k.keys.empty() ? orient::squad_spline<T>{} : orient::squad_spline<T>(k.times, k.keys);
  }
};
// cumulative_bspline: interpolate() (which returns the keys at the key times when converged),
// uniform() and from_knots() with clamped (repeated) end knots, in turn; fewer than 4 keys for
// interpolate's two-key case is fine (it pads), uniform() and from_knots need 4 control points.
template <class T> struct maker<orient::cumulative_bspline<T>> {
  static orient::cumulative_bspline<T> make(const key_set<T>& k, std::size_t c) {
    using B = orient::cumulative_bspline<T>;
    if (k.keys.empty()) return B{};
    const std::size_t n = k.keys.size();
    if (c % 3 == 0 || n < 4) return B::interpolate(k.times, k.keys);
    if (c % 3 == 1) return B::uniform(k.keys, k.times.front(), T(0.75));
    std::vector<T> knots;
    knots.reserve(n + 4);
    for (int i = 0; i < 3; ++i) knots.push_back(k.times.front());
    for (std::size_t i = 0; i + 2 < n; ++i) knots.push_back(k.times[i]);
    for (int i = 0; i < 3; ++i) knots.push_back(k.times[n - 3]);
    return B::from_knots(knots, k.keys);  // n + 4 knots: 3 + (n - 2) + 3
  }
};

template <class C> std::vector<C> make_curves(const std::vector<key_set<typename C::value_type>>& sets) {
  std::vector<C> curves;
  for (std::size_t c = 0; c < sets.size(); ++c) curves.push_back(maker<C>::make(sets[c], c));
  return curves;
}

// The times to evaluate at: before, at and after every domain's ends, every knot of a few curves
// and points inside, so that each curve sees clamping and interior segments in one batch.
template <class C> std::vector<typename C::value_type> sample_times(const std::vector<C>& curves, ref::rng& r) {
  using T = typename C::value_type;
  std::vector<T> ts{T(-1e3), T(-2), T(0), T(0.5), T(1e3)};
  if (!orient_test::finite_math_only) {
    ts.push_back(std::numeric_limits<T>::infinity());
    ts.push_back(-std::numeric_limits<T>::infinity());
  }
  for (std::size_t c = 0; c < curves.size(); c += 3) {
    const std::vector<T>& times = curves[c].times();
    if (times.empty()) continue;
    for (const T t : times) ts.push_back(t);
    ts.push_back(std::nextafter(times.front(), -std::numeric_limits<T>::infinity()));
    ts.push_back(std::nextafter(times.back(), std::numeric_limits<T>::infinity()));
    for (int j = 0; j < 6; ++j)
      ts.push_back(times.front() + (times.back() - times.front()) * static_cast<T>(r.uniform(-0.1, 1.1)));
  }
  return ts;
}

template <class T> bool same_bits(const quat<T>& a, const quat<T>& b) {
  const auto same = [](T x, T y) { return x == y || (orient::detail::is_nan(x) && orient::detail::is_nan(y)); };
  return same(a.w, b.w) && same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}

// The 113-bit chain of the same control points at the curve's segment and parameter for t
// (tests/curves_test.cpp, PrecomputedEvaluationMatchesTheFullChain); false for the B-spline, and
// where one of the chain's t-dependent slerps is within rounding of 180 degrees (|a . b| <= 16 eps of
// T): both arcs are equally short there, and which one the exact chain takes says nothing about the
// rounded chains (adversarial keys: squad float, mid-segment of a 180-degree segment, measured the
// other arc, ~3 rad away, while batch and scalar agree to 1 eps).
template <class T> ref::quat fixed_slerp_ref(const quat<T>& a, const quat<T>& b, const ref::real& u) {
  return ref::slerp_as_given(ref::from(a), ref::from(orient::same_hemisphere(a, b)), u);
}
template <class T> bool at_tie(const ref::quat& a, const ref::quat& b) {
  return std::fabs(static_cast<double>(ref::dot(a, b))) <= 16.0 * static_cast<double>(std::numeric_limits<T>::epsilon());
}
template <class T> bool chain_ref(const orient::bezier_spline<T>& c, T t, ref::quat& out, bool& tie) {
  const T tc = orient::detail::clamp_time(c.times(), t);
  const std::size_t i = orient::detail::find_segment(c.times(), tc);
  const ref::real u(orient::detail::segment_fraction(tc, c.times()[i], c.times()[i + 1]));
  const orient::bezier_segment<T> s = c.segment(i);
  const ref::quat b01 = fixed_slerp_ref(s.p0, s.p1, u), b12 = fixed_slerp_ref(s.p1, s.p2, u),
                  b23 = fixed_slerp_ref(s.p2, s.p3, u);
  const ref::quat b012 = ref::slerp(b01, b12, u), b123 = ref::slerp(b12, b23, u);
  out = ref::slerp(b012, b123, u);
  tie = at_tie<T>(b01, b12) || at_tie<T>(b12, b23) || at_tie<T>(b012, b123);
  return !tie;
}
template <class T> bool chain_ref(const orient::squad_spline<T>& c, T t, ref::quat& out, bool& tie) {
  const T tc = orient::detail::clamp_time(c.times(), t);
  const std::size_t i = orient::detail::find_segment(c.times(), tc);
  const ref::real u(orient::detail::segment_fraction(tc, c.times()[i], c.times()[i + 1]));
  const std::vector<quat<T>>& k = c.keys();
  const ref::quat a = fixed_slerp_ref(k[i], k[i + 1], u), b = fixed_slerp_ref(c.control_after(i), c.control_before(i + 1), u);
  out = ref::slerp(a, b, 2 * u * (1 - u));
  tie = at_tie<T>(a, b);
  return !tie;
}
template <class T> bool chain_ref(const orient::cumulative_bspline<T>&, T, ref::quat&, bool& tie) {
  tie = false;
  return false;
}

// Bounds, in eps of T (rotation angle):
//  - the B-spline's lane code is the scalar evaluate's arithmetic: bit for bit where the compiler
//    contracts alike (IEEE, no FMA: asserted); with FMA contraction or -ffast-math the two
//    compilations round differently (the basis is a sum of products that contraction rounds once
//    less, and fast-math reassociates), measured 2.3 eps in float with g++ -mavx2 -mfma (double bit
//    for bit there): 8, scaled by 4 under fast-math;
//  - Bezier / squad: the arcs are the scalar's arithmetic; the t-dependent slerps are the batch
//    slerp (5 eps from the scalar slerp each, batch/ops.hpp), measured <= 3.2 eps from the scalar
//    evaluate (fast-math 3.0): 8; against the 113-bit chain the scalar evaluate is within 4 eps
//    (curves_test.cpp), the batch measured within 3.1 (fast-math 3.6): 6; x4 under fast-math.
template <class C> struct bounds;
template <class T> struct bounds<orient::bezier_spline<T>> {
  static constexpr double vs_scalar = 8, vs_ref = 6;
  static constexpr bool exact = std::is_same<T, long double>::value;
};
template <class T> struct bounds<orient::squad_spline<T>> {
  static constexpr double vs_scalar = 8, vs_ref = 6;
  static constexpr bool exact = std::is_same<T, long double>::value;
};
template <class T> struct bounds<orient::cumulative_bspline<T>> {
  static constexpr double vs_scalar = 8, vs_ref = 0;
  static constexpr bool exact = std::is_same<T, long double>::value || (!ORIENT_HAS_FMA && !orient_test::fast_math);
};

// Batch and scalar results agree: bit for bit where bounds<C>::exact, else within bounds<C>::vs_scalar.
template <class C, class T> bool agrees(const quat<T>& got, const quat<T>& expected) {
  if (same_bits(got, expected)) return true;
  return !bounds<C>::exact && ref::in_eps<T>(ref::rotation_angle(ref::from(got), ref::from(expected))) <=
                                  bounds<C>::vs_scalar * orient_test::bound_scale;
}

template <class C> const char* curve_name() {
  using T = typename C::value_type;
  if (std::is_same<C, orient::bezier_spline<T>>::value) return "bezier_spline";
  if (std::is_same<C, orient::squad_spline<T>>::value) return "squad_spline";
  return "cumulative_bspline";
}

// Every curve of the batch, at every sample time, against its scalar evaluate (and the 113-bit
// chain), through both output layouts.
template <class C> void check_against_scalar(std::size_t count, std::uint64_t seed) {
  using T = typename C::value_type;
  ref::rng r(seed);
  const std::vector<C> curves = make_curves<C>(batch_key_sets<T>(r, count));
  std::vector<T> ts = sample_times(curves, r);
  ft::worst_case vs_scalar, vs_ref;
  long exact = 0, compared = 0, ties_skipped = 0;
  std::vector<T> w(count), x(count), y(count), z(count);
  std::vector<quat<T>> aos(count);
  for (const T t : ts) {
    batch::evaluate(curves, t, batch::quat_view<T>{w.data(), x.data(), y.data(), z.data(), count});
    batch::evaluate(batch::span<const C>{curves.data(), count}, t, batch::span<quat<T>>{aos.data(), count});
    for (std::size_t i = 0; i < count; ++i) {
      const quat<T> expected = curves[i].evaluate(t);
      const quat<T> soa{w[i], x[i], y[i], z[i]};
      const auto input = [&] {
        return ft::describe(curve_name<C>(), "curve", i, "of", count, "t", t, "expected", expected, "got", soa);
      };
      // The two layouts: the same loop, so the same bits.
      EXPECT_TRUE(same_bits(soa, aos[i])) << input();
      if (!curves[i].valid()) {
        // Invalid curves: NaN, as the scalar evaluate (nan_quat, written by the scalar call).
        EXPECT_TRUE(same_bits(soa, expected)) << input();
        continue;
      }
      ref::quat chain;
      bool tie = false;
      const bool has_chain = chain_ref(curves[i], t, chain, tie);
      // At a slerp within rounding of 180 degrees the batch and the scalar evaluate each pick one of
      // the two equally short arcs by the sign of a dot product that rounds to zero; IEEE builds
      // compute the same sign (compared), -ffast-math may not (fastmath-clang, squad float, the
      // middle of a 180-degree segment: the other arc). Compared modulo the tie there, as
      // tests/curves_test.cpp does.
      if (orient_test::fast_math && tie) {
        ++ties_skipped;
        continue;
      }
      ++compared;
      if (same_bits(soa, expected)) {
        ++exact;
        continue;
      }
      EXPECT_FALSE(bounds<C>::exact) << "not bit for bit: " << input();
      vs_scalar.add(ref::in_eps<T>(ref::rotation_angle(ref::from(soa), ref::from(expected))), input);
      if (has_chain) vs_ref.add(ref::in_eps<T>(ref::rotation_angle(ref::from(soa), chain)), input);
    }
  }
  std::printf(
      "[%s %s, %zu curves] batch vs scalar evaluate: %ld of %ld bit for bit, worst %.2f eps; vs 113-bit chain %.2f eps"
      " (%ld samples at 180-degree ties not compared)\n",
      curve_name<C>(), ft::type_name<T>(), count, exact, compared, vs_scalar.error, vs_ref.error, ties_skipped);
  EXPECT_LE(vs_scalar.error, bounds<C>::vs_scalar * orient_test::bound_scale) << vs_scalar;
  if (bounds<C>::vs_ref > 0) {
    EXPECT_LE(vs_ref.error, bounds<C>::vs_ref * orient_test::bound_scale) << vs_ref;
  }
}

template <class T, class F> void for_each_curve_type(F&& f) {
  f(orient::bezier_spline<T>{});
  f(orient::squad_spline<T>{});
  f(orient::cumulative_bspline<T>{});
}

TYPED_TEST(BatchCurves, MatchesTheScalarEvaluate) {
  using T = TypeParam;
  for_each_curve_type<T>([](auto tag) {
    using C = decltype(tag);
    // Around the block size (32): one short block, exactly one, one and a bit, several.
    for (const std::size_t count :
         {std::size_t{1}, std::size_t{5}, std::size_t{31}, std::size_t{32}, std::size_t{33}, std::size_t{70}})
      check_against_scalar<C>(count, 900 + count);
  });
}

TYPED_TEST(BatchCurves, MatchesTheScalarEvaluateOnASkeleton) {
  using T = TypeParam;
  // 64 curves of 64 evenly spaced keys (the benchmark's shape), at frame times through the domain.
  ref::rng r(77);
  std::vector<key_set<T>> sets;
  sets.reserve(64);
  for (int c = 0; c < 64; ++c) sets.push_back(random_keys<T>(r, 64, true, T(0)));
  for_each_curve_type<T>([&](auto tag) {
    using C = decltype(tag);
    const std::vector<C> curves = make_curves<C>(sets);
    std::vector<quat<T>> out(curves.size());
    double worst = 0;
    for (int f = -3; f <= 64 * 30 + 3; ++f) {
      const T t = static_cast<T>(f) / T(30);
      batch::evaluate(curves, t, batch::span<quat<T>>{out.data(), out.size()});
      for (std::size_t i = 0; i < curves.size(); ++i) {
        const quat<T> e = curves[i].evaluate(t);
        if (bounds<C>::exact) {
          EXPECT_TRUE(same_bits(out[i], e)) << curve_name<C>() << " curve " << i << " t " << t;
        } else {
          worst = std::max(worst, ref::in_eps<T>(ref::rotation_angle(ref::from(out[i]), ref::from(e))));
        }
      }
    }
    EXPECT_LE(worst, bounds<C>::vs_scalar * orient_test::bound_scale) << curve_name<C>();
  });
}

TYPED_TEST(BatchCurves, NanTimeGivesNan) {
  using T = TypeParam;
  if (orient_test::finite_math_only) GTEST_SKIP() << "NaN unspecified under -ffinite-math-only";
  ref::rng r(5);
  for_each_curve_type<T>([&](auto tag) {
    using C = decltype(tag);
    const std::vector<C> curves = make_curves<C>(batch_key_sets<T>(r, 40));
    std::vector<quat<T>> out(curves.size());
    batch::evaluate(curves, std::numeric_limits<T>::quiet_NaN(), batch::span<quat<T>>{out.data(), out.size()});
    for (std::size_t i = 0; i < curves.size(); ++i) {
      EXPECT_TRUE(orient::detail::is_nan(out[i].w)) << curve_name<C>() << " " << i;
      EXPECT_TRUE(same_bits(out[i], curves[i].evaluate(std::numeric_limits<T>::quiet_NaN()))) << curve_name<C>() << " " << i;
    }
  });
}

TYPED_TEST(BatchCurves, EmptyAndMismatchedSizes) {
  using T = TypeParam;
  ref::rng r(6);
  for_each_curve_type<T>([&](auto tag) {
    using C = decltype(tag);
    const std::vector<C> curves = make_curves<C>(batch_key_sets<T>(r, 10));
    // Empty input writes nothing.
    quat<T> sentinel{T(7), T(7), T(7), T(7)};
    batch::evaluate(batch::span<const C>{curves.data(), 0}, T(0.5), batch::span<quat<T>>{&sentinel, 0});
    EXPECT_TRUE(same_bits(sentinel, quat<T>{T(7), T(7), T(7), T(7)}));
    const std::vector<C> none;
    batch::evaluate(none, T(0.5), batch::span<quat<T>>{&sentinel, 0});
    EXPECT_TRUE(same_bits(sentinel, quat<T>{T(7), T(7), T(7), T(7)}));
#ifdef NDEBUG
    // Release builds process the smaller size (debug builds assert): never past the output's end.
    std::vector<quat<T>> out(4, sentinel);
    batch::evaluate(curves, T(0.5), batch::span<quat<T>>{out.data(), 3});
    for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(agrees<C>(out[i], curves[i].evaluate(T(0.5)))) << i;
    EXPECT_TRUE(same_bits(out[3], sentinel));
#endif
    // A mutable span of curves and the xyzw layout give the same values.
    std::vector<C> mutable_curves = curves;
    std::vector<T> xyzw(4 * curves.size());
    batch::evaluate(batch::span<C>{mutable_curves.data(), mutable_curves.size()}, T(1.25),
                    batch::xyzw_view<T>{xyzw.data(), curves.size()});
    std::vector<quat<T>> aos(curves.size());
    batch::evaluate(curves, T(1.25), batch::span<quat<T>>{aos.data(), aos.size()});
    for (std::size_t i = 0; i < curves.size(); ++i)
      EXPECT_TRUE(same_bits(aos[i], quat<T>{xyzw[4 * i + 3], xyzw[4 * i], xyzw[4 * i + 1], xyzw[4 * i + 2]})) << i;
  });
}

TYPED_TEST(BatchCurves, KnotRangeBeyondTheLargestTIsTheScalarPath) {
  using T = TypeParam;
  // Times near -max and max: the key splines' segment fraction works on halved times, and the batch
  // computes their u by the same segment_fraction; the B-spline's span cubics (from the knots in a
  // wider type, with the offsets scaled by a power of two) stay finite, so the batch evaluates it
  // in lanes as evaluate does: bit for bit where bounds<>::exact, else within its bound.
  const T big = std::numeric_limits<T>::max() / T(2);
  const std::vector<T> times{-big, -big / T(2), T(0), big / T(2), big};
  ref::rng r(8);
  std::vector<quat<T>> keys;
  keys.reserve(5);
  for (int i = 0; i < 5; ++i) keys.push_back(r.unit_quat_of<T>());
  const std::vector<orient::bezier_spline<T>> bz{orient::bezier_spline<T>(times, keys)};
  const std::vector<orient::squad_spline<T>> sq{orient::squad_spline<T>(times, keys)};
  const std::vector<orient::cumulative_bspline<T>> bs{orient::cumulative_bspline<T>::interpolate(times, keys)};
  for (const T t : {-big, T(-1), T(0), big / T(3), big}) {
    quat<T> a, b, c;
    batch::evaluate(bz, t, batch::span<quat<T>>{&a, 1});
    batch::evaluate(sq, t, batch::span<quat<T>>{&b, 1});
    batch::evaluate(bs, t, batch::span<quat<T>>{&c, 1});
    EXPECT_LE(ref::in_eps<T>(ref::rotation_angle(ref::from(a), ref::from(bz[0].evaluate(t)))), 8.0 * orient_test::bound_scale)
        << t;
    EXPECT_LE(ref::in_eps<T>(ref::rotation_angle(ref::from(b), ref::from(sq[0].evaluate(t)))), 8.0 * orient_test::bound_scale)
        << t;
    using B = bounds<orient::cumulative_bspline<T>>;
    if (B::exact) {
      EXPECT_TRUE(same_bits(c, bs[0].evaluate(t))) << t;
    } else {
      EXPECT_LE(ref::in_eps<T>(ref::rotation_angle(ref::from(c), ref::from(bs[0].evaluate(t)))),
                B::vs_scalar * orient_test::bound_scale)
          << t;
    }
  }
}

}  // namespace
