#!/usr/bin/env bash
# The main job: installs what is missing, builds Release into build/, then
# replays the demo recording (assets/sessions/demo_car.csv: a designer's
# session as the magnetic tracker reported it, with its calibration in
# assets/calib/) headless into out/demo/, and with a display opens the result
# in the interactive application (desktop mode: the mouse is the pen).
#   out/demo/document.ssk   the design document (with its whole undo history)
#   out/demo/model.igs      the NURBS curves and surfaces for CAD (IGES 5.3)
#   out/demo/final.png      the last frame, side-by-side stereo
#   out/demo/three_quarter.png, zebra.png   the result from the front, and with reflection lines
#   out/demo/frame_*.png    every 1200th frame (10 s)
#   out/demo/summary.json   counts, per-system times, input-to-frame latency
# SPATIAL_DEMO_HEADLESS=1 skips the window even with a display; SPATIAL_DEMO_LIVE=1
# first plays the recording live in a window (the session as the wall showed it).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

install_missing_packages
configure_and_build
SKETCH="$BUILD_DIR/bin/spatial-sketch"
OUT_DIR="$ROOT/out/demo"
rm -rf "$OUT_DIR"
mkdir -p "$OUT_DIR"

step "replaying the demo recording headless (input, registration, every tool, the renderer)"
"$SKETCH" replay "$ROOT/assets/sessions/demo_car.csv" --fast --calib "$ROOT/assets/calib" --out "$OUT_DIR" \
  --stereo side-by-side --size 1920x720 --frames-every 1200 | grep -v "^  drag"
"$SKETCH" info "$OUT_DIR/document.ssk"

step "drawing the result framed: front three-quarter, front, and three-quarter with reflection lines"
"$SKETCH" render "$OUT_DIR/document.ssk" --out "$OUT_DIR/three_quarter.png" --stereo mono --size 1280x720 \
  --screen 1000x562 --view three-quarter 2>/dev/null
"$SKETCH" render "$OUT_DIR/document.ssk" --out "$OUT_DIR/front.png" --stereo mono --size 1280x720 \
  --screen 1000x562 --view front 2>/dev/null
"$SKETCH" render "$OUT_DIR/document.ssk" --out "$OUT_DIR/zebra.png" --stereo mono --size 1280x720 \
  --screen 1000x562 --view three-quarter --zebra 2>/dev/null

step "exporting for CAD and the web (OBJ, glTF; the IGES is written by the replay)"
for format in obj gltf; do
  "$SKETCH" export "$OUT_DIR/document.ssk" --format "$format" --out "$OUT_DIR/model.$format"
done

echo ""
echo "wrote in $OUT_DIR:"
(cd "$OUT_DIR" && ls -1 | grep -v '^frame_' | sed 's/^/  /' && echo "  frame_*.png ($(ls frame_*.png | wc -l) frames)")

if [ -n "${DISPLAY:-}" ] && [ -z "${SPATIAL_DEMO_HEADLESS:-}" ]; then
  if [ -n "${SPATIAL_DEMO_LIVE:-}" ]; then
    step "playing the recording live in the window, as the wall showed it (side-by-side; Esc quits)"
    rm -f "$OUT_DIR/live.ssk" "$OUT_DIR/live.ssk.journal"
    "$SKETCH" run --tracker "replay:$ROOT/assets/sessions/demo_car.csv" --calib "$ROOT/assets/calib" \
      --stereo side-by-side --size 1600x600 --screen-mm 1000x750 --open "$OUT_DIR/live.ssk" \
      || echo "(the window could not open: see the message above; the files are written)"
  fi
  step "opening the demo document in the application (desktop mode: the mouse is the pen; Esc quits)"
  cp "$OUT_DIR/document.ssk" "$OUT_DIR/my_sketch.ssk"
  "$SKETCH" run --open "$OUT_DIR/my_sketch.ssk" --size 1280x720 \
    || echo "(the window could not open: see the message above; the files are written)"
fi
