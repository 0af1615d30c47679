#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# One command from a fresh Debian 12 (as root): install every package SelfSim needs, build
# it (release preset), and run the main job on a bundled mesh. Running it again only rebuilds
# what changed and reruns the job.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

scripts/install-packages.sh

if [ ! -f build/release/CMakeCache.txt ]; then
  cmake --preset release
fi
cmake --build --preset release

# The main job: validate the bundled mesh, then write the validated (repaired) mesh as .vtp.
mesh=Data/human_man.obj
out=build/release/out
mkdir -p "$out"
build/release/bin/selfsim info "$mesh"
build/release/bin/selfsim convert --repair --quiet "$mesh" "$out/human_man.vtp"
echo
echo "Result: $(pwd)/$out/human_man.vtp (validated mesh; the report is above)"
