/// \file
/// orient: the batch layer -- the rotation operations over many elements at once, on
/// structure-of-arrays views (separate w, x, y, z arrays) or on arrays of orient's own structs
/// (namespace orient::batch).
///
/// Why: engines rotate thousands of vectors per frame and robotics code converts streams of
/// orientations. Each op is one plain loop whose body is branch-free (selects, not branches) and
/// calls no libm function (sqrt is orient's own Newton iteration, sin/cos/atan2 are kernels.hpp's
/// *_bounded / branch-free kernels), so GCC and clang vectorise it at -O3 with or without -march; no
/// intrinsics, no -march needed for correctness, -march=native (AVX2 / AVX-512) makes it faster.
///
///       orient/batch/views.hpp        span, quat_view, vec3_view, euler_view, mat3_view; the
///                                     preconditions (sizes, aliasing) of every call
///       orient/batch/validation.hpp   validate(out, inputs...): sizes and overlaps, in every build
///       orient/batch/ops.hpp          multiply, rotate, to_mat3, to_quat, normalize, slerp, nlerp,
///                                     from_euler, to_euler; their accuracy
///       orient/batch/curves.hpp       evaluate(curves, t, out): many bezier_spline, squad_spline or
///                                     cumulative_bspline curves at one time t (a skeleton's joints)
///       orient/batch/elements.hpp     (internal) the branch-free element bodies
///
/// Which loops vectorise where, and the speed: docs/batch.md.
#pragma once

#include "batch/curves.hpp"
#include "batch/ops.hpp"
#include "batch/validation.hpp"
#include "batch/views.hpp"
