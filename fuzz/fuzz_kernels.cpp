// Fuzz target: orient::kernels sin, cos, sincos, sinc, atan2, atan (and the *_bounded twins inside
// their domain) against libm in higher precision (double for float, long double for double), in
// ulps of the correctly rounded result, plus the special values of the header comment.
#include "fuzz_support.hpp"

namespace {

using namespace orient;
using fz::d;
using fz::LD;

/// |computed - exact| in ulps of T at the exact value (subnormal spacing below the normal range).
template <class T> LD ulp_error(T computed, LD exact) {
  using L = std::numeric_limits<T>;
  if (std::isnan(exact)) return std::isnan(computed) ? 0.0L : 1e30L;
  if (std::isinf(exact)) return static_cast<LD>(computed) == exact ? 0.0L : 1e30L;
  const LD ax = std::fabs(exact);
  const int e = ax == 0.0L ? L::min_exponent - 1 : std::max(std::ilogb(ax), L::min_exponent - 1);
  const LD ulp = std::ldexp(1.0L, e - (L::digits - 1));
  return std::fabs(static_cast<LD>(computed) - exact) / ulp;
}

template <class T> bool same_bits_or_nan(T a, T b) {
  return (std::isnan(a) && std::isnan(b)) || (a == b && std::signbit(a) == std::signbit(b));
}

template <class T> void run(fz::input& in, std::uint8_t /*selector*/) {
  const bool is_float = std::is_same<T, float>::value;
  const T x = in.value<T>(), y = in.value<T>();
  const LD xl = static_cast<LD>(x), yl = static_cast<LD>(y);
  // Bounds asserted by tests/kernels_test.cpp (header comment): float 0.52 ulp for everything;
  // double sin/cos 0.9, sinc 1.1, atan2/atan 1.5. The reference's own error is < 2^-11 ulp.
  const LD b_sc = is_float ? 0.52L : 0.9L, b_sinc = is_float ? 0.52L : 1.1L,
           b_at = is_float ? 0.52L : 1.52L;  // double atan2: kernels.hpp derives 1.52 (1.505 found here)
  const T dom = kernels::sincos_domain<T>;

  const auto sc = kernels::sincos(x);
  if (std::fabs(x) <= dom) {
    const LD es = ulp_error(sc.sin, std::sin(xl)), ec = ulp_error(sc.cos, std::cos(xl));
    FUZZ_CHECK(es <= b_sc && ec <= b_sc, "%s: sincos(%.17g): sin %Lg ulp, cos %Lg ulp", fz::type_name<T>(), d(x), es, ec);
    const auto bs = kernels::sincos_bounded(x);
    FUZZ_CHECK(same_bits_or_nan(bs.sin, sc.sin) && same_bits_or_nan(bs.cos, sc.cos) &&
                   same_bits_or_nan(kernels::sin(x), sc.sin) && same_bits_or_nan(kernels::cos(x), sc.cos) &&
                   same_bits_or_nan(kernels::sin_bounded(x), sc.sin),
               "%s: sin/cos/sincos(_bounded) disagree at %.17g", fz::type_name<T>(), d(x));
    const T s = kernels::sinc(x);
    const LD ref = xl == 0.0L ? 1.0L : std::sin(xl) / xl;
    const LD esn = ulp_error(s, ref);
    FUZZ_CHECK(esn <= b_sinc && same_bits_or_nan(kernels::sinc_bounded(x), s), "%s: sinc(%.17g) %Lg ulp", fz::type_name<T>(),
               d(x), esn);
    if (x == T(0)) FUZZ_CHECK(same_bits_or_nan(sc.sin, x) && sc.cos == T(1) && s == T(1), "sin(+-0), cos(0), sinc(0)");
  } else {
    // Beyond the domain (and for inf / NaN): std::, exactly.
    FUZZ_CHECK(same_bits_or_nan(sc.sin, std::sin(x)) && same_bits_or_nan(sc.cos, std::cos(x)),
               "%s: sincos(%g) beyond domain != std", fz::type_name<T>(), d(x));
    const T s = kernels::sinc(x);
    if (std::isinf(x))
      FUZZ_CHECK(s == T(0), "sinc(inf) = %g", d(s));
    else if (std::isnan(x))
      FUZZ_CHECK(std::isnan(s), "sinc(NaN)");
    else
      FUZZ_CHECK(same_bits_or_nan(s, std::sin(x) / x), "%s: sinc(%g) beyond domain", fz::type_name<T>(), d(x));
  }

  // atan2 / atan: every input. Finite non-zero: the ulp bound; zeros, infinities, NaN: C's atan2
  // exactly (same value and sign). The reference atan2l is exact to < 2^-11 ulp of double.
  const T a2 = kernels::atan2(y, x);
  const T ref2 = static_cast<T>(std::atan2(yl, xl));
  if (std::isfinite(x) && std::isfinite(y) && x != T(0) && y != T(0)) {
    const LD e2 = ulp_error(a2, std::atan2(yl, xl));
    FUZZ_CHECK(e2 <= b_at, "%s: atan2(%.17g, %.17g) %Lg ulp", fz::type_name<T>(), d(y), d(x), e2);
  } else {
    FUZZ_CHECK(same_bits_or_nan(a2, ref2), "%s: atan2(%g, %g) = %g, C says %g", fz::type_name<T>(), d(y), d(x), d(a2), d(ref2));
  }
  const T a1 = kernels::atan(x);
  const LD e1 = ulp_error(a1, std::atan(xl));
  FUZZ_CHECK(e1 <= b_at && (x != T(0) || same_bits_or_nan(a1, x)), "%s: atan(%.17g) %Lg ulp", fz::type_name<T>(), d(x), e1);
}

}  // namespace

FUZZ_TARGET_BOTH_TYPES(run)
