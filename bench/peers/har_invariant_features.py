#!/usr/bin/env python3
"""numpy/scipy reference of the "isense-invariant-v1" features (src/har/invariant_features.cpp).

The two exploration scripts the set was designed with (part 1: 1,765 features; part 2:
930 features on gravity-projected signals) as one function, invariant_features(R) with R of shape
(N, 125, 45) -> (N, 2695). The computations are copied verbatim; only the file I/O is
new. The C++ test compares against tests/har/data/invariant_reference.csv, written by

    /usr/bin/python3 bench/peers/har_invariant_features.py \
        data/daily-sports-activities/dsa-subset.tar.xz a01/p1/s01.txt ... \
        > tests/har/data/invariant_reference.csv

SOURCE is a .tar/.tar.xz archive (members aNN/pK/sMM.txt, an optional top-level "data/"
prefix is accepted) or a directory; each MEMBER is a comma-separated 125 x 45 segment file.
Output: one CSV row per member, "member,f_0,...,f_2694" with %.17g values. --float32
rounds the inputs to float32 first (as the lead's raw.npy did).
"""
import argparse
import io
import os
import sys
import tarfile

import numpy as np
from scipy.stats import kurtosis, skew


def _inv(R):
    """Part 1 (features [0, 1765)), as designed (names dropped)."""
    N = R.shape[0]; F = []
    def add(v): F.append(v.reshape(N, -1))
    U = R.reshape(N, 125, 5, 3, 3)  # unit, sensor(acc,gyro,mag), axis
    acc = U[:, :, :, 0, :]; gyr = U[:, :, :, 1, :]; mag = U[:, :, :, 2, :]
    am = np.linalg.norm(acc, axis=-1); gm = np.linalg.norm(gyr, axis=-1); mm = np.linalg.norm(mag, axis=-1)  # N,125,5
    sig = np.concatenate([am, gm], axis=2)  # N,125,10
    def stats(x):  # x N,T,C
        add(x.mean(1)); add(np.log(x.std(1) + 1e-6)); add(x.min(1)); add(x.max(1))
        q = np.percentile(x, [10, 25, 50, 75, 90], axis=1); add(np.moveaxis(q, 0, 1))
        add(skew(x, axis=1)); add(np.log(kurtosis(x, axis=1) + 3.0 + 1e-6))
    stats(sig)
    stats(R)
    def spec(x):
        x = x - x.mean(1, keepdims=True)
        P = np.abs(np.fft.rfft(x * np.hanning(125)[None, :, None], axis=1))**2  # N,63,C
        f = np.fft.rfftfreq(125, 1 / 25)
        edges = [0.1, 0.6, 1.1, 1.6, 2.1, 3.1, 4.1, 6.1, 9.1, 12.6]
        B = np.stack([P[:, (f >= edges[i]) & (f < edges[i + 1])].sum(1) for i in range(len(edges) - 1)], 1)
        tot = B.sum(1, keepdims=True) + 1e-9
        add(np.log(B + 1e-9)); add(B / tot)
        k = np.argmax(P[:, 1:], axis=1) + 1; add(f[k])
        p = P[:, 1:] / (P[:, 1:].sum(1, keepdims=True) + 1e-12); add(-(p * np.log(p + 1e-12)).sum(1))
    spec(sig)
    spec(R[:, :, [i for i in range(45) if (i % 9) < 6]])
    x = sig - sig.mean(1, keepdims=True); v = (x * x).sum(1) + 1e-9
    ac = np.stack([(x[:, :125 - l] * x[:, l:]).sum(1) / v for l in range(2, 51, 2)], 1); add(ac)
    g = acc.mean(1); g = g / np.linalg.norm(g, axis=-1, keepdims=True); add(g)
    mmean = mag.mean(1); add((mmean * g).sum(-1) / (np.linalg.norm(mmean, axis=-1) + 1e-9))
    md = mag / (np.linalg.norm(mag, axis=-1, keepdims=True) + 1e-9); add(np.log(md.std(1).sum(-1) + 1e-6))
    z = (sig - sig.mean(1, keepdims=True)) / (sig.std(1, keepdims=True) + 1e-9)
    C = np.einsum('ntc,ntd->ncd', z, z) / 125; iu = np.triu_indices(10, 1); add(C[:, iu[0], iu[1]])
    for S in (acc, gyr):
        zz = (S - S.mean(1, keepdims=True)) / (S.std(1, keepdims=True) + 1e-9)
        add(np.stack([(zz[..., 0] * zz[..., 1]).mean(1), (zz[..., 0] * zz[..., 2]).mean(1),
                      (zz[..., 1] * zz[..., 2]).mean(1)], 2))
    add(np.log(np.abs(np.diff(sig, axis=1)).mean(1) + 1e-6))
    return np.concatenate(F, 1)


def _inv2(R):
    """Part 2 (features [1765, 2695)), as designed."""
    N = R.shape[0]
    U = R.reshape(N, 125, 5, 3, 3); acc = U[:, :, :, 0, :]; gyr = U[:, :, :, 1, :]; mag = U[:, :, :, 2, :]
    g = acc.mean(1); g = g / np.linalg.norm(g, axis=-1, keepdims=True)  # N,5,3
    av = np.einsum('ntuk,nuk->ntu', acc, g); ah = np.linalg.norm(acc - av[..., None] * g[:, None], axis=-1)
    wv = np.einsum('ntuk,nuk->ntu', gyr, g); wh = np.linalg.norm(gyr - wv[..., None] * g[:, None], axis=-1)
    mm = np.linalg.norm(mag, axis=-1); mv = np.einsum('ntuk,nuk->ntu', mag, g)
    sig = np.concatenate([av, ah, wv, wh, mm, mv], 2)  # N,125,30
    F = []
    def add(v): F.append(v.reshape(N, -1))
    x = sig
    add(x.mean(1)); add(np.log(x.std(1) + 1e-6)); add(x.min(1)); add(x.max(1))
    add(np.moveaxis(np.percentile(x, [10, 25, 50, 75, 90], axis=1), 0, 1)); add(skew(x, axis=1))
    add(np.log(kurtosis(x, axis=1) + 3 + 1e-6))
    xc = x - x.mean(1, keepdims=True)
    P = np.abs(np.fft.rfft(xc * np.hanning(125)[None, :, None], axis=1))**2; f = np.fft.rfftfreq(125, 1 / 25)
    edges = [0.1, 0.6, 1.1, 1.6, 2.1, 3.1, 4.1, 6.1, 9.1, 12.6]
    B = np.stack([P[:, (f >= edges[i]) & (f < edges[i + 1])].sum(1) for i in range(9)], 1)
    add(np.log(B + 1e-9)); add(B / (B.sum(1, keepdims=True) + 1e-9))
    z = xc / (x.std(1, keepdims=True) + 1e-9)
    iu = np.triu_indices(5, 1)
    for blk in range(6):
        zz = z[:, :, blk * 5:(blk + 1) * 5]; C = np.einsum('ntc,ntd->ncd', zz, zz) / 125; add(C[:, iu[0], iu[1]])
    return np.concatenate(F, 1)


def invariant_features(R):
    """(N, 125, 45) float64 segments -> (N, 2695) features, [inv.py | inv2.py]."""
    R = np.asarray(R, dtype=np.float64)
    if R.ndim != 3 or R.shape[1:] != (125, 45):
        raise ValueError(f"segments must have shape (N, 125, 45), got {R.shape}")
    F = np.hstack([_inv(R), _inv2(R)])
    assert F.shape[1] == 2695
    return F


def read_members(source, members):
    """The segments `members` of an archive or directory, as an (N, 125, 45) array."""
    out = []
    if os.path.isdir(source):
        for m in members:
            out.append(np.loadtxt(os.path.join(source, m), delimiter=","))
    else:
        with tarfile.open(source) as t:
            names = {n[5:] if n.startswith("data/") else n: n for n in t.getnames()}
            for m in members:
                if m not in names:
                    sys.exit(f"{source}: no member {m}")
                out.append(np.loadtxt(io.BytesIO(t.extractfile(names[m]).read()), delimiter=","))
    for m, seg in zip(members, out):
        if seg.shape != (125, 45):
            sys.exit(f"{m}: expected 125 x 45, got {seg.shape}")
    return np.stack(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("source")
    ap.add_argument("members", nargs="+")
    ap.add_argument("--float32", action="store_true", help="round inputs to float32 first")
    args = ap.parse_args()
    R = read_members(args.source, args.members)
    if args.float32:
        R = R.astype(np.float32).astype(np.float64)
    F = invariant_features(R)
    for m, row in zip(args.members, F):
        sys.stdout.write(m + "," + ",".join("%.17g" % v for v in row) + "\n")


if __name__ == "__main__":
    main()
