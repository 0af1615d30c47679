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
version=$(dpkg-query -W -f='${Version}' paraview | sed 's/[+~-].*//')
printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\n' > "$work/config/ParaView/ParaView$version.ini"

xvfb-run -a -s "-screen 0 1600x1000x24" "$scene" "$plugin_dir/SelfSimPlugin.so" \
  "$PWD/Data/creature.vtp" "$work" "$work/scene.pvsm"
# Grab the screen every 2 s once ParaView runs; the picture is taken once it has settled (below),
# at most after 120 s, else the script fails. The test player selects the similarity map in the
# Pipeline Browser, so that its properties are on show. (No apostrophes in the Python below: it
# is inside a single-quoted bash -c.)
XDG_CONFIG_HOME=$work/config xvfb-run -a -s "-screen 0 1600x1000x24" bash -c '
  paraview -geometry 1600x1000+0+0 --plugin-search-paths="$1" --plugins=SelfSimPlugin \
    --state="$2" --test-script="$5" > "$4/paraview.log" 2>&1 &
  viewer=$!
  /usr/bin/python3 - "$3" <<EOF
import os, sys, time
from PIL import ImageChops, ImageGrab
# The ParaView window freezes while the state runs SSDS: wait until the screen has changed from
# the first grab and then stayed the same for three grabs in a row.
first, previous, same, start = None, None, 0, time.time()
while time.time() - start < 120:
    time.sleep(2)
    image = ImageGrab.grab(xdisplay=os.environ["DISPLAY"])
    if first is None:
        first = image
    elif ImageChops.difference(image, first).getbbox() is not None:
        same = same + 1 if previous is not None and \
            ImageChops.difference(image, previous).getbbox() is None else 0
        if same >= 3:
            image.save(sys.argv[1])
            sys.exit(0)
    previous = image
sys.exit("ParaView did not settle within 120 s")
EOF
  status=$?
  kill "$viewer"
  exit $status' screenshot "$plugin_dir" "$work/scene.pvsm" "$output" "$work" \
  "$PWD/Apps/paraview/Testing/select-similarity-map.xml"
if grep -E "ERR\||Error" "$work/paraview.log"; then
  echo "ParaView reported errors (above)" >&2
  exit 1
fi
echo "wrote $output"
