// The batch tests (batch_test_body.hpp) with the scalar API's function per element (the default
// without __AVX__): the loops, views, dispatch and aliasing rules are the same as on the vector
// path, and every element must equal the scalar result within the same tolerances.
#define ORIENT_BATCH_VECTOR_ELEMENTS 0
#include "batch_test_body.hpp"
