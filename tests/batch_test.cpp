// The batch tests (batch_test_body.hpp) on the vectorisable element bodies: orient's Newton sqrt,
// mask selects and *_bounded kernels (the default where __AVX__ is defined). The tests are built
// without -march, so this is where those bodies' agreement with the scalar API is checked.
#define ORIENT_BATCH_VECTOR_ELEMENTS 1
#include "batch_test_body.hpp"
