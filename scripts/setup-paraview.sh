#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The third command (after scripts/setup.sh): installs Debian's ParaView 5.11 development files
# and builds the SelfSim ParaView plugin against ParaView's own VTK (preset `paraview`, folder
# build/paraview), then runs its tests. See README "ParaView".
#
# Two things Debian 12 needs around it (measured; Documentation/Architecture.md "ParaView"):
# - paraview-dev without its recommended packages: paraview recommends python3-paraview, which
#   conflicts with python3-vtk9 and would remove libvtk9-dev (the main build);
# - the wrap-hierarchy files of ParaView's modules, which only python3-paraview ships: its
#   package is downloaded with apt (not installed) and only that folder is unpacked into
#   build/paraview-deps.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

export DEBIAN_FRONTEND=noninteractive
# libqt5svg5: the paraview application draws its icons from SVG (without it the toolbars are blank);
# python3-pil: scripts/paraview-screenshot.sh grabs the screen with it.
for package in paraview-dev libqt5svg5 python3-pil; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    apt-get update
    apt-get install -y --no-install-recommends paraview-dev libqt5svg5 python3-pil
    break
  fi
done

hierarchy=build/paraview-deps/hierarchy
version=$(dpkg-query -W -f='${Version}' paraview-dev)
if [ ! -f "$hierarchy/.version" ] || [ "$(cat "$hierarchy/.version")" != "$version" ]; then
  work=$(mktemp -d)
  chmod 755 "$work" && chown _apt "$work" 2>/dev/null || true # apt downloads as _apt
  (cd "$work" && apt-get download "python3-paraview=$version")
  rm -rf "$hierarchy"
  mkdir -p "$hierarchy"
  dpkg-deb --fsys-tarfile "$work"/python3-paraview_*.deb |
    tar -x -C "$hierarchy" --strip-components=7 ./usr/lib/x86_64-linux-gnu/vtk/hierarchy/ParaView
  echo "$version" > "$hierarchy/.version"
  rm -rf "$work"
fi

if [ ! -f build/paraview/CMakeCache.txt ]; then
  cmake --preset paraview
fi
cmake --build --preset paraview
ctest --preset paraview
