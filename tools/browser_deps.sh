#!/bin/sh
# The browser test's dependencies: Debian's chromium (tools/deps.sh) and the npm
# packages of tests/browser/package-lock.json (playwright-core only; it downloads
# no browser). Idempotent; npm ci runs only when node_modules is missing or older
# than the lockfile. Uses the machine's npm (Debian's npm is not installed here).
set -eu
cd "$(dirname "$0")/.."
if [ ! -x /usr/bin/chromium ]; then FAIRWAY_DEPS=chromium sh tools/deps.sh; fi
if ! command -v npm >/dev/null 2>&1; then
    echo "browser_deps: npm not found (it comes with the nodejs package of NodeSource or Debian's npm)" >&2
    exit 1
fi
D=tests/browser
if [ ! -f "$D/node_modules/playwright-core/package.json" ] || [ "$D/package-lock.json" -nt "$D/node_modules/.package-lock.json" ]; then
    echo "browser_deps: npm ci in $D" >&2
    (cd "$D" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
fi
