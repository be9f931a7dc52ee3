"""The Python module's round trip against the C++ pipeline, in the same run.

    PYTHONPATH=build/python /usr/bin/python3 benchmark/python_roundtrip.py [--gcparam build/examples/gcparam]
        [--faces 1000000] [--runs 3]

Builds a torus of about --faces triangles with NumPy, writes it as an OFF
file for gcparam, then alternates, --runs times each: gcparam FILE --report,
whose map of the first form is the same work as the module's, and
global_conformal.conformal_map(V, F, coefficients=[1]) from the arrays in to
the per-corner UV array out. gcparam's time is its timings_ms.total
(validation to the last map; the file's reading and the report's writing
left out) less timings_ms.branched_map, the refinement at the zeros that the
module's conformal_map does not make; the module's is the wall clock in
Python, with the arrays' checks, the soup's validation, the mesh's
construction and the copies out, and the zeros and the non-uniformity that
gcparam computes too. Prints the best of each and their ratio.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import global_conformal as gc


def torus(faces, R=1.0, r=0.4):
    """A torus of 2 * n * m triangles, n around the axis and m around the tube (n = 2 m)."""
    m = max(3, int(round(np.sqrt(faces / 4))))
    n = 2 * m
    u = np.repeat(np.arange(n), m) * (2 * np.pi / n)
    v = np.tile(np.arange(m), n) * (2 * np.pi / m)
    V = np.column_stack([(R + r * np.cos(v)) * np.cos(u), (R + r * np.cos(v)) * np.sin(u), r * np.sin(v)])
    i, j = np.meshgrid(np.arange(n), np.arange(m), indexing="ij")
    a = i * m + j
    b = ((i + 1) % n) * m + j
    c = ((i + 1) % n) * m + (j + 1) % m
    d = i * m + (j + 1) % m
    F = np.vstack([np.column_stack([a.ravel(), b.ravel(), c.ravel()]),
                   np.column_stack([a.ravel(), c.ravel(), d.ravel()])]).astype(np.int64)
    return V, F


def write_off(path, V, F):
    with open(path, "w") as out:
        out.write(f"OFF\n{len(V)} {len(F)} 0\n")
        np.savetxt(out, V, fmt="%.17g")
        np.savetxt(out, np.column_stack([np.full(len(F), 3), F]), fmt="%d")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--gcparam", default=os.path.join("build", "examples", "gcparam"))
    parser.add_argument("--faces", type=int, default=1_000_000)
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()

    V, F = torus(args.faces)
    print(f"torus: {len(V)} vertices, {len(F)} faces; solver default (CHOLMOD: {gc.has_cholmod})")
    with tempfile.TemporaryDirectory() as folder:
        mesh = os.path.join(folder, "torus.off")
        report = os.path.join(folder, "report.json")
        write_off(mesh, V, F)
        cpp, python, cpp_stages, python_stages = [], [], None, None
        for _ in range(args.runs):
            subprocess.run([args.gcparam, mesh, "--report", report], check=True, stdout=subprocess.DEVNULL)
            with open(report) as file:
                timings = json.load(file)["timings_ms"]
            cpp.append(timings["total"] - timings["branched_map"])
            if cpp[-1] == min(cpp):
                cpp_stages = timings
            start = time.perf_counter()
            result = gc.conformal_map(V, F, coefficients=[1])
            python.append(1000 * (time.perf_counter() - start))
            if python[-1] == min(python):
                python_stages = result["timings"]
        assert result["uv"].shape == (len(F), 3, 2)
    print(f"gcparam timings_ms.total - branched_map, best of {args.runs}: {min(cpp):.0f} ms (all: {', '.join(f'{t:.0f}' for t in cpp)})")
    print(f"Python conformal_map, arrays in to arrays out, best of {args.runs}: {min(python):.0f} ms "
          f"(all: {', '.join(f'{t:.0f}' for t in python)})")
    # The stages of the same C++ pipeline, as each measured them (the topology runs beside the factorization).
    stages = ("validation", "topology", "assembly", "factorization", "solves", "periods")
    print("  gcparam stages: " + ", ".join(f"{s} {cpp_stages[s]:.0f}" for s in stages + ("integration",)))
    print("  module stages:  " + ", ".join(f"{s} {python_stages[s + '_ms']:.0f}" for s in stages) +
          f"; before them, the input (array checks, soup validation, mesh) {python_stages['input_ms']:.0f}")
    print(f"ratio Python / C++: {min(python) / min(cpp):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
