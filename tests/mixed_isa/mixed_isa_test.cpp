// Two translation units compiled with different instruction-set flags in one program, linked in
// both orders (mixed_isa_test and mixed_isa_test_reversed): each must run its own orient code.
// Without orient's per-configuration inline namespace the linker keeps one copy of every inline
// function, and the baseline translation unit can run AVX / FMA instructions, or get results that
// depend on link order (docs/robustness.md, "Mixing translation units built with different flags").
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>

#include "probe.hpp"

namespace {

bool cpu_has_avx2_fma() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

TEST(MixedIsa, ConfigurationsHaveDifferentNamespaces) {
  const mixed_isa::results base = mixed_isa::probe_base();
  EXPECT_STREQ(base.isa_namespace, mixed_isa::probe_main().isa_namespace);
  if (!cpu_has_avx2_fma()) GTEST_SKIP() << "this CPU has no AVX2 + FMA";
  const mixed_isa::results avx2 = mixed_isa::probe_avx2();
  EXPECT_STRNE(base.isa_namespace, avx2.isa_namespace);
  EXPECT_FALSE(base.has_fma_code);
  EXPECT_TRUE(avx2.has_fma_code);
}

// configuration_name() is an out-of-line inline function: had both translation units the same
// symbol, the linker would keep one, and one of them would report the other's configuration.
TEST(MixedIsa, EachTranslationUnitRunsItsOwnOutOfLineCode) {
  const mixed_isa::results base = mixed_isa::probe_base();
  EXPECT_STREQ(base.configuration, base.isa_namespace);
  if (!cpu_has_avx2_fma()) GTEST_SKIP() << "this CPU has no AVX2 + FMA";
  const mixed_isa::results avx2 = mixed_isa::probe_avx2();
  EXPECT_STREQ(avx2.configuration, avx2.isa_namespace);
}

// The baseline translation unit gives exactly what the same code gives in another baseline
// translation unit (the test's own), in either link order.
/// The bit patterns of x and y agree element by element (floating-point values compared as their
/// 32- or 64-bit patterns: -0 differs from +0, equal NaNs are equal).
template <class F, std::size_t N>::testing::AssertionResult same_bits(const F (&x)[N], const F (&y)[N]) {
  using U = std::conditional_t<sizeof(F) == 4, std::uint32_t, std::uint64_t>;
  static_assert(sizeof(F) == sizeof(U), "float or double");
  for (std::size_t i = 0; i < N; ++i) {
    U bx, by;
    std::memcpy(&bx, &x[i], sizeof bx);
    std::memcpy(&by, &y[i], sizeof by);
    if (bx != by) return ::testing::AssertionFailure() << "element " << i << ": " << x[i] << " vs " << y[i];
  }
  return ::testing::AssertionSuccess();
}

TEST(MixedIsa, BaselineResultsAreTheBaselineBuildsBitForBit) {
  const mixed_isa::results base = mixed_isa::probe_base();
  const mixed_isa::results main = mixed_isa::probe_main();
  EXPECT_EQ(base.has_fma_code, main.has_fma_code);
  EXPECT_TRUE(same_bits(base.two_vectors_same, main.two_vectors_same));
  EXPECT_TRUE(same_bits(base.two_vectors, main.two_vectors));
  EXPECT_TRUE(same_bits(base.slerp_f, main.slerp_f));
  EXPECT_TRUE(same_bits(base.slerp_d, main.slerp_d));
  EXPECT_TRUE(same_bits(base.euler_d, main.euler_d));
  EXPECT_TRUE(same_bits(base.from_euler_d, main.from_euler_d));
  const double sin_base[1] = {base.sin_d}, sin_main[1] = {main.sin_d};
  EXPECT_TRUE(same_bits(sin_base, sin_main));
  EXPECT_TRUE(same_bits(base.batch_slerp_f, main.batch_slerp_f));
  EXPECT_TRUE(same_bits(base.batch_euler_d, main.batch_euler_d));
}

// Both configurations are right: from_two_vectors(a, a) is the identity exactly (with FMA too),
// and every other result agrees within a few eps (they may differ by FMA contraction).
TEST(MixedIsa, BothConfigurationsAreAccurate) {
  if (!cpu_has_avx2_fma()) GTEST_SKIP() << "this CPU has no AVX2 + FMA";
  const mixed_isa::results base = mixed_isa::probe_base();
  const mixed_isa::results avx2 = mixed_isa::probe_avx2();
  for (const mixed_isa::results* r : {&base, &avx2}) {
    EXPECT_EQ(r->two_vectors_same[0], 1.0) << r->isa_namespace;
    for (int i = 1; i < 4; ++i) EXPECT_EQ(r->two_vectors_same[i], 0.0) << r->isa_namespace;
  }
  const double de = 16 * 2.220446049250313e-16, fe = 16 * 1.1920929e-7;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(base.two_vectors[i], avx2.two_vectors[i], de) << i;
    EXPECT_NEAR(base.slerp_f[i], avx2.slerp_f[i], fe) << i;
    EXPECT_NEAR(base.slerp_d[i], avx2.slerp_d[i], de) << i;
    EXPECT_NEAR(base.from_euler_d[i], avx2.from_euler_d[i], de) << i;
  }
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(base.euler_d[i], avx2.euler_d[i], de) << i;
  EXPECT_NEAR(base.sin_d, std::sin(1.0), 2.220446049250313e-16);
  EXPECT_NEAR(avx2.sin_d, std::sin(1.0), 2.220446049250313e-16);
  for (std::size_t i = 0; i < 4 * mixed_isa::batch_size; ++i)
    EXPECT_NEAR(base.batch_slerp_f[i], avx2.batch_slerp_f[i], fe) << "batch slerp component " << i;
  for (std::size_t i = 0; i < 3 * mixed_isa::batch_size; ++i)
    EXPECT_NEAR(base.batch_euler_d[i], avx2.batch_euler_d[i], 64 * de) << "batch to_euler angle " << i;
}

}  // namespace
