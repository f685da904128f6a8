# Shared set-up for scripts/demo.sh and scripts/test.sh: sourced, not run.
# Every step announces itself; a failing step stops the script and is named.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
BUILD_TYPE="${BUILD_TYPE:-Release}"
CURRENT_STEP="start"

step() {
  CURRENT_STEP="$1"
  echo "==> $1"
}

on_error() {
  local rc=$?
  echo "" >&2
  echo "FAILED at step: ${CURRENT_STEP} (exit code ${rc})" >&2
  exit "$rc"
}
trap on_error ERR

# The Debian 12 packages the project builds, runs and tests with. Checked with
# dpkg -s so that a warm machine spends seconds here, not minutes.
PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  mesa-vulkan-drivers libvulkan-dev vulkan-tools vulkan-validationlayers
  glslang-tools glslang-dev spirv-tools
  libglfw3-dev libglm-dev libosd-dev libhidapi-dev libstb-dev
  nlohmann-json3-dev libcli11-dev libeigen3-dev libtinygltf-dev libsqlite3-dev sqlite3
  libgtest-dev libgmock-dev libbenchmark-dev
  libocct-modeling-data-dev libocct-modeling-algorithms-dev libocct-data-exchange-dev libocct-visualization-dev
  libocct-ocaf-dev libtbb-dev
  xvfb xauth xdotool python3
  clang-14 libfuzzer-14-dev
)

install_missing_packages() {
  step "checking Debian packages"
  local missing=()
  local p
  for p in "${PACKAGES[@]}"; do
    dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
  done
  if [ "${#missing[@]}" -eq 0 ]; then
    echo "    all ${#PACKAGES[@]} packages present"
    return 0
  fi
  step "installing missing packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "Missing packages and not root: run as root, or install them: apt-get install ${missing[*]}" >&2
    return 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
}

configure_and_build() {
  step "configuring ${BUILD_TYPE} build in ${BUILD_DIR}"
  cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE="$BUILD_TYPE" "$@"
  step "building"
  cmake --build "$BUILD_DIR" --parallel "$(nproc)"
}
