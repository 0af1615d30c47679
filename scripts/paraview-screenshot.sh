#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The README's picture of ParaView with the SelfSim plugin: writes the plugin's scene (the labeled
# creature through SSDS and the similarity map, two views; Apps/paraview/Testing/SelfSimPluginScene)
# and opens it in Debian's paraview under a virtual X display, with the plugin loaded by name,
# then grabs the screen once ParaView has drawn it. Needs scripts/setup-paraview.sh first.
#
# Usage: scripts/paraview-screenshot.sh [OUTPUT.png]   (default Documentation/images/paraview.png)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
output=$(realpath -m "${1:-Documentation/images/paraview.png}")
plugin_dir=$PWD/build/paraview/lib/paraview-5.11/plugins/SelfSimPlugin
scene=$PWD/build/paraview/bin/SelfSimPluginScene
if [ ! -x "$scene" ] || [ ! -f "$plugin_dir/SelfSimPlugin.so" ]; then
  echo "build the plugin first: scripts/setup-paraview.sh" >&2
  exit 1
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A settings folder of its own: no welcome dialog, nothing of the user's settings read or changed.
mkdir -p "$work/config/ParaView"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\n' > "$work/config/ParaView/ParaView5.11.0.ini"

xvfb-run -a -s "-screen 0 1600x1000x24" "$scene" "$plugin_dir/SelfSimPlugin.so" \
  "$PWD/Data/creature.vtp" "$work" "$work/scene.pvsm"
# Grab the screen every 2 s once ParaView runs; the picture is taken when two grabs in a row are
# the same (ParaView has finished drawing), at most after 90 s. The test player selects the
# similarity map in the Pipeline Browser, so that its properties are on show.
XDG_CONFIG_HOME=$work/config xvfb-run -a -s "-screen 0 1600x1000x24" bash -c '
  paraview -geometry 1600x1000+0+0 --plugin-search-paths="$1" --plugins=SelfSimPlugin \
    --state="$2" --test-script="$5" > "$4/paraview.log" 2>&1 &
  viewer=$!
  /usr/bin/python3 - "$3" <<EOF
import os, sys, time
from PIL import ImageChops, ImageGrab
previous, start = None, time.time()
while time.time() - start < 90:
    time.sleep(2)
    image = ImageGrab.grab(xdisplay=os.environ["DISPLAY"])
    if time.time() - start > 10 and previous is not None and \
            ImageChops.difference(image, previous).getbbox() is None:
        break
    previous = image
image.save(sys.argv[1])
EOF
  kill "$viewer"' screenshot "$plugin_dir" "$work/scene.pvsm" "$output" "$work" \
  "$PWD/Apps/paraview/Testing/select-similarity-map.xml"
if grep -E "ERR\||Error" "$work/paraview.log"; then
  echo "ParaView reported errors (above)" >&2
  exit 1
fi
echo "wrote $output"
