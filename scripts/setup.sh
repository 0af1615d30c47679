#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# One command from a fresh Debian 12 (as root): install every package SelfSim needs, build
# it (release preset), and run the main job on a bundled mesh (validation report, SSDS and a
# rendered picture). Running it again only rebuilds
# what changed and reruns the job.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

scripts/install-packages.sh

if [ ! -f build/release/CMakeCache.txt ]; then
  cmake --preset release
fi
cmake --build --preset release

# The main job: validate the bundled mesh, compute its Smoothed Shape Diameter Signature
# (100 scales) and render one scale to a PNG offscreen (Debian's VTK renders through X11:
# xvfb-run provides the display).
mesh=Data/human_man.obj
out=build/release/out
mkdir -p "$out"
build/release/bin/selfsim info "$mesh"
PYTHONPATH="$(pwd)/build/release/lib/python3/dist-packages" xvfb-run -a /usr/bin/python3 \
  Documentation/examples/ssds_picture.py "$mesh" "$out/human_man_ssds.png" \
  --vtp "$out/human_man_ssds.vtp" --scale 0.4
echo
echo "Result: $(pwd)/$out/human_man_ssds.vtp (SSDS, 100 scales) and $(pwd)/$out/human_man_ssds.png"
