#!/usr/bin/env python3
"""Merges Google Benchmark JSON (ours) with peer JSON into results.json and prints a table.

Used by scripts/run-bench.sh (which documents the conventions); stdlib only.

  combine_results.py --out results.json --ours a.json b.json --peers p.json \
                     --target 'edt-*:ratio>=1.0' --target 'error-criterion-1e5:seconds<=0.1'

results.json is a JSON list, one object per benchmark:
  benchmark, ours_seconds (median), peer, peer_seconds, ratio (peer/ours, null without a
  peer), target, met (null without a target), machine {uname, cpu, logical_cpus}, date,
  plus "ours_<counter>" for each Google Benchmark counter and every extra field of the
  peer's object (e.g. agree, accuracy).
"""
import argparse
import datetime
import fnmatch
import json
import os
import platform
import statistics
import sys

UNIT_SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
STANDARD_KEYS = {
    "name", "family_index", "per_family_instance_index", "run_name", "run_type",
    "repetitions", "repetition_index", "threads", "iterations", "real_time", "cpu_time",
    "time_unit", "aggregate_name", "aggregate_unit", "label", "error_occurred",
    "error_message", "big_o", "rms", "complexity_n",
}
PEER_KEYS = {"benchmark", "peer", "peer_seconds"}


def family(name):
    """Benchmark names are family names; strip Google Benchmark's /real_time etc."""
    return name.split("/", 1)[0]


def read_ours(paths):
    """{benchmark: (median seconds, counters)}, in first-seen order."""
    runs, aggregates, order = {}, {}, []
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        for b in data.get("benchmarks", []):
            if b.get("error_occurred"):
                print(f"combine: {path}: {b['name']}: {b.get('error_message')}", file=sys.stderr)
                continue
            name = family(b.get("run_name", b["name"]))
            if name not in order:
                order.append(name)
            counters = {k: v for k, v in b.items() if k not in STANDARD_KEYS}
            seconds = b["real_time"] * UNIT_SECONDS[b.get("time_unit", "ns")]
            if b.get("run_type") == "aggregate":
                if b.get("aggregate_name") == "median":
                    aggregates[name] = (seconds, counters)
            else:
                runs.setdefault(name, []).append((seconds, counters))
    ours = {}
    for name in order:
        if name in aggregates:
            ours[name] = aggregates[name]
        elif name in runs:
            ours[name] = (statistics.median(s for s, _ in runs[name]), runs[name][-1][1])
    return ours


def read_peers(paths):
    peers = {}
    for path in paths:
        with open(path) as f:
            text = f.read()
        if not text.strip():
            print(f"combine: {path}: empty peer output", file=sys.stderr)
            continue
        for entry in json.loads(text):
            peers[entry["benchmark"]] = entry
    return peers


def parse_target(spec):
    pattern, _, rule = spec.partition(":")
    for op in (">=", "<="):
        if op in rule:
            key, value = rule.split(op)
            if key not in ("ratio", "seconds"):
                break
            return pattern, key, op, float(value)
    raise SystemExit(f"combine: bad --target {spec!r}: want PATTERN:ratio>=X or PATTERN:seconds<=X")


def evaluate(entry, targets):
    for pattern, key, op, value in targets:
        if fnmatch.fnmatchcase(entry["benchmark"], pattern):
            actual = entry["ratio"] if key == "ratio" else entry["ours_seconds"]
            text = f"{key} {op} {value:g}"
            if actual is None:
                return text, None
            return text, actual >= value if op == ">=" else actual <= value
    return None, None


def machine():
    cpu = platform.processor() or "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    uname = " ".join(part for part in platform.uname() if part)
    return {"uname": uname, "cpu": cpu, "logical_cpus": os.cpu_count()}


def combine(ours, peers, targets):
    info, date = machine(), datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    names = list(ours) + [n for n in peers if n not in ours]
    entries = []
    for name in names:
        seconds, counters = ours.get(name, (None, {}))
        peer = peers.get(name, {})
        peer_seconds = peer.get("peer_seconds")
        entry = {
            "benchmark": name,
            "ours_seconds": seconds,
            "peer": peer.get("peer"),
            "peer_seconds": peer_seconds,
            "ratio": peer_seconds / seconds if seconds and peer_seconds is not None else None,
        }
        entry["target"], entry["met"] = evaluate(entry, targets)
        entry["machine"], entry["date"] = info, date
        entry.update({f"ours_{k}": v for k, v in counters.items()})
        entry.update({k: v for k, v in peer.items() if k not in PEER_KEYS})
        entries.append(entry)
    return entries


def human(seconds):
    if seconds is None:
        return "-"
    return f"{seconds * 1e3:.3f} ms" if seconds < 1 else f"{seconds:.3f} s"


def print_table(entries):
    header = ("benchmark", "ours (median)", "peer (median)", "ratio", "target", "met")
    rows = []
    for e in entries:
        met = {True: "met", False: "NOT MET", None: "-"}[e["met"]]
        if e.get("agree") is False:
            met += " (RESULTS DISAGREE)"
        ratio = f"{e['ratio']:.2f}" if e["ratio"] is not None else "-"
        rows.append((e["benchmark"], human(e["ours_seconds"]), human(e["peer_seconds"]), ratio,
                     e["target"] or "-", met))
    widths = [max(len(r[i]) for r in rows + [header]) for i in range(len(header))]
    for row in [header, tuple("-" * w for w in widths)] + rows:
        print("  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--ours", nargs="*", default=[])
    parser.add_argument("--peers", nargs="*", default=[])
    parser.add_argument("--target", action="append", default=[])
    args = parser.parse_args()
    entries = combine(read_ours(args.ours), read_peers(args.peers),
                      [parse_target(t) for t in args.target])
    tmp = f"{args.out}.tmp.{os.getpid()}"
    with open(tmp, "w") as f:
        json.dump(entries, f, indent=2)
        f.write("\n")
    os.replace(tmp, args.out)
    print_table(entries)
    print(f"\nwrote {args.out}")


if __name__ == "__main__":
    main()
