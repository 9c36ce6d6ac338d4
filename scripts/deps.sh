#!/usr/bin/env bash
# Installs the Debian packages stepfis needs to build, run and test.
# Sourced by scripts/run and scripts/test. As root it uses apt-get; otherwise
# sudo when available; otherwise it prints the exact command and stops.
set -euo pipefail

STEPFIS_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libnlopt-cxx-dev libnlopt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libfuzzylite-dev
  libhdf5-dev
  qt6-base-dev qt6-charts-dev qt6-datavisualization-dev qt6-declarative-dev
  libqt6opengl6-dev qt6-qpa-plugins libgl1-mesa-dri libglx-mesa0 xvfb xauth fonts-dejavu-core
  octave octave-fuzzy-logic-toolkit
  gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm
)

stepfis_missing_packages() {
  local missing=()
  for p in "${STEPFIS_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  echo "${missing[@]:-}"
}

stepfis_install_deps() {
  local missing
  missing=$(stepfis_missing_packages)
  [ -z "$missing" ] && return 0
  echo "stepfis: installing missing Debian packages: $missing" >&2
  local cmd="apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $missing"
  if [ "$(id -u)" -eq 0 ]; then
    bash -c "$cmd"
  elif command -v sudo >/dev/null 2>&1; then
    sudo bash -c "$cmd"
  else
    echo "stepfis: cannot install packages (not root, no sudo). Run as root:" >&2
    echo "  $cmd" >&2
    exit 1
  fi
}

stepfis_configure_and_build() {
  local root
  root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  cmake --preset release -S "$root" >/dev/null
  cmake --build --preset release -j "$(nproc)"
}
