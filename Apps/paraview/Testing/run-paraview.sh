#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs Debian's paraview (under xvfb-run) with a settings folder of its own, made afresh for
# each run: no welcome dialog (it would wait for a click), nothing remembered from an earlier run
# (ParaView keeps the plugins it loaded in its settings), the user's settings untouched.
#
# Usage: run-paraview.sh VERSION PARAVIEW_ARGUMENTS...   (VERSION names the settings file)
set -euo pipefail
version=$1
shift
config=$(mktemp -d)
trap 'rm -rf "$config"' EXIT
mkdir -p "$config/ParaView"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\n' > "$config/ParaView/ParaView$version.ini"
XDG_CONFIG_HOME=$config xvfb-run -a -s "-screen 0 1600x1000x24" paraview "$@"
