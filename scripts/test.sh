#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks the formatting, builds what is needed and runs every test: the release build (C++,
# command line, Python, installed package), the AddressSanitizer + UndefinedBehaviorSanitizer
# build, and the ParaView plugin's build. Tests run under xvfb-run so that rendering tests have a display.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

scripts/install-packages.sh
status=0
# A formatting failure fails the run but still lets every test run.
scripts/check-format.sh || status=1

display=()
if command -v xvfb-run >/dev/null; then
  display=(xvfb-run -a -s "-screen 0 1280x1024x24")
fi

for preset in release asan; do
  if [ ! -f "build/$preset/CMakeCache.txt" ]; then
    cmake --preset "$preset"
  fi
  cmake --build --preset "$preset"
  echo "== tests: $preset"
  "${display[@]}" ctest --preset "$preset" || status=1
done
# The ParaView plugin: its own build against ParaView's VTK (installs paraview-dev without its
# recommended packages when it is missing; README "ParaView").
echo "== tests: paraview"
scripts/setup-paraview.sh || status=1
exit "$status"
