// Bad-input contract, part 2 (docs/robustness.md): matrix.hpp, rotation_matrix.hpp, transform.hpp,
// euler.hpp, angles.hpp.
#include "fp_mode.hpp"
#include "matchers.hpp"
#include "robustness_support.hpp"

#include <initializer_list>

namespace {

using orient::mat3;
using orient::mat4;
using orient::quat;
using orient::status;
using orient::vec3;

template <class T> class RobustMatrix : public ::testing::Test {};
TYPED_TEST_SUITE(RobustMatrix, ft::AllScalars, ft::ScalarNames);

template <class T> mat3<T> some_rotation() {
  return orient::to_mat3(orient::normalize(quat<T>{T(0.9), T(-0.3), T(0.2), T(0.4)}));
}

// ---- matrix.hpp ----------------------------------------------------------------------------------

TYPED_TEST(RobustMatrix, InverseOfSingularIsInfOrNaN) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  using T = TypeParam;
  EXPECT_FALSE(ft::all_finite(orient::inverse(mat3<T>{})));  // inf or NaN, never a finite fake
  EXPECT_FALSE(ft::all_finite(orient::inverse(mat4<T>{})));
}

TYPED_TEST(RobustMatrix, InverseOfSingularAndCheckedInverse) {
  using T = TypeParam;
  const mat3<T> zero{};
  const mat3<T> rank2 = mat3<T>::from_rows(T(1), T(2), T(3), T(2), T(4), T(6), T(0), T(1), T(1));
  EXPECT_EQ(orient::checked_inverse(rank2).error, status::singular);
  EXPECT_EQ(orient::checked_inverse(zero).error, status::singular);
  mat3<T> n = some_rotation<T>();
  n(1, 2) = rb::nan<T>;
  const auto cn = orient::checked_inverse(n);
  EXPECT_EQ(cn.error, status::not_finite);
  EXPECT_TRUE(rb::all_nan(cn.value));
  // Accepted: any well-conditioned matrix at any scale (the test is relative to |M|_F^3).
  const mat3<T> a = mat3<T>::from_rows(T(2), T(1), T(0), T(0), T(3), T(1), T(1), T(0), T(4));
  for (const T s : {T(1), T(1e-6), T(1e6)}) {
    const auto c = orient::checked_inverse(s * a);
    ASSERT_TRUE(c) << s;
    if (!orient_test::fast_math) {  // (fast-math: two inlined copies may round differently)
      EXPECT_EQ(c.value, orient::inverse(s * a));
    }
  }
  EXPECT_EQ(orient::checked_inverse(T(-1) * mat3<T>::identity()).error, status::ok);  // reflections invert fine
}

// ---- checked_inverse at every scale (mat3 and mat4) ------------------------------------------------

// A = [[2 1 0] [0 3 1] [1 0 4]], det 25, A^-1 = [[12 -4 1] [1 8 -2] [-3 1 6]] / 25 (cofactors by hand).
// M = [A t; 0 1] with t = (1, -2, 3): M^-1 = [A^-1, -A^-1 t; 0 1], -A^-1 t = (-23, 21, -13) / 25.
template <class T> mat3<T> inv_a() { return mat3<T>::from_rows(T(2), T(1), T(0), T(0), T(3), T(1), T(1), T(0), T(4)); }
template <class T> mat4<T> inv_m() {
  mat4<T> m = orient::to_mat4(inv_a<T>());
  m(0, 3) = T(1);
  m(1, 3) = T(-2);
  m(2, 3) = T(3);
  return m;
}
constexpr long double kInvA[3][3] = {{12, -4, 1}, {1, 8, -2}, {-3, 1, 6}};
constexpr long double kInvM[4][4] = {{12, -4, 1, -23}, {1, 8, -2, 21}, {-3, 1, 6, -13}, {0, 0, 0, 25}};

/// max |got - exact| / max |exact|, in eps of T, for the inverse of A (n = 3) or M (n = 4) with
/// column j scaled by col[j] (uniform scaling: all col[j] = s): exact (i, j) = inv(i, j) / col[i].
template <class T, class Mat, std::size_t n>
double inverse_error_eps(const Mat& got, const long double (&exact)[n][n], const long double (&col)[n]) {
  long double worst = 0, big = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const long double e = exact[i][j] / 25.0L / col[i];
      big = std::max(big, std::fabs(e));
      worst = std::max(worst, std::fabs(static_cast<long double>(got(i, j)) - e));
    }
  return static_cast<double>(worst / big / static_cast<long double>(ft::eps<T>));
}

/// Powers of two and non-powers spanning T's range, for which s A, s M and their inverses have
/// normal elements only (|A| <= 4, |A^-1| in [1/25, 23/25]): 2^k (3/4) for k from min_exponent + 3
/// to max_exponent - 8.
template <class T> std::vector<T> inverse_scales() {
  const int lo = std::numeric_limits<T>::min_exponent + 3, hi = std::numeric_limits<T>::max_exponent - 8;
  std::vector<T> s;
  for (const int k : {lo, lo + 1, lo / 2, lo / 3 - 1, -40, -13, 0, 1, 13, 40, hi / 3 + 1, hi / 2, hi - 1, hi})
    for (const T f : {T(1), T(0.75)}) s.push_back(std::ldexp(f, k));
  return s;
}

TYPED_TEST(RobustMatrix, CheckedInverseOfHugeAndTinyMatrices) {
  using T = TypeParam;
  // Documented: any well-conditioned matrix at any scale is inverted to the accuracy of the
  // unscaled one (inside [2^-L, 2^L] the same code runs; outside it the matrix is scaled by a
  // power of two first, which is exact). Measured over every exponent k of 2^k (1, 0.75, 0.9):
  // <= 0.4 eps of the largest element for mat3, 1.05 for mat4, 1.24 for mat4 with one column scaled
  // (float, double, long double, g++ -O2 and -O3 -march=native); 4 eps leaves room for the
  // rounding of the scaled inputs, times 4 under fast-math.
  const double tol = 4 * orient_test::bound_scale;
  const mat3<T> a = inv_a<T>();
  const mat4<T> m = inv_m<T>();
  for (const T s : inverse_scales<T>()) {
    const long double sl = static_cast<long double>(s);
    const auto c3 = orient::checked_inverse(s * a);
    ASSERT_EQ(c3.error, status::ok) << "mat3 scale " << s;
    EXPECT_LE(inverse_error_eps<T>(c3.value, kInvA, {sl, sl, sl}), tol) << "mat3 scale " << s;
    mat4<T> sm{};
    for (std::size_t i = 0; i < 16; ++i) sm.elements[i] = s * m.elements[i];
    const auto c4 = orient::checked_inverse(sm);
    ASSERT_EQ(c4.error, status::ok) << "mat4 scale " << s;
    EXPECT_LE(inverse_error_eps<T>(c4.value, kInvM, {sl, sl, sl, sl}), tol) << "mat4 scale " << s;
    // mat4, one column scaled: the translation column (a homogeneous transform with a huge or
    // tiny translation and w), and the first column.
    for (const std::size_t col : {std::size_t{3}, std::size_t{0}}) {
      mat4<T> cm = m;
      for (std::size_t i = 0; i < 4; ++i) cm(i, col) = s * m(i, col);
      long double d[4] = {1, 1, 1, 1};
      d[col] = sl;
      const auto cc = orient::checked_inverse(cm);
      ASSERT_EQ(cc.error, status::ok) << "mat4 column " << col << " scale " << s;
      EXPECT_LE(inverse_error_eps<T>(cc.value, kInvM, d), tol) << "mat4 column " << col << " scale " << s;
    }
  }
  // The reported cases: 1e13 I and 1e-13 I in float (were ok with zeros / infinities), 1e103 and
  // 1e-103 in double, and their mat4 counterparts.
  for (const T s : {T(1e13), T(1e-13), T(1e30), T(1e-30), static_cast<T>(std::sqrt(std::numeric_limits<T>::max()))}) {
    const auto c3 = orient::checked_inverse(s * mat3<T>::identity());
    ASSERT_TRUE(c3) << s;
    mat4<T> s4 = mat4<T>::identity();
    for (std::size_t i = 0; i < 4; ++i) s4(i, i) = s;
    const auto c4 = orient::checked_inverse(s4);
    ASSERT_TRUE(c4) << s;
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_NEAR(static_cast<double>(c3.value(i, i) * s), 1.0, tol * static_cast<double>(ft::eps<T>)) << s;
    for (std::size_t i = 0; i < 4; ++i)
      EXPECT_NEAR(static_cast<double>(c4.value(i, i) * s), 1.0, tol * static_cast<double>(ft::eps<T>)) << s;
    EXPECT_EQ(c3.value(0, 1), T(0));
    EXPECT_EQ(c4.value(3, 0), T(0));
  }
  if constexpr (!std::is_same<T, float>::value) {
    for (const T s : {T(1e103), T(1e-103), T(1e300), T(1e-300)}) {
      const auto c = orient::checked_inverse(s * mat3<T>::identity());
      ASSERT_TRUE(c) << s;
      EXPECT_NEAR(static_cast<double>(c.value(1, 1) * s), 1.0, tol * static_cast<double>(ft::eps<T>)) << s;
    }
  }
  // A rigid transform with a large translation: its inverse [I -t; 0 1] is exact, and the column
  // test accepts it up to |t| ~ 1 / eps (a test relative to |M|_F^4 would refuse |t| = 1e4 in float).
  for (const T t : {T(1e4), T(1e6)}) {
    const mat4<T> tr = orient::translation(orient::vec3<T>{t, -t, T(0.5) * t});
    const auto c = orient::checked_inverse(tr);
    ASSERT_TRUE(c) << t;
    EXPECT_EQ(c.value, orient::translation(orient::vec3<T>{-t, t, T(-0.5) * t})) << t;
  }
}

TYPED_TEST(RobustMatrix, CheckedInverseRefusesSingularAtEveryScale) {
  using T = TypeParam;
  // Singular (rank 2, rank 3) and zero matrices at every scale: the test is relative, so scaling
  // never turns them into "ok".
  const mat3<T> rank2 = mat3<T>::from_rows(T(1), T(2), T(3), T(2), T(4), T(6), T(0), T(1), T(1));
  mat4<T> rank3 = inv_m<T>();
  for (std::size_t i = 0; i < 4; ++i) rank3(i, 2) = rank3(i, 0) + T(2) * rank3(i, 1);  // column 2 = c0 + 2 c1
  for (const T s : inverse_scales<T>()) {
    EXPECT_EQ(orient::checked_inverse(s * rank2).error, status::singular) << s;
    mat4<T> r4{};
    for (std::size_t i = 0; i < 16; ++i) r4.elements[i] = s * rank3.elements[i];
    EXPECT_EQ(orient::checked_inverse(r4).error, status::singular) << s;
    mat4<T> zero_column = inv_m<T>();
    for (std::size_t i = 0; i < 4; ++i) zero_column(i, 1) = T(0);
    for (std::size_t i = 0; i < 4; ++i) zero_column(i, 3) = s * zero_column(i, 3);
    EXPECT_EQ(orient::checked_inverse(zero_column).error, status::singular) << s;
  }
  EXPECT_EQ(orient::checked_inverse(mat3<T>{}).error, status::singular);
  EXPECT_EQ(orient::checked_inverse(mat4<T>{}).error, status::singular);
  // Non-finite elements, in every build (bit classification): not_finite, NaN-filled value.
  for (const T bad : {rb::nan<T>, rb::inf<T>, -rb::inf<T>}) {
    mat3<T> n3 = inv_a<T>();
    n3(2, 1) = bad;
    const auto c3 = orient::checked_inverse(n3);
    EXPECT_EQ(c3.error, status::not_finite);
    EXPECT_TRUE(rb::all_nan(c3.value));
    mat4<T> n4 = inv_m<T>();
    n4(1, 3) = bad;
    const auto c4 = orient::checked_inverse(n4);
    EXPECT_EQ(c4.error, status::not_finite);
    EXPECT_TRUE(rb::all_nan(c4.value));
  }
  // Regular but tiny, with an inverse beyond the largest finite T: not_finite, not infinities.
  // B = [[1 1 0] [1 1+d 0] [0 0 1]], det d, scaled by 2^(min_exponent + 4): inverse ~ 2^(-min_exponent) / d.
  const T d = std::ldexp(T(1), -(std::numeric_limits<T>::digits / 2 + 4));
  const T s = std::ldexp(T(1), std::numeric_limits<T>::min_exponent + 4);
  const mat3<T> b = mat3<T>::from_rows(s, s, T(0), s, s * (T(1) + d), T(0), T(0), T(0), s);
  const auto cb = orient::checked_inverse(b);
  EXPECT_EQ(cb.error, status::not_finite);
  EXPECT_TRUE(rb::all_nan(cb.value));
  mat4<T> b4 = orient::to_mat4(b);
  b4(3, 3) = s;
  EXPECT_EQ(orient::checked_inverse(b4).error, status::not_finite);
}

TYPED_TEST(RobustMatrix, CheckedInverseWithSubnormals) {
  ORIENT_TEST_NEEDS_SUBNORMALS();
  using T = TypeParam;
  const double tol = 4 * orient_test::bound_scale;
  // A subnormal scale: the inverse (2^-exponent of denorm_min I) overflows: not_finite.
  EXPECT_EQ(orient::checked_inverse(rb::subnormal<T> * mat3<T>::identity()).error, status::not_finite);
  // Subnormal and normal elements with a representable inverse: s A with s = 2^(min_exponent - 3)
  // (float 2^-128) has the elements s, 2 s, 3 s (subnormal, exact) and 4 s (the smallest normal);
  // its inverse, up to 0.48 / s, is finite.
  const T s = std::ldexp(T(1), std::numeric_limits<T>::min_exponent - 3);
  const auto c = orient::checked_inverse(s * inv_a<T>());
  ASSERT_TRUE(c);
  const long double sl = static_cast<long double>(s);
  EXPECT_LE(inverse_error_eps<T>(c.value, kInvA, {sl, sl, sl}), tol);
  // A matrix near the largest finite T: the inverse's elements (1/25 .. 12/25 of 8 / max) are
  // below the normal range and returned rounded to subnormals: absolute error <= half the smallest
  // subnormal plus the unscaled inverse's error.
  const T big = std::numeric_limits<T>::max() / T(8);
  const auto cb = orient::checked_inverse(big * inv_a<T>());
  ASSERT_TRUE(cb);
  const long double largest = 12.0L / 25.0L / static_cast<long double>(big);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const long double e = kInvA[i][j] / 25.0L / static_cast<long double>(big);
      EXPECT_LE(std::fabs(static_cast<long double>(cb.value(i, j)) - e),
                static_cast<long double>(rb::subnormal<T>) +
                    static_cast<long double>(tol) * static_cast<long double>(ft::eps<T>) * largest)
          << i << "," << j;
    }
}

TYPED_TEST(RobustMatrix, MatrixArithmeticPropagatesNaN) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  using T = TypeParam;
  mat3<T> m = mat3<T>::identity();
  m(0, 0) = rb::nan<T>;
  EXPECT_TRUE(std::isnan(orient::determinant(m)));
  EXPECT_TRUE(rb::any_nan(m * vec3<T>{T(1), T(0), T(0)}));
  EXPECT_FALSE(m == m);
}

// ---- rotation_matrix.hpp -------------------------------------------------------------------------

TYPED_TEST(RobustMatrix, ToMat3BadQuaternion) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  using T = TypeParam;
  EXPECT_FALSE(ft::all_finite(orient::to_mat3(quat<T>{T(0), T(0), T(0), T(0)})));  // 1/0: NaN / inf
  const mat3<T> n = orient::to_mat3(quat<T>{rb::nan<T>, T(0), T(0), T(0)});
  EXPECT_TRUE(std::isnan(n(0, 0)));
}

TYPED_TEST(RobustMatrix, ToQuatOfNaNMatrixIsNaN) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  using T = TypeParam;
  // NaN element: NaN components, never a finite rotation.
  mat3<T> n = some_rotation<T>();
  n(2, 0) = rb::nan<T>;
  EXPECT_TRUE(rb::any_nan(orient::to_quat(n)));
}

TYPED_TEST(RobustMatrix, ToQuatBadMatrices) {
  using T = TypeParam;
  mat3<T> n = some_rotation<T>();
  n(2, 0) = rb::nan<T>;
  // The zero matrix is no rotation; the unchecked to_quat returns a quaternion that is far from
  // unit (documented: use checked_to_quat), the checked one refuses it.
  const quat<T> z = orient::to_quat(mat3<T>{});
  EXPECT_GT(rb::unit_defect_eps(z), 1e3L);
  EXPECT_EQ(orient::checked_to_quat(mat3<T>{}).error, status::singular);
  // A reflection: the unchecked result is not unit either (the magnitudes cannot all be
  // consistent), the checked ones say why.
  const mat3<T> refl = T(-1) * mat3<T>::identity();
  EXPECT_EQ(orient::checked_to_quat(refl).error, status::reflection);
  EXPECT_EQ(orient::checked_to_quat_nearest(refl).error, status::reflection);
  EXPECT_EQ(orient::checked_to_quat(n).error, status::not_finite);
  // Non-orthonormal (scaled by 1.01): checked_to_quat refuses, _nearest accepts and returns the
  // rotation's quaternion.
  const mat3<T> scaled = T(1.01) * some_rotation<T>();
  EXPECT_EQ(orient::checked_to_quat(scaled).error, status::not_orthonormal);
  const auto near = orient::checked_to_quat_nearest(scaled);
  ASSERT_TRUE(near);
  EXPECT_THAT(near.value, ft::IsSameRotation(orient::to_quat(some_rotation<T>()), 8));
  EXPECT_TRUE(orient::checked_to_quat(some_rotation<T>()));
  // A near-singular matrix (rank 2 plus rounding) is singular, not "a rotation".
  const mat3<T> flat = mat3<T>::from_rows(T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(0));
  EXPECT_EQ(orient::checked_to_quat_nearest(flat).error, status::singular);
  // Huge-scaled rotation: singular test is relative, so accepted by _nearest.
  EXPECT_TRUE(orient::checked_to_quat_nearest(T(1e10) * some_rotation<T>()));
}

TYPED_TEST(RobustMatrix, NearestRotationOfReflectionAndSingular) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  using T = TypeParam;
  // Documented: det < 0 gives the nearest orthogonal matrix (a reflection), singular gives NaN.
  const mat3<T> r = orient::nearest_rotation(T(-2) * mat3<T>::identity());
  EXPECT_LT(orient::determinant(r), T(0));
  EXPECT_FALSE(ft::all_finite(orient::nearest_rotation(mat3<T>{})));
}

// ---- transform.hpp -------------------------------------------------------------------------------

TYPED_TEST(RobustMatrix, DecomposeTrsRefusals) {
  using T = TypeParam;
  const orient::trs<T> x{{T(1), T(2), T(3)}, orient::normalize(quat<T>{T(1), T(2), T(3), T(4)}), {T(2), T(0.5), T(1)}};
  const mat4<T> m = orient::compose_trs(x);
  ASSERT_TRUE(orient::checked_decompose_trs(m));
  mat4<T> bad = m;
  bad(3, 0) = T(0.5);
  EXPECT_EQ(orient::checked_decompose_trs(bad).error, status::not_affine);
  bad = m;
  bad(0, 3) = rb::inf<T>;
  EXPECT_EQ(orient::checked_decompose_trs(bad).error, status::not_finite);
  const orient::trs<T> flat{{T(0), T(0), T(0)}, quat<T>::identity(), {T(1), T(0), T(1)}};
  EXPECT_EQ(orient::checked_decompose_trs(orient::compose_trs(flat)).error, status::singular);
  const orient::trs<T> mirror{{T(0), T(0), T(0)}, quat<T>::identity(), {T(-1), T(1), T(1)}};
  EXPECT_EQ(orient::checked_decompose_trs(orient::compose_trs(mirror)).error, status::reflection);
}

TYPED_TEST(RobustMatrix, ProjectPointAtInfinity) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  using T = TypeParam;
  // project_point with w = 0 (a point at infinity) divides by zero: inf / NaN, documented.
  mat4<T> p = mat4<T>::identity();
  p(3, 3) = T(0);
  EXPECT_FALSE(ft::all_finite(orient::project_point(p, vec3<T>{T(0), T(0), T(0)})));
}

// ---- euler.hpp -----------------------------------------------------------------------------------

TYPED_TEST(RobustMatrix, EulerInvalidOrderAndBadQuaternion) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  using T = TypeParam;
  const orient::euler_order invalid{0, 0, 1, orient::euler_frame::intrinsic};
  ASSERT_FALSE(invalid.valid());
  EXPECT_STREQ(invalid.name(), "invalid");
  const orient::euler<T> e{T(0.1), T(0.2), T(0.3)};
  EXPECT_TRUE(ft::all_nan(orient::from_euler(e, invalid)));
  EXPECT_TRUE(std::isnan(orient::to_mat3(e, invalid)(0, 0)));
  const orient::euler<T> a = orient::to_euler(quat<T>::identity(), invalid);
  EXPECT_TRUE(std::isnan(a.a0) && std::isnan(a.a1) && std::isnan(a.a2));
  const orient::euler<T> b = orient::to_euler(quat<T>::identity(), invalid, e);
  EXPECT_TRUE(std::isnan(b.a0) && std::isnan(b.a1) && std::isnan(b.a2));
  for (const orient::euler_order& o : orient::euler_orders) {
    const orient::euler<T> z = orient::to_euler(quat<T>{T(0), T(0), T(0), T(0)}, o);
    EXPECT_TRUE(std::isnan(z.a0) && std::isnan(z.a1) && std::isnan(z.a2)) << o.name();
    const orient::euler<T> n = orient::to_euler(quat<T>{rb::nan<T>, T(0), T(0), T(0)}, o);
    EXPECT_TRUE(std::isnan(n.a0) && std::isnan(n.a1) && std::isnan(n.a2)) << o.name();
    EXPECT_TRUE(rb::any_nan(orient::from_euler(orient::euler<T>{rb::nan<T>, T(0), T(0)}, o))) << o.name();
    EXPECT_TRUE(rb::any_nan(orient::from_euler(orient::euler<T>{T(0), rb::inf<T>, T(0)}, o))) << o.name();
  }
}

TYPED_TEST(RobustMatrix, EulerOfNonUnitQuaternion) {
  using T = TypeParam;
  for (const orient::euler_order& o : orient::euler_orders) {
    // Non-unit q: angles of q / |q| (only ratios are used), also at huge scale for float.
    const quat<T> u = orient::normalize(quat<T>{T(0.9), T(-0.3), T(0.2), T(0.4)});
    const orient::euler<T> ref = orient::to_euler(u, o);
    const orient::euler<T> s = orient::to_euler(T(1e3) * u, o);
    EXPECT_NEAR(static_cast<double>(s.a0), static_cast<double>(ref.a0), 8 * static_cast<double>(ft::eps<T>)) << o.name();
    EXPECT_NEAR(static_cast<double>(s.a1), static_cast<double>(ref.a1), 8 * static_cast<double>(ft::eps<T>)) << o.name();
  }
}

TEST(RobustEuler, ParseUnknownNames) {
  for (const char* bad : {"", "x", "xy", "xyzz", "XyZ", "xxy", "abc", "xYz", "XXY", " xyz", "xyz "}) {
    const auto p = orient::parse_euler_order(bad);
    EXPECT_EQ(p.error, status::unknown_name) << '"' << bad << '"';
    EXPECT_FALSE(p);
  }
  for (const orient::euler_order& o : orient::euler_orders) {
    const auto p = orient::parse_euler_order(o.name());
    ASSERT_TRUE(p) << o.name();
    EXPECT_EQ(p.value, o);
  }
}

TEST(RobustEuler, RefusedParseValueIsAnInvalidOrder) {
  // The value of a refused parse is no convention (it was intrinsic::xyz, which hid the failure).
  for (const char* bad : {"bad", "", "XyZ", "xxy"}) {
    const auto p = orient::parse_euler_order(bad);
    ASSERT_FALSE(p) << '"' << bad << '"';
    EXPECT_FALSE(p.value.valid()) << '"' << bad << '"';
    EXPECT_EQ(p.value.index(), 24u);
    EXPECT_STREQ(p.value.name(), "invalid");
    for (const orient::euler_order& o : orient::euler_orders) EXPECT_NE(p.value, o) << o.name();
  }
  static_assert(!orient::parse_euler_order("bad").value.valid(), "constexpr, and invalid");
}

TYPED_TEST(RobustMatrix, RefusedParseValueGivesNaNConversions) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  using T = TypeParam;
  // Like every refused checked value, the order of a failed parse makes the functions that use it
  // return NaN, so an ignored status cannot pass for a result.
  const orient::euler_order o = orient::parse_euler_order("bad").value;
  const orient::euler<T> e{T(0.1), T(0.2), T(0.3)};
  const quat<T> q = orient::normalize(quat<T>{T(0.9), T(-0.3), T(0.2), T(0.4)});
  EXPECT_TRUE(rb::all_nan(orient::from_euler(e, o)));
  EXPECT_TRUE(rb::all_nan(orient::to_mat3(e, o)));
  EXPECT_TRUE(rb::all_nan(orient::upper_left(orient::to_mat4(e, o))));
  EXPECT_TRUE(rb::all_nan(orient::to_euler(q, o)));
  EXPECT_TRUE(rb::all_nan(orient::to_euler(q, o, e)));
  EXPECT_TRUE(rb::all_nan(orient::to_euler(orient::to_mat3(q), o)));
  EXPECT_TRUE(rb::all_nan(orient::to_euler_decomposition(q, o).angles));
}

TYPED_TEST(RobustMatrix, OutOfRangeEulerAxesGiveAnInvalidOrder) {
  using T = TypeParam;
  // Axes >= 3 are stored as 3, not narrowed modulo 256: 256 was axis 0, a valid "xyz".
  constexpr std::size_t wide[] = {3, 255, 256, 257, 258, 512 + 1, std::numeric_limits<std::size_t>::max()};
  for (const std::size_t a : wide) {
    for (int pos = 0; pos < 3; ++pos) {
      const std::size_t ax[3] = {pos == 0 ? a : 0, pos == 1 ? a : 1, pos == 2 ? a : 2};
      for (const auto f : {orient::euler_frame::extrinsic, orient::euler_frame::intrinsic}) {
        const orient::euler_order o{ax[0], ax[1], ax[2], f};
        EXPECT_FALSE(o.valid()) << a << " at " << pos;
        EXPECT_EQ(o.index(), 24u) << a << " at " << pos;
        EXPECT_STREQ(o.name(), "invalid") << a << " at " << pos;
        EXPECT_EQ(o.axis(static_cast<std::size_t>(pos)), 3u) << a << " at " << pos;
        EXPECT_FALSE(o.reversed().valid());
      }
    }
  }
  static_assert(!orient::euler_order(256, 1, 2, orient::euler_frame::extrinsic).valid(), "constexpr, and invalid");
  static_assert(orient::euler_order(256, 1, 2, orient::euler_frame::extrinsic) != orient::extrinsic::xyz, "not xyz");
  if (orient_test::finite_math_only) return;  // the rest is about NaN output
  const orient::euler_order o{256, 1, 2, orient::euler_frame::extrinsic};
  EXPECT_TRUE(rb::all_nan(orient::from_euler(orient::euler<T>{T(0.1), T(0.2), T(0.3)}, o)));
  EXPECT_TRUE(rb::all_nan(orient::to_euler(quat<T>::identity(), o)));
}

TYPED_TEST(RobustMatrix, EulerToMat3FollowsFromEulerBeyondTheKernelDomain) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  using T = TypeParam;
  // One rule for both: to_mat3(e) is to_mat3(from_euler(e)) up to rounding for every e. In
  // float and double from_euler refuses |angle| >= 2^51 (the kernels' reduction has no digit of
  // sin / cos left there), and so does to_mat3 now (it gave the std::sin rotation of 1e30);
  // long double uses std:: in both and is exact for every finite angle.
  constexpr bool exact_everywhere = std::is_same<T, long double>::value;
  const T limit = T(0x1p51), max = std::numeric_limits<T>::max();
  const auto both = [](const orient::euler<T>& e, const orient::euler_order& o) {
    return std::make_pair(orient::to_mat3(e, o), orient::to_mat3(orient::from_euler(e, o)));
  };
  for (const orient::euler_order& o : orient::euler_orders) {
    for (int pos = 0; pos < 3; ++pos) {
      const auto with = [&](T a) {
        orient::euler<T> e{T(0.25), T(-0.5), T(1)};
        e[static_cast<std::size_t>(pos)] = a;
        return e;
      };
      // Inside the reduction range the two agree to the angle's rounding: from_euler's reduction
      // of a/2 loses at most half an ulp of a/2, a rotation by <= ulp(a) / 2 <= eps |a|; plus the
      // 1.2 eps of to_mat3 and ~3 eps of to_mat3(from_euler) per element.
      for (const T a : {T(1e3), T(-1e5), std::nextafter(T(0x1p20), T(0))}) {
        const auto [m, r] = both(with(a), o);
        const double tol = (5.0 + std::fabs(static_cast<double>(a))) * static_cast<double>(ft::eps<T>);
        EXPECT_LE(static_cast<double>(ft::max_abs_diff(m, r)), tol) << o.name() << " a" << pos << " = " << a;
      }
      // Just below 2^51: both finite.
      {
        const auto [m, r] = both(with(std::nextafter(limit, T(0))), o);
        EXPECT_TRUE(ft::all_finite(m) && ft::all_finite(r)) << o.name() << " a" << pos;
      }
      for (const T a : {limit, -limit, T(1e30), max, -max}) {
        const auto [m, r] = both(with(a), o);
        if (exact_everywhere) {
          EXPECT_TRUE(ft::all_finite(m)) << o.name() << " a" << pos << " = " << a;
          EXPECT_LE(static_cast<double>(ft::max_abs_diff(m, r)), 8.0 * static_cast<double>(ft::eps<T>))
              << o.name() << " a" << pos << " = " << a;
        } else {
          EXPECT_TRUE(rb::all_nan(m)) << o.name() << " a" << pos << " = " << a;
          EXPECT_TRUE(rb::all_nan(r)) << o.name() << " a" << pos << " = " << a;
        }
      }
      for (const T a : {rb::inf<T>, -rb::inf<T>, rb::nan<T>}) {
        const auto [m, r] = both(with(a), o);
        EXPECT_TRUE(rb::any_nan(m) && rb::any_nan(r)) << o.name() << " a" << pos << " = " << a;
      }
    }
  }
}

// ---- angles.hpp ----------------------------------------------------------------------------------

TYPED_TEST(RobustMatrix, AngleHelpersBadInput) {
  ORIENT_TEST_NEEDS_IEEE_SPECIALS();
  ORIENT_TEST_NEEDS_SUBNORMALS();
  using T = TypeParam;
  EXPECT_TRUE(std::isnan(orient::wrap_angle(rb::nan<T>)));
  EXPECT_TRUE(std::isnan(orient::wrap_angle(rb::inf<T>)));  // inf / 2pi -> nearbyint(inf) -> inf - inf
  EXPECT_TRUE(std::isnan(orient::deg_to_rad(rb::nan<T>)));
  EXPECT_EQ(orient::deg_to_rad(rb::inf<T>), rb::inf<T>);
  // Huge finite angles: wrapped into [-pi, pi] (the value is meaningless beyond ~1/eps turns, but
  // it is in range and finite).
  const T w = orient::wrap_angle(std::numeric_limits<T>::max());
  EXPECT_TRUE(std::abs(w) <= orient::pi_v<T>) << w;
  EXPECT_EQ(orient::wrap_angle(rb::subnormal<T>), rb::subnormal<T>);
  // rad_to_deg overflows to inf near max (the factor 57.3): documented.
  EXPECT_TRUE(std::isinf(orient::rad_to_deg(std::numeric_limits<T>::max())));
}

}  // namespace
