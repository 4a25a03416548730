// orient: header-only C++17 rotation math. This header includes the whole library.
// Conventions: docs/conventions.md. Error bounds: docs/accuracy.md.
#pragma once

#include "config.hpp"
#include "checked.hpp"
#include "vector.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "exp_log.hpp"
#include "two_vectors.hpp"
#include "rotation_matrix.hpp"
#include "transform.hpp"
#include "euler.hpp"
#include "slerp.hpp"
#include "curve_support.hpp"
#include "bezier.hpp"
#include "squad.hpp"
#include "bspline.hpp"
#include "arc_length.hpp"
#include "batch.hpp"
