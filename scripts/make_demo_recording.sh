#!/usr/bin/env bash
# Makes the demo recording and its calibration:
#   assets/sessions/demo_car.csv  the session as a magnetic tracker reports it
#                                 (raw frame, 120 Hz, the field's distortion and noise)
#   assets/calib/                 tracker.json (A), screen.json (B), eyes.json, depth.json (C),
#                                 fitted by spatial-calib from the rig's calibration measurements
#                                 (kept in assets/calib/measurements/)
# The session itself is scripts/make_demo_story.py (screen frame); the rig is
# calib/simulated_rig.h. Deterministic: the same files every time.
# Usage: scripts/make_demo_recording.sh   (builds first if needed)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

if [ ! -x "$BUILD_DIR/bin/spatial-calib" ]; then
  install_missing_packages
  configure_and_build
fi
CALIB="$BUILD_DIR/bin/spatial-calib"
OUT_CALIB="$ROOT/assets/calib"
MEAS="$OUT_CALIB/measurements"
mkdir -p "$MEAS" "$ROOT/assets/sessions"
story="$(mktemp --suffix=.csv)"
trap 'rm -f "$story"' EXIT

step "the session, as performed (screen frame)"
python3 "$ROOT/scripts/make_demo_story.py" "$story"
step "as the simulated magnetic tracker reports it, with the rig's calibration measurements"
"$CALIB" simulate-session "$story" --out "$ROOT/assets/sessions/demo_car.csv" --measurements "$MEAS" --seed 11 \
  --spikes 6
step "calibrating: A (tracker), B (screen), eye model, C (depth)"
"$CALIB" fit --eye "$MEAS/eye.csv" --pen "$MEAS/pen.csv" --method best --out "$OUT_CALIB/tracker.json" | sed -n 1p
"$CALIB" screen "$MEAS/grid.csv" --out "$OUT_CALIB/screen.json" | sed -n 1p
"$CALIB" eyes "$MEAS/left_marks.csv" "$MEAS/right_marks.csv" --ipd 63 \
  --calibration "$OUT_CALIB/tracker.json" --screen "$OUT_CALIB/screen.json" --out "$OUT_CALIB/eyes.json" | sed -n 1p
"$CALIB" depth "$MEAS/depth.csv" --out "$OUT_CALIB/depth.json" | sed -n 1p
rm -f "$OUT_CALIB"/*.json.bak*  # spatial-calib keeps backups of what it overwrites; the repository has git
echo "wrote assets/sessions/demo_car.csv and assets/calib/{tracker,screen,eyes,depth}.json"
