#!/usr/bin/env bash
# CTest's browser check of the dashboard: starts `hemuro run --web` (paused, on loopback) with the
# hemuro just built, steers it from the page in Debian's headless chromium (playwright-core), then
# replays the finished run with `hemuro serve`. Screenshots in WORK_DIR/screenshots.
#   run_check.sh HEMURO SOURCE_DIR WORK_DIR
# Exits 77 (skipped) where chromium, node or npm (or npm's registry) is unavailable.
set -euo pipefail
hemuro=$1 source=$2 work=$3
source "$source/test/browser/setup_playwright.sh"
cp "$source/test/web/browser/check_dashboard.mjs" "$work/"
rm -rf "$work/run" "$work/screenshots"
mkdir -p "$work/screenshots"
cd "$source"
"$node" "$work/check_dashboard.mjs" "$chromium" "$hemuro" "$work/run" "$work/screenshots"
