#!/usr/bin/env bash
# End-to-end: the tools the demo does not use, driven by a replayed trace
# (scripts/make_tools_tour_trace.py) through input, registration and every
# tool, headless; checks the document: layers (made, locked against the
# eraser, hidden, chosen), style, snapping onto a guide, the 3D mouse's move
# and undo, ruled / T-type / Coons surfaces from clicked curves, the handle's
# rotate and scale knobs, restyling the selection, the menu called to the pen.
# Usage: tools_tour_test.sh SPATIAL_SKETCH SOURCE_DIR WORK_DIR
set -u
sketch="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
python3 "$src/scripts/make_tools_tour_trace.py" "$work/tour.csv" || { echo "FAIL: the trace"; exit 1; }
if ! "$sketch" replay "$work/tour.csv" --fast --out "$work/out" --size 320x120 >"$work/replay.txt" 2>&1; then
  echo "FAIL: replay: $(cat "$work/replay.txt")"; exit 1
fi
# The document is a database: its readable form, for the checks below.
"$sketch" export "$work/out/document.ssk" --format json --out "$work/out/document.json" >/dev/null \
  || { echo "FAIL: export --format json"; exit 1; }
python3 - "$work/out" <<'PY' || { echo "FAIL: the tour's document (above)"; exit 1; }
import json, math, sys
out = sys.argv[1]
s = json.load(open(out + "/summary.json"))
assert s["commands_refused"] == [], s["commands_refused"]  # the locked layer was out of the eraser's reach
assert s["entities"] == {"layer": 2, "stroke": 4, "guide": 6, "curve": 9, "surface": 3, "ribbon": 1}, s["entities"]
doc = json.load(open(out + "/document.json"))
objs = doc["document"]["objects"]
layers = {o["name"]: o for o in objs if o["kind"] == "layer"}
assert set(layers) == {"Layer 1", "Layer 2"}, layers
assert layers["Layer 2"]["visible"] is False and layers["Layer 2"]["locked"] is False, layers["Layer 2"]
assert doc["document"]["settings"]["active_layer"] == layers["Layer 1"]["id"]
strokes = [o for o in objs if o["kind"] == "stroke"]
by_z = {round(o["samples"][0][3]): o for o in strokes}  # samples: t, x, y, z, ...
on_2 = by_z[120]
assert on_2["layer"] == layers["Layer 2"]["id"]
ys = [p[2] for p in on_2["samples"]]
assert min(abs(y) for y in ys) < 3.0, "the locked stroke lost its middle"
red = by_z[60]
assert red["layer"] == layers["Layer 1"]["id"] and red["style"]["width_mm"] == 8.0, red["style"]
assert abs(red["style"]["colour"][0] - 0.85) < 1e-6, red["style"]
snapped = by_z[-250]
assert all(abs(p[1] - 150.0) < 1e-6 and abs(p[3] + 250.0) < 1e-6 for p in snapped["samples"]), "not on the ground line"
assert snapped["style"]["width_mm"] == 1.0, snapped["style"]  # picked by the other hand, thinned from the menu
black = by_z[-420]
assert black["style"]["colour"][0] < 0.2 and black["style"]["width_mm"] == 1.0, black["style"]  # 1 MM set the pencil too
# The 3D mouse moved the workspace, and its undo button took the move back (a branch is left).
nodes = doc["history"]["nodes"]
assert any(n["command"] == "workspace.set" for n in nodes)
assert doc["document"]["settings"]["workspace"] == [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0]
constructions = sorted(o["construction"] for o in objs if o["kind"] == "surface")
assert constructions == ["coons", "ruled", "t_type"], constructions
# The handle: the straight curve turned 30 degrees about the viewing axis and made 1.5 times longer.
line = [o for o in objs if o["kind"] == "curve" and len(o["passage"]) == 2][0]
a, b = line["passage"]
length = math.dist(a, b)
angle = math.degrees(math.atan2(b[2] - a[2], b[1] - a[1]))
assert abs(length - 180.0) < 3.0, length
assert abs(angle - 30.0) < 2.0, angle
assert abs(line["style"]["colour"][1] - 0.6) < 1e-6, line["style"]  # GREEN while it was selected
ribbon = [o for o in objs if o["kind"] == "ribbon"][0]
assert max(ribbon["widths_mm"]) > 3 * min(ribbon["widths_mm"]), "the ribbon's width should follow the speed"
print(f"tour: handle length {length:.1f} mm, angle {angle:.1f} deg")
PY
# The session's settings: the ribbon's width mapping, known structures, handedness; bad values named.
if ! "$sketch" replay "$work/tour.csv" --fast --out "$work/set" --size 64x32 --ribbon-width 3,0,3 \
    --guide "$src/assets/guides/hvac_unit.obj" --guide-scale 0.2 --guide-at 150,-100,-150 >"$work/set.txt" 2>&1; then
  echo "FAIL: replay with settings: $(cat "$work/set.txt")"; exit 1
fi
"$sketch" export "$work/set/document.ssk" --format json --out "$work/set/document.json" >/dev/null \
  || { echo "FAIL: export --format json (settings)"; exit 1; }
python3 - "$work/set/document.json" <<'PY' || { echo "FAIL: the settings did not take"; exit 1; }
import json, sys
objs = json.load(open(sys.argv[1]))["document"]["objects"]
ribbon = [o for o in objs if o["kind"] == "ribbon"][0]
assert all(abs(w - 3.0) < 1e-9 for w in ribbon["widths_mm"]), ribbon["widths_mm"][:5]
hvac = [o for o in objs if o["kind"] == "guide" and o.get("name") == "hvac_unit"]
assert len(hvac) == 1 and hvac[0]["shape"] == "mesh", [o.get("name") for o in objs if o["kind"] == "guide"]
xs = [p[0] for p in hvac[0]["points"]]
assert 150 - 0.2 * 130 < min(xs) and max(xs) < 150 + 0.2 * 130, (min(xs), max(xs))  # scaled, placed
PY
"$sketch" replay "$work/tour.csv" --fast --ribbon-width 3,0 >"$work/bad.txt" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "needs 3 numbers" "$work/bad.txt" || { echo "FAIL: bad --ribbon-width: $code $(cat "$work/bad.txt")"; exit 1; }
"$sketch" replay "$work/tour.csv" --fast --guide /nowhere.obj >"$work/bad.txt" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "no such file" "$work/bad.txt" || { echo "FAIL: bad --guide: $code $(cat "$work/bad.txt")"; exit 1; }
# Left-handed, the tour's clicks near the right shoulder are the other hand's side: no Clean Up, no surfaces.
"$sketch" replay "$work/tour.csv" --fast --out "$work/left" --size 64x32 --left-handed >/dev/null 2>&1 \
  || { echo "FAIL: left-handed replay"; exit 1; }
python3 -c "import json,sys; e=json.load(open(sys.argv[1]))['entities']; assert e.get('surface', 0) < 3, e" \
  "$work/left/summary.json" || { echo "FAIL: --left-handed changed nothing"; exit 1; }
echo "tools tour: all checks passed"
