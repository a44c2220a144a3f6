#!/usr/bin/env bash
# CTest's browser check of the reports: makes a hospital run, a time-limited one
# and a small batch with the hemuro just built (the check itself steers one more
# run through its dashboard), installs the test driver (playwright-core, from
# package-lock.json) and opens every report.html in Debian's chromium.
#   run_check.sh HEMURO SOURCE_DIR WORK_DIR
# Exits 77 (skipped) where chromium or node is absent.
set -euo pipefail
hemuro=$1 source=$2 work=$3
source "$source/test/browser/setup_playwright.sh"
cp "$source/test/report/browser/check_reports.mjs" "$work/"
rm -rf "$work/run" "$work/time_limited" "$work/steered" "$work/batch" "$work/screenshots"
mkdir -p "$work/screenshots"
cd "$source"
"$hemuro" run scenarios/hospital.yaml --quiet --out "$work/run" > "$work/run.txt"
# Exit 2: a mission is still open at the time limit, as the fixture means.
"$hemuro" run test/report/browser/time_limited.yaml --quiet --out "$work/time_limited" > "$work/time_limited.txt" || [ $? -eq 2 ]
"$hemuro" batch --sweep-file "$source/test/report/browser/sweep.yaml" --jobs 2 --quiet --out "$work/batch" > "$work/batch.txt"
"$node" "$work/check_reports.mjs" "$chromium" "$work/run" "$work/batch" "$work/screenshots" "$hemuro" "$work"
