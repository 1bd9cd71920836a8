#!/usr/bin/python3
"""Peer of som-thesis-room: R's kohonen::som (online) fitting a closed chain of the same
number of neurons to the same VT map points from the same initial circle that
mapfit_benchmark wrote (ISENSE_BENCH_INPUTS/som-thesis-room.*), timed inside R around som()
alone (median of ISENSE_BENCH_REPETITIONS runs after one warm-up; the online mode is
single-threaded), and E of Eq. (2.2) of its codebook against the VT points and the laser
points over seeds 1..10, next to ours from ISENSE_BENCH_OUTPUTS/som-thesis-room.json.
Informational: the only check is that every E is finite (exit 3 otherwise).

Mapping (kohonen 3.0 source, supersom.c / neighbourhood-functions.c, against fit_som):
  * Chain: somgrid(N, 1, "rectangular", neighbourhood.fct = "gaussian", toroidal = TRUE):
    unit distance min(|i − j|, N − |i − j|), as ours on a closed chain; rlen = epochs, one
    epoch = as many presentations as points; init = our circle.
  * Kernel: both exp(−d²/2r²) times the learning rate; winner by squared Euclidean distance.
  * Schedules: ours decays per epoch, λ_e = λ0 k_λ^e and σ_e = σ0 k_σ^e (e = 0..E−1);
    kohonen decays linearly per presentation from alpha[1] to alpha[2] and from radius[1]
    to radius[2], and uses r = 0.5 whenever the linear radius is below 1. The closest
    mapping, used here, matches the end points: alpha = (λ0, λ0 k_λ^(E−1)), radius =
    (σ0, σ0 k_σ^(E−1)). It cannot match the shape: with the thesis values (0.03, 0.83,
    2.59, 0.76, 20 epochs) kohonen's mean rate is 0.0154 against our 0.0086, its radius
    stays above 1 for 62 % of the run against our first 4 epochs (20 %), and its final
    r = 0.5 keeps the next neighbour's weight at e^−2 = 0.135 where ours falls to ~0.
  * Presentation order: kohonen draws each input uniformly with replacement (R's RNG,
    set.seed(seed)); ours shuffles all inputs per epoch (mt19937_64). Seeds only index runs.
  * Spacing: kohonen keeps N neurons; ours (the benchmark) inserts/removes neurons to keep
    neighbours 10–16 px apart (Sec. 2.3.2). Ours is reported both ways: "our_*" with the
    constraint (the timed benchmark), "our_fixed_*" without it (enforce_spacing = false).
  * E: symmetric mean nearest-neighbour distance (scipy cKDTree), neurons as points, in VT
    arc-map pixels (px) and world units; ours recomputed the same way from our curves.
Times: peer_seconds = kohonen som() (N = 160 fixed), of which peer_seconds_unit_distances
is its unit.distances(grid) (R code; most of som()'s time on a toroidal chain); ours is the
benchmark (with spacing, including its final E).
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile

import numpy as np
import scipy
from scipy.spatial import cKDTree

NAME = "som-thesis-room"
HERE = os.path.dirname(os.path.abspath(__file__))


def error_criterion(a, b):
    """Eq. (2.2): the symmetric mean nearest-neighbour distance between two point sets."""
    return 0.5 * (cKDTree(b).query(a)[0].mean() + cKDTree(a).query(b)[0].mean())


def read_xy(path):
    return np.fromfile(path, dtype="<f8").reshape(-1, 2)


def read_seconds(path):
    with open(path) as f:
        return [float(line) for line in f if line.strip()]


def summary(prefix, curves, vt, laser, pixel):
    """mean/min/max of E vs the VT and the laser points, px and world, as prefixed fields."""
    out = {}
    for what, ref in (("error", vt), ("error_laser", laser)):
        e = np.array([error_criterion(c, ref) for c in curves])
        for stat in ("mean", "min", "max"):
            v = float(getattr(np, stat)(e))
            out[f"{prefix}_{what}_{stat}"] = v
            out[f"{prefix}_{what}_px_{stat}"] = v / pixel
    out[f"{prefix}_neurons_mean"] = float(np.mean([len(c) for c in curves]))
    return out


def main():
    inputs, outputs = os.environ.get("ISENSE_BENCH_INPUTS"), os.environ.get("ISENSE_BENCH_OUTPUTS")
    if not inputs:
        sys.exit("som_kohonen: set ISENSE_BENCH_INPUTS (run mapfit_benchmark first)")
    reps = int(os.environ.get("ISENSE_BENCH_REPETITIONS", "5"))
    with open(os.path.join(inputs, NAME + ".json")) as f:
        meta = json.load(f)
    vt = read_xy(os.path.join(inputs, meta["points_file"]))
    laser = read_xy(os.path.join(inputs, meta["laser_file"]))
    init = np.asarray(meta["init_circle"], dtype=np.float64)
    pixel, epochs, seeds = meta["pixel"], meta["epochs"], meta["seeds"]
    last = epochs - 1  # index of the last epoch: our λ, σ there are the schedules' ends
    alpha = (meta["lambda0"], meta["lambda0"] * meta["k_lambda"] ** last)
    radius = (meta["sigma0"], meta["sigma0"] * meta["k_sigma"] ** last)

    with tempfile.TemporaryDirectory(prefix="som-kohonen-") as work:
        init_path = os.path.join(work, "init.f64")
        init.astype("<f8").tofile(init_path)
        env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
        subprocess.run(["Rscript", os.path.join(HERE, "som_kohonen.R"), os.path.join(inputs, meta["points_file"]),
                        init_path, str(epochs), repr(alpha[0]), repr(alpha[1]), repr(radius[0]), repr(radius[1]),
                        str(seeds), str(reps), work], check=True, env=env, stdout=sys.stderr)
        times, ud_times = (read_seconds(os.path.join(work, n)) for n in ("seconds.txt", "unit_distances_seconds.txt"))
        with open(os.path.join(work, "version.txt")) as f:
            version = f.read().strip()
        peer_curves = [read_xy(os.path.join(work, f"codes-{s}.f64")) for s in range(1, seeds + 1)]

    result = {"benchmark": NAME, "peer": f"R kohonen {version}, scipy {scipy.__version__} (E)",
              "peer_seconds": statistics.median(times),
              "peer_seconds_unit_distances": statistics.median(ud_times), "seeds": seeds, "epochs": epochs,
              "neurons": int(init.shape[0]), "map_points": int(vt.shape[0]), "laser_points": int(laser.shape[0]),
              "peer_alpha": list(alpha), "peer_radius": list(radius)}
    result.update(summary("peer", peer_curves, vt, laser, pixel))
    path = os.path.join(outputs, NAME + ".json") if outputs else None
    if path and os.path.exists(path):
        with open(path) as f:
            ours = json.load(f)["runs"]
        for prefix, key in (("our", "spacing"), ("our_fixed", "no_spacing")):
            curves = [np.asarray(r["curve"], dtype=np.float64) for r in ours[key]]
            result.update(summary(prefix, curves, vt, laser, pixel))
            # Our own E (core::error_criterion) against the recomputation: same definition.
            result[f"{prefix}_error_selfcheck_max_diff"] = float(max(
                abs(error_criterion(c, vt) - r["error"]) for c, r in zip(curves, ours[key])))
    else:
        print(f"som_kohonen: no output of ours to compare ({path})", file=sys.stderr)
    errors = [v for k, v in result.items() if "_error" in k and isinstance(v, float)]
    result["finite"] = bool(np.all(np.isfinite(errors)))
    json.dump([result], sys.stdout, indent=2)
    print()
    return 0 if result["finite"] else 3


if __name__ == "__main__":
    sys.exit(main())
