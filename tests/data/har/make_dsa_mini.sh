#!/usr/bin/env bash
# Regenerates the tiny synthetic fixtures dsa-mini.tar.xz and dsa-mini.zip used by
# tests/har/dataset_test.cpp: activities a01, a19 x subjects p1, p8 x segment s60, each
# file 125 rows x 45 columns. Cell (row r, column c), both 0-based:
#   column 0:  (a*100 + p) + r/1000            (a, p 1-based: the file's label)
#   column c:  (-1)^c * (c + r/1000)           (odd columns negative)
#   column 44: 44 + r/1000 in exponent form    ("4.40050e+01")
# The zip keeps the UCI zip's top-level data/ folder; the tar.xz has none.
set -euo pipefail
cd "$(dirname "$0")"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for a in 1 19; do
  for p in 1 8; do
    dir=$(printf '%s/data/a%02d/p%d' "$work" "$a" "$p")
    mkdir -p "$dir"
    awk -v label=$((a * 100 + p)) 'BEGIN {
      for (r = 0; r < 125; ++r) {
        line = sprintf("%d.%03d", label, r)
        for (c = 1; c < 44; ++c) line = line sprintf(",%s%d.%03d", (c % 2) ? "-" : "", c, r)
        print line sprintf(",%.5e", 44 + r / 1000)
      }
    }' > "$dir/s60.txt"
  done
done
find "$work/data" -exec touch -d '2022-04-08 00:00:00Z' {} +
tar -C "$work/data" --sort=name --owner=0 --group=0 --numeric-owner --mode='a+rX,u+w,go-w' \
    --mtime='2022-04-08 00:00:00Z' --format=gnu -cf - a01 a19 | xz -9e -T1 > dsa-mini.tar.xz
rm -f dsa-mini.zip
(cd "$work" && find data | LC_ALL=C sort | TZ=UTC zip -q -X -9 "$OLDPWD/dsa-mini.zip" -@)
