// The mixed-ISA test: the same orient code compiled into two translation units with different
// instruction-set flags (probe_base.cpp with the project's flags, probe_avx2.cpp with -mavx2
// -mfma), linked into one program. orient's inline ISA namespace (detail/platform.hpp) gives each
// its own symbols, so neither can run the other's copy of an inline function.
#pragma once

#include <cstddef>

namespace mixed_isa {

inline constexpr std::size_t batch_size = 37;  // a vector body and a remainder

/// What each translation unit computes with orient, field by field comparable.
struct results {
  const char* isa_namespace;             // ORIENT_ISA_CONFIGURATION (= its namespace) at compile time
  const char* configuration;             // orient::configuration_name() called from there (out of line)
  bool has_fma_code;                     // ORIENT_HAS_FMA there
  double two_vectors_same[4];            // from_two_vectors(a, a): the identity exactly
  double two_vectors[4];                 // from_two_vectors(a, b)
  float slerp_f[4];                      // slerp, float
  double slerp_d[4];                     // slerp, double
  double euler_d[3];                     // to_euler(q, intrinsic::zyx)
  double from_euler_d[4];                // from_euler(e, extrinsic::xyz)
  double sin_d;                          // kernels::sin(1)
  float batch_slerp_f[4 * batch_size];   // batch::slerp over SoA arrays
  double batch_euler_d[3 * batch_size];  // batch::to_euler
};

results probe_base();
results probe_main();
results probe_avx2();

}  // namespace mixed_isa
