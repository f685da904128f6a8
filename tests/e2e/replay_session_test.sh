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
python3 - "$work/out_fast/document.ssk" "$work/again/document.ssk" <<'PY' || fail "two replays of one trace differ"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["document"] == b["document"], "documents differ"
PY

# Bad arguments are named.
"$sketch" replay "$work/session.csv" --out "$work/bad" --size huge >"$work/bad.txt" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "size 'huge'" "$work/bad.txt" || fail "bad --size: $code $(cat "$work/bad.txt")"
"$sketch" replay "$work/missing.csv" --out "$work/bad" >"$work/bad.txt" 2>&1; code=$?
[ "$code" -eq 1 ] && grep -q "missing.csv" "$work/bad.txt" || fail "missing trace: $code $(cat "$work/bad.txt")"

if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "replay session: all checks passed"
