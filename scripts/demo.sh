#!/usr/bin/env bash
# Installs what is missing, builds Release into build/, and runs the main job.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

install_missing_packages
configure_and_build
OUT_DIR="$ROOT/out/demo"
mkdir -p "$OUT_DIR"
step "running the headless smoke run of the frame graph with the example tool"
"$BUILD_DIR/bin/spatial-sketch" smoke --frames 240 \
  --dump-frame-graph "$OUT_DIR/frame_graph.dot" \
  --timings "$OUT_DIR/timings.json"
echo "wrote $OUT_DIR/frame_graph.dot and $OUT_DIR/timings.json"

step "replaying generated Clean Up drags (input, registration, gestures)"
"$BUILD_DIR/bin/spatial-sketch" gesture-generate --out "$OUT_DIR/drags" --users 1 --per-class 1 --seed 7
for trace in "$OUT_DIR"/drags/*.csv; do
  "$BUILD_DIR/bin/spatial-sketch" replay "$trace" --fast | sed -n '2p'
done

step "calibrating a simulated magnetic tracker (the paper's Table 1 and better methods)"
"$BUILD_DIR/bin/spatial-calib" simulate --out "$OUT_DIR/calib" --seed 1 >/dev/null
"$BUILD_DIR/bin/spatial-calib" table --eye "$OUT_DIR/calib/eye.csv" --pen "$OUT_DIR/calib/pen.csv" "$OUT_DIR/calib/test.csv"

step "building a design document from commands, then exporting it (IGES 5.3, OBJ, glTF)"
rm -f "$OUT_DIR/demo.ssk" "$OUT_DIR/demo.ssk.journal"
"$BUILD_DIR/bin/spatial-sketch" edit "$OUT_DIR/demo.ssk" --commands "$ROOT/assets/sessions/demo_commands.json"
"$BUILD_DIR/bin/spatial-sketch" info "$OUT_DIR/demo.ssk"
for format in iges obj gltf; do
  "$BUILD_DIR/bin/spatial-sketch" export "$OUT_DIR/demo.ssk" --format "$format" --out "$OUT_DIR/demo.$format"
done

step "drawing the document in stereo with the Vulkan renderer (offscreen PNGs)"
"$BUILD_DIR/bin/spatial-sketch" render "$OUT_DIR/demo.ssk" --out "$OUT_DIR/demo_side_by_side.png" \
  --stereo side-by-side --size 1280x480 --screen 600x450 --head 700,0,60
"$BUILD_DIR/bin/spatial-sketch" render "$OUT_DIR/demo.ssk" --out "$OUT_DIR/demo_anaglyph_zebra.png" \
  --stereo anaglyph --size 640x480 --screen 600x450 --head 700,0,60 --zebra
if [ -n "${DISPLAY:-}" ]; then
  step "showing it in a window (close the window to finish)"
  "$BUILD_DIR/bin/spatial-sketch" render "$OUT_DIR/demo.ssk" --window --stereo side-by-side --size 1280x480 \
    --screen 600x450 --head 700,0,60 || echo "(no window: see the message above; the PNGs are written)"
fi
