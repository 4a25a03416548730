// Functional tests of mat3 / mat4: column-major storage, identity, products, transpose,
// determinant, inverse, upper_left and to_mat4(mat3). The integer examples are computed by hand;
// with small integers every operation is exact in float, double and long double, so they are
// compared with ==.
#include "functional_support.hpp"

namespace {

using orient::mat3;
using orient::mat4;
using orient::vec3;
using orient::vec4;

template <class T> class Matrix : public ::testing::Test {};
TYPED_TEST_SUITE(Matrix, ft::AllScalars, ft::ScalarNames);

// A = [[1 2 3] [4 5 6] [7 8 10]] (rows), det = 1(50-48) - 2(40-42) + 3(32-35) = 2 + 4 - 9 = -3.
template <class T> mat3<T> hand_a() { return mat3<T>::from_rows(T(1), T(2), T(3), T(4), T(5), T(6), T(7), T(8), T(10)); }
// B = [[2 0 1] [1 3 0] [0 1 4]] (rows), det = 2(12-0) - 0 + 1(1-0) = 25.
template <class T> mat3<T> hand_b() { return mat3<T>::from_rows(T(2), T(0), T(1), T(1), T(3), T(0), T(0), T(1), T(4)); }

TYPED_TEST(Matrix, Mat3StorageIsColumnMajor) {
  using T = TypeParam;
  mat3<T> m{};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) m(r, c) = T(10 * r + c);
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(m.data()[c * 3 + r], T(10 * r + c)) << r << "," << c;
  static_assert(sizeof(mat3<T>) == 9 * sizeof(T), "mat3 must be nine packed scalars (GL upload)");
}

TYPED_TEST(Matrix, Mat4StorageIsColumnMajor) {
  using T = TypeParam;
  mat4<T> m{};
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < 4; ++c) m(r, c) = T(10 * r + c);
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(m.data()[c * 4 + r], T(10 * r + c)) << r << "," << c;
  static_assert(sizeof(mat4<T>) == 16 * sizeof(T), "mat4 must be sixteen packed scalars (GL upload)");
}

TYPED_TEST(Matrix, FromRowsFromColumnsRowColumnAgree) {
  using T = TypeParam;
  const mat3<T> a = hand_a<T>();
  EXPECT_EQ(a(0, 1), T(2));
  EXPECT_EQ(a(1, 0), T(4));
  EXPECT_EQ(a(2, 2), T(10));
  EXPECT_EQ(a.row(1), (vec3<T>{T(4), T(5), T(6)}));
  EXPECT_EQ(a.column(1), (vec3<T>{T(2), T(5), T(8)}));
  EXPECT_EQ(mat3<T>::from_columns(a.column(0), a.column(1), a.column(2)), a);
  const mat4<T> m = orient::to_mat4(a);
  EXPECT_EQ(m.row(2), (vec4<T>{T(7), T(8), T(10), T(0)}));
  EXPECT_EQ(m.column(3), (vec4<T>{T(0), T(0), T(0), T(1)}));
}

TYPED_TEST(Matrix, ZeroInitialisedByEmptyBraces) {
  using T = TypeParam;
  const mat3<T> a{};
  const mat4<T> b{};
  for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(a.data()[i], T(0));
  for (std::size_t i = 0; i < 16; ++i) EXPECT_EQ(b.data()[i], T(0));
}

TYPED_TEST(Matrix, IdentityIsNeutral) {
  using T = TypeParam;
  const mat3<T> i3 = mat3<T>::identity();
  const mat4<T> i4 = mat4<T>::identity();
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(i3(r, c), r == c ? T(1) : T(0));
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(i4(r, c), r == c ? T(1) : T(0));
  EXPECT_EQ(i3 * hand_a<T>(), hand_a<T>());
  EXPECT_EQ(hand_a<T>() * i3, hand_a<T>());
  const mat4<T> m = orient::to_mat4(hand_b<T>());
  EXPECT_EQ(i4 * m, m);
  EXPECT_EQ(m * i4, m);
}

TYPED_TEST(Matrix, Mat3ProductByHand) {
  using T = TypeParam;
  // A B, row i of A dotted with column j of B:
  //   row 0: (1*2+2*1+3*0, 1*0+2*3+3*1, 1*1+2*0+3*4) = (4, 9, 13)
  //   row 1: (4*2+5*1+6*0, 4*0+5*3+6*1, 4*1+5*0+6*4) = (13, 21, 28)
  //   row 2: (7*2+8*1+10*0, 7*0+8*3+10*1, 7*1+8*0+10*4) = (22, 34, 47)
  EXPECT_EQ(hand_a<T>() * hand_b<T>(), mat3<T>::from_rows(T(4), T(9), T(13), T(13), T(21), T(28), T(22), T(34), T(47)));
}

TYPED_TEST(Matrix, Mat3VectorProductByHand) {
  using T = TypeParam;
  // A (1, -1, 2) = (1-2+6, 4-5+12, 7-8+20) = (5, 11, 19)
  EXPECT_EQ((hand_a<T>() * vec3<T>{T(1), T(-1), T(2)}), (vec3<T>{T(5), T(11), T(19)}));
}

TYPED_TEST(Matrix, Mat4ProductAndVectorByHand) {
  using T = TypeParam;
  // Translation by (1, 2, 3) times diag(2, 3, 4, 1) = [[2 0 0 1] [0 3 0 2] [0 0 4 3] [0 0 0 1]].
  mat4<T> t = mat4<T>::identity(), s = mat4<T>::identity(), expected = mat4<T>::identity();
  t(0, 3) = T(1), t(1, 3) = T(2), t(2, 3) = T(3);
  s(0, 0) = T(2), s(1, 1) = T(3), s(2, 2) = T(4);
  expected(0, 0) = T(2), expected(1, 1) = T(3), expected(2, 2) = T(4);
  expected(0, 3) = T(1), expected(1, 3) = T(2), expected(2, 3) = T(3);
  EXPECT_EQ(t * s, expected);
  // (t s) (1, 1, 1, 1) = (2+1, 3+2, 4+3, 1)
  EXPECT_EQ(((t * s) * vec4<T>{T(1), T(1), T(1), T(1)}), (vec4<T>{T(3), T(5), T(7), T(1)}));
  // s t applies the translation first, then scales it: last column (2, 6, 12, 1).
  const mat4<T> st = s * t;
  EXPECT_EQ(st.column(3), (vec4<T>{T(2), T(6), T(12), T(1)}));
}

TYPED_TEST(Matrix, ProductIsAssociativeExactlyOnIntegers) {
  using T = TypeParam;
  const mat3<T> a = hand_a<T>(), b = hand_b<T>(), c = transpose(hand_a<T>());
  EXPECT_EQ((a * b) * c, a * (b * c));
}

TYPED_TEST(Matrix, ProductIsAssociativeOnRandomMatrices) {
  using T = TypeParam;
  ref::rng r(21);
  for (int i = 0; i < 500; ++i) {
    const mat3<T> a = ft::uniform_mat3<T>(r, -1, 1), b = ft::uniform_mat3<T>(r, -1, 1), c = ft::uniform_mat3<T>(r, -1, 1);
    // Entries of the triple product are sums of 9 terms <= 1; each side rounds ~6 times per term.
    EXPECT_LE(ft::max_abs_diff((a * b) * c, a * (b * c)), ft::n_eps<T>(32));
    const mat4<T> p = ft::uniform_mat4<T>(r, -1, 1), q = ft::uniform_mat4<T>(r, -1, 1), s = ft::uniform_mat4<T>(r, -1, 1);
    EXPECT_LE(ft::max_abs_diff((p * q) * s, p * (q * s)), ft::n_eps<T>(64));
  }
}

TYPED_TEST(Matrix, ProductActsAsCompositionOnVectors) {
  using T = TypeParam;
  ref::rng r(22);
  for (int i = 0; i < 500; ++i) {
    const mat3<T> a = ft::uniform_mat3<T>(r, -1, 1), b = ft::uniform_mat3<T>(r, -1, 1);
    const vec3<T> v = ft::uniform_vec3<T>(r, -1, 1);
    // (A B) v = A (B v): "apply B, then A", the convention quaternion products follow.
    EXPECT_LE(ft::dist((a * b) * v, a * (b * v)), ft::n_eps<T>(32));
  }
}

TYPED_TEST(Matrix, TransposeByHandAndInvolution) {
  using T = TypeParam;
  const mat3<T> a = hand_a<T>();
  const mat3<T> at = transpose(a);
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(at(r, c), a(c, r));
  EXPECT_EQ(transpose(at), a);
  // (A B)^T = B^T A^T, exact on integers.
  EXPECT_EQ(transpose(a * hand_b<T>()), transpose(hand_b<T>()) * at);
  ref::rng r(23);
  const mat4<T> m = ft::uniform_mat4<T>(r, -1, 1);
  const mat4<T> mt = transpose(m);
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) EXPECT_EQ(mt(i, j), m(j, i));
  EXPECT_EQ(transpose(mt), m);
}

TYPED_TEST(Matrix, Mat3DeterminantByHand) {
  using T = TypeParam;
  EXPECT_EQ(determinant(hand_a<T>()), T(-3));
  EXPECT_EQ(determinant(hand_b<T>()), T(25));
  EXPECT_EQ(determinant(mat3<T>::identity()), T(1));
  // det(A B) = det A det B = -75, exact on integers.
  EXPECT_EQ(determinant(hand_a<T>() * hand_b<T>()), T(-75));
  EXPECT_EQ(determinant(transpose(hand_a<T>())), T(-3));
  // Swapping two columns negates it.
  const mat3<T> a = hand_a<T>();
  EXPECT_EQ(determinant(mat3<T>::from_columns(a.column(1), a.column(0), a.column(2))), T(3));
}

TYPED_TEST(Matrix, Mat4DeterminantByHand) {
  using T = TypeParam;
  EXPECT_EQ(determinant(mat4<T>::identity()), T(1));
  // Block diagonal [A 0; 0 2]: det = 2 det A = -6.
  mat4<T> m = orient::to_mat4(hand_a<T>());
  m(3, 3) = T(2);
  EXPECT_EQ(determinant(m), T(-6));
  // An upper-triangular matrix: det = product of the diagonal = 1*2*3*4.
  mat4<T> u{};
  for (std::size_t c = 0; c < 4; ++c)
    for (std::size_t r = 0; r <= c; ++r) u(r, c) = r == c ? T(c + 1) : T(7);
  EXPECT_EQ(determinant(u), T(24));
  EXPECT_EQ(determinant(transpose(u)), T(24));
  // A permutation matrix of the cycle (0 1 2 3), an odd permutation: det = -1.
  mat4<T> p{};
  for (std::size_t c = 0; c < 4; ++c) p((c + 1) % 4, c) = T(1);
  EXPECT_EQ(determinant(p), T(-1));
}

TYPED_TEST(Matrix, DeterminantOfProductIsProductOfDeterminants) {
  using T = TypeParam;
  ref::rng r(24);
  for (int i = 0; i < 500; ++i) {
    const mat3<T> a = ft::well_conditioned_mat3<T>(r), b = ft::well_conditioned_mat3<T>(r);
    const T lhs = determinant(a * b), rhs = determinant(a) * determinant(b);
    // Both sides are well conditioned (|det| >= 8 for these matrices): relative error a few tens of eps.
    EXPECT_LE(std::abs(lhs - rhs), ft::n_eps<T>(64) * std::abs(rhs));
    const mat4<T> p = ft::well_conditioned_mat4<T>(r), q = ft::well_conditioned_mat4<T>(r);
    const T l4 = determinant(p * q), r4 = determinant(p) * determinant(q);
    EXPECT_LE(std::abs(l4 - r4), ft::n_eps<T>(128) * std::abs(r4));
  }
}

TYPED_TEST(Matrix, DeterminantAgreesWithReference) {
  using T = TypeParam;
  ref::rng r(25);
  for (int i = 0; i < 300; ++i) {
    const mat3<T> a = ft::well_conditioned_mat3<T>(r);
    const T exact = static_cast<T>(ref::determinant(ref::from(a)));
    EXPECT_LE(std::abs(determinant(a) - exact), ft::n_eps<T>(16) * std::abs(exact));
    // The 4x4 determinant of [A 0; 0 1] is det A.
    EXPECT_LE(std::abs(determinant(orient::to_mat4(a)) - exact), ft::n_eps<T>(16) * std::abs(exact));
  }
}

TYPED_TEST(Matrix, Mat3InverseByHand) {
  using T = TypeParam;
  // B^-1 = adj(B) / 25 with adj(B) = [[12 1 -3] [-4 8 1] [1 -2 6]] (cofactors, transposed).
  const mat3<T> adj = mat3<T>::from_rows(T(12), T(1), T(-3), T(-4), T(8), T(1), T(1), T(-2), T(6));
  const mat3<T> expected = (T(1) / T(25)) * adj;
  EXPECT_LE(ft::max_abs_diff(inverse(hand_b<T>()), expected), ft::n_eps<T>(1));
  EXPECT_EQ(hand_b<T>() * adj, T(25) * mat3<T>::identity());  // the hand computation itself
}

TYPED_TEST(Matrix, Mat3InverseOfRandomWellConditioned) {
  using T = TypeParam;
  ref::rng r(26);
  for (int i = 0; i < 1000; ++i) {
    const mat3<T> a = ft::well_conditioned_mat3<T>(r);
    const mat3<T> ai = inverse(a);
    // Condition number < 4 and entries of A up to 5: residuals of a few tens of eps.
    EXPECT_LE(ft::max_abs_diff(a * ai, mat3<T>::identity()), ft::n_eps<T>(32));
    EXPECT_LE(ft::max_abs_diff(ai * a, mat3<T>::identity()), ft::n_eps<T>(32));
  }
}

TYPED_TEST(Matrix, Mat4InverseOfRandomWellConditioned) {
  using T = TypeParam;
  ref::rng r(27);
  for (int i = 0; i < 1000; ++i) {
    const mat4<T> a = ft::well_conditioned_mat4<T>(r);
    const mat4<T> ai = inverse(a);
    EXPECT_LE(ft::max_abs_diff(a * ai, mat4<T>::identity()), ft::n_eps<T>(64));
    EXPECT_LE(ft::max_abs_diff(ai * a, mat4<T>::identity()), ft::n_eps<T>(64));
  }
}

TYPED_TEST(Matrix, Mat4InverseOfBlockMatchesMat3Inverse) {
  using T = TypeParam;
  ref::rng r(28);
  for (int i = 0; i < 200; ++i) {
    const mat3<T> a = ft::well_conditioned_mat3<T>(r);
    const mat4<T> ai4 = inverse(orient::to_mat4(a));
    EXPECT_LE(ft::max_abs_diff(orient::upper_left(ai4), inverse(a)), ft::n_eps<T>(16));
    // The last row's zeros are exact; its 1 is det A / det [A 0; 0 1], a ratio of two roundings.
    const vec4<T> last = ai4.row(3);
    EXPECT_EQ(last.x, T(0));
    EXPECT_EQ(last.y, T(0));
    EXPECT_EQ(last.z, T(0));
    EXPECT_LE(std::abs(last.w - T(1)), ft::n_eps<T>(4));
  }
}

TYPED_TEST(Matrix, InverseOfSingularIsNotFinite) {
  using T = TypeParam;
  // Third column = first + second: rank 2, det exactly 0 in every type.
  const mat3<T> s = mat3<T>::from_rows(T(1), T(2), T(3), T(4), T(5), T(9), T(7), T(8), T(15));
  EXPECT_EQ(determinant(s), T(0));
  EXPECT_FALSE(ft::all_finite(inverse(s)));
  EXPECT_FALSE(ft::all_finite(inverse(mat3<T>{})));
  mat4<T> s4 = orient::to_mat4(s);
  EXPECT_EQ(determinant(s4), T(0));
  EXPECT_FALSE(ft::all_finite(inverse(s4)));
  EXPECT_FALSE(ft::all_finite(inverse(mat4<T>{})));
}

TYPED_TEST(Matrix, UpperLeftAndToMat4RoundTrip) {
  using T = TypeParam;
  ref::rng r(29);
  const mat3<T> a = ft::uniform_mat3<T>(r, -3, 3);
  const mat4<T> m = orient::to_mat4(a);
  EXPECT_EQ(orient::upper_left(m), a);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(m(i, 3), T(0));
    EXPECT_EQ(m(3, i), T(0));
  }
  EXPECT_EQ(m(3, 3), T(1));
  const mat4<T> b = ft::uniform_mat4<T>(r, -3, 3);
  const mat3<T> ul = orient::upper_left(b);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(ul(i, j), b(i, j));
  // to_mat4 is a homomorphism: [A 0; 0 1][B 0; 0 1] = [AB 0; 0 1], exact on integers.
  EXPECT_EQ(orient::to_mat4(hand_a<T>()) * orient::to_mat4(hand_b<T>()), orient::to_mat4(hand_a<T>() * hand_b<T>()));
}

TYPED_TEST(Matrix, ElementwiseOperators) {
  using T = TypeParam;
  const mat3<T> a = hand_a<T>(), b = hand_b<T>();
  const mat3<T> sum = a + b, diff = a - b, twice = T(2) * a;
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(sum.data()[i], a.data()[i] + b.data()[i]);
    EXPECT_EQ(diff.data()[i], a.data()[i] - b.data()[i]);
    EXPECT_EQ(twice.data()[i], T(2) * a.data()[i]);
  }
  EXPECT_NE(a, b);
  EXPECT_EQ(sum - b, a);
}

TYPED_TEST(Matrix, ConstexprUsable) {
  using T = TypeParam;
  constexpr mat3<T> a = mat3<T>::from_rows(T(1), T(2), T(3), T(4), T(5), T(6), T(7), T(8), T(10));
  constexpr T d = determinant(a);
  static_assert(d == T(-3), "determinant must be constexpr");
  constexpr mat4<T> i4 = mat4<T>::identity();
  static_assert(determinant(i4 * i4) == T(1), "mat4 product and determinant must be constexpr");
  SUCCEED();
}

/// true when p points into m's storage.
template <class M, class T> bool inside(const M& m, const T* p) { return p >= m.data() && p < m.data() + sizeof(M) / sizeof(T); }

TYPED_TEST(Matrix, OutOfRangeIndicesAreAssertedAndNeverOutOfBounds) {
  using T = TypeParam;
  // Documented precondition (row, col < 3 resp. 4), debug-asserted; in release builds the index is
  // clamped, so m(3, 3) of a mat3 (which read elements[12], past the nine elements) stays inside.
  mat3<T> m = mat3<T>::from_rows(T(1), T(2), T(3), T(4), T(5), T(6), T(7), T(8), T(9));
  mat4<T> n = mat4<T>::identity();
  const mat3<T>& cm = m;
  const mat4<T>& cn = n;
  // In range nothing changes: the storage order is the documented one (column-major).
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(&m(r, c), m.data() + c * 3 + r);
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(&cn(r, c), n.data() + c * 4 + r);
#if ORIENT_ENABLE_ASSERTS
  EXPECT_DEATH((void)m(3, 3), "mat3: row and column must be 0, 1 or 2");
  EXPECT_DEATH((void)cm(0, 3), "mat3: row and column must be 0, 1 or 2");
  EXPECT_DEATH((void)cm.column(3), "mat3::column");
  EXPECT_DEATH((void)cm.row(3), "mat3::row");
  EXPECT_DEATH((void)n(4, 0), "mat4: row and column must be 0..3");
  EXPECT_DEATH((void)cn(0, 4), "mat4: row and column must be 0..3");
  EXPECT_DEATH((void)cn.column(4), "mat4::column");
  EXPECT_DEATH((void)cn.row(4), "mat4::row");
#else
  const std::size_t bad[] = {3, 4, 16, 100, std::numeric_limits<std::size_t>::max()};
  for (const std::size_t i : bad) {
    for (const std::size_t j : {std::size_t{0}, std::size_t{2}, i}) {
      EXPECT_TRUE(inside(m, &m(i, j)) && inside(m, &m(j, i)) && inside(m, &cm(i, j))) << i << "," << j;
      if (i >= 4) {
        EXPECT_TRUE(inside(n, &n(i, j)) && inside(n, &n(j, i)) && inside(n, &cn(i, j))) << i << "," << j;
      }
    }
    EXPECT_EQ(cm.column(i), cm.column(2)) << i;
    EXPECT_EQ(cm.row(i), cm.row(2)) << i;
    if (i >= 4) {
      EXPECT_EQ(cn.column(i), cn.column(3)) << i;
      EXPECT_EQ(cn.row(i), cn.row(3)) << i;
    }
  }
  EXPECT_EQ(m(3, 3), T(9));  // the last element
#endif
}

}  // namespace
