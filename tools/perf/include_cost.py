#!/usr/bin/env python3
"""Include cost: how long a translation unit takes to compile when it includes orient/orient.hpp
and calls slerp and a product, against the same TU written with GLM's quaternion headers, with g++
and clang++ at -O2 (-c) and -fsyntax-only. Medians of N interleaved runs; a measurement, not a
test. usage: tools/perf/include_cost.py [N]   (default 7)"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SOURCES = {
    "orient": "#include <orient/orient.hpp>\n"
              "orient::quat<float> f(orient::quat<float> a, orient::quat<float> b) { return orient::slerp(a, b, 0.5f) * a; }\n",
    "glm": "#define GLM_ENABLE_EXPERIMENTAL\n#include <glm/gtc/quaternion.hpp>\n#include <glm/gtx/quaternion.hpp>\n"
           "glm::quat f(glm::quat a, glm::quat b) { return glm::slerp(a, b, 0.5f) * a; }\n",
}


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 7
    with tempfile.TemporaryDirectory() as d:
        for name, text in SOURCES.items():
            with open(os.path.join(d, name + ".cpp"), "w") as f:
                f.write(text)
        print("| compiler | mode | orient s | GLM s | orient / GLM |\n|---|---|---|---|---|")
        for cxx in ("g++", "clang++"):
            for mode in (["-O2", "-c", "-o", os.devnull], ["-O2", "-fsyntax-only"]):
                times = {k: [] for k in SOURCES}
                for _ in range(n):
                    for name in SOURCES:
                        cmd = [cxx, "-std=c++17", "-I", os.path.join(ROOT, "include"), *mode, os.path.join(d, name + ".cpp")]
                        start = time.perf_counter()
                        subprocess.run(cmd, check=True)
                        times[name].append(time.perf_counter() - start)
                o, g = statistics.median(times["orient"]), statistics.median(times["glm"])
                label = "-O2 -c" if "-c" in mode else "-fsyntax-only"
                print(f"| {cxx} | {label} | {o:.3f} | {g:.3f} | {o / g:.2f} |")


if __name__ == "__main__":
    main()
