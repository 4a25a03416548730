// The probe compiled with -mavx2 -mfma (tests/mixed_isa/CMakeLists.txt).
#define PROBE_NAME probe_avx2
#include "probe_body.inc"
