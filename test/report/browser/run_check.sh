#!/usr/bin/env bash
# CTest's browser check of the reports: makes a hospital run and a small batch
# with the hemuro just built, installs the test driver (playwright-core, from
# package-lock.json) and opens both report.html files in Debian's chromium.
#   run_check.sh HEMURO SOURCE_DIR WORK_DIR
# Exits 77 (skipped) where chromium or node is absent.
set -euo pipefail
hemuro=$1 source=$2 work=$3
chromium=$(command -v chromium || true)
node=$(command -v node || true)
npm=$(command -v npm || true)
if [ -z "$chromium" ] || [ -z "$node" ] || [ -z "$npm" ]; then
  echo "SKIP: the browser check needs chromium, node and npm (scripts/bootstrap installs them); found:" \
       "chromium '${chromium}', node '${node}', npm '${npm}'"
  exit 77
fi
mkdir -p "$work"
cp "$source/test/report/browser/package.json" "$source/test/report/browser/package-lock.json" \
   "$source/test/report/browser/check_reports.mjs" "$work/"
if ! cmp -s "$work/package-lock.json" "$work/node_modules/.package-lock.json" 2>/dev/null; then
  if ! (cd "$work" && "$npm" ci --ignore-scripts --no-audit --no-fund --loglevel=error) > "$work/npm.log" 2>&1; then
    cat "$work/npm.log"
    # No way to the registry (no network, or a certificate this machine does not trust): nothing to drive
    # the browser with. Any other npm failure is a failure.
    if grep -qE "code (ENOTFOUND|EAI_AGAIN|ECONNREFUSED|ECONNRESET|ETIMEDOUT|ENETUNREACH|SELF_SIGNED_CERT_IN_CHAIN|UNABLE_TO_GET_ISSUER_CERT_LOCALLY|UNABLE_TO_VERIFY_LEAF_SIGNATURE|CERT_[A-Z_]+)" "$work/npm.log"; then
      echo "SKIP: npm could not reach its registry to install playwright-core (see above)"
      exit 77
    fi
    exit 1
  fi
fi
rm -rf "$work/run" "$work/batch" "$work/screenshots"
mkdir -p "$work/screenshots"
cd "$source"
"$hemuro" run scenarios/hospital.yaml --quiet --out "$work/run" > "$work/run.txt"
"$hemuro" batch --sweep-file "$source/test/report/browser/sweep.yaml" --jobs 2 --quiet --out "$work/batch" > "$work/batch.txt"
"$node" "$work/check_reports.mjs" "$chromium" "$work/run" "$work/batch" "$work/screenshots"
