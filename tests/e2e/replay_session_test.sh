#!/usr/bin/env bash
# End-to-end: a scripted design session (scripts/make_session_trace.py) as a
# trace, replayed headless through input, registration, the workbench and
# every tool; checks the document, the IGES, the image and the summary.
# Usage: replay_session_test.sh SPATIAL_SKETCH SOURCE_DIR WORK_DIR
set -u
sketch="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
python3 "$src/scripts/make_session_trace.py" "$work/session.csv" || fail "could not write the session trace"

for mode in "--fast" ""; do
  out="$work/out${mode:+_fast}"
  if ! "$sketch" replay "$work/session.csv" $mode --out "$out" --size 320x120 --stereo side-by-side \
      >"$work/replay${mode:+_fast}.txt" 2>&1; then
    fail "replay $mode: $(cat "$work/replay${mode:+_fast}.txt")"
    continue
  fi
  for f in document.ssk model.igs final.png summary.json; do
    [ -s "$out/$f" ] || fail "replay $mode wrote no $f"
  done
  python3 - "$out/summary.json" <<'PY' || fail "replay $mode summary: $(cat "$out/summary.json" | head -20)"
import json, sys
s = json.load(open(sys.argv[1]))
e = s["entities"]
assert e.get("stroke") == 2, e     # the line, rubbed in two
assert e.get("ribbon") == 1, e
assert e.get("curve") == 2, e
assert e.get("surface") == 1, e    # ruled, from the two curves
assert s["commands_executed"] >= 6 and not s["commands_refused"], s
assert s["frames"] > 500, s["frames"]
assert any(x["name"] == "line_sketch.draw" for x in s["systems"])
assert "p95" in s["input_to_frame_latency_ms"]
PY
  grep -q "^     126" "$out/model.igs" || fail "replay $mode: the IGES has no curve entity"
  "$sketch" info "$out/document.ssk" >"$work/info.txt" 2>&1 || fail "the saved document does not load: $(cat "$work/info.txt")"
done
# The same trace gives the same document (a virtual clock).
"$sketch" replay "$work/session.csv" --fast --out "$work/again" --size 320x120 >/dev/null 2>&1
for d in out_fast again; do
  "$sketch" export "$work/$d/document.ssk" --format json --out "$work/$d/document.json" >/dev/null \
    || fail "export --format json $d"
done
python3 - "$work/out_fast/document.json" "$work/again/document.json" <<'PY' || fail "two replays of one trace differ"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["document"] == b["document"], "documents differ"
PY

# --record never replaces the replayed trace: not by its name, a symlink or a hard link.
cp "$work/session.csv" "$work/input.csv"
ln -s "$work/input.csv" "$work/input_link.csv"
ln "$work/input.csv" "$work/input_hard.csv"
for target in "$work/input.csv" "$work/input_link.csv" "$work/input_hard.csv" "$work/../$(basename "$work")/input.csv"; do
  "$sketch" replay "$work/input.csv" --fast --record "$target" >"$work/self.txt" 2>&1; code=$?
  [ "$code" -eq 2 ] && grep -q "is the replayed trace" "$work/self.txt" \
    || fail "--record over the input ($target): exit $code: $(cat "$work/self.txt")"
done
cmp -s "$work/session.csv" "$work/input.csv" || fail "--record over the input changed the input"
# --record writes what the trace delivered, glitches included (the guards drop them later).
printf 't,sensor,x,y,z,qw,qx,qy,qz,buttons\n0,pen,300,0,0,1,0,0,0,0\n0.01,pen,300,1,0,1,0,0,0,0\n0.02,pen,300,5000,0,1,0,0,0,0\n0.03,pen,nan,2,0,1,0,0,0,0\n0.04,pen,300,3,0,1,0,0,0,0\n' \
  >"$work/glitch.csv"
"$sketch" replay "$work/glitch.csv" --fast --record "$work/glitch_rec.csv" >"$work/glitch.txt" 2>&1 \
  || fail "replay of the glitch trace: $(cat "$work/glitch.txt")"
grep -q "2 readings rejected by the guards" "$work/glitch.txt" || fail "glitch replay: $(head -1 "$work/glitch.txt")"
grep -q ",pen,300,5000," "$work/glitch_rec.csv" && grep -q ",pen,nan," "$work/glitch_rec.csv" \
  || fail "the recording dropped the glitches: $(cat "$work/glitch_rec.csv")"
# A long gap is named, and real-time replay skips it instead of running for months.
printf 't,sensor,x,y,z,qw,qx,qy,qz,buttons\n0,pen,300,0,0,1,0,0,0,0\n10000000,pen,300,1,0,1,0,0,0,0\n' >"$work/gap.csv"
timeout 60 "$sketch" replay "$work/gap.csv" >"$work/gap.txt" 2>&1 || fail "real-time replay of a 1e7 s gap: $(cat "$work/gap.txt")"
grep -q "gap.csv line 3: no sample for 1e+07 s (t = 0 s to 10000000 s); real-time replay shortens the gap to 2 s" \
  "$work/gap.txt" || fail "the gap was not reported: $(cat "$work/gap.txt")"
frames=$(sed -n 's/.*: \([0-9]*\) frames (real time).*/\1/p' "$work/gap.txt")
[ -n "$frames" ] && [ "$frames" -lt 400 ] || fail "the shortened gap should take about 2 s (180 frames at 90 Hz): $frames"
"$sketch" replay "$work/gap.csv" --fast >"$work/gap_fast.txt" 2>&1 || fail "fast replay of the gap"
grep -q "no sample for 1e+07 s" "$work/gap_fast.txt" && ! grep -q "shortens" "$work/gap_fast.txt" \
  || fail "--fast should name the gap and keep it: $(cat "$work/gap_fast.txt")"

# Bad arguments are named.
"$sketch" replay "$work/session.csv" --out "$work/bad" --size huge >"$work/bad.txt" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "size 'huge'" "$work/bad.txt" || fail "bad --size: $code $(cat "$work/bad.txt")"
"$sketch" replay "$work/missing.csv" --out "$work/bad" >"$work/bad.txt" 2>&1; code=$?
[ "$code" -eq 1 ] && grep -q "missing.csv" "$work/bad.txt" || fail "missing trace: $code $(cat "$work/bad.txt")"

if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "replay session: all checks passed"
