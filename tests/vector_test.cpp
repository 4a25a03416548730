// Functional tests of vec3 / vec4: construction, indexing, arithmetic, dot, cross, norm, normalize.
// Small integer examples are computed by hand (exact in every floating-point type).
#include "fp_mode.hpp"
#include "functional_support.hpp"

namespace {

using orient::vec3;
using orient::vec4;

template <class T> class Vector : public ::testing::Test {};
TYPED_TEST_SUITE(Vector, ft::AllScalars, ft::ScalarNames);

TYPED_TEST(Vector, Vec3IsAggregateWithIndexing) {
  using T = TypeParam;
  vec3<T> v{T(1), T(2), T(3)};
  EXPECT_EQ(v[0], T(1));
  EXPECT_EQ(v[1], T(2));
  EXPECT_EQ(v[2], T(3));
  v[1] = T(7);
  EXPECT_EQ(v.y, T(7));
  static_assert(std::is_trivially_copyable_v<vec3<T>>, "vec3 must stay trivially copyable");
  static_assert(sizeof(vec3<T>) == 3 * sizeof(T), "vec3 must be three packed scalars");
}

TYPED_TEST(Vector, Vec4IsAggregateWithIndexing) {
  using T = TypeParam;
  vec4<T> v{T(1), T(2), T(3), T(4)};
  EXPECT_EQ(v[0], T(1));
  EXPECT_EQ(v[3], T(4));
  v[3] = T(9);
  EXPECT_EQ(v.w, T(9));
  static_assert(sizeof(vec4<T>) == 4 * sizeof(T), "vec4 must be four packed scalars");
}

TYPED_TEST(Vector, IndexIsAssertedAndInBounds) {
  using T = TypeParam;
  vec3<T> a{T(1), T(2), T(3)};
  vec4<T> b{T(1), T(2), T(3), T(4)};
  const vec3<T>& ca = a;
  const vec4<T>& cb = b;
#if ORIENT_ENABLE_ASSERTS
  EXPECT_DEATH((void)a[3], "vec3::operator\\[\\]: index must be 0, 1 or 2");
  EXPECT_DEATH((void)ca[7], "vec3::operator\\[\\]: index must be 0, 1 or 2");
  EXPECT_DEATH((void)b[4], "vec4::operator\\[\\]: index must be 0 to 3");
  EXPECT_DEATH((void)cb[9], "vec4::operator\\[\\]: index must be 0 to 3");
#else
  // Release: documented precondition; a larger index gives the last component, never memory past it.
  for (const std::size_t i : {std::size_t{3}, std::size_t{4}, std::numeric_limits<std::size_t>::max()}) {
    EXPECT_EQ(&a[i], &a.z) << i;
    EXPECT_EQ(&ca[i], &a.z) << i;
  }
  for (const std::size_t i : {std::size_t{4}, std::size_t{5}, std::numeric_limits<std::size_t>::max()}) {
    EXPECT_EQ(&b[i], &b.w) << i;
    EXPECT_EQ(&cb[i], &b.w) << i;
  }
#endif
}

TYPED_TEST(Vector, Vec3ArithmeticByHand) {
  using T = TypeParam;
  const vec3<T> a{T(1), T(-2), T(3)}, b{T(4), T(5), T(-6)};
  EXPECT_EQ(a + b, (vec3<T>{T(5), T(3), T(-3)}));
  EXPECT_EQ(a - b, (vec3<T>{T(-3), T(-7), T(9)}));
  EXPECT_EQ(-a, (vec3<T>{T(-1), T(2), T(-3)}));
  EXPECT_EQ(T(2) * a, (vec3<T>{T(2), T(-4), T(6)}));
  EXPECT_EQ(a * T(2), T(2) * a);
  EXPECT_EQ(b / T(2), (vec3<T>{T(2), T(2.5), T(-3)}));
  vec3<T> c = a;
  c += b;
  EXPECT_EQ(c, a + b);
  c -= b;
  EXPECT_EQ(c, a);
  c *= T(3);
  EXPECT_EQ(c, T(3) * a);
  c /= T(3);
  EXPECT_EQ(c, a);
  EXPECT_NE(a, b);
}

TYPED_TEST(Vector, Vec4ArithmeticByHand) {
  using T = TypeParam;
  const vec4<T> a{T(1), T(-2), T(3), T(-4)}, b{T(4), T(5), T(-6), T(8)};
  EXPECT_EQ(a + b, (vec4<T>{T(5), T(3), T(-3), T(4)}));
  EXPECT_EQ(a - b, (vec4<T>{T(-3), T(-7), T(9), T(-12)}));
  EXPECT_EQ(-a, (vec4<T>{T(-1), T(2), T(-3), T(4)}));
  EXPECT_EQ(T(2) * a, a * T(2));
  EXPECT_EQ(b / T(2), (vec4<T>{T(2), T(2.5), T(-3), T(4)}));
  // 1*4 - 2*5 - 3*6 - 4*8 = 4 - 10 - 18 - 32
  EXPECT_EQ(dot(a, b), T(-56));
  // |(1, 2, 2, 4)| = sqrt(1 + 4 + 4 + 16) = 5
  EXPECT_EQ(norm(vec4<T>{T(1), T(2), T(2), T(4)}), T(5));
}

TYPED_TEST(Vector, DotByHandAndSymmetric) {
  using T = TypeParam;
  const vec3<T> a{T(1), T(-2), T(3)}, b{T(4), T(5), T(-6)};
  EXPECT_EQ(dot(a, b), T(4 - 10 - 18));
  EXPECT_EQ(dot(a, b), dot(b, a));
  EXPECT_EQ(dot(a, a), T(14));
}

TYPED_TEST(Vector, CrossIsRightHanded) {
  using T = TypeParam;
  const vec3<T> x{T(1), T(0), T(0)}, y{T(0), T(1), T(0)}, z{T(0), T(0), T(1)};
  EXPECT_EQ(cross(x, y), z);
  EXPECT_EQ(cross(y, z), x);
  EXPECT_EQ(cross(z, x), y);
  EXPECT_EQ(cross(y, x), -z);
  EXPECT_EQ(cross(x, x), (vec3<T>{T(0), T(0), T(0)}));
}

TYPED_TEST(Vector, CrossByHand) {
  using T = TypeParam;
  // (1,2,3) x (4,5,6) = (2*6-3*5, 3*4-1*6, 1*5-2*4) = (-3, 6, -3)
  EXPECT_EQ(cross(vec3<T>{T(1), T(2), T(3)}, vec3<T>{T(4), T(5), T(6)}), (vec3<T>{T(-3), T(6), T(-3)}));
}

TYPED_TEST(Vector, CrossIsPerpendicularAndAntiSymmetric) {
  using T = TypeParam;
  ref::rng r(11);
  for (int i = 0; i < 1000; ++i) {
    const vec3<T> a = ft::uniform_vec3<T>(r, -1, 1), b = ft::uniform_vec3<T>(r, -1, 1);
    const vec3<T> c = cross(a, b);
    // Each dot is a sum of 6 products of magnitude <= 2, each rounded twice: a few eps absolute.
    EXPECT_LE(std::abs(dot(c, a)), ft::n_eps<T>(16));
    EXPECT_LE(std::abs(dot(c, b)), ft::n_eps<T>(16));
    // The same products subtracted in the other order: exact, unless the compiler contracts
    // a*b - c*d into an FMA, which leaves one rounding of difference.
    EXPECT_LE(ft::dist(cross(b, a), -c), ft::n_eps<T>(4));
  }
}

TYPED_TEST(Vector, CrossNormIsLagrangeIdentity) {
  using T = TypeParam;
  ref::rng r(12);
  for (int i = 0; i < 1000; ++i) {
    const vec3<T> a = ft::uniform_vec3<T>(r, -1, 1), b = ft::uniform_vec3<T>(r, -1, 1);
    // |a x b|^2 = |a|^2 |b|^2 - (a.b)^2; all terms <= 9, a handful of roundings each.
    const T lhs = dot(cross(a, b), cross(a, b));
    const T rhs = dot(a, a) * dot(b, b) - dot(a, b) * dot(a, b);
    EXPECT_LE(std::abs(lhs - rhs), ft::n_eps<T>(64));
  }
}

TYPED_TEST(Vector, NormByHand) {
  using T = TypeParam;
  EXPECT_EQ(norm(vec3<T>{T(2), T(3), T(6)}), T(7));
  EXPECT_EQ(norm(vec3<T>{T(-1), T(-2), T(2)}), T(3));
  EXPECT_EQ(norm(vec3<T>{T(0), T(0), T(0)}), T(0));
}

TYPED_TEST(Vector, NormalizeGivesUnitLengthAndSameDirection) {
  using T = TypeParam;
  ref::rng r(13);
  for (int i = 0; i < 1000; ++i) {
    const vec3<T> a = ft::uniform_vec3<T>(r, -100, 100);
    const vec3<T> n = normalize(a);
    EXPECT_LE(std::abs(norm(n) - T(1)), ft::n_eps<T>(3));
    EXPECT_LE(norm(cross(n, a)), ft::n_eps<T>(4) * norm(a));
    EXPECT_GT(dot(n, a), T(0));
  }
  const vec3<T> n = normalize(vec3<T>{T(0), T(3), T(-4)});
  EXPECT_LE(ft::dist(n, vec3<T>{T(0), T(3) / T(5), T(-4) / T(5)}), ft::n_eps<T>(2));
}

TYPED_TEST(Vector, NormalizeZeroIsNaNNotADefaultDirection) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  using T = TypeParam;
  const vec3<T> n = normalize(vec3<T>{T(0), T(0), T(0)});
  EXPECT_TRUE(orient::detail::is_nan(n.x) && orient::detail::is_nan(n.y) && orient::detail::is_nan(n.z));
  const vec4<T> m = normalize(vec4<T>{T(0), T(0), T(0), T(0)});
  EXPECT_TRUE(orient::detail::is_nan(m.x) && orient::detail::is_nan(m.w));
}

// Finite vectors whose squared length overflows to infinity or underflows below the normal range:
// normalize scales them first and returns the unit vector (every build: under -ffinite-math-only
// the overflow is recognised by bit pattern, not by a comparison the compiler may fold).
TYPED_TEST(Vector, NormalizeScalesWhenTheSquaredLengthOverOrUnderflows) {
  using T = TypeParam;
  const T big = (std::numeric_limits<T>::max)() / T(4), tiny = std::sqrt((std::numeric_limits<T>::min)()) / T(64);
  for (const T s : {big, -big, tiny}) {
    const vec3<T> n = normalize(vec3<T>{T(0), T(3) * (s / T(4)), T(-4) * (s / T(4))});
    const T sign = s < T(0) ? T(-1) : T(1);
    EXPECT_LE(ft::dist(n, vec3<T>{T(0), sign * T(3) / T(5), sign * T(-4) / T(5)}), ft::n_eps<T>(2 * orient_test::bound_scale))
        << s;
    const vec4<T> m = normalize(vec4<T>{s, s, s, s});
    EXPECT_LE(std::abs(m.x - sign * T(0.5)) + std::abs(m.w - sign * T(0.5)), ft::n_eps<T>(2 * orient_test::bound_scale)) << s;
  }
}

TYPED_TEST(Vector, Vec4NormalizeGivesUnitLength) {
  using T = TypeParam;
  ref::rng r(14);
  for (int i = 0; i < 500; ++i) {
    const vec4<T> a{ft::uniform<T>(r, -5, 5), ft::uniform<T>(r, -5, 5), ft::uniform<T>(r, -5, 5), ft::uniform<T>(r, -5, 5)};
    EXPECT_LE(std::abs(norm(normalize(a)) - T(1)), ft::n_eps<T>(3));
  }
}

TYPED_TEST(Vector, EqualityIsExactAndNaNIsUnequal) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  using T = TypeParam;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const vec3<T> a{nan, T(0), T(0)};
  EXPECT_NE(a, a);
  EXPECT_EQ((vec3<T>{T(0), T(0), T(0)}), (vec3<T>{T(-0.0), T(0), T(0)}));
  EXPECT_NE((vec3<T>{T(1), T(0), T(0)}), (vec3<T>{std::nextafter(T(1), T(2)), T(0), T(0)}));
}

TYPED_TEST(Vector, ConstexprUsable) {
  using T = TypeParam;
  constexpr vec3<T> a{T(1), T(2), T(3)}, b{T(4), T(5), T(6)};
  constexpr T d = dot(a, b);
  constexpr vec3<T> c = cross(a, b);
  static_assert(d == T(32), "dot must be constexpr");
  static_assert(c.x == T(-3) && c.y == T(6) && c.z == T(-3), "cross must be constexpr");
  SUCCEED();
}

}  // namespace
