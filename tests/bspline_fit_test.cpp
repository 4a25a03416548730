// Tests of cumulative_bspline::interpolate()'s Newton fit (bspline.hpp), typed over float, double and
// long double: the closed-form Jacobian blocks against finite differences of the public curve on
// random spans, the motion-capture style curve the fit was made fast for (converged within 5 Newton
// iterations, every key to the formula bound against a 113-bit reference), and key sets with far-apart
// keys and unequal gaps (the line search's cases) still converging. The other interpolate() properties
// (keys, continuity, end conditions, refused input, time scales) are in curves_test.cpp and
// robustness_interp_test.cpp.
#include <gtest/gtest.h>

#include <orient/orient.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <vector>

#include "mocap_clip.hpp"
#include "reference/mp.hpp"
#include "reference/random.hpp"
#include "scalar_names.hpp"

namespace {

using orient::mat3;
using orient::quat;
using orient::vec3;

template <class T> class BsplineFit : public ::testing::Test {};
using Types = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(BsplineFit, Types, ft::ScalarNames);

template <class T> constexpr double eps() { return static_cast<double>(std::numeric_limits<T>::epsilon()); }

// The cumulative basis B~_{k-2..k}(t) = sum_{l >= j} B_l on span k of the knots u and its first two
// derivatives, by Cox-de Boor and the derivative formula B'_{i,p} = p (B_{i,p-1} / (u_{i+p} - u_i) -
// B_{i+1,p-1} / (u_{i+p+1} - u_{i+1})) in long double (written here, not taken from bspline.hpp).
template <class T>
void cumulative_basis(const std::vector<long double>& u, std::size_t k, long double t, T (&c)[3], T (&c1)[3], T (&c2)[3]) {
  // nb[p][x]: degree-p basis function i = x + k - 3 at t; d1 and d2: derivatives of degrees 2 and 3.
  long double nb[4][5] = {}, d2q[5] = {}, b[4] = {}, b1[4] = {}, b2[4] = {};
  const auto ratio = [](long double num, long double den) { return den > 0 ? num / den : 0.0L; };
  nb[0][3] = 1;
  for (std::size_t p = 1; p <= 3; ++p)
    for (std::size_t i = k - p; i <= k; ++i) {
      const std::size_t x = i + 3 - k;
      nb[p][x] =
          ratio(t - u[i], u[i + p] - u[i]) * nb[p - 1][x] + ratio(u[i + p + 1] - t, u[i + p + 1] - u[i + 1]) * nb[p - 1][x + 1];
    }
  for (std::size_t i = k - 3; i <= k; ++i) {
    const std::size_t x = i + 3 - k;
    d2q[x] = 2 * (ratio(nb[1][x], u[i + 2] - u[i]) - ratio(nb[1][x + 1], u[i + 3] - u[i + 1]));
  }
  for (std::size_t i = k - 3; i <= k; ++i) {
    const std::size_t x = i + 3 - k;
    b[x] = nb[3][x];
    b1[x] = 3 * (ratio(nb[2][x], u[i + 3] - u[i]) - ratio(nb[2][x + 1], u[i + 4] - u[i + 1]));
    b2[x] = 3 * (ratio(d2q[x], u[i + 3] - u[i]) - ratio(d2q[x + 1], u[i + 4] - u[i + 1]));
  }
  for (std::size_t x = 0; x < 3; ++x) {
    long double s0 = 0, s1 = 0, s2 = 0;
    for (std::size_t l = x + 1; l < 4; ++l) {
      s0 += b[l];
      s1 += b1[l];
      s2 += b2[l];
    }
    c[x] = static_cast<T>(s0);
    c1[x] = static_cast<T>(s1);
    c2[x] = static_cast<T>(s2);
  }
}

template <class T> double max_abs(const mat3<T>& m) {
  double r = 0;
  for (const T e : m.elements) r = std::max(r, std::abs(static_cast<double>(e)));
  return r;
}

// World rotation vector of b a* (a's change to b, on the left).
template <class T> vec3<T> left_difference(const quat<T>& b, const quat<T>& a) {
  return orient::to_rotation_vector(b * orient::conjugate(a));
}

// A random span: four control points a random walk of steps up to 1.5 rad (hemisphere-aligned, so
// from_knots keeps them), knots u_0 .. u_7 with gaps 0.3 .. 3, t inside [u_3, u_4] or at u_3.
template <class T> struct random_span {
  std::vector<T> knots;
  std::vector<long double> knots_ld;
  std::vector<quat<T>> p;
  T t;
};
template <class T> random_span<T> make_span(ref::rng& r, bool at_knot) {
  random_span<T> s;
  ref::quat q = r.unit_quat();
  for (int i = 0; i < 4; ++i) {
    s.p.push_back(orient::normalize(ref::to<T>(q)));
    q = q * ref::rotation_by(r, ref::real(r.uniform(0.05, 1.5)));
  }
  orient::align_hemispheres(s.p);
  T u = T(0);
  for (int i = 0; i < 8; ++i) {
    s.knots.push_back(u);
    s.knots_ld.push_back(static_cast<long double>(u));
    u += static_cast<T>(r.uniform(0.3, 3.0));
  }
  s.t = at_knot ? s.knots[3] : s.knots[3] + static_cast<T>(r.uniform(0.1, 0.9)) * (s.knots[4] - s.knots[3]);
  return s;
}

// ---- the Jacobian blocks ---------------------------------------------------------------------------

// detail::bspline_span_derivatives (the acceleration rows' blocks and the value blocks) and
// detail::bspline_key_row (the key rows' blocks, the fit's inner loop) against central differences of
// the public curve (from_knots, state_in) under world-frame corrections p_i <- Exp(h e_a) p_i, on
// random spans with arcs up to 1.5 rad, where the SO(3) Jacobians are far from I (neglecting them,
// as the pre-solve does, is off by up to ~40% there: the test fails for any such slip).
TYPED_TEST(BsplineFit, JacobianBlocksMatchFiniteDifferences) {
  using T = TypeParam;
  ref::rng r(301);
  const T h = static_cast<T>(std::cbrt(eps<T>()));
  double worst_value = 0, worst_accel = 0, worst_key = 0, scale_gap = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const bool at_knot = trial % 2 == 0;
    const random_span<T> s = make_span<T>(r, at_knot);
    const auto curve = orient::cumulative_bspline<T>::from_knots(s.knots, s.p);
    ASSERT_TRUE(curve.valid());
    T c[3], c1[3], c2[3];
    cumulative_basis(s.knots_ld, 3, static_cast<long double>(s.t), c, c1, c2);
    const quat<T> pp[4] = {s.p[0], s.p[1], s.p[2], s.p[3]};
    vec3<T> d[3];
    for (std::size_t x = 0; x < 3; ++x) d[x] = orient::to_rotation_vector(orient::conjugate(s.p[x]) * s.p[x + 1]);
    const auto jac = orient::detail::bspline_span_derivatives(pp, d, c, c1, c2, true);
    // The acceleration itself, against the curve's (a check of the basis and of the world form).
    const auto st = curve.state_in(0, s.t);
    const vec3<T> alpha_w = orient::rotate(st.q, st.alpha);
    const double alpha_scale = std::max(1.0, static_cast<double>(orient::norm(alpha_w)));
    EXPECT_LE(static_cast<double>(orient::norm(jac.alpha - alpha_w)) / alpha_scale, 64 * eps<T>()) << "trial " << trial;
    for (std::size_t i = 0; i < 4; ++i) {
      mat3<T> fd_value{}, fd_accel{};
      for (std::size_t a = 0; a < 3; ++a) {
        vec3<T> e{T(0), T(0), T(0)};
        e[a] = h;
        std::vector<quat<T>> plus = s.p, minus = s.p;
        plus[i] = orient::from_rotation_vector(e) * s.p[i];
        minus[i] = orient::from_rotation_vector(-e) * s.p[i];
        const auto cp = orient::cumulative_bspline<T>::from_knots(s.knots, plus);
        const auto cm = orient::cumulative_bspline<T>::from_knots(s.knots, minus);
        const auto sp = cp.state_in(0, s.t), sm = cm.state_in(0, s.t);
        const vec3<T> dv = left_difference(sp.q, sm.q) / (T(2) * h);
        const vec3<T> da = (orient::rotate(sp.q, sp.alpha) - orient::rotate(sm.q, sm.alpha)) / (T(2) * h);
        for (std::size_t row = 0; row < 3; ++row) {
          fd_value(row, a) = dv[row];
          fd_accel(row, a) = da[row];
        }
      }
      worst_value = std::max(worst_value, max_abs(jac.value[i] - fd_value));
      worst_accel = std::max(worst_accel, max_abs(jac.accel[i] - fd_accel) / alpha_scale);
      scale_gap = std::max(scale_gap, max_abs(fd_value));
      if (at_knot && i < 3) {
        // At the span's first knot the third factor is the identity: the key rows' fast path.
        const auto arc = [&](std::size_t x) {
          const T theta = orient::norm(d[x]);
          return orient::detail::make_bspline_arc(s.p[x], d[x] / theta, theta / T(2));
        };
        const auto blk = orient::detail::bspline_key_row(arc(0), arc(1), c[0], c[1]);
        const mat3<T>& fast = i == 0 ? blk.lo : (i == 1 ? blk.di : blk.up);
        worst_key = std::max(worst_key, max_abs(fast - fd_value));
      }
    }
  }
  std::printf(
      "[bspline_fit %s] Jacobian blocks vs central differences: value %.2g, acceleration %.2g (relative), key rows %.2g\n",
      ft::type_name<T>(), worst_value, worst_accel, worst_key);
  // Central differences with h = eps^(1/3): error ~eps^(2/3) times the derivatives' size (blocks up to
  // ~1, accelerations relative to |alpha| with gaps >= 0.3): 100 eps^(2/3) as for the curves' rates.
  const double bound = 100 * std::pow(eps<T>(), 2.0 / 3.0);
  EXPECT_LE(worst_value, bound);
  EXPECT_LE(worst_accel, 10 * bound);
  EXPECT_LE(worst_key, bound);
  EXPECT_GT(scale_gap, 0.1);  // the blocks are not trivially small
}

// ---- the motion-capture style curve ------------------------------------------------------------------

// 1000 keys at 120 Hz of a smooth joint motion with 1e-3 rad of noise, consecutive keys 0.3 .. 4.6
// degrees apart (tests/mocap_clip.hpp, here with the tests' generator; the benchmark fits 2000).
template <class T> orient_clip::mocap_clip<T> mocap_clip(std::size_t n) {
  ref::rng r(302);
  return orient_clip::make_mocap_clip<T>(n, [&] { return 1e-3 * r.normal(); });
}

TYPED_TEST(BsplineFit, MotionCaptureCurveConvergesWithinFiveIterations) {
  using T = TypeParam;
  const orient_clip::mocap_clip<T> k = mocap_clip<T>(1000);
  const auto c = orient::cumulative_bspline<T>::interpolate(k.times, k.keys);
  ASSERT_TRUE(c.valid());
  EXPECT_TRUE(c.converged()) << c.residual();
  // The bound; measured 1 (float) and 2 (double, long double) on this clip and on the
  // benchmark's 2000 keys (21-22 before the closed-form Jacobian).
  EXPECT_LE(c.iterations(), 5);
  double worst = 0;
  std::size_t worst_key = 0;
  for (std::size_t i = 0; i < k.keys.size(); ++i) {
    const std::size_t seg = std::min(i, k.keys.size() - 2);
    // The formula itself at the key (evaluate() returns the key there): the bound of curves_test's
    // KeysAreInterpolatedAndCurvesStayUnit, 8 eps, against the 113-bit reference.
    const double e = ref::in_eps<T>(ref::rotation_angle(ref::from(c.evaluate_in(seg, k.times[i])), ref::from(k.keys[i])));
    if (e > worst) {
      worst = e;
      worst_key = i;
    }
    const quat<T> at_key = c.evaluate(k.times[i]);
    EXPECT_TRUE(at_key == k.keys[i] || at_key == -k.keys[i]) << i;
  }
  std::printf(
      "[bspline_fit %s] motion-capture clip, %zu keys: %d Newton iterations, residual %.2f eps, formula at keys <= %.2f eps\n",
      ft::type_name<T>(), k.keys.size(), c.iterations(), static_cast<double>(c.residual()) / eps<T>(), worst);
  EXPECT_LE(worst, 8.0) << "key " << worst_key;
  EXPECT_LE(static_cast<double>(c.residual()), 8 * eps<T>());
}

// ---- keys far apart, unequal gaps ----------------------------------------------------------------------

// The line search's cases: keys 0.05 .. 1.5 rad apart with gap ratios up to 10 (as curves_test's
// BsplineFitOnHarderKeySetsConvergesOrSaysSo, other seeds), and random walks of 1.5 .. 2.5 rad steps at
// uniform times, where full Newton steps overshoot. Measured (this sweep): 99 of 100 and 40 of 40
// converge in every type, within 12 Newton iterations; the fit that does not stops with
// converged() == false and a residual it reports, as before the closed-form Jacobian.
TYPED_TEST(BsplineFit, FarApartKeysStillConverge) {
  using T = TypeParam;
  int converged = 0, total = 0, most_iterations = 0;
  const auto fit = [&](const std::vector<T>& times, const std::vector<quat<T>>& keys) {
    const auto c = orient::cumulative_bspline<T>::interpolate(times, keys);
    ASSERT_TRUE(c.valid());
    ++total;
    EXPECT_EQ(c.converged(), c.residual() <= T(64) * std::numeric_limits<T>::epsilon());
    if (!c.converged()) return;
    ++converged;
    most_iterations = std::max(most_iterations, c.iterations());
  };
  for (int seed = 0; seed < 100; ++seed) {
    ref::rng r(4000 + static_cast<std::uint64_t>(seed));
    const std::size_t n = 2 + static_cast<std::size_t>(seed % 15);
    std::vector<T> times;
    std::vector<quat<T>> keys;
    ref::quat q = r.unit_quat();
    T t = T(0);
    for (std::size_t i = 0; i < n; ++i) {
      keys.push_back(ref::to<T>(r.uniform() < 0.5 ? q : -q));
      times.push_back(t);
      q = q * ref::rotation_by(r, ref::real(r.uniform(0.05, 1.5)));
      t += seed % 2 != 0 ? T(1) : static_cast<T>(r.uniform(0.3, 3.0));
    }
    fit(times, keys);
  }
  const int harder = converged;  // of the first 100
  converged = 0;
  for (int seed = 0; seed < 40; ++seed) {
    ref::rng r(5000 + static_cast<std::uint64_t>(seed));
    const std::size_t n = 3 + static_cast<std::size_t>(seed % 6);
    std::vector<T> times;
    std::vector<quat<T>> keys;
    ref::quat q = r.unit_quat();
    for (std::size_t i = 0; i < n; ++i) {
      keys.push_back(ref::to<T>(q));
      times.push_back(static_cast<T>(i));
      q = q * ref::rotation_by(r, ref::real(r.uniform(1.5, 2.5)));
    }
    fit(times, keys);
  }
  std::printf("[bspline_fit %s] far-apart keys: %d of 100 and %d of 40 converged, at most %d Newton iterations\n",
              ft::type_name<T>(), harder, converged, most_iterations);
  EXPECT_GE(harder, 97);  // curves_test allows 57 of 60 on its seeds; measured 99
  EXPECT_GE(converged, 38);
  EXPECT_LE(most_iterations, 30);  // within interpolate()'s default max_iterations
}

}  // namespace
