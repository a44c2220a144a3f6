#!/usr/bin/env bash
# CTest's browser check of the reports: makes a hospital run and a small batch
# with the hemuro just built, installs the test driver (playwright-core, from
# package-lock.json) and opens both report.html files in Debian's chromium.
#   run_check.sh HEMURO SOURCE_DIR WORK_DIR
# Exits 77 (skipped) where chromium or node is absent.
set -euo pipefail
hemuro=$1 source=$2 work=$3
source "$source/test/browser/setup_playwright.sh"
cp "$source/test/report/browser/check_reports.mjs" "$work/"
rm -rf "$work/run" "$work/batch" "$work/screenshots"
mkdir -p "$work/screenshots"
cd "$source"
"$hemuro" run scenarios/hospital.yaml --quiet --out "$work/run" > "$work/run.txt"
"$hemuro" batch --sweep-file "$source/test/report/browser/sweep.yaml" --jobs 2 --quiet --out "$work/batch" > "$work/batch.txt"
"$node" "$work/check_reports.mjs" "$chromium" "$work/run" "$work/batch" "$work/screenshots"
