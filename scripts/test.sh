#!/usr/bin/env bash
# Installs what is missing, builds Release into build/, and runs every test through ctest.
# Extra arguments go to ctest (e.g. scripts/test.sh -L unit).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

install_missing_packages
configure_and_build
step "running tests (ctest)"
cd "$BUILD_DIR"
ctest --output-on-failure --timeout 600 -j "$(nproc)" "$@"
