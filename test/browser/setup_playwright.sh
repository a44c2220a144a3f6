# Sourced by the browser checks (test/report/browser, test/web/browser) with `source` and $source
# (the repository) and $work (the check's folder) set: finds Debian's chromium, node and npm and
# installs the test driver (playwright-core, from test/report/browser/package-lock.json) into $work,
# beside test/browser/chromium.mjs (the checks' way to start chromium).
# Exits 77 (skipped) where chromium, node or npm is absent or npm cannot reach its registry; sets
# $chromium, $node and $npm otherwise.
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
   "$source/test/browser/chromium.mjs" "$work/"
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
