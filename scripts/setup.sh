#!/usr/bin/env bash
# Installs the Debian 12 packages the workbench needs that are missing, then configures and
# builds one CMake preset. Idempotent: when nothing is missing and the build is current it only
# checks and returns in seconds.
#   scripts/setup.sh [--preset release|debug|asan] [--no-build]
# Uses sudo for apt-get when not run as root.
set -euo pipefail
cd "$(dirname "$0")/.."

preset=release
build=1
while [ $# -gt 0 ]; do
  case $1 in
    --preset) preset=${2:?--preset needs a value}; shift 2 ;;
    --no-build) build=0; shift ;;
    *) echo "setup.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

# Build tools, libraries, and what the tests and the headless run need.
packages=(
  cmake ninja-build g++ ccache pkg-config clang-format
  libeigen3-dev
  qt6-base-dev qt6-svg-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libgl-dev
  libqcustomplot-dev libqcustomplot2.1-qt6
  qt6-serialbus-dev qt6-serialport-dev
  python3-pymodbus python3-serial-asyncio python3-scipy socat libmodbus-dev
  libqt6sql6-sqlite libmatio-dev poppler-utils
  xvfb xauth qt6-translations-l10n fonts-noto-cjk
  nodejs
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_=""
  [ "$(id -u)" -ne 0 ] && sudo_=sudo
  echo "setup.sh: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  if ! $sudo_ apt-get install -y -q --no-install-recommends "${missing[@]}"; then
    $sudo_ apt-get update -q
    $sudo_ apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
fi

# npm: Debian's package beside Debian's nodejs; a nodejs that brings its own (NodeSource's) has it.
if ! command -v npm > /dev/null; then
  sudo_=""
  [ "$(id -u)" -ne 0 ] && sudo_=sudo
  echo "setup.sh: installing npm"
  DEBIAN_FRONTEND=noninteractive $sudo_ apt-get install -y -q --no-install-recommends npm
fi
[ "$build" -eq 1 ] || exit 0
if [ ! -f "build/$preset/CMakeCache.txt" ]; then
  cmake --preset "$preset"
fi
cmake --build --preset "$preset" -j "$(nproc)"
