#!/usr/bin/env bash
# End-to-end checks of spatial-calib: simulate -> fit -> eval/table, screen,
# depth, eyes, and clear messages with exit code 1 for bad input.
# Usage: calib_cli_test.sh SPATIAL_CALIB WORK_DIR
set -u
calib="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
run() {  # run WANT_EXIT DESCRIPTION -- command...
  local want="$1" what="$2"; shift 3
  "$@" >"$work/out.txt" 2>"$work/err.txt"
  local got=$?
  [ "$got" -eq "$want" ] || fail "$what: exit $got, expected $want: $(head -c 400 "$work/err.txt")"
}

d="$work/sim"
run 0 "simulate" -- "$calib" simulate --out "$d" --seed 3
for f in eye.csv pen.csv test.csv grid.csv depth.csv truth.json; do [ -s "$d/$f" ] || fail "simulate did not write $f"; done
[ "$(wc -l <"$d/eye.csv")" -eq 61 ] || fail "eye.csv should hold 60 points"
[ "$(wc -l <"$d/pen.csv")" -eq 91 ] || fail "pen.csv should hold 90 points"

for method in paper poly rbf best; do
  run 0 "fit --method $method" -- "$calib" fit --eye "$d/eye.csv" --pen "$d/pen.csv" --method $method --out "$work/$method.json"
  run 0 "eval $method" -- "$calib" eval "$work/$method.json" "$d/test.csv" --json
  num='[0-9.e+-]+'
  grep -Eq "^\{\"eye\":\{\"n\":100,\"mean\":$num,\"rms\":$num,\"max\":$num\},\"pen\":\{\"n\":100,\"mean\":$num,\"rms\":$num,\"max\":$num\},\"all\":\{\"n\":200,\"mean\":$num,\"rms\":$num,\"max\":$num\}\}\$" "$work/out.txt" ||
    fail "eval --json output for $method: $(cat "$work/out.txt")"
done
run 0 "eval (text)" -- "$calib" eval "$work/best.json" "$d/test.csv"
grep -q "^pen " "$work/out.txt" || fail "eval text output lacks the pen row"
run 0 "fit with --s and --t" -- "$calib" fit --eye "$d/eye.csv" --pen "$d/pen.csv" --method paper --s 200 --t 150 --out "$work/st.json"
grep -q '"s": 200' "$work/st.json" || fail "--s not recorded in the calibration"

run 0 "table" -- "$calib" table --eye "$d/eye.csv" --pen "$d/pen.csv" "$d/test.csv"
for row in "A1 only" "A2 only" "mixed A (paper)" "best:"; do grep -q "$row" "$work/out.txt" || fail "table lacks the row '$row'"; done
grep -q "near eye" "$work/out.txt" || fail "table lacks the column headings"

run 0 "screen" -- "$calib" screen "$d/grid.csv" --out "$work/screen.json"
grep -q '"optical_to_screen"' "$work/screen.json" || fail "screen JSON lacks the matrix"
grep -q "residual rms" "$work/out.txt" || fail "screen does not report residuals"
run 0 "depth" -- "$calib" depth "$d/depth.csv" --out "$work/depth.json"
grep -q '"left_eye_offset_mm"' "$work/depth.json" && grep -q '"right_eye_offset_mm"' "$work/depth.json" &&
  grep -q '"screen_offset_mm"' "$work/depth.json" || fail "depth JSON keys: $(cat "$work/depth.json")"

# Bad input: a message naming the problem, exit 1, nothing written.
printf 'mx,my,mz,ox,oy\n1,2,3,4,5\n' >"$work/nocol.csv"
run 1 "missing column" -- "$calib" fit --eye "$work/nocol.csv" --pen "$d/pen.csv" --out "$work/x.json"
grep -q "no column 'oz'" "$work/err.txt" || fail "missing column message: $(cat "$work/err.txt")"
[ ! -e "$work/x.json" ] || fail "a failed fit wrote its output"
{ head -1 "$d/eye.csv"; sed -n '2,10p' "$d/eye.csv"; echo "1,2,nan,4,5,6"; } >"$work/nan.csv"
run 1 "NaN value" -- "$calib" fit --eye "$work/nan.csv" --pen "$d/pen.csv" --out "$work/x.json"
grep -q "nan.csv:11: column 'mz' is not a finite number" "$work/err.txt" || fail "NaN message: $(cat "$work/err.txt")"
{ echo "mx,my,mz,ox,oy,oz"; for k in 1 2 3 4 5 6 7 8; do echo "$((k*10)),$((k*k)),0,$k,$k,0"; done; } >"$work/flat.csv"
run 1 "coplanar points" -- "$calib" fit --eye "$work/flat.csv" --pen "$d/pen.csv" --method paper --out "$work/x.json"
grep -q "coplanar" "$work/err.txt" || fail "coplanar message: $(cat "$work/err.txt")"
{ head -4 "$d/eye.csv"; } >"$work/few.csv"
run 1 "too few points" -- "$calib" fit --eye "$work/few.csv" --pen "$d/pen.csv" --method paper --out "$work/x.json"
grep -q "3 points, at least 4" "$work/err.txt" || fail "too-few message: $(cat "$work/err.txt")"
{ head -3 "$d/eye.csv"; sed -n '2p' "$d/eye.csv"; sed -n '4,30p' "$d/eye.csv"; } >"$work/dup.csv"
run 1 "duplicate points" -- "$calib" fit --eye "$work/dup.csv" --pen "$d/pen.csv" --method paper --out "$work/x.json"
grep -q "same magnetic reading" "$work/err.txt" || fail "duplicate message: $(cat "$work/err.txt")"
run 2 "unknown method" -- "$calib" fit --eye "$d/eye.csv" --pen "$d/pen.csv" --method magic --out "$work/x.json"
run 1 "eval of a non-calibration file" -- "$calib" eval "$d/truth.json" "$d/test.csv"
grep -q "not a calibration file" "$work/err.txt" || fail "eval bad file message: $(cat "$work/err.txt")"
printf 'region,mx,my,mz,ox,oy,oz\nhead,1,2,3,4,5,6\n' >"$work/badregion.csv"
run 1 "bad region" -- "$calib" eval "$work/best.json" "$work/badregion.csv"
grep -q "region must be 'eye' or 'pen', got 'head'" "$work/err.txt" || fail "bad region message: $(cat "$work/err.txt")"

# Out-of-range measurements: refused with the file, line, column and value;
# nothing written (issue 19: one row of 1e308 wrote a screen.json of nulls).
{ head -5 "$d/grid.csv"; echo "3,2,1e308,0,0"; sed -n '6,$p' "$d/grid.csv"; } >"$work/huge_grid.csv"
run 1 "screen with a 1e308 row" -- "$calib" screen "$work/huge_grid.csv" --out "$work/huge_screen.json"
grep -q "huge_grid.csv:6: column 'ox' is 1e+308, outside -100000..100000" "$work/err.txt" ||
  fail "1e308 grid row message: $(cat "$work/err.txt")"
[ ! -e "$work/huge_screen.json" ] || fail "screen wrote a calibration from a 1e308 row: $(head -c 300 "$work/huge_screen.json")"
{ head -3 "$d/eye.csv"; echo "1e308,0,0,1,2,3"; sed -n '4,$p' "$d/eye.csv"; } >"$work/huge_eye.csv"
run 1 "fit with a 1e308 point" -- "$calib" fit --eye "$work/huge_eye.csv" --pen "$d/pen.csv" --out "$work/x.json"
grep -q "huge_eye.csv:4: column 'mx' is 1e+308" "$work/err.txt" || fail "1e308 point message: $(cat "$work/err.txt")"
[ ! -e "$work/x.json" ] || fail "fit wrote a calibration from a 1e308 point"
# What spatial-calib writes never holds null (NaN/inf).
for f in "$work"/paper.json "$work"/poly.json "$work"/rbf.json "$work"/best.json "$work"/screen.json "$work"/depth.json; do
  ! grep -q "null" "$f" || fail "$f holds null"
done

# Broken calibration files: refused when loaded, naming the file, the field and the value.
sed 's/"scale": [0-9.e+-]*/"scale": -1/' "$work/rbf.json" >"$work/neg_scale.json"
run 1 "eval of an RBF with scale -1" -- "$calib" eval "$work/neg_scale.json" "$d/test.csv"
grep -q "neg_scale.json': tracker correction: field 'correction.scale' is -1; expected 0.001..100000 mm" "$work/err.txt" ||
  fail "scale -1 message: $(cat "$work/err.txt")"
printf '{"optical_to_screen":[[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,1]]}\n' >"$work/zero_screen.json"
printf 'hx,hy,hz,hqw,hqx,hqy,hqz,px,py,pz\n0,0,0,1,0,0,0,20,-30,0\n' >"$work/marks.csv"
run 1 "eyes with an all-zero screen matrix" -- "$calib" eyes "$work/marks.csv" "$work/marks.csv" --ipd 63 \
  --screen "$work/zero_screen.json" --out "$work/x.json"
grep -q "zero_screen.json': screen registration: field 'optical_to_screen' is not rigid" "$work/err.txt" ||
  fail "zero screen message: $(cat "$work/err.txt")"

if [ "$failures" -ne 0 ]; then echo "$failures check(s) failed"; exit 1; fi
echo "spatial-calib: all checks passed"
