#!/usr/bin/python3
"""Peer of bench/edt_benchmark.cpp: scipy.ndimage.distance_transform_edt on the same grids.

Reads $ISENSE_BENCH_INPUTS/edt.json and the raw grids it lists (written by edt_benchmark),
times scipy single-threaded (median of --repeats runs after one warm-up), and checks that
scipy's distances equal ours ($ISENSE_BENCH_OUTPUTS/<name>.sqdist.i32, written by
edt_benchmark). Prints the peer JSON of scripts/run-bench.sh on stdout:
  [{"benchmark", "peer", "peer_seconds", "agree", "mismatched_cells", "max_abs_diff"}]
A disagreement is reported on stderr and makes the exit status 2 (the JSON is still
printed). Run with Debian's /usr/bin/python3, which has numpy and scipy.
"""
import argparse
import json
import os
import statistics
import sys
import time

import numpy as np
import scipy
import scipy.ndimage


def time_edt(free, repeats):
    scipy.ndimage.distance_transform_edt(free)  # warm-up: allocator, caches
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        scipy.ndimage.distance_transform_edt(free)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def compare(name, dist, outputs):
    """Exact check: scipy returns sqrt of an exact integer sum, so dist² rounds back to it."""
    path = os.path.join(outputs, name + ".sqdist.i32") if outputs else None
    if not path or not os.path.exists(path):
        print(f"edt_scipy: {name}: no output of ours to compare ({path})", file=sys.stderr)
        return None, None, None
    ours_sq = np.fromfile(path, dtype="<i4").astype(np.int64)
    if ours_sq.size != dist.size:
        return False, int(dist.size), None
    ours_sq = ours_sq.reshape(dist.shape)
    scipy_sq = np.rint(dist * dist).astype(np.int64)
    mismatched = int(np.count_nonzero(ours_sq != scipy_sq))
    max_abs_diff = float(np.max(np.abs(np.sqrt(ours_sq) - dist)))
    return mismatched == 0 and max_abs_diff == 0.0, mismatched, max_abs_diff


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--inputs", default=os.environ.get("ISENSE_BENCH_INPUTS"))
    parser.add_argument("--outputs", default=os.environ.get("ISENSE_BENCH_OUTPUTS"))
    parser.add_argument("--repeats", type=int, default=int(os.environ.get("ISENSE_BENCH_REPETITIONS", "5")))
    args = parser.parse_args()
    if not args.inputs:
        sys.exit("edt_scipy: set ISENSE_BENCH_INPUTS or pass --inputs (run edt_benchmark first)")
    with open(os.path.join(args.inputs, "edt.json")) as f:
        manifest = json.load(f)

    results, failed = [], False
    for grid in manifest:
        name, rows, cols = grid["benchmark"], grid["rows"], grid["cols"]
        cells = np.fromfile(os.path.join(args.inputs, grid["file"]), dtype=np.uint8)
        if cells.size != rows * cols:
            sys.exit(f"edt_scipy: {grid['file']}: {cells.size} bytes, expected {rows * cols}")
        # scipy measures the distance of every non-zero cell to the nearest zero cell,
        # so its input is the free space (our features are its zeros).
        free = cells.reshape(rows, cols) == 0
        seconds = time_edt(free, args.repeats)
        agree, mismatched, max_abs_diff = compare(name, scipy.ndimage.distance_transform_edt(free),
                                                  args.outputs)
        if agree is False:
            failed = True
            print(f"edt_scipy: *** MISMATCH *** {name}: {mismatched} cells differ from scipy, "
                  f"max |Δd| = {max_abs_diff}", file=sys.stderr)
        results.append({"benchmark": name,
                        "peer": f"scipy.ndimage.distance_transform_edt (scipy {scipy.__version__})",
                        "peer_seconds": seconds, "agree": agree,
                        "mismatched_cells": mismatched, "max_abs_diff": max_abs_diff})
    json.dump(results, sys.stdout, indent=2)
    print()
    return 2 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
