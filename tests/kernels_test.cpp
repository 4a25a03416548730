// Tests of orient/kernels.hpp: maximum error in ulp of every kernel over its whole stated domain,
// and the special values (signed zeros, infinities, NaN, subnormals, huge arguments).
//
// Error = |computed - exact| / ulp(exact), ulp of the tested type at the exact value (subnormal
// ulp below the normal range). References:
//   - 113-bit boost::multiprecision (tests/reference/mp.hpp) for every adversarial set (the
//     floats/doubles nearest to multiples of pi/2 and pi/4, the atan2 reduction boundary t =
//     tan(pi/8), the diagonal) and for a random subset;
//   - for the bulk (tens of millions of floats, millions of doubles), libm one precision up:
//     double libm for float kernels (its < 1 ulp double error is < 2^-28 ulp float) and long
//     double libm for double kernels (< 2^-10 ulp double). A test checks these proxies against
//     the 113-bit reference on the same kind of inputs, so the bulk figure is honest to 1e-3 ulp.
// Each test prints its measured maxima; the bounds asserted are the documented ones in the header,
// times orient_test::bound_scale (4 when this file is compiled with -ffast-math: the header's
// fast-math contract). NaN results are recognised by bit pattern (orient::detail::is_nan), so a NaN
// counts as an infinite error in every build.
#include <gtest/gtest.h>
#include <boost/multiprecision/cpp_bin_float.hpp>

#include <orient/kernels.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "fp_mode.hpp"
#include "matchers.hpp"
#include "reference/mp.hpp"

namespace {

namespace k = orient::kernels;
using orient::detail::is_nan;
using orient_test::bound_scale;
using ref::real;

// ---- error measurement --------------------------------------------------------------------------

/// ulp of type T at the exact value e (e given in a wider type W).
template <class T, class W> W ulp_at(W e) {
  using std::fabs;
  using std::frexp;
  using std::ldexp;
  int ex = 0;
  (void)frexp(fabs(e), &ex);  // |e| = m 2^ex, m in [0.5, 1)
  const int digits = std::numeric_limits<T>::digits;
  const int lowest = std::numeric_limits<T>::min_exponent - digits;  // exponent of denorm_min
  return ldexp(W(1), std::max(ex - digits, lowest));
}

template <class T, class R> R ulp_at_mp(const R& e) {
  int ex = 0;
  (void)frexp(R(abs(e)), &ex);
  const int digits = std::numeric_limits<T>::digits;
  const int lowest = std::numeric_limits<T>::min_exponent - digits;
  return ldexp(R(1), std::max(ex - digits, lowest));
}

/// Error in ulp of T of `got` against the exact `e` (W: double for float, long double for double).
template <class T, class W> double ulp_error(T got, W e) {
  if (is_nan(e)) return is_nan(got) ? 0.0 : std::numeric_limits<double>::infinity();
  return static_cast<double>(std::fabs(static_cast<W>(got) - e) / ulp_at<T>(e));
}
template <class T, class R> double ulp_error_mp(T got, const R& e) {
  if (is_nan(got)) return std::numeric_limits<double>::infinity();
  return static_cast<double>(R(abs(R(got) - e)) / ulp_at_mp<T>(e));
}

/// 240-bit arithmetic for sin/cos of doubles near multiples of pi/2: there |sin| or |cos| can be as
/// small as 2^-60.5 at |x| ~ 2^14, and the 113-bit type's own pi/2 (error 2^-114 relative) would
/// put ~2^-107 into x - n pi/2, i.e. several ulp of error into the *reference* (seen: 13 ulp).
/// 240 bits leave > 100 bits to spare.
using wide = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<240, boost::multiprecision::digit_base_2>>;

/// Worst error seen and where; a NaN error counts as infinite.
struct worst {
  double err = 0;
  double x = 0, y = 0;
  long count = 0;
  void add(double e, double at_x, double at_y = 0) {
    ++count;
    if (!(e <= err)) {
      err = is_nan(e) ? std::numeric_limits<double>::infinity() : e;
      x = at_x;
      y = at_y;
    }
  }
};

void report(const char* what, const worst& w) {
  std::printf("  %-44s max %.4f ulp at (%.17g, %.17g), %ld points\n", what, w.err, w.x, w.y, w.count);
}
/// For a failed bound on w.err: the worst error and where (as report() prints them, in w's unit).
std::ostream& operator<<(std::ostream& o, const worst& w) {
  const std::streamsize saved = o.precision(17);
  o << "max " << w.err << " at (" << w.x << ", " << w.y << "), " << w.count << " points";
  o.precision(saved);
  return o;
}

template <class T> T from_bits(std::uint64_t b) {
  if constexpr (sizeof(T) == 4) {
    const auto u = static_cast<std::uint32_t>(b);
    float f;
    std::memcpy(&f, &u, 4);
    return f;
  } else {
    double d;
    std::memcpy(&d, &b, 8);
    return d;
  }
}

/// The T nearest to n * c (c in 113 bits) and `spread` neighbours on each side.
template <class T> void near_multiples(const real& c, long n_max, int spread, std::vector<T>& out, long n_step = 1) {
  for (long n = 1; n <= n_max; n += n_step) {
    T v = static_cast<T>(c * n);
    for (int i = 0; i < spread; ++i) v = std::nextafter(v, T(0));
    for (int i = 0; i <= 2 * spread; ++i) {
      out.push_back(v);
      out.push_back(-v);
      v = std::nextafter(v, std::numeric_limits<T>::infinity());
    }
  }
}

real mp_pi() { return ref::pi(); }

/// long double libm as the double kernels' bulk reference, called through pointers to the libm
/// symbols: with -ffast-math GCC expands std::sin / std::cos on long double to the x87 fsin / fcos
/// instructions (1e5 ulp wrong near multiples of pi at |x| ~ 1e4), which would corrupt the reference.
long double (*volatile libm_sin)(long double) = ::sinl;
long double (*volatile libm_cos)(long double) = ::cosl;
long double (*volatile libm_atan)(long double) = ::atanl;
long double (*volatile libm_atan2)(long double, long double) = ::atan2l;

// Documented bounds (kernels.hpp header comment), asserted here (times 4 under fast-math).
constexpr double float_bound = 0.52 * bound_scale;  // every float kernel: correctly rounded double result, rounded once
constexpr double sincos_double_bound = 0.9 * bound_scale;
constexpr double sinc_double_bound = 1.1 * bound_scale;
constexpr double atan2_double_bound = 1.52 * bound_scale;  // derived in kernels.hpp (atan2_d): 1.5 + the polynomial

// ---- sin / cos ----------------------------------------------------------------------------------

/// Every float kernel against the 113-bit reference at the given points.
void float_sincos_mp(const std::vector<float>& xs, worst& ws, worst& wc, worst& wn) {
  for (float x : xs) {
    const real r(x);
    const auto sc = k::sincos(x);
    ws.add(ulp_error_mp(sc.sin, sin(r)), static_cast<double>(x));
    wc.add(ulp_error_mp(sc.cos, cos(r)), static_cast<double>(x));
    wn.add(ulp_error_mp(k::sinc(x), x == 0.0f ? real(1) : real(sin(r) / r)), static_cast<double>(x));
  }
}

TEST(KernelsSinCos, FloatStridedOverDomainAndNearMultiplesOfPiOver2) {
  worst ws, wc, wn;
  auto check = [&](float x) {
    const auto sc = k::sincos(x);
    const double xd = static_cast<double>(x);
    const double s = std::sin(xd), c = std::cos(xd);
    ws.add(ulp_error<float>(sc.sin, s), xd);
    wc.add(ulp_error<float>(sc.cos, c), xd);
    wn.add(ulp_error<float>(k::sinc(x), x == 0.0f ? 1.0 : s / xd), xd);
  };
  // Every 97th float in [0, 2^20], both signs (the stride cycles through the low mantissa bits).
  const std::uint32_t top = 0x49800000u;  // 2^20
  for (std::uint32_t b = 0; b <= top; b += 97) {
    const float x = from_bits<float>(b);
    check(x);
    check(-x);
  }
  // Dense: every other float in [1/2, 4] (rotation angles; the first quadrant switches), and the floats
  // nearest to n pi/2 (+-4 neighbours) for every n up to the domain's end, and to odd multiples of
  // pi/4 (+-2; where the reduction switches quadrant).
  for (std::uint32_t b = 0x3f000000u; b <= 0x40800000u; b += 2) check(from_bits<float>(b));
  std::vector<float> adversarial;
  near_multiples<float>(mp_pi() / 2, 667544, 4, adversarial);
  near_multiples<float>(mp_pi() / 4, 1335088, 2, adversarial, 2);
  for (float x : adversarial) check(x);
  report("sin  float vs double libm", ws);
  report("cos  float vs double libm", wc);
  report("sinc float vs double libm", wn);
  EXPECT_LE(ws.err, float_bound) << ws;
  EXPECT_LE(wc.err, float_bound) << wc;
  EXPECT_LE(wn.err, float_bound) << wn;

  // The same kernels against the 113-bit reference: the hardest adversarial points (every 37th)
  // plus the ends of the domain and points near 0.
  worst ms, mc, mn;
  std::vector<float> sub;
  for (std::size_t i = 0; i < adversarial.size(); i += 257) sub.push_back(adversarial[i]);
  for (float x : {1048576.0f, -1048576.0f, 1e-20f, 3e-4f, 0.785f, 0.7853982f, 2.3561945f}) sub.push_back(x);
  // A subnormal argument only where subnormals survive: with FTZ/DAZ (fast-math start-up code) the
  // kernel sees 0, while the reference, built IEEE, converts the float exactly.
  if (orient_test::subnormals_supported()) sub.push_back(1e-40f);
  float_sincos_mp(sub, ms, mc, mn);
  report("sin  float vs 113-bit", ms);
  report("cos  float vs 113-bit", mc);
  report("sinc float vs 113-bit", mn);
  EXPECT_LE(ms.err, float_bound) << ms;
  EXPECT_LE(mc.err, float_bound) << mc;
  EXPECT_LE(mn.err, float_bound) << mn;
}

TEST(KernelsSinCos, DoubleRandomVsLongDouble) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), expo(-30.0, 14.0);
  worst ws, wc, wn;
  auto check = [&](double x) {
    const auto sc = k::sincos(x);
    const long double xl = static_cast<long double>(x);
    const long double s = libm_sin(xl), c = libm_cos(xl);
    ws.add(ulp_error<double>(sc.sin, s), x);
    wc.add(ulp_error<double>(sc.cos, c), x);
    wn.add(ulp_error<double>(k::sinc(x), x == 0.0 ? 1.0L : s / xl), x);
  };
  for (int i = 0; i < 1000000; ++i) check(unit(rng) * 3.5);                                 // rotation angles
  for (int i = 0; i < 1000000; ++i) check(unit(rng) * 16384.0);                             // the whole domain
  for (int i = 0; i < 1000000; ++i) check(std::copysign(std::exp2(expo(rng)), unit(rng)));  // all scales
  report("sin  double random vs long double", ws);
  report("cos  double random vs long double", wc);
  report("sinc double random vs long double", wn);
  EXPECT_LE(ws.err, sincos_double_bound) << ws;
  EXPECT_LE(wc.err, sincos_double_bound) << wc;
  EXPECT_LE(wn.err, sinc_double_bound) << wn;
}

TEST(KernelsSinCos, DoubleAdversarialVs240Bit) {
  // The doubles nearest to n pi/2 (+-1 ulp) for every n of the domain (|x| <= 2^14, n <= 10430),
  // which include the closest approach of any double there (2^-60.5 from 11 pi/2... see
  // tools/kernels), and to odd multiples of pi/4 (where the reduction switches quadrant).
  std::vector<double> xs;
  near_multiples<double>(mp_pi() / 2, 10430, 1, xs);
  near_multiples<double>(mp_pi() / 4, 20860, 1, xs, 2);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 5000; ++i) xs.push_back(unit(rng) * 3.5);
  for (double x : {16384.0, -16384.0, 1e-300, 5e-324, 1e-8, 0.78125, 0.7853981633974483, 1.5707963267948966}) xs.push_back(x);
  worst ws, wc, wn;
  for (double x : xs) {
    const wide r(x);
    const auto sc = k::sincos(x);
    const wide s = sin(r);
    ws.add(ulp_error_mp(sc.sin, s), x);
    wc.add(ulp_error_mp(sc.cos, cos(r)), x);
    wn.add(ulp_error_mp(k::sinc(x), x == 0.0 ? wide(1) : wide(s / r)), x);
  }
  report("sin  double adversarial vs 240-bit", ws);
  report("cos  double adversarial vs 240-bit", wc);
  report("sinc double adversarial vs 240-bit", wn);
  EXPECT_LE(ws.err, sincos_double_bound) << ws;
  EXPECT_LE(wc.err, sincos_double_bound) << wc;
  EXPECT_LE(wn.err, sinc_double_bound) << wn;
}

TEST(KernelsSinCos, LibmProxiesAgreeWith113Bit) {
  // The bulk references (double libm for float, long double libm for double) against 113 bits.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  ft::worst_case worst_d, worst_ld;
  for (int i = 0; i < 5000; ++i) {
    const double x = unit(rng) * 16384.0;
    const real r(x);
    worst_d.add(ulp_error_mp<double>(std::sin(x), sin(r)), [&] { return ft::describe("std::sin(", x, ")"); });
    worst_ld.add(ulp_error_mp<long double>(libm_sin(static_cast<long double>(x)), sin(r)),
                 [&] { return ft::describe("sinl(", x, ")"); });
    worst_d.add(ulp_error_mp<double>(std::atan2(x, 1.5), atan2(r, real(1.5))),
                [&] { return ft::describe("std::atan2(", x, ", 1.5)"); });
    worst_ld.add(ulp_error_mp<long double>(libm_atan2(static_cast<long double>(x), 1.5L), atan2(r, real(1.5))),
                 [&] { return ft::describe("atan2l(", x, ", 1.5)"); });
  }
  std::printf("  libm double %.3f ulp, libm long double %.3f ulp (of their own types)\n", worst_d.error, worst_ld.error);
  EXPECT_LE(worst_d.error, 1.0) << worst_d;    // so < 2^-28 ulp of float
  EXPECT_LE(worst_ld.error, 1.0) << worst_ld;  // so < 2^-10 ulp of double
}

/// got == want, with the same sign of zero (not asserted under fast-math, whose -fno-signed-zeros
/// lets the compiler ignore it), and NaN for NaN.
template <class T> void expect_same(T got, T want, const char* what, T x) {
  if (is_nan(want)) {
    EXPECT_TRUE(is_nan(got)) << what << "(" << x << ")";
  } else {
    EXPECT_EQ(got, want) << what << "(" << x << ")";
    if (!orient_test::fast_math) {
      EXPECT_EQ(std::signbit(got), std::signbit(want)) << what << "(" << x << ") sign";
    }
  }
}

/// Zeros, tiny and huge finite arguments and the end of the domain (every build).
template <class T> void sincos_finite_special_values() {
  std::vector<T> tiny = {T(0), -T(0), std::numeric_limits<T>::min(), T(1e-30)};
  if (orient_test::subnormals_supported()) {
    tiny.push_back(std::numeric_limits<T>::denorm_min());
    tiny.push_back(-std::numeric_limits<T>::denorm_min());
  }
  for (T x : tiny) {
    expect_same(k::sin(x), x, "sin", x);
    expect_same(k::sin_bounded(x), x, "sin_bounded", x);
    expect_same(k::cos(x), T(1), "cos", x);
    expect_same(k::sinc(x), T(1), "sinc", x);
    expect_same(k::sinc_bounded(x), T(1), "sinc_bounded", x);
  }
  const T inf = std::numeric_limits<T>::infinity();
  // Huge arguments: the checked functions fall back to libm, so they agree with it exactly.
  for (T x : {std::numeric_limits<T>::max(), T(1e10), T(-3e7), std::nextafter(k::sincos_domain<T>, inf),
              T(1) / std::numeric_limits<T>::epsilon()}) {
    expect_same(k::sin(x), std::sin(x), "sin", x);
    expect_same(k::cos(x), std::cos(x), "cos", x);
    expect_same(k::sincos(x).sin, std::sin(x), "sincos.sin", x);
    expect_same(k::sincos(x).cos, std::cos(x), "sincos.cos", x);
    expect_same(k::sinc(x), std::sin(x) / x, "sinc", x);
  }
  // Exact end of the domain: still the kernel, still accurate.
  const T d = k::sincos_domain<T>;
  EXPECT_LE(ulp_error_mp(k::sin(d), sin(real(d))), 1.0 * bound_scale);
  EXPECT_LE(ulp_error_mp(k::cos(-d), cos(real(-d))), 1.0 * bound_scale);
}

/// NaN and infinite arguments (IEEE builds only: unspecified under -ffinite-math-only).
template <class T> void sincos_nonfinite_values() {
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  for (T x : {inf, -inf, nan, -nan}) {
    expect_same(k::sin(x), nan, "sin", x);
    expect_same(k::cos(x), nan, "cos", x);
    expect_same(k::sin_bounded(x), nan, "sin_bounded", x);
    expect_same(k::cos_bounded(x), nan, "cos_bounded", x);
    const auto sc = k::sincos(x);
    EXPECT_TRUE(is_nan(sc.sin) && is_nan(sc.cos));
  }
  expect_same(k::sinc(inf), T(0), "sinc", inf);
  expect_same(k::sinc(-inf), T(0), "sinc", -inf);
  expect_same(k::sinc_bounded(inf), T(0), "sinc_bounded", inf);
  EXPECT_TRUE(is_nan(k::sinc(nan)));
  EXPECT_TRUE(is_nan(k::sinc_bounded(nan)));
}

TEST(KernelsSinCos, SpecialValuesFloat) { sincos_finite_special_values<float>(); }
TEST(KernelsSinCos, SpecialValuesDouble) { sincos_finite_special_values<double>(); }
TEST(KernelsSinCos, NonFiniteFloat) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  sincos_nonfinite_values<float>();
}
TEST(KernelsSinCos, NonFiniteDouble) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  sincos_nonfinite_values<double>();
}

TEST(KernelsSinCos, LongDoubleForwardsToLibm) {
  for (long double x : {0.0L, -0.5L, 1.25L, 1e6L}) {
    EXPECT_EQ(k::sin(x), std::sin(x));
    EXPECT_EQ(k::cos(x), std::cos(x));
    EXPECT_EQ(k::sincos(x).sin, std::sin(x));
    EXPECT_EQ(k::atan2(x, 1.5L), std::atan2(x, 1.5L));
    EXPECT_EQ(k::atan(x), std::atan(x));
  }
  EXPECT_EQ(k::sinc(0.0L), 1.0L);
  EXPECT_EQ(k::sinc(2.0L), std::sin(2.0L) / 2.0L);
}

// ---- atan2 / atan -------------------------------------------------------------------------------

/// Angles (y, x) for atan2: random directions at random scales, plus the reduction's boundaries.
template <class T> std::vector<std::pair<T, T>> atan2_inputs(std::size_t random_count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-3.2, 3.2), unit(-1.0, 1.0), expo(-60.0, 60.0), pick(0.0, 1.0);
  std::vector<std::pair<T, T>> v;
  for (std::size_t i = 0; i < random_count; ++i) {
    const double a = angle(rng), s = std::exp2(expo(rng));
    if (pick(rng) < 0.8) {
      v.emplace_back(static_cast<T>(s * std::sin(a)), static_cast<T>(s * std::cos(a)));
    } else {  // independent magnitudes: very small and very large ratios
      v.emplace_back(static_cast<T>(unit(rng) * std::exp2(expo(rng))), static_cast<T>(unit(rng) * std::exp2(expo(rng))));
    }
  }
  // The boundary t = tan(pi/8) (switch to (t - 1)/(t + 1)), the diagonal t = 1, the axes, in all
  // octants: y = x * c (rounded) and its neighbours, for random x.
  const T c_list[] = {static_cast<T>(0.41421356237309504880L), T(1), static_cast<T>(2.41421356237309504880L)};
  for (std::size_t i = 0; i < random_count / 8; ++i) {
    const T x = static_cast<T>(std::exp2(expo(rng)) * (1 + pick(rng)));
    for (T c : c_list) {
      T y = x * c;
      y = std::nextafter(y, T(0));
      y = std::nextafter(y, T(0));
      for (int j = 0; j < 5; ++j, y = std::nextafter(y, std::numeric_limits<T>::infinity()))
        for (int q = 0; q < 4; ++q) v.emplace_back(q & 1 ? -y : y, q & 2 ? -x : x);
    }
  }
  return v;
}

TEST(KernelsAtan2, FloatRandomAndBoundariesVsDoubleLibm) {
  worst w;
  for (const auto& [y, x] : atan2_inputs<float>(1000000, 1))
    w.add(ulp_error<float>(k::atan2(y, x), std::atan2(static_cast<double>(y), static_cast<double>(x))), static_cast<double>(y),
          static_cast<double>(x));
  report("atan2 float vs double libm", w);
  EXPECT_LE(w.err, float_bound) << w;
  worst m;
  for (const auto& [y, x] : atan2_inputs<float>(20000, 2))
    m.add(ulp_error_mp(k::atan2(y, x), atan2(real(y), real(x))), static_cast<double>(y), static_cast<double>(x));
  report("atan2 float vs 113-bit", m);
  EXPECT_LE(m.err, float_bound) << m;
}

TEST(KernelsAtan2, FloatAtanStridedOverAllFloats) {
  worst wa;
  // atan: every 61st positive float (all of them, subnormals to infinity), odd function checked too.
  for (std::uint32_t b = 0; b < 0x7f800000u; b += 61) {
    const float x = from_bits<float>(b);
    const double e = std::atan(static_cast<double>(x));
    wa.add(ulp_error<float>(k::atan(x), e), static_cast<double>(x));
    wa.add(ulp_error<float>(k::atan(-x), -e), -static_cast<double>(x));
  }
  report("atan float vs double libm", wa);
  EXPECT_LE(wa.err, float_bound) << wa;
}

TEST(KernelsAtan2, DoubleRandomVsLongDouble) {
  worst w, wa;
  for (const auto& [y, x] : atan2_inputs<double>(1000000, 3))
    w.add(ulp_error<double>(k::atan2(y, x), libm_atan2(static_cast<long double>(y), static_cast<long double>(x))), y, x);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), expo(-1074.0, 1023.0);
  for (int i = 0; i < 1000000; ++i) {
    const double x = unit(rng) * std::exp2(expo(rng));
    wa.add(ulp_error<double>(k::atan(x), libm_atan(static_cast<long double>(x))), x);
    const double t = unit(rng) * 3.0;
    wa.add(ulp_error<double>(k::atan(t), libm_atan(static_cast<long double>(t))), t);
  }
  // Huge and tiny magnitudes together (overflow of min + max, subnormal ratios).
  const double big = std::numeric_limits<double>::max();
  for (int i = 0; i < 200000; ++i) {
    const double y = big * unit(rng), x = big * unit(rng);
    w.add(ulp_error<double>(k::atan2(y, x), libm_atan2(static_cast<long double>(y), static_cast<long double>(x))), y, x);
    const double ys = 1e-310 * unit(rng), xs = 1e-310 * unit(rng);
    w.add(ulp_error<double>(k::atan2(ys, xs), libm_atan2(static_cast<long double>(ys), static_cast<long double>(xs))), ys, xs);
  }
  report("atan2 double vs long double", w);
  report("atan  double vs long double", wa);
  EXPECT_LE(w.err, atan2_double_bound) << w;
  EXPECT_LE(wa.err, atan2_double_bound) << wa;
}

TEST(KernelsAtan2, DoubleAdversarialVs113Bit) {
  worst w;
  for (const auto& [y, x] : atan2_inputs<double>(16000, 5)) w.add(ulp_error_mp(k::atan2(y, x), atan2(real(y), real(x))), y, x);
  report("atan2 double vs 113-bit", w);
  EXPECT_LE(w.err, atan2_double_bound) << w;
}

template <class T> void atan2_special_values() {
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const T values[] = {T(0),
                      -T(0),
                      std::numeric_limits<T>::denorm_min(),
                      -std::numeric_limits<T>::denorm_min(),
                      std::numeric_limits<T>::min(),
                      T(1),
                      T(-1),
                      T(0.5),
                      T(-3),
                      std::numeric_limits<T>::max(),
                      -std::numeric_limits<T>::max(),
                      inf,
                      -inf,
                      nan};
  // Every pair of special values, identical to std::atan2 (value and sign of zero; NaN for NaN),
  // except that the kernel's results for finite nonzero pairs are compared within the bound.
  for (T y : values)
    for (T x : values) {
      const T want = std::atan2(y, x), got = k::atan2(y, x);
      if (is_nan(want)) {
        EXPECT_TRUE(is_nan(got)) << "atan2(" << y << ", " << x << ")";
      } else if (want == 0 || orient::detail::is_inf(x) || orient::detail::is_inf(y) || x == 0 || y == 0) {
        // Exact cases: zeros, axes, infinities (the quadrant multiples of pi/4 are all rounded pi/4 k).
        EXPECT_EQ(got, want) << "atan2(" << y << ", " << x << ")";
        EXPECT_EQ(std::signbit(got), std::signbit(want)) << "atan2(" << y << ", " << x << ") sign";
      } else {
        EXPECT_LE(ulp_error_mp(got, atan2(real(y), real(x))), atan2_double_bound) << "atan2(" << y << ", " << x << ")";
      }
    }
  for (T x : {T(0), -T(0), std::numeric_limits<T>::denorm_min(), inf, -inf, nan, T(1), T(-1)}) {
    const T want = std::atan(x), got = k::atan(x);
    if (is_nan(want)) {
      EXPECT_TRUE(is_nan(got));
    } else {
      EXPECT_EQ(got, want) << "atan(" << x << ")";
      EXPECT_EQ(std::signbit(got), std::signbit(want));
    }
  }
}

// IEEE builds only: infinities, NaN, subnormals and the signs of zero (which -ffast-math's
// -fno-signed-zeros does not keep, and which select atan2's half plane) are unspecified there.
TEST(KernelsAtan2, SpecialValuesFloat) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  atan2_special_values<float>();
}
TEST(KernelsAtan2, SpecialValuesDouble) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  atan2_special_values<double>();
}

TEST(KernelsAtan2, RangeAndOddness) {
  // atan2 stays in [-pi, pi] (rounded pi), and atan2(-y, x) = -atan2(y, x) exactly.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 100000; ++i) {
    const double y = unit(rng), x = unit(rng);
    const double a = k::atan2(y, x);
    EXPECT_LE(std::fabs(a), orient::pi_v<double>);
    EXPECT_EQ(k::atan2(-y, x), -a);
    const float af = k::atan2(static_cast<float>(y), static_cast<float>(x));
    EXPECT_LE(std::fabs(af), orient::pi_v<float>);
  }
}

}  // namespace

// ---- sqrt ---------------------------------------------------------------------------------------

/// kernels::sqrt against std::sqrt (correctly rounded by IEEE 754): random significands over the
/// whole exponent range (including subnormals, where they survive, and the rescaled ends), perfect
/// squares and their neighbours. The IEEE claim is exact agreement, so any difference fails; under
/// fast-math (the exact-residual correction may fold away without FMA) the error against the exact
/// root must stay within 4x the half ulp of correct rounding, i.e. |got - std::sqrt| <= 1.5 ulp.
template <class T> void sqrt_matches_ieee() {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> sig(1.0, 2.0);
  const int lo = orient_test::subnormals_supported() ? std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits - 1
                                                     : std::numeric_limits<T>::min_exponent;
  const int hi = std::numeric_limits<T>::max_exponent - 1;
  std::uniform_int_distribution<int> expo(lo, hi);
  long mismatches = 0;
  double worst_ulp = 0;
  T worst_at = 0;
  // The reference: std::sqrt in IEEE builds. Under fast-math the compiler may replace std::sqrt
  // itself by an estimate (clang 14 -O3 -march=native -ffast-math on an AVX-512 Zen 4 machine
  // compiles std::sqrt(float) to vrsqrtss and one Newton step: 3 ulp off at x = 3.93), so there
  // the correctly rounded root comes from the 113-bit reference, built IEEE in its own translation
  // unit (113 >= 2 x 53 + 2: rounding it to T is correct rounding).
  const auto correct_sqrt = [](T x) {
    if constexpr (orient_test::fast_math)
      return x == T(0) ? x : static_cast<T>(sqrt(real(x)));
    else
      return std::sqrt(x);
  };
  const auto check = [&](T x) {
    const T got = k::sqrt(x), want = correct_sqrt(x);
    if (got != want) ++mismatches;
    const double e = static_cast<double>(std::fabs(got - want) / ulp_at<T>(want));
    if (!(e <= worst_ulp)) {
      worst_ulp = e;
      worst_at = x;
    }
  };
  for (int i = 0; i < 400000; ++i) {
    check(static_cast<T>(std::ldexp(sig(rng), expo(rng))));
    const T s = static_cast<T>(sig(rng));  // perfect squares (exact results) and their neighbours
    const T sq = s * s;
    check(sq);
    check(std::nextafter(sq, T(4)));
  }
  std::printf("  sqrt: %ld differences from the correctly rounded root, worst %.3f ulp at %.17g\n", mismatches, worst_ulp,
              static_cast<double>(worst_at));
  if (orient_test::fast_math) {
    EXPECT_LE(worst_ulp, 2.0 - 0.5) << "at " << worst_at;  // exact error <= 4 x 0.5 ulp
  } else {
    EXPECT_EQ(mismatches, 0) << "worst at " << worst_at;
  }
  for (T x : {T(0), std::numeric_limits<T>::min(), std::numeric_limits<T>::max(), T(4), T(0.25)}) {
    if (orient_test::fast_math) {
      EXPECT_LE(std::fabs(k::sqrt(x) - std::sqrt(x)), T(1.5) * ulp_at<T>(std::sqrt(x))) << x;
    } else {
      expect_same(k::sqrt(x), std::sqrt(x), "sqrt", x);
    }
  }
}

/// Signed zero, infinity, subnormals and NaN (IEEE builds only).
template <class T> void sqrt_special_values() {
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  for (T x : {T(0), -T(0), inf, std::numeric_limits<T>::denorm_min()}) expect_same(k::sqrt(x), std::sqrt(x), "sqrt", x);
  for (T x : {T(-1), -std::numeric_limits<T>::denorm_min(), -inf, nan}) EXPECT_TRUE(is_nan(k::sqrt(x))) << x;
}

TEST(KernelsSqrt, FloatIsCorrectlyRounded) { sqrt_matches_ieee<float>(); }
TEST(KernelsSqrt, DoubleIsCorrectlyRounded) { sqrt_matches_ieee<double>(); }
TEST(KernelsSqrt, SpecialValuesFloat) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  sqrt_special_values<float>();
}
TEST(KernelsSqrt, SpecialValuesDouble) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  sqrt_special_values<double>();
}
TEST(KernelsSqrt, LongDoubleForwardsToLibm) {
  for (long double x : {0.0L, 2.0L, 1e300L}) EXPECT_EQ(k::sqrt(x), std::sqrt(x));
}

// ---- scalar helpers of slerp's short path (kernels::detail) -------------------------------------

// atan_first_octant(y, x, first_octant_mid(y^2, x^2)) = atan(y / x) for 0 <= y <= x: random pairs
// over all ratios, the reduction boundary y / x = tan(pi/8) (where first_octant_mid decides from the
// rounded squares), the diagonal and y = 0. Reference: long double libm (a < 2^-10 ulp proxy).
TEST(KernelsDetail, AtanFirstOctantMatchesAtan2) {
  namespace kd = k::detail;
  std::mt19937_64 rng(91);
  std::uniform_real_distribution<double> ratio(0.0, 1.0), scale(0.5, 4.0);
  std::vector<std::pair<double, double>> in;
  for (int i = 0; i < 400000; ++i) {
    const double x = scale(rng);
    in.push_back({x * ratio(rng), x});
  }
  for (int i = -2000; i <= 2000; ++i) {
    const double x = scale(rng);
    in.push_back({x * kd::tan_pi_8 * (1.0 + i * 0x1p-52), x});
  }
  for (const double x : {0.5, 1.0, 2.0, 1.9999999999999998}) {
    in.push_back({x, x});
    in.push_back({0.0, x});
    in.push_back({std::nextafter(x, 0.0), x});
  }
  worst worst_d, worst_f;  // at (y, x)
  for (const auto& [y, x] : in) {
    const double m = kd::first_octant_mid(y * y, x * x);
    const long double e = libm_atan2(static_cast<long double>(y), static_cast<long double>(x));
    worst_d.add(ulp_error<double>(kd::atan_first_octant<false>(y, x, m), e), y, x);
    // Float variant: its polynomial is accurate to 2^-35.1 relative (in double); measured relative.
    if (e != 0) {
      const double rel = static_cast<double>(std::fabs((static_cast<long double>(kd::atan_first_octant<true>(y, x, m)) - e) / e));
      worst_f.add(rel, y, x);
    } else {
      EXPECT_EQ(kd::atan_first_octant<true>(y, x, m), 0.0);
    }
  }
  std::printf("[atan_first_octant] double %.3f ulp, float variant relative error 2^%.1f\n", worst_d.err, std::log2(worst_f.err));
  EXPECT_LE(worst_d.err, atan2_double_bound) << worst_d;       // atan2_d's documented bound: the same arithmetic
  EXPECT_LE(worst_f.err, 0x1.0p-34 * bound_scale) << worst_f;  // the float polynomial's 2^-35.1 plus a few double roundings
}

// sinc_taylor on [0, sinc_taylor_domain]: random and near both ends. Reference: sinl(x) / x.
TEST(KernelsDetail, SincTaylorMatchesSinOverX) {
  namespace kd = k::detail;
  std::mt19937_64 rng(92);
  std::uniform_real_distribution<double> uni(0.0, kd::sinc_taylor_domain);
  std::vector<double> xs = {0.0, 0x1p-30, 1e-8, 0.5, 1.0, 1.5, 1.5707963267948966, kd::sinc_taylor_domain};
  for (int i = 0; i < 1000000; ++i) xs.push_back(uni(rng));
  for (int i = 0; i < 100000; ++i) xs.push_back(kd::sinc_taylor_domain - 1e-3 * uni(rng));
  worst worst_d, worst_f;
  for (const double x : xs) {
    const long double xl = static_cast<long double>(x);
    const long double e = x == 0 ? 1.0L : libm_sin(xl) / xl;
    worst_d.add(ulp_error<double>(kd::sinc_taylor<false>(x), e), x);
    worst_f.add(static_cast<double>(std::fabs((static_cast<long double>(kd::sinc_taylor<true>(x)) - e) / e)), x);
  }
  std::printf("[sinc_taylor] double %.3f ulp, float variant relative error 2^%.1f\n", worst_d.err, std::log2(worst_f.err));
  EXPECT_LE(worst_d.err, 1.5 * bound_scale) << worst_d;        // documented: 1.4 ulp (c1 u, the sum and 1 + sum rounded)
  EXPECT_LE(worst_f.err, 0x1.0p-36 * bound_scale) << worst_f;  // truncation 2^-37.3 relative at the top, plus double rounding
}

// ---- float kernels evaluated in float (batch::slerp) --------------------------------------------

// sincos_in_float over its domain |x| <= 2^18 pi/2: every 61st float (both signs), every float in
// [1/2, 4] that slerp's angles t A reach, and the floats nearest to n pi/2 (+-4 neighbours) for every
// n of the domain. Reference: double libm (its error is < 2^-28 float eps). The error is relative
// where no reduction happens (|x| <= pi/4, r = x exactly), absolute otherwise (the reduction's
// absolute error grows with n; kernels.hpp), measured in float eps (2^-23).
TEST(KernelsDetail, SinCosInFloatOverDomain) {
  namespace kd = k::detail;
  constexpr double eps = static_cast<double>(std::numeric_limits<float>::epsilon());
  worst relative, absolute, scaled;
  auto check = [&](float x) {
    const auto sc = kd::sincos_in_float(x);
    const double xd = static_cast<double>(x), s = std::sin(xd), c = std::cos(xd);
    const double es = std::fabs(static_cast<double>(sc.sin) - s), ec = std::fabs(static_cast<double>(sc.cos) - c);
    const double ax = std::fabs(xd);
    if (ax <= 0.78539816339744831) {
      if (s != 0) relative.add(es / (std::fabs(s) * eps), xd);
      relative.add(ec / (c * eps), xd);
      if (x == 0.0f) {
        EXPECT_EQ(sc.sin, x);
        if (!orient_test::fast_math) {  // -fno-signed-zeros: the sign of a zero is not kept
          EXPECT_EQ(std::signbit(sc.sin), std::signbit(x));
        }
        EXPECT_EQ(sc.cos, 1.0f);
      }
    }
    if (ax <= 3.5)
      absolute.add(std::max(es, ec) / eps, xd);
    else
      scaled.add(std::max(es, ec) / (ax * eps), xd);
  };
  const std::uint32_t top = 0x48c90fdau;  // the float below 2^18 pi/2
  for (std::uint32_t b = 0; b <= top; b += 61) {
    check(from_bits<float>(b));
    check(-from_bits<float>(b));
  }
  for (std::uint32_t b = 0x3f000000u; b <= 0x40800000u; ++b) check(from_bits<float>(b));
  std::vector<float> adversarial;
  near_multiples<float>(mp_pi() / 2, 262144, 4, adversarial);
  for (float x : adversarial) check(x);
  std::printf("[sincos_in_float] |x| <= pi/4: %.3f eps relative; |x| <= 3.5: %.3f eps absolute; beyond: %.3f eps |x|\n",
              relative.err, absolute.err, scaled.err);
  EXPECT_LE(relative.err, 1.0 * bound_scale) << relative;  // documented 0.85: the polynomials' float roundings
  EXPECT_LE(absolute.err, 1.0 * bound_scale) << absolute;  // documented 0.8
  EXPECT_LE(scaled.err, 0.25 * bound_scale) << scaled;     // documented 0.2 eps |x|: the reduction's n (6.1e-11 + 2^-31)
}

// sincos_short_d / _f over their range [-pi/4, 3pi/4]: random arguments, every float of [1/2, 2.356],
// the doubles and floats next to pi/4 (where the reduction switches on) and next to pi/2 (where
// cos x is small and the reduction's absolute error shows). Errors absolute, in eps of the type
// (the B-spline's factors need the rotation to an absolute eps), against long double libm (double)
// and double libm (float); and the same values as sincos to within those errors.
TEST(KernelsDetail, SincosShortMatchesTheReference) {
  namespace kd = k::detail;
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> range(kd::sincos_short_min, kd::sincos_short_max);
  worst wd, wf;
  const auto check_d = [&](double x) {
    const auto sc = kd::sincos_short_d(x);
    const long double xl = static_cast<long double>(x);
    const long double es = std::fabs(static_cast<long double>(sc.sin) - libm_sin(xl)),
                      ec = std::fabs(static_cast<long double>(sc.cos) - libm_cos(xl));
    wd.add(static_cast<double>(std::max(es, ec)) / std::numeric_limits<double>::epsilon(), x);
  };
  const auto check_f = [&](float x) {
    const auto sc = kd::sincos_short_f(x);
    const double xd = static_cast<double>(x);
    const double es = std::fabs(static_cast<double>(sc.sin) - std::sin(xd)),
                 ec = std::fabs(static_cast<double>(sc.cos) - std::cos(xd));
    wf.add(std::max(es, ec) / static_cast<double>(std::numeric_limits<float>::epsilon()), xd);
  };
  for (int i = 0; i < 1000000; ++i) check_d(range(rng));
  for (int i = 0; i < 200000; ++i) check_f(static_cast<float>(range(rng)));
  for (float x = 0.5f; x <= 2.356f; x = std::nextafter(x, 10.0f)) check_f(x);
  for (const double edge : {0.78539816339744828, 1.5707963267948966, kd::sincos_short_min, kd::sincos_short_max, 0.0}) {
    double x = edge, y = edge;
    for (int i = 0; i < 64; ++i, x = std::nextafter(x, 10.0), y = std::nextafter(y, -10.0)) {
      check_d(x);
      check_d(y);
    }
    float xf = static_cast<float>(edge), yf = xf;
    for (int i = 0; i < 64; ++i, xf = std::nextafter(xf, 10.0f), yf = std::nextafter(yf, -10.0f)) {
      check_f(xf);
      check_f(yf);
    }
  }
  std::printf("[sincos_short] double %.3f eps, float %.3f eps absolute\n", wd.err, wf.err);
  EXPECT_LE(wd.err, 1.0 * bound_scale) << wd;  // measured 0.54 eps: a rounding of values up to 1 plus the polynomial's
  EXPECT_LE(wf.err, 1.0 * bound_scale) << wf;  // measured 0.25 eps: rounded once from double
}

TEST(KernelsDetail, SinCosInFloatNonFinite) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  namespace kd = k::detail;
  const float inf = std::numeric_limits<float>::infinity();
  for (float x : {inf, -inf, std::numeric_limits<float>::quiet_NaN()}) {
    EXPECT_TRUE(is_nan(kd::sincos_in_float(x).sin)) << x;
    EXPECT_TRUE(is_nan(kd::sincos_in_float(x).cos)) << x;
  }
}

// atan_unit_d / atan_unit_f(t, u = t^2) = atan t over t in [0, 1 + 2^-21]: uniform t, t = 2^-k
// scaled (tiny arguments, where atan t = t to rounding), t just below and above 1 (slerp's 90
// degree pairs, and their rounding past 1), and a u a few ulp away from t^2 (the caller's u is a
// separate quotient). Reference: long double atan (a < 2^-10 ulp proxy for double, exact enough
// for float).
TEST(KernelsDetail, AtanOnUnitInterval) {
  namespace kd = k::detail;
  std::mt19937_64 rng(93);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<double> ts = {0.0, 1.0, 0x1p-1074, 0x1p-30, 0.5, std::sqrt(0.5), 1.0 + 0x1p-21};
  for (int i = 0; i < 2000000; ++i) ts.push_back(uni(rng));
  for (int i = 0; i < 200000; ++i) ts.push_back(std::ldexp(uni(rng), -(i % 64)));
  for (int i = 1; i <= 20000; ++i) {
    ts.push_back(1.0 - i * 0x1p-53);
    ts.push_back(1.0 + (i % 512) * 0x1p-52 * 0.25);
  }
  worst worst_d, worst_f, worst_shifted_u;  // at (t, u)
  for (const double t : ts) {
    const long double e = libm_atan(static_cast<long double>(t));
    worst_d.add(ulp_error<double>(kd::atan_unit_d(t, t * t), e), t, t * t);
    const float tf = static_cast<float>(t);
    const double ef = std::atan(static_cast<double>(tf));
    worst_f.add(ulp_error<float>(kd::atan_unit_f(tf, tf * tf), ef), static_cast<double>(tf), static_cast<double>(tf * tf));
    // u off by 4 ulp: the result moves by at most (1 - pi/4) of that relative error of u (t u A(u)
    // is at most 21.5 % of atan t), about 1 ulp more.
    const double u4 = t * t * (1.0 + 4 * 0x1p-53);
    worst_shifted_u.add(ulp_error<double>(kd::atan_unit_d(t, u4), e), t, u4);
  }
  std::printf("[atan_unit] double %.3f ulp, float %.3f ulp, double with u off by 4 ulp %.3f ulp\n", worst_d.err, worst_f.err,
              worst_shifted_u.err);
  EXPECT_LE(worst_d.err, 1.3 * bound_scale) << worst_d;  // documented 1.2 ulp (1.1 with FMA contraction)
  EXPECT_LE(worst_f.err, 1.4 * bound_scale) << worst_f;  // documented 1.3 (1.2 with FMA)
  EXPECT_LE(worst_shifted_u.err, 2.3 * bound_scale) << worst_shifted_u;
  EXPECT_EQ(kd::atan_unit_d(0.0, 0.0), 0.0);
  EXPECT_EQ(kd::atan_unit_f(0.0f, 0.0f), 0.0f);
}

TEST(KernelsDetail, AtanOnUnitIntervalNaN) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  namespace kd = k::detail;
  EXPECT_TRUE(is_nan(kd::atan_unit_d(std::numeric_limits<double>::quiet_NaN(), 0.25)));
  EXPECT_TRUE(is_nan(kd::atan_unit_f(0.5f, std::numeric_limits<float>::quiet_NaN())));
}

// sincos_d_lanes32 is sincos_d with a 32-bit quadrant index: the same bits over the double domain.
TEST(KernelsDetail, SinCosLanes32IsSinCosBitForBit) {
  namespace kd = k::detail;
  std::mt19937_64 rng(94);
  std::uniform_real_distribution<double> dom(-k::sincos_domain<double>, k::sincos_domain<double>), small(-8.0, 8.0);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  std::vector<double> xs = {0.0, -0.0, 1e-300};
  if (!orient_test::finite_math_only) xs.insert(xs.end(), {nan, inf, -inf});
  for (int i = 0; i < 500000; ++i) {
    xs.push_back(dom(rng));
    xs.push_back(small(rng));
  }
  const auto bits = [](double v) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  const auto same = [&](double p, double q) { return bits(p) == bits(q) || (is_nan(p) && is_nan(q)); };
  for (const double x : xs) {
    const auto a = kd::sincos_d(x), b = kd::sincos_d_lanes32(x);
    ASSERT_TRUE(same(a.sin, b.sin) && same(a.cos, b.cos)) << x;
  }
}
