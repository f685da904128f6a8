#!/usr/bin/env bash
# End-to-end: `replay --guide` with OBJ files the import refuses (an index
# past the vertices through an int overflow, a non-number coordinate) exits
# non-zero naming the file and line; a guide of one 200,000-vertex face and one
# of a 50,000-vertex concave face import (issue 19, items 14 and 16).
# Usage: guide_import_test.sh SPATIAL_SKETCH SOURCE_DIR WORK_DIR
set -u
sketch="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
python3 "$src/scripts/make_held_stroke_trace.py" 20 "$work/short.csv" || fail "could not write the trace"

printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 1431655767\n' >"$work/overflow.obj"
printf 'v 0 0 0\nv a b c\nv 1 1 0\nf 1 2 3\n' >"$work/letters.obj"
for bad in overflow:5 letters:2; do
  name=${bad%%:*}; line=${bad##*:}
  "$sketch" replay "$work/short.csv" --fast --guide "$work/$name.obj" >"$work/$name.txt" 2>&1; code=$?
  [ "$code" -ne 0 ] || fail "replay --guide $name.obj exited 0: $(cat "$work/$name.txt")"
  grep -q "$name.obj, line $line" "$work/$name.txt" || fail "replay --guide $name.obj: no line $line named: $(cat "$work/$name.txt")"
done

python3 - "$work" <<'PY'
import math, sys
work = sys.argv[1]
with open(work + "/circle.obj", "w") as f:
    n = 200000
    for i in range(n):
        a = 2 * math.pi * i / n
        f.write("v %.6f %.6f 0\n" % (100 * math.cos(a), 100 * math.sin(a)))
    f.write("f " + " ".join(str(i + 1) for i in range(n)) + "\n")
with open(work + "/star.obj", "w") as f:
    n = 50000
    for i in range(n):
        a = 2 * math.pi * i / n
        r = 100 if i % 2 else 90
        f.write("v %.6f 0 %.6f\n" % (r * math.cos(a), r * math.sin(a)))
    f.write("f " + " ".join(str(i + 1) for i in range(n)) + "\n")
PY
for big in circle star; do
  if ! "$sketch" replay "$work/short.csv" --fast --guide "$work/$big.obj" --out "$work/$big" --size 64x32 \
      >"$work/$big.txt" 2>&1; then
    fail "replay --guide $big.obj: $(tail -5 "$work/$big.txt")"
    continue
  fi
  "$sketch" info "$work/$big/document.ssk" >"$work/${big}_info.txt" 2>&1 || fail "info $big: $(cat "$work/${big}_info.txt")"
  grep -q "guide" "$work/${big}_info.txt" || fail "the $big guide is not in the document: $(cat "$work/${big}_info.txt")"
done

if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "guide import: all checks passed"
