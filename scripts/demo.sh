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
