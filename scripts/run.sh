#!/usr/bin/env bash
# Installs what is missing, builds the release preset and starts the workbench on the built-in
# simulated air motor. Extra arguments go to airmotor-workbench.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --preset release
app=build/release/app/airmotor-workbench
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ] && [ -z "${QT_QPA_PLATFORM:-}" ]; then
  cat >&2 <<MSG
airmotor-workbench is built ($app), but this machine has no display (DISPLAY and WAYLAND_DISPLAY
are not set). Run it in a virtual X display instead:
  xvfb-run -a -s '-screen 0 1600x1000x24' $app
or from a desktop session: $app
MSG
  exit 1
fi
exec "$app" "$@"
