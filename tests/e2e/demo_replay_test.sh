#!/usr/bin/env bash
# End-to-end: the demo recording (assets/sessions/demo_car.csv: raw magnetic
# tracker readings, 120 Hz, with 6 glitches) replayed headless with its calibration
# (assets/calib) at reduced resolution, as scripts/demo.sh does. Checks what
# the designer made (scripts/make_demo_story.py): the counts by kind, mirror
# twins about the car's centre plane, the copy / delete / undo / undo / redo
# branch, the dragged control point, feature points where the story clicked
# them (so the calibration works), the IGES read back by OpenCASCADE, the
# images and the summary.
# Usage: demo_replay_test.sh SPATIAL_SKETCH IGES_SUMMARY SOURCE_DIR WORK_DIR
set -u
sketch="$1"; iges_summary="$2"; src="$3"; work="$4"
rm -rf "$work"; mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
out="$work/demo"
if ! "$sketch" replay "$src/assets/sessions/demo_car.csv" --fast --calib "$src/assets/calib" --out "$out" \
    --size 480x180 --stereo side-by-side --frames-every 2000 >"$work/replay.txt" 2>&1; then
  echo "FAIL: the demo replay: $(cat "$work/replay.txt")"; exit 1
fi
for f in document.ssk model.igs final.png summary.json frame_00000.png frame_06000.png; do
  [ -s "$out/$f" ] || fail "the replay wrote no $f"
done
grep -q "6 readings rejected by the guards, pen lost 0 time" "$work/replay.txt" \
  || fail "the recording's 6 tracker glitches should be rejected: $(sed -n 1p "$work/replay.txt")"
grep -q "drag .*: copy" "$work/replay.txt" || fail "no copy gesture: $(grep drag "$work/replay.txt" | tail -5)"
grep -q "drag .*: delete" "$work/replay.txt" || fail "no delete gesture"

# The document is a database: its readable form, for the checks below.
"$sketch" export "$out/document.ssk" --format json --out "$out/document.json" >/dev/null || fail "export --format json"
python3 - "$out" <<'PY' || fail "the demo's document or summary (above)"
import json, math, struct, sys
out = sys.argv[1]
s = json.load(open(out + "/summary.json"))
e = s["entities"]
# The story: 6 lines + the door cut, mirrored (14), the sill rubbed in two on both sides (+2);
# 3 ribbons mirrored; 4 curves + the belt line's copy, mirrored; loft + sweep, mirrored; 6 package guides.
expected = {"stroke": 16, "ribbon": 6, "curve": 10, "surface": 4, "guide": 6, "layer": 1}
assert e == expected, f"entities {e}, expected {expected}"
assert s["commands_refused"] == [], s["commands_refused"]
assert s["frames"] > 8000, s["frames"]
assert 65.0 < s["duration_s"] < 75.0, s["duration_s"]
for k in ("p50", "p95", "p99", "max"):
    assert k in s["input_to_frame_latency_ms"], s
assert any(x["name"] == "registration.correct" or "registration" in x["name"] for x in s["systems"]), s["systems"]

doc = json.load(open(out + "/document.json"))
objects = {o["id"]: o for o in doc["document"]["objects"]}
nodes = {n["id"]: n for n in doc["history"]["nodes"]}
current = doc["history"]["current"]
path = []
while current:
    path.append(nodes[current]["command"])
    current = nodes[current]["parent"]
path.reverse()
# Undo, undo, redo: the delete is kept on a branch; the copy is on the current path.
assert "object.delete" not in path and any(n["command"] == "object.delete" for n in nodes.values()), path
assert "object.copy" in path, path
assert path.count("curve.create") == 4 and "surface.create_loft" in path and "surface.create_sweep" in path, path
assert "surface.move_point" in path and "stroke.erase_part" in path and path.count("ribbon.draw") == 3, path
assert doc["document"]["settings"]["mirror"] is True

# Every curve and surface has a twin mirrored about the centre plane X = -30.
curves = [o for o in objects.values() if o["kind"] == "curve"]
for c in curves:
    twin = objects[c["mirror_twin"]]
    for p, q in zip(c["passage"], twin["passage"]):
        assert abs(p[0] + q[0] + 60.0) < 1e-6 and abs(p[1] - q[1]) < 1e-6 and abs(p[2] - q[2]) < 1e-6, (p, q)
assert all("mirror_twin" in o for o in objects.values() if o["kind"] == "surface")
assert any(o.get("construction") == "edited" for o in objects.values() if o["kind"] == "surface")

# The calibrated tracker puts the feature points where the designer clicked (story: doc mm).
clicked = [(150, -440, -150), (150, -300, -100), (150, -160, -82), (150, -20, 24), (150, 200, 20),
           (150, 340, -55), (150, 430, -70)]
silhouette = [c for c in curves if len(c["passage"]) == 7 and c["passage"][0][0] > 0]
assert len(silhouette) == 1, [len(c["passage"]) for c in curves]
worst = max(math.dist(p, q) for p, q in zip(silhouette[0]["passage"], clicked))
assert worst < 4.0, f"silhouette points off by up to {worst:.1f} mm"
print(f"silhouette feature points within {worst:.2f} mm (document) of the story's clicks")

with open(out + "/final.png", "rb") as f:
    head = f.read(24)
assert head[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">II", head[16:24]) == (480, 180), head
PY

if "$iges_summary" "$out/model.igs" >"$work/iges.txt" 2>&1; then
  grep -qx "bspline_curves 26" "$work/iges.txt" || fail "IGES curves (16 strokes + 10 curves): $(cat "$work/iges.txt")"
  grep -qx "bspline_surfaces 4" "$work/iges.txt" || fail "IGES surfaces: $(cat "$work/iges.txt")"
  grep -qx "shapes 30" "$work/iges.txt" || fail "IGES shapes after transfer: $(cat "$work/iges.txt")"
else
  fail "OpenCASCADE could not read model.igs: $(cat "$work/iges.txt")"
fi

# The same recording gives the same document every time (a virtual clock).
"$sketch" replay "$src/assets/sessions/demo_car.csv" --fast --calib "$src/assets/calib" --out "$work/again" \
  --size 64x32 >/dev/null 2>&1 || fail "the second replay"
"$sketch" export "$work/again/document.ssk" --format json --out "$work/again/document.json" >/dev/null \
  || fail "export --format json (again)"
python3 - "$out/document.json" "$work/again/document.json" <<'PY' || fail "the two replays differ"
import json, sys
a, b = (json.load(open(p))["document"] for p in sys.argv[1:3])
assert a == b
PY

# Without the calibration the raw readings miss the menu and the shoulder: the designer gets nothing done.
"$sketch" replay "$src/assets/sessions/demo_car.csv" --fast --out "$work/raw" --size 64x32 >/dev/null 2>&1 \
  || fail "the uncalibrated replay"
python3 -c "import json,sys; e=json.load(open(sys.argv[1]))['entities']; assert 'curve' not in e, e" \
  "$work/raw/summary.json" || fail "the uncalibrated replay should make no curves"

if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "demo replay: all checks passed"
