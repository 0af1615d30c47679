#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks that every C++ file follows .clang-format (VTK's style: Allman braces, 100 columns).
# With --fix the files are formatted in place instead.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# Version 14 (Debian 12's): other versions format some constructs differently.
format=clang-format-14
command -v "$format" >/dev/null || format=clang-format
mapfile -t files < <(git ls-files --cached --others --exclude-standard '*.h' '*.cxx' '*.txx')
if [ "${1:-}" = "--fix" ]; then
  "$format" -i "${files[@]}"
  exit 0
fi
if ! "$format" --dry-run --Werror "${files[@]}"; then
  echo "check-format: run scripts/check-format.sh --fix to format the files above" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files follow .clang-format"
