#!/usr/bin/python3
"""Peer of pso-rosenbrock-2d, pso-rosenbrock-4d, pso-sphere-4d and (separate entry)
pso-snake-dm: pyswarms.single.GlobalBestPSO against our optim::pso, comparing the
distribution of the best value over seeds (informational: different random streams, so
only distributions compare).

Test functions: the set-up (box, particles, iterations, constants) and our best values for
seeds 1..20 come from ISENSE_BENCH_OUTPUTS/<benchmark>.json (optim_benchmark). PySwarms
runs with numpy.random.seed(seed) per run, seeds 1..20, one process; time per run is the
median over the seeds, of construction (swarm initialisation) plus optimize().

Mapping of our PsoOptions onto PySwarms 1.3 (read from its source):
  * c1 = m1 = 2, c2 = m2 = 2; star topology (global best), synchronous update — as ours.
  * Inertia: oh_strategy={"w": "lin_variation"} with w = 0.9 gives
    w_i = 0.4 + 0.5 (iters − i)/iters at loop i (its end value 0.4 is built in).
  * Iterations: PySwarms' loop evaluates, then moves, so iters = our iterations + 1 gives
    the same evaluations (particles × (iterations + 1)); its last move is never evaluated.
    Its effective inertia thus runs 0.9 → 0.4 + 1/(iterations + 1), not exactly 0.9 → 0.4
    (0.405 at 200 iterations, 0.448 at 20).
  * velocity_clamp = (−width, width), ours |v_d| ≤ 1 × box width; vh_strategy="unmodified".
  * Initial velocity: PySwarms draws U[vmin, vmax); we start at zero, so the peer sets
    optimizer.swarm.velocity to zero before optimize().
  * Boundary: bh_strategy="reflective" mirrors until inside; ours mirrors once (then clamps
    onto the face) and also negates that velocity component — PySwarms leaves the velocity
    as is (its "invert" velocity strategy tests the pre-move position, so it never fires).
  * "Within 1e-3 of the optimum" means best value − optimum value ≤ 1e-3.

Snake (pso-snake-dm, env PSO_SNAKE=0 skips it, PSO_SNAKE_SEEDS=N seeds 1..N, default 5):
the objective E(snake(DM; α, β, γ, κ), laser) of `isense map tune`, box [0, 7.2]^4,
20 particles × 20 iterations (Table 2.3). Inputs made in a temporary directory with
`isense sonar simulate` and `isense sonar process --method dm`. Ours:
`isense --json --seed S --threads 1 map tune --model snake --search pso` (pso.error);
PySwarms calls `isense --json --threads 1 map tune --evaluate PARAMS.csv` once per swarm
iteration (our objective, one thread), so its time includes a process start and the
potential build per iteration. Every call runs under a 4 GiB address-space limit and a
timeout (PSO_SNAKE_TIMEOUT, default 300 s for our run; an evaluation batch gets 5 s + 0.5 s
per row, then each row alone 5 s): a fit that does not finish counts as +inf for PySwarms,
as our objective scores a fit that throws (peer_failed_evaluations counts them; their
timeouts are in peer_seconds). peer_seconds = wall time per PySwarms run;
our_wall_seconds the same for ours (process included), our_seconds its own pso.seconds.
The binary: ISENSE_BIN, else BUILD/apps/isense/isense with BUILD = ISENSE_BENCH_INPUTS/../..

Prints the peer JSON of scripts/run-bench.sh. Exit 0; 3 if a result is not finite or our
CLI fails on the snake PSO.
"""
import json
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

BENCHMARKS = ("pso-rosenbrock-2d", "pso-rosenbrock-4d", "pso-sphere-4d")
SEEDS = range(1, 21)
TOLERANCE = 1e-3
SNAKE_BOX = (0.0, 7.2)
SNAKE_PARTICLES, SNAKE_ITERATIONS = 20, 20  # Table 2.3
MEMORY_LIMIT = 4 << 30
ROW_TIMEOUT = 5.0  # a normal fit takes 0.05–1 s


def rosenbrock(x):
    return np.sum(100.0 * (x[:, 1:] - x[:, :-1] ** 2) ** 2 + (1.0 - x[:, :-1]) ** 2, axis=1)


def make_objective(meta):
    if meta["function"] == "rosenbrock":
        return rosenbrock
    if meta["function"] == "shifted-sphere":
        shift = np.asarray(meta["optimum"], dtype=np.float64)
        return lambda x: np.sum((x - shift) ** 2, axis=1)
    raise SystemExit(f"pso_pyswarms: unknown function {meta['function']!r}")


def run_pyswarms(f, lower, upper, particles, iterations, seed):
    """One GlobalBestPSO run mapped onto our options; returns (best value, point, seconds)."""
    import pyswarms as ps
    lower, upper = np.asarray(lower, dtype=np.float64), np.asarray(upper, dtype=np.float64)
    width = float(np.max(upper - lower))
    np.random.seed(seed)
    start = time.perf_counter()
    opt = ps.single.GlobalBestPSO(
        n_particles=particles, dimensions=lower.size, options={"c1": 2.0, "c2": 2.0, "w": 0.9},
        bounds=(lower, upper), oh_strategy={"w": "lin_variation"}, bh_strategy="reflective",
        velocity_clamp=(-width, width), vh_strategy="unmodified")
    opt.swarm.velocity[:] = 0.0
    cost, pos = opt.optimize(f, iters=iterations + 1, verbose=False)
    return float(cost), [float(v) for v in pos], time.perf_counter() - start


def stats(values, optimum=None):
    v = np.asarray(values, dtype=np.float64)
    s = {"median": float(np.median(v)), "mean": float(np.mean(v)), "min": float(np.min(v)),
         "max": float(np.max(v))}
    if optimum is not None:
        s["within_1e-3"] = float(np.mean(v - optimum <= TOLERANCE))
    return s


def prefixed(prefix, s):
    return {f"{prefix}_{k}": v for k, v in s.items()}


def test_functions(outputs, version):
    entries, ok = [], True
    for name in BENCHMARKS:
        path = os.path.join(outputs, name + ".json")
        if not os.path.exists(path):
            print(f"pso_pyswarms: {path} missing (run optim_benchmark first); {name} skipped",
                  file=sys.stderr)
            continue
        with open(path) as f:
            meta = json.load(f)
        f_obj = make_objective(meta)
        ours = {r["seed"]: r["best_value"] for r in meta["runs"]}
        peer, times = [], []
        run_pyswarms(f_obj, meta["lower"], meta["upper"], meta["particles"], meta["iterations"], 0)
        for seed in SEEDS:
            value, _, seconds = run_pyswarms(f_obj, meta["lower"], meta["upper"], meta["particles"],
                                             meta["iterations"], seed)
            peer.append(value)
            times.append(seconds)
        our_values = [ours[s] for s in SEEDS if s in ours]
        finite = all(math.isfinite(v) for v in peer + our_values)
        ok &= finite and len(our_values) == len(SEEDS)
        entry = {"benchmark": name, "peer": f"PySwarms {version} GlobalBestPSO",
                 "peer_seconds": statistics.median(times), "seeds": len(SEEDS),
                 "particles": meta["particles"], "iterations": meta["iterations"],
                 "box": [meta["lower"][0], meta["upper"][0]], "finite": finite}
        entry.update(prefixed("our_best", stats(our_values, meta["optimum_value"])))
        entry.update(prefixed("peer_best", stats(peer, meta["optimum_value"])))
        entries.append(entry)
    return entries, ok


def limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


def run_cli(args, timeout):
    """(stdout, None) or (None, reason); the child is limited to MEMORY_LIMIT bytes."""
    for attempt in range(5):
        try:
            p = subprocess.run(args, capture_output=True, text=True, timeout=timeout, preexec_fn=limit_memory)
            break
        except subprocess.TimeoutExpired:
            return None, f"timeout after {timeout:g} s"
        except OSError as e:  # e.g. the binary being relinked: retry a few times
            if attempt == 4:
                return None, str(e)
            time.sleep(2)
    if p.returncode != 0:
        return None, f"exit {p.returncode}: {p.stderr.strip()[-200:]}"
    return p.stdout, None


class SnakeObjective:
    """PySwarms objective: one `map tune --evaluate` call per swarm; rows of a failed call
    are retried one at a time, a row that fails again is +inf."""

    def __init__(self, isense, dm, laser, workdir):
        self.base = [isense, "--json", "--threads", "1", "map", "tune", "--model", "snake",
                     "--points", dm, "--reference", laser]
        self.params = os.path.join(workdir, "params.csv")
        self.failed = 0
        self.failures = []

    def evaluate(self, rows, timeout):
        with open(self.params, "w") as f:
            f.write("alpha,beta,gamma,kappa\n")
            for r in rows:
                f.write(",".join(repr(float(v)) for v in r) + "\n")
        out, err = run_cli(self.base + ["--evaluate", self.params], timeout)
        if out is None:
            return None, err
        return [math.inf if v is None else float(v) for v in json.loads(out)["values"]], None

    def __call__(self, x):
        values, err = self.evaluate(x, ROW_TIMEOUT + 0.5 * len(x))
        if values is not None:
            return np.asarray(values)
        values = []
        for row in x:
            v, err = self.evaluate([row], ROW_TIMEOUT)
            if v is None:
                self.failed += 1
                if len(self.failures) < 5:
                    self.failures.append(f"{[round(float(c), 4) for c in row]}: {err}")
            values.append(math.inf if v is None else v[0])
        return np.asarray(values)


def snake(version):
    inputs = os.environ.get("ISENSE_BENCH_INPUTS", "")
    isense = os.environ.get("ISENSE_BIN") or os.path.join(
        os.path.dirname(os.path.dirname(os.path.abspath(inputs))), "apps", "isense", "isense")
    if not os.access(isense, os.X_OK):
        print(f"pso_pyswarms: {isense} not executable; pso-snake-dm skipped", file=sys.stderr)
        return [], True
    seeds = range(1, int(os.environ.get("PSO_SNAKE_SEEDS", "5")) + 1)
    our_timeout = float(os.environ.get("PSO_SNAKE_TIMEOUT", "300"))
    with tempfile.TemporaryDirectory(prefix="pso-snake-") as work:
        echo, laser, dm = (os.path.join(work, n) for n in ("echo.csv", "laser.csv", "dm.csv"))
        for args in ([isense, "sonar", "simulate", "--out", echo, "--laser-out", laser],
                     [isense, "sonar", "process", "--scans", echo, "--method", "dm", "--out", dm]):
            _, err = run_cli(args, 120)
            if err:
                print(f"pso_pyswarms: {' '.join(args)}: {err}", file=sys.stderr)
                return [], False
        ours, our_wall, our_inside, our_error = [], [], [], None
        for seed in seeds:
            start = time.perf_counter()
            out, err = run_cli([isense, "--json", "--seed", str(seed), "--threads", "1", "map", "tune",
                                "--model", "snake", "--points", dm, "--reference", laser,
                                "--search", "pso"], our_timeout)
            if out is None:
                our_error = f"seed {seed}: {err}"
                print(f"pso_pyswarms: *** our snake PSO failed *** {our_error}", file=sys.stderr)
                break  # a failure would repeat: spare the time of the other seeds
            our_wall.append(time.perf_counter() - start)
            j = json.loads(out)["pso"]
            ours.append(j["error"])
            our_inside.append(j["seconds"])
        objective = SnakeObjective(isense, dm, laser, work)
        peer, times = [], []
        lower, upper = np.full(4, SNAKE_BOX[0]), np.full(4, SNAKE_BOX[1])
        for seed in seeds:
            value, _, seconds = run_pyswarms(objective, lower, upper, SNAKE_PARTICLES, SNAKE_ITERATIONS, seed)
            peer.append(value)
            times.append(seconds)
    finite = all(math.isfinite(v) for v in ours + peer)
    entry = {"benchmark": "pso-snake-dm",
             "peer": f"PySwarms {version} GlobalBestPSO (objective: isense map tune --evaluate)",
             "peer_seconds": statistics.median(times), "seeds": len(seeds),
             "particles": SNAKE_PARTICLES, "iterations": SNAKE_ITERATIONS, "box": list(SNAKE_BOX),
             "our_wall_seconds": statistics.median(our_wall) if our_wall else None,
             "our_seconds": statistics.median(our_inside) if our_inside else None,
             "our_failed": our_error, "peer_failed_evaluations": objective.failed,
             "peer_failures": objective.failures, "finite": finite}
    entry.update(prefixed("our_best", stats(ours)) if ours else {})
    entry.update(prefixed("peer_best", stats(peer)))
    return [entry], finite and our_error is None


def main():
    outputs = os.environ.get("ISENSE_BENCH_OUTPUTS")
    if not outputs:
        sys.exit("pso_pyswarms: set ISENSE_BENCH_OUTPUTS (run optim_benchmark first)")
    outputs = os.path.abspath(outputs)
    if "ISENSE_BENCH_INPUTS" in os.environ:
        os.environ["ISENSE_BENCH_INPUTS"] = os.path.abspath(os.environ["ISENSE_BENCH_INPUTS"])
    cwd = os.getcwd()
    # PySwarms' Reporter opens ./report.log whenever an optimizer is made: keep it out of cwd.
    with tempfile.TemporaryDirectory(prefix="pso-pyswarms-") as scratch:
        os.chdir(scratch)
        try:
            import pyswarms
            entries, ok = test_functions(outputs, pyswarms.__version__)
            if os.environ.get("PSO_SNAKE", "1") != "0":
                more, ok_snake = snake(pyswarms.__version__)
                entries += more
                ok &= ok_snake
        finally:
            os.chdir(cwd)
    json.dump(entries, sys.stdout, indent=2)
    print()
    return 0 if ok else 3


if __name__ == "__main__":
    sys.exit(main())
