// Coefficient generator for include/orient/kernels.hpp (orient's own sin/cos/atan kernels).
//
// Rerun (standalone, header-only Boost; no CMake wiring on purpose):
//   g++ -O2 -std=c++17 tools/kernels/remez.cpp -o /tmp/orient_remez && /tmp/orient_remez
// It prints, for every kernel polynomial, the weighted minimax coefficients (Remez exchange in
// 50-digit cpp_bin_float arithmetic), rounded to double, as hex-float literals ready to paste into
// kernels.hpp, plus the approximation error of the *rounded* coefficients (relative to the
// function value), the Cody-Waite splits of pi/2, and the closest approach of doubles / floats to
// a multiple of pi/2 for |n| <= 2^k (which fixes how many bits of pi/2 the reduction needs).
//
// Nothing here is copied from another library: the fits are of the plain Taylor-remainder forms
//   sin r = r + r^3 S(r^2),   cos r = 1 - r^2/2 + r^4 C(r^2),   atan t = t + t^3 A(t^2)
// with the weight chosen so that the minimised quantity is the relative error of sin, cos, atan.
#include <boost/multiprecision/cpp_bin_float.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

using real = boost::multiprecision::cpp_bin_float_50;
using fn = std::function<real(const real&)>;

static real pi() { return boost::math::constants::pi<real>(); }

// Solves a dense linear system by Gaussian elimination with partial pivoting.
static std::vector<real> solve(std::vector<std::vector<real>> a, std::vector<real> b) {
  const std::size_t n = b.size();
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < n; ++r)
      if (abs(a[r][c]) > abs(a[p][c])) p = r;
    std::swap(a[c], a[p]);
    std::swap(b[c], b[p]);
    for (std::size_t r = c + 1; r < n; ++r) {
      const real f = a[r][c] / a[c][c];
      for (std::size_t k = c; k < n; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  std::vector<real> x(n);
  for (std::size_t i = n; i-- > 0;) {
    real s = b[i];
    for (std::size_t k = i + 1; k < n; ++k) s -= a[i][k] * x[k];
    x[i] = s / a[i][i];
  }
  return x;
}

static real horner(const std::vector<real>& c, const real& u) {
  real s = 0;
  for (std::size_t i = c.size(); i-- > 0;) s = s * u + c[i];
  return s;
}

// Weighted minimax polynomial of degree m for f on [lo, hi]: minimises max |w (P - f)|.
static std::vector<real> remez(const fn& f, const fn& w, real lo, real hi, int m) {
  const int n = m + 2;
  std::vector<real> ref(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) ref[static_cast<std::size_t>(i)] = (lo + hi) / 2 - (hi - lo) / 2 * cos(pi() * i / (n - 1));
  std::vector<real> c;
  const int grid = 6000;
  for (int iter = 0; iter < 60; ++iter) {
    std::vector<std::vector<real>> a(static_cast<std::size_t>(n), std::vector<real>(static_cast<std::size_t>(n)));
    std::vector<real> b(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      real p = 1;
      for (int j = 0; j <= m; ++j, p *= ref[ui]) a[ui][static_cast<std::size_t>(j)] = p;
      a[ui][static_cast<std::size_t>(m + 1)] = (i % 2 ? real(-1) : real(1)) / w(ref[ui]);
      b[ui] = f(ref[ui]);
    }
    std::vector<real> x = solve(a, b);
    c.assign(x.begin(), x.begin() + m + 1);
    // Error on a grid, split into runs of equal sign; the extremum of each run.
    std::vector<real> xs, es;
    for (int g = 0; g <= grid; ++g) {
      // Chebyshev-spaced grid: denser at the ends where the extrema crowd.
      const real u = (lo + hi) / 2 - (hi - lo) / 2 * cos(pi() * g / grid);
      xs.push_back(u);
      es.push_back(w(u) * (horner(c, u) - f(u)));
    }
    std::vector<real> nr, ne;
    for (std::size_t g = 0; g < xs.size();) {
      std::size_t best = g;
      const bool positive = es[g] >= 0;
      std::size_t h = g;
      for (; h < xs.size() && (es[h] >= 0) == positive; ++h)
        if (abs(es[h]) > abs(es[best])) best = h;
      nr.push_back(xs[best]);
      ne.push_back(abs(es[best]));
      g = h;
    }
    while (static_cast<int>(nr.size()) > n) {  // drop the smaller end
      if (ne.front() < ne.back()) {
        nr.erase(nr.begin());
        ne.erase(ne.begin());
      } else {
        nr.pop_back();
        ne.pop_back();
      }
    }
    if (static_cast<int>(nr.size()) < n) {
      std::printf("  (remez: only %zu alternations)\n", nr.size());
      break;
    }
    real emax = 0, emin = ne[0];
    for (const real& e : ne) {
      emax = std::max(emax, e);
      emin = std::min(emin, e);
    }
    ref = nr;
    if (emax / emin - 1 < real(1e-9)) break;
  }
  return c;
}

// Prints coefficients rounded to double and the max relative error of the rounded polynomial
// (through `rel`, which maps (P(u), u) to the relative error of the kernel's final value).
static void emit(const char* name, const std::vector<real>& c, real lo, real hi,
                 const std::function<real(const real&, const real&)>& rel) {
  std::vector<real> rounded;
  std::printf("%s (%zu coefficients, u in [%.3g, %.6g]):\n", name, c.size(), static_cast<double>(lo), static_cast<double>(hi));
  for (const real& v : c) {
    const double d = static_cast<double>(v);
    rounded.emplace_back(d);
    std::printf("  %a,  // %.17g\n", d, d);
  }
  real worst = 0;
  for (int g = 0; g <= 20000; ++g) {
    const real u = lo + (hi - lo) * g / 20000;
    worst = std::max(worst, real(abs(rel(horner(rounded, u), u))));
  }
  std::printf("  max relative error with rounded coefficients: %.3g = 2^%.2f\n\n", static_cast<double>(worst),
              std::log2(static_cast<double>(worst)));
}

// pi/2 split: c1 truncated to b1 significant bits, c2 the next b2 bits, c3 the rest rounded.
static void split(int b1, int b2, const char* what) {
  const real h = pi() / 2;
  auto trunc_bits = [](const real& v, int bits) {
    int e;
    const real m = frexp(v, &e);  // v = m 2^e, m in [0.5, 1)
    return ldexp(real(trunc(ldexp(m, bits))), e - bits);
  };
  const real c1 = trunc_bits(h, b1);
  const real c2 = trunc_bits(h - c1, b2);
  const double c3 = static_cast<double>(h - c1 - c2);
  std::printf("pi/2 split for %s: c1 %d bits, c2 %d bits\n  %a, %a, %a\n  representation error %.3g\n\n", what, b1, b2,
              static_cast<double>(c1), static_cast<double>(c2), c3, static_cast<double>(abs(h - c1 - c2 - real(c3))));
}

template <class F> static void closest(int kmax, const char* what) {
  // For n in [2^(k-1), 2^k): the smallest |x - n pi/2| over x of type F (the nearest F to n pi/2).
  const real h = pi() / 2;
  real best = 1;
  int next = 1;
  for (long n = 1; n < (1L << kmax); ++n) {
    const real v = h * n;
    const F x = static_cast<F>(v);
    const real r = abs(v - real(x));
    if (r < best) best = r;
    if (n + 1 == (1L << next)) {
      std::printf("  %s |n| < 2^%-2d: min |x - n pi/2| = 2^%.2f\n", what, next, std::log2(static_cast<double>(best)));
      ++next;
    }
  }
  std::printf("\n");
}

int main() {
  const real margin = real(1) / 64;  // fit a little beyond the reduced interval's end
  const real r_max = pi() / 4 * (1 + margin);
  const real u_lo = real(1e-12), u_hi = r_max * r_max;

  // sin r = r + r^3 S(u): f = (sin r - r)/r^3, weight r^3/sin r (relative error of sin).
  const fn sin_f = [](const real& u) {
    const real r = sqrt(u);
    return (sin(r) - r) / (r * u);
  };
  const fn sin_w = [](const real& u) {
    const real r = sqrt(u);
    return r * u / sin(r);
  };
  auto sin_rel = [](const real& p, const real& u) {
    const real r = sqrt(u);
    return (r + r * u * p - sin(r)) / sin(r);
  };
  // cos r = 1 - u/2 + u^2 C(u): f = (cos r - 1 + u/2)/u^2, weight u^2/cos r.
  const fn cos_f = [](const real& u) {
    const real r = sqrt(u);
    return (cos(r) - 1 + u / 2) / (u * u);
  };
  const fn cos_w = [](const real& u) {
    const real r = sqrt(u);
    return u * u / cos(r);
  };
  auto cos_rel = [](const real& p, const real& u) {
    const real r = sqrt(u);
    return (1 - u / 2 + u * u * p - cos(r)) / cos(r);
  };
  // float kernels (evaluated in double): cos r = 1 + u C(u), f = (cos r - 1)/u, weight u/cos r.
  const fn cosf_f = [](const real& u) {
    const real r = sqrt(u);
    return (cos(r) - 1) / u;
  };
  const fn cosf_w = [](const real& u) {
    const real r = sqrt(u);
    return u / cos(r);
  };
  auto cosf_rel = [](const real& p, const real& u) {
    const real r = sqrt(u);
    return (1 + u * p - cos(r)) / cos(r);
  };

  emit("sin, double: S(u)", remez(sin_f, sin_w, u_lo, u_hi, 5), u_lo, u_hi, sin_rel);
  emit("cos, double: C(u)", remez(cos_f, cos_w, u_lo, u_hi, 5), u_lo, u_hi, cos_rel);
  emit("sin, float (in double): S(u)", remez(sin_f, sin_w, u_lo, u_hi, 3), u_lo, u_hi, sin_rel);
  emit("cos, float (in double): C(u)", remez(cosf_f, cosf_w, u_lo, u_hi, 4), u_lo, u_hi, cosf_rel);

  // atan t = t + t^3 A(u), u = t^2, t in [0, tan(pi/8)] (with margin).
  const real t_max = (sqrt(real(2)) - 1) * (1 + margin);
  const real a_hi = t_max * t_max;
  const fn atan_f = [](const real& u) {
    const real t = sqrt(u);
    return (atan(t) - t) / (t * u);
  };
  const fn atan_w = [](const real& u) {
    const real t = sqrt(u);
    return t * u / atan(t);
  };
  auto atan_rel = [](const real& p, const real& u) {
    const real t = sqrt(u);
    return (t + t * u * p - atan(t)) / atan(t);
  };
  const int atan_double_degree = 10, atan_float_degree = 5;
  emit("atan, double: A(u)", remez(atan_f, atan_w, u_lo, a_hi, atan_double_degree), u_lo, a_hi, atan_rel);
  emit("atan, float (in double): A(u)", remez(atan_f, atan_w, u_lo, a_hi, atan_float_degree), u_lo, a_hi, atan_rel);

  // The same A(u) without octant reduction, t in [0, 1] (u up to 1 + 2^-20: the caller's u = t^2 may
  // round above 1): batch::slerp's half angle atan(tan(A/2)), kernels::detail::atan_unit_d / _f.
  const real w_hi = 1 + ldexp(real(1), -20);
  // Fitted in v = u - 1/2 (|v| <= 1/2): in u itself the coefficients alternate in sign with
  // sum |c_k| ~ 5 |A(1)|, and their rounding and the evaluation's cancellation measured 1.5 ulp
  // (2^-54.0 from the rounded coefficients alone); in v, 1.1 ulp (2^-57.9).
  const fn atan_fv = [&](const real& v) { return atan_f(v + real(0.5)); };
  const fn atan_wv = [&](const real& v) { return atan_w(v + real(0.5)); };
  auto atan_relv = [&](const real& p, const real& v) { return atan_rel(p, v + real(0.5)); };
  emit("atan on [0, 1], double: A(1/2 + v)", remez(atan_fv, atan_wv, u_lo - real(0.5), w_hi - real(0.5), 20), u_lo - real(0.5),
       w_hi - real(0.5), atan_relv);
  emit("atan on [0, 1], float: A(1/2 + v)", remez(atan_fv, atan_wv, u_lo - real(0.5), w_hi - real(0.5), 9), u_lo - real(0.5),
       w_hi - real(0.5), atan_relv);

  std::printf("pi/4 hi (50 bits) / lo: %a %a\n\n", static_cast<double>(ldexp(round(ldexp(pi() / 4, 50)), -50)),
              static_cast<double>(pi() / 4 - ldexp(round(ldexp(pi() / 4, 50)), -50)));
  split(33, 53, "float in double, |n| < 2^20");
  for (int k : {14, 15, 16, 17, 18}) {
    char what[64];
    std::snprintf(what, sizeof what, "double, |n| < 2^%d", k);
    split(53 - k, 53 - k, what);
  }
  closest<double>(20, "double");
  closest<float>(20, "float ");
}
