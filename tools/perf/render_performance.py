#!/usr/bin/env python3
"""Runs orient_bench (-O2), orient_bench_avx2 (-O2 -mavx2 -mfma) and orient_bench_native (-O3
-march=native) once each and renders
docs/performance.md (ns/op per library, ratio orient / faster peer) and docs/performance.png
(a bar chart, drawn by gnuplot when it is installed). Standard library only.

usage: tools/perf/render_performance.py BUILD_DIR [--clang CLANG_BUILD_DIR] [--min-time SECONDS] [--repetitions N]
With --clang, the same three binaries built by clang++ in CLANG_BUILD_DIR run too, and every table
has the clang++ settings beside g++'s.
"""
import argparse
import datetime
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PEERS = ("glm", "eigen")


def run(binary, min_time, repetitions):
    out = subprocess.run([binary, "--benchmark_format=json", f"--benchmark_min_time={min_time}",
                          f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true"],
                         check=True, capture_output=True, text=True).stdout
    data = json.loads(out)
    results = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name", "median") != "median":
            continue
        name = b.get("run_name", b["name"])
        parts = name.split("/")
        if len(parts) != 3:
            continue
        op, ty, lib = parts
        if "items_per_second" in b:
            results[(op, ty, lib)] = 1e9 / b["items_per_second"]
        else:  # one construction per iteration (the curve fits): CPU time per iteration, and counters
            scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
            CONSTRUCTIONS[(op, ty, lib, id(results))] = dict(b, cpu_ns=b["cpu_time"] * scale)
    return data["context"], results


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def compiler_version(cxx="c++"):
    try:
        return subprocess.run([cxx, "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    except (OSError, IndexError):
        return "unknown compiler"


def table(results):
    ops = []
    for (op, ty, _lib) in results:
        if (op, ty) not in ops:
            ops.append((op, ty))
    rows = ["| op | type | orient | GLM | Eigen | libm | orient / faster peer |", "|---|---|---|---|---|---|---|"]
    for op, ty in ops:
        def cell(lib):
            v = results.get((op, ty, lib))
            return f"{v:.2f}" if v is not None else "-"
        ours = results.get((op, ty, "orient"))
        peers = [results[(op, ty, p)] for p in PEERS + ("libm",) if (op, ty, p) in results]
        ratio = f"**{ours / min(peers):.2f}**" if ours is not None and peers else "-"
        rows.append(f"| {op} | {ty} | {cell('orient')} | {cell('glm')} | {cell('eigen')} | {cell('libm')} | {ratio} |")
    return "\n".join(rows)


def summary(results_by_flags):
    """One row per scalar op: orient / faster peer at each setting (bold where above 1)."""
    flags_list = list(results_by_flags)
    ops = []
    for results in results_by_flags.values():
        for (op, ty, _lib) in without_batch(results):
            if (op, ty) not in ops:
                ops.append((op, ty))
    rows = ["| op | type | " + " | ".join(flags_list) + " |", "|---|---|" + "---|" * len(flags_list)]
    for op, ty in ops:
        cells = []
        for flags in flags_list:
            r = results_by_flags[flags]
            ours = r.get((op, ty, "orient"))
            peers = [r[(op, ty, p)] for p in PEERS + ("libm",) if (op, ty, p) in r]
            if ours is None or not peers:
                cells.append("-")
                continue
            ratio = ours / min(peers)
            cells.append(f"**{ratio:.2f}**" if ratio > 1.0 else f"{ratio:.2f}")
        if any(c != "-" for c in cells):
            rows.append(f"| {op} | {ty} | " + " | ".join(cells) + " |")
    return "\n".join(rows)


def chart(results_by_flags, png):
    gnuplot = shutil.which("gnuplot")
    if not gnuplot:
        return False
    dat = png + ".dat"
    with open(dat, "w") as f:
        f.write("label orient glm eigen\n")
        # The chart shows the last (fastest-flags) run; the tables show every run.
        flags, results = list(results_by_flags.items())[-1]
        seen = []
        for (op, ty, lib) in results:
            if (op, ty) in seen or not any((op, ty, p) in results for p in PEERS):
                continue
            seen.append((op, ty))
            vals = [results.get((op, ty, l), float("nan")) for l in ("orient",) + PEERS]
            f.write(f"{op}/{ty} " + " ".join(f"{v:.3f}" for v in vals) + "\n")
    script = f"""
set terminal pngcairo noenhanced size 1200,520 font ',9'
set output '{png}'
set title 'ns per operation, {flags} (lower is better)'
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.85 border -1
set xtics rotate by -40 scale 0
set key top left
set ylabel 'ns/op'
set grid ytics
plot '{dat}' using 2:xtic(1) title 'orient', '' using 3 title 'GLM', '' using 4 title 'Eigen'
"""
    subprocess.run([gnuplot], input=script, text=True, check=True)
    os.remove(dat)
    return True


# ---- batch (structure-of-arrays) section: tools/perf owner of this block is the batch layer -------

# Flops per element of orient's batch loops (adds + muls; an FMA counts 2, a division or compare 1,
# selects and integer bit operations 0), counted by hand from include/orient/batch/elements.hpp and
# kernels.hpp -- estimates to +-15 %. Per op: (float flops, double flops) for f32 (the float ops
# evaluate sin/cos/atan2 in double, at half the lanes), and the double flops for f64. Breakdown:
#   quat_mul        16 mul + 12 add
#   rotate          |q|^2 7, 2/|q|^2 1, two cross products 18, scalings 6, sums 6
#   rotate_one      R v: 9 mul + 6 add (the matrix is made once per batch)
#   quat_to_mat3    4 squares, |q|^2 3, 1/|q|^2 1, 6 products, diagonal 10, off-diagonal 12
#   mat3_to_quat    sums 14; per component 1 + d, N/(3 - d) 7, 0.5 sqrt; sqrt = Newton rsqrt
#                   (3 steps float / 4 double, 4 flops each) + correction 6 + scalings 3
#   normalize       |q|^2 7, rsqrt 15 / 19, 4 products
#   nlerp           dot 7, sign 4, lerp 13, normalize 26 / 30
#   slerp           hemisphere 11, a -+ b' 8, two norms 14, their product 1 + one sqrt (18 / 22),
#                   3 divisions + 2p 4, half angle atan_unit (f32 degree 9: 25; f64 degree 20: 48)
#                   and 2 A/2 1, 1/sin A and cot A 4, t A 1, sincos (f32: in float 30; f64 ~57),
#                   weights 4, sum 12, equality 5 (all in float for f32)
#   euler_to_quat   3 sincos (29 in double for float, ~57 for double) + 2 sparse products 24 + 3
#   quat_to_euler   in double for both: Hopf coordinates 10, two sqrt 50, lock test 2,
#                   atan2 arguments 25, three atan2 (28 each for float, ~60 for double)
BATCH_FLOPS = {
    "batch_quat_mul": ((28, 0), 28),
    "batch_rotate": ((38, 0), 38),
    "batch_rotate_one": ((15, 0), 15),
    "batch_quat_to_mat3": ((37, 0), 37),
    "batch_mat3_to_quat": ((138, 0), 154),
    "batch_normalize": ((26, 0), 30),
    "batch_nlerp": ((50, 0), 54),
    "batch_slerp": ((139, 0), 193),
    "batch_euler_to_quat_xyz": ((27, 87), 198),
    "batch_quat_to_euler_xyz": ((0, 172), 268),
}
# Elements of T read + written per element (the memory traffic of the SoA loop).
BATCH_SCALARS_MOVED = {
    "batch_quat_mul": 12, "batch_rotate": 10, "batch_rotate_one": 6, "batch_quat_to_mat3": 13,
    "batch_mat3_to_quat": 13, "batch_normalize": 8, "batch_nlerp": 13, "batch_slerp": 13,
    "batch_euler_to_quat_xyz": 7, "batch_quat_to_euler_xyz": 7,
}
# Ops the issue calls arithmetic (target: within 2x of max(arithmetic limit, memory floor)); the
# others (slerp, Euler) have the target "5x faster per element than GLM's scalar loop".
BATCH_ARITHMETIC = ("batch_quat_mul", "batch_rotate", "batch_rotate_one", "batch_quat_to_mat3",
                    "batch_mat3_to_quat", "batch_normalize", "batch_nlerp")


def cpu_ghz():
    """The nominal clock from /proc/cpuinfo ("cpu MHz"), in GHz; None when unknown."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("cpu MHz"):
                    return float(line.split(":", 1)[1]) / 1000.0
    except (OSError, ValueError):
        pass
    return None


def batch_section(results_by_flags):
    """Markdown lines for the batch ops: ns/element, AVX2 arithmetic limit (2 FMA ports x 8 float
    or 4 double lanes x 2 flops per cycle = 32 / 16 flops per cycle), memory floor (bytes moved /
    bandwidth of batch_copy), fraction of the higher of the two, and speed-up over GLM's scalar loop."""
    ghz = cpu_ghz()
    lines = ["## Batch (structure-of-arrays) ops", "",
             "`orient::batch` (include/orient/batch.hpp) on arrays of 4096, ns per element. *limit* is the",
             "AVX2 arithmetic limit of orient's loop, flops per element / (32 float or 16 double flops per",
             f"cycle) at the nominal {ghz:.3f} GHz (/proc/cpuinfo); the flop counts are estimates, see" if ghz else
             "cycle) (clock unknown: limits omitted); the flop counts are estimates, see",
             "`BATCH_FLOPS` in tools/perf/render_performance.py. *floor* is the memory floor: scalars",
             "read and written per element / the bandwidth of `batch_copy` (8 arrays copied in the same",
             "cache level). *of bound* = max(limit, floor) / measured (1 = at the bound; the issue's",
             "target for the arithmetic ops is >= 0.5 at -O3 -march=native). *vs GLM* = GLM's scalar loop",
             "/ orient's batch (the target for slerp and Euler is >= 5). AVX-512 machines can beat the",
             "AVX2 limit (of bound > 1).", ""]
    for flags, results in results_by_flags.items():
        ops = []
        for (op, ty, _lib) in results:
            if op in BATCH_FLOPS and (op, ty) not in ops:
                ops.append((op, ty))
        if not ops:
            continue
        lines += [f"### {flags}", "",
                  "| op | type | orient | orient_aos | orient scalar | GLM | Eigen | limit | floor | of bound | vs GLM |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for op, ty in ops:
            def cell(lib):
                v = results.get((op, ty, lib))
                return f"{v:.2f}" if v is not None else "-"
            ours = results.get((op, ty, "orient"))
            limit = None
            if ghz:
                (ff, fd), d = BATCH_FLOPS[op]
                cycles = ff / 32.0 + fd / 16.0 if ty == "f32" else d / 16.0
                limit = cycles / ghz
            floor = None
            copy = results.get(("batch_copy", ty, "memory"))
            if copy:
                size = 4 if ty == "f32" else 8
                bandwidth = 16 * size / copy  # bytes per ns
                floor = BATCH_SCALARS_MOVED[op] * size / bandwidth
            bound = max(x for x in (limit, floor) if x is not None) if (limit or floor) else None
            frac = f"{bound / ours:.2f}" if bound and ours else "-"
            if op in BATCH_ARITHMETIC and bound and ours:
                frac = f"**{frac}**"
            glm_ns = results.get((op, ty, "glm"))
            speedup = f"{glm_ns / ours:.1f}x" if glm_ns and ours else "-"
            if op not in BATCH_ARITHMETIC and glm_ns and ours:
                speedup = f"**{speedup}**"
            lines.append(f"| {op[len('batch_'):]} | {ty} | {cell('orient')} | {cell('orient_aos')} | {cell('orient_scalar')} | "
                         f"{cell('glm')} | {cell('eigen')} | {f'{limit:.2f}' if limit else '-'} | "
                         f"{f'{floor:.2f}' if floor else '-'} | {frac} | {speedup} |")
        lines.append("")
    return lines


# The construction benchmarks (no items per second), keyed (op, type, lib, id of the run's results).
CONSTRUCTIONS = {}
# The targets for one evaluation at -O2, double (ns).
CURVE_TARGETS = {"bezier_spline": 100, "squad_spline": 60, "cumulative_bspline": 50}


def curves_section(results_by_flags):
    """Markdown lines for the curves: one evaluation (64 keys, random t), batch::evaluate of 64 curves
    at one t against the scalar loop (per curve), and construction on a 2000-key clip."""
    lines = ["## Curves", "",
             "One evaluation (ns; `bezier_spline`, `squad_spline`, `cumulative_bspline` of 64 random keys at random t;",
             "targets at -O2, double: 100, 60, 50). Batch: `batch::evaluate` of 64 curves of 64 keys at one frame time,",
             "ns per curve, against the scalar loop over the same curves (`batch_curves_*`, bench/batch_bench.cpp).",
             "Construction: ms per curve on a 2000-key motion-capture style clip (120 Hz; bench_inputs.hpp),",
             "with the B-spline fit's Newton iterations and its page faults per fit (pf: first touches of fresh",
             "heap pages; run alone, the fit gets its memory afresh each iteration and pays ~8 us a page on",
             "this virtual machine, docs/interpolation.md).", "",
             "| setting | type | bezier | squad | bspline | batch bezier (scalar, x) | batch squad | batch bspline "
             "| fit bspline ms (iterations, pf) | bezier ms | squad ms |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for flags, results in results_by_flags.items():
        for ty in ("f32", "f64"):
            def ev(op):
                v = results.get((op, ty, "orient"))
                if v is None:
                    return "-"
                target = CURVE_TARGETS.get(op)
                text = f"{v:.1f}"
                return f"**{text}**" if target and ty == "f64" and flags == "-O2" and v > target else text
            def batch(name):
                b, s_ = results.get((f"batch_curves_{name}", ty, "orient")), results.get((f"batch_curves_{name}", ty, "orient_scalar"))
                return f"{b:.1f} ({s_:.1f}, {s_ / b:.1f}x)" if b and s_ else "-"
            def fit(op, with_iterations=False):
                c = CONSTRUCTIONS.get((op, ty, "orient", id(results)))
                if c is None:
                    return "-"
                text = f"{c['cpu_ns'] / 1e6:.2f}"
                if with_iterations and "newton_iterations" in c:
                    faults = f", {c['page_faults']:.0f} pf" if "page_faults" in c else ""
                    text += f" ({c['newton_iterations']:.0f}{faults})"
                return text
            lines.append(f"| {flags} | {ty} | {ev('bezier_spline')} | {ev('squad_spline')} | {ev('cumulative_bspline')} | "
                         f"{batch('bezier')} | {batch('squad')} | {batch('bspline')} | {fit('bspline_interpolate', True)} | "
                         f"{fit('bezier_interpolate')} | {fit('squad_interpolate')} |")
    lines += ["", "Bold: above the target. Construction before this round's fit (the same clip, central-difference",
              "Jacobian): 167 / 221 ms and 12 / 16 iterations (f32 / f64, g++ -O2).", ""]
    return lines


def without_batch(results):
    """The scalar-op results only (the batch ops have their own section)."""
    return {k: v for k, v in results.items() if not k[0].startswith("batch_")}


# Closing note of docs/performance.md: why the ratios that miss the speed contract (docs/design.md: <= 1
# everywhere, <= 0.5 for slerp, from_euler, to_euler) miss it. Prose, kept by hand next to the code
# it explains; the numbers in it are the ones the tables above show.
GAPS_TEXT = """## Why the remaining gaps

The contract (docs/design.md) is orient <= the faster peer everywhere and <= 0.5 for slerp, from_euler and
to_euler. The transcendental ops now meet it by a wide margin at -O3 -march=native: their loops are
branch-free (selects, orient::kernels instead of libm, kernels::sqrt instead of std::sqrt, whose errno
path is a libm call that stops GCC and clang vectorising), so they vectorise, while GLM's and Eigen's
call libm per element. At -O2 (no AVX) nothing vectorises: there slerp and to_euler take std::sqrt
(one instruction; kernels::sqrt's Newton chain only pays off in vector loops; both are correctly
rounded, so results do not change), float from_euler takes glibc's sinf / cosf (faster than the float
kernel in scalar code), and slerp takes a scalar short path for t in [0, 1] (detail::slerp_short_path:
atan without octant logic, sinc by its Taylor series on [0, pi/2], no range reduction), which halved
its time (-O2 ratio 3.5 -> 1.9 float, 2.8 -> 1.05 double) but still leaves it at or above the peers:
its dependency chain (two square roots, the atan and sinc polynomials, divisions, ~140 cycles) is
longer than GLM's and Eigen's single libm acos / sin (GLM's acos-based angle loses about half the
digits near 0). from_euler and to_euler at -O2 are at about parity with the faster peer (0.4-1.1
across runs), not 2x faster: in scalar code orient's kernels are no faster than glibc's (the sincos
and atan2 rows above), and that is where their time goes.

Where orient is still slower than a peer, it does more arithmetic for a documented property:

- rotate, quat_to_mat3: orient scales by the exact 2/|q|^2 so that rotate(3q, v) and to_mat3(5q) are
  still exact rotations; GLM and Eigen assume |q| = 1 and use 2. That costs |q|^2 (4 multiply-adds),
  a division and one multiply per output element (quat_to_mat3 also evaluates the diagonal in the
  homogeneous form, for 1.5 instead of 2.2 eps): rotate 37 operations and a division against GLM's
  30, quat_to_mat3 38 and a division against Eigen's 27. Each element is a long dependency chain, so
  to_mat3 folds the 2 of s into the products (2xy = (x + x) y, exact, same results bit for bit) so
  that no addition follows the division (A/B in one binary, ns/op, old -> new, 3 runs x 5 medians:
  -O3 -march=native 3.90 -> 2.97 f32, 4.13 -> 3.21 f64; -O2 3.72 -> 3.33 / 3.58 -> 3.42). rotate
  applying s last, v + s (w c + u x c) with c = u x v, was 5-10% faster (0.48 -> 0.44 f32, 1.02 ->
  0.96 f64) but is not used: for a tiny non-unit q and a subnormal v its second cross product
  underflows to 0 (fuzz/fuzz_rotate: a half turn returned v, not -v), so rotate keeps
  t = s (u x v) first. What remains is the operation count (at -O2, scalar SSE, the loops are
  throughput-bound: rotate and quat_to_mat3 stay ~1.3-1.45x the faster peer there).
  A near-unit shortcut 1/n ~ 2 - n behind a predictable branch was measured and dropped: no faster
  in scalar code (the division overlaps other work; the branch adds compare and jump), slower at -O2
  (to_mat3 f64 3.58 -> 3.93), and the branch stops the caller's loop from vectorising (rotate f32
  0.47 -> 0.52 at -O3 -march=native).
- quat_mul: the same 16 multiplies and 12 adds as GLM. Its vector components are now summed in one
  pattern for x, y, z (a.w b_i + a_i b.w + cross term; same worst case as any order of four
  products, measured <= 1.1 eps per component either way); the old row-by-row order mixed signs and
  operand order per component and GCC 12 made poor float code of it: f32 0.86 -> 0.53 ns at -O3
  -march=native, 2.35 -> 1.43 at -O2 (A/B in one binary), on par with or ahead of GLM; Eigen's
  hand-written SSE product is still faster at -O2. For double GCC emits loops of the same length for
  orient and GLM (4-wide permutes within one element; on page-aligned arrays orient 0.66, GLM 0.70
  ns at -O3 -march=native), so the f64 ratio in the table is this harness's placement of the arrays
  (for the same two loops it moved between 0.7 and 1.7 from one build to the next), not the formula
  or the w-first layout.
- mat3_to_quat: orient computes all four Sarabandi-Thomas magnitudes (each a square root of 1 + d, or
  for d <= 0 of (a^2 + b^2 + c^2) / (3 - d), i.e. with a division) and takes the signs from the largest
  component: measured 1.22 eps worst, unit 0.59 eps, including exactly 180 degrees, which is
  docs/design.md's contract (<= 1.5 eps, unit to 1 eps). GLM and Eigen (Shepperd) compute one square root
  and one division for the largest component only, and miss that contract (1.8-2.3 eps). Four square
  roots (and up to four divisions) against one is the gap. A branch-free scalar version measured
  1.5-2x slower; the batch layer's to_quat is branch-free and vectorises (docs/batch.md).
- from_two_vectors: q = normalize(|h|^2, 2 a x h) with h = a + b, one square root and one
  reciprocal (was two of each; 30% faster, worst residual 1.49 / 1.67 eps instead of 2.08 /
  1.96). What remains is the unit-length check of both inputs, the projection of h that removes their
  length mismatch near antipodal (a branch on the angle, measured cheaper than a select because the
  division is then skipped half the time), and the exact antipodal fallback; GLM's rotation() has
  none of these and turns the rotation by up to pi near antipodal inputs (docs/design.md's accuracy table).
  With FMA (-march=native) a x h is Kahan's difference of products (6 more operations), because
  GCC's contraction of the plain formula left from_two_vectors(a, a) a rotation by ~1e-8 instead
  of the identity (tests/two_vectors_test.cpp, found by running the suite with -march=native).
- to_rotation_vector: w's sign is now a select (the branch mispredicted on random rotations) and the
  angle is atan2 in the first quadrant (atan_first_octant, and pi/2 - a above the diagonal): 2x faster
  than with kernels::atan2 in a scratch A/B run (-O3 -march=native f32 22.9 -> 11.8 ns, f64 39.7 ->
  19.0). GLM's angle is 2 acos(w) with the axis v / sqrt(1 - w^2): one libm call, but it loses half
  the digits near 0 and near pi; orient's is within 2 eps relative everywhere (1.23 / 1.61 eps;
  1.46 in double with kernels::atan2).
- normalize, nlerp: the same arithmetic as GLM's (one reciprocal square root, four products) plus
  a range test that sends a |q|^2 outside the normal range to a rescaling path (huge or tiny q still
  give a unit result, where GLM's gives 0 or inf), and in nlerp the exact sign choice at a . b = 0
  (canonical(b), so that b and -b give the same result): 1.02-1.44 of the faster peer across the
  last two runs (normalize f32 1.08 and 1.44 with unchanged code: this machine's noise). A
  branch-free sign (copysign of a . b) in nlerp measured slower (f32 3.6 -> 4.0 ns).
- Curves, one evaluation (targets at -O2, double: bezier_spline <= 100 ns, squad_spline <= 60,
  cumulative_bspline <= 50; the Curves table above). The B-spline takes its basis from closed forms of
  the recursion per span and its three factors' sincos from a kernel with one fixed reduction step. The key splines store
  their fixed-end slerps per segment (two sinc polynomials each instead of a slerp), but an
  evaluation still has three (Bezier: de Casteljau's levels 2 and 3) or one (squad: the outer
  slerp) slerps between points that move with t. One contract-accurate scalar slerp takes 40-45 ns
  in double at -O2 (the slerp row; slerp_fast, the polynomial one, about the same), so three are
  above the Bezier target before anything else is counted, and squad's one plus its two arcs are
  at the squad target. What would change that: a scalar double slerp well under 25 ns (no formula
  here reaches it at 2.5 eps), or evaluating the curves of a skeleton together, batch::evaluate,
  which is the answer for that case (the batch columns of the Curves table). That is >= 4x the scalar
  loop with -O3 -march=native for the key splines, but at -O2 -mavx2 -mfma only Bezier float reaches
  it (Bezier double 3.5-3.8x, squad 3.1-3.8x), and the B-spline, whose scalar evaluate is already
  ~330 instructions, stays at 1.4-2.4x: gathering each curve's span data into lanes costs about as
  much as evaluating it. What would change that: curves stored together in a layout made for the
  batch (span data per segment, curve after curve), so that the joints of a clip, which share their
  key times, load contiguous lanes without a per-curve gather.
- clang: the same loops vectorise for double, but clang keeps quat<float> / vec3<float> values as
  pairs of <2 x float> (the x86-64 calling convention's split) after inlining, which its loop
  vectoriser does not widen; float loops stay scalar there. The worst case was the scalar float
  slerp, whose branch-free body then ran scalar at 3.3x the faster peer's time (66 ns per element
  against clang's GLM loop at 21, clang 14 -O3 -march=native spot check); float slerp under clang
  now takes the scalar path (detail::slerp_uses_branch_free), 1.5x. Double slerp is 0.44 there,
  and the batch layer's structure-of-arrays loops vectorise with clang in both types (docs/batch.md).
"""


# Second closing section: the A/B measurements behind design choices in the headers (whose comments
# state the contract and point here). Kept by hand; not regenerated.
HISTORY_TEXT = """## Design changes, measured before and after

Each change below was measured A/B (the same benchmark, old and new code, in one run or one binary;
g++ 12, the shared 2-core EPYC VM, CPU time, ns per element; ratio = orient / the faster of GLM and
Eigen). The header comments say what the code does and why; the numbers that justified it are here.

- from_euler on orient::kernels' sincos instead of libm, no branch on the data (-O3 -march=native):
  float 10.3 -> 2.3 ns (ratio 0.63 -> 0.15), double 32.7 -> 4.2 ns (0.97 -> 0.13).
- to_euler branch-free (detail::euler_core, kernels::atan2; intrinsic xyz / zyx, -O3 -march=native):
  float 62 -> 6.3 ns (0.64 -> 0.07), double 58 -> 8.0 ns (0.72 -> 0.10).
- to_rotation_vector with the sign of w as a select and detail::atan2_first_quadrant instead of
  kernels::atan2 (-O3 -march=native, scratch A/B): float 22.9 -> 11.8, double 39.7 -> 19.0; double
  accuracy 1.46 -> 1.61 eps worst (docs/accuracy.md), within its 2-eps bound.
- slerp, the branch-free body with AVX and the scalar short path without (before: one body with
  libm): -O3 -march=native float 62 -> 8.6 (3.17 -> 0.45), double 75 -> 10.2 (2.29 -> 0.31); -O2
  float 63.4 -> 35.7 (3.49 -> 1.92), double 89.8 -> 44.9 (2.78 -> 1.36); Eigen, the faster peer,
  18.6 / 33.0 ns. Moving the rare cases (slerp_branch_free, slerp_long_arc) out of line, with the
  float sign test of slerp_shortest_scalar: -O2 ratio float 2.14 -> 1.92, double 1.48 -> 1.36.
- batch slerp's one-sincos formula (detail::slerp_lanes) and the 32-bit quadrant index, against the
  scalar slerp's three sinc (-O3 -march=native, AVX-512): double 6.6 -> 4.5, float 2.6 -> 2.1.
- quat_mul's one summation pattern for x, y, z (the row-by-row order before): orient_bench f32
  0.86 -> 0.53 at -O3 -march=native, 2.35 -> 1.43 at -O2; page-aligned arrays (8 placements of the
  output, median) f32 0.33 -> 0.30 and f64 0.72 -> 0.66 at -O3 -march=native, f32 2.42 -> 1.41 at
  -O2, f64 at -O2 unchanged (2.4).
- to_mat3 with the 2 of s folded into the products: f32 3.90 -> 2.97, f64 4.13 -> 3.21 at -O3
  -march=native, 3.72 -> 3.33 and 3.58 -> 3.42 at -O2.
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build_dir")
    ap.add_argument("--min-time", default="0.2")
    ap.add_argument("--repetitions", default="5")
    ap.add_argument("--clang", default=None, help="a build directory of the same benchmarks built with clang++")
    args = ap.parse_args()
    results_by_flags = {}
    context = None
    settings = (("orient_bench", "-O2"), ("orient_bench_avx2", "-O2 -mavx2 -mfma"), ("orient_bench_native", "-O3 -march=native"))
    builds = [("", args.build_dir)] + ([("clang++ ", args.clang)] if args.clang else [])
    for prefix, build_dir in builds:
        for binary, flags in settings:
            path = os.path.join(build_dir, "bench", binary)
            if not os.path.exists(path):
                sys.exit(f"missing {path}: build the targets " + ", ".join(b for b, _ in settings) + " first")
            context, results_by_flags[prefix + flags] = run(path, args.min_time, args.repetitions)
    png = os.path.join(ROOT, "docs", "performance.png")
    have_chart = chart({f: without_batch(r) for f, r in results_by_flags.items()}, png)
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    lines = [
        "# orient performance",
        "",
        "Generated by `tools/perf/render_performance.py` from one run each of `orient_bench` (-O2),",
        "`orient_bench_avx2` (-O2 -mavx2 -mfma) and `orient_bench_native` (-O3 -march=native)"
        + (", built by g++ and by clang++ (the settings named clang++)," if args.clang else "")
        + " (Google Benchmark, median of "
        f"{args.repetitions} repetitions, arrays of 4096 seeded inputs); not typed by hand.",
        "Times are ns per element; the ratio is orient divided by the faster of the peers measured in the",
        "same run (GLM 0.9.9.8, Eigen 3.4, or libm for the math kernels): below 1 means orient is faster.",
        "The machine is shared and noisy: trust the ratios more than the absolute times.",
        "",
        f"- date: {now}",
        f"- machine: {cpu_name()}, {os.cpu_count()} cores; load average at start "
        f"{context.get('load_avg', ['?'])[0] if context else '?'}",
        f"- compiler: {compiler_version()}" + (f"; clang++: {compiler_version('clang++')}" if args.clang else ""),
        "",
    ]
    if have_chart:
        lines += ["![ns per operation](performance.png)", ""]
    lines += ["## All settings", "", "orient / the faster peer, per setting (the tables below have the times; bold: orient slower).", "",
              summary(results_by_flags), ""]
    for flags, results in results_by_flags.items():
        lines += [f"## {flags}", "", table(without_batch(results)), ""]
    lines += batch_section(results_by_flags)
    lines += curves_section(results_by_flags)
    include_cost = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "perf", "include_cost.py")],
                                  check=True, capture_output=True, text=True).stdout.strip()
    lines += ["## Include cost", "",
              "Compile time of one translation unit that includes orient/orient.hpp and calls slerp and a product, against",
              "the same with GLM's quaternion headers (tools/perf/include_cost.py, medians of 7 interleaved runs):", "",
              include_cost, ""]
    lines += [GAPS_TEXT, HISTORY_TEXT]
    with open(os.path.join(ROOT, "docs", "performance.md"), "w") as f:
        f.write("\n".join(lines))
    print("wrote docs/performance.md" + (" and docs/performance.png" if have_chart else ""))


if __name__ == "__main__":
    main()
