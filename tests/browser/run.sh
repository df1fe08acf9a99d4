#!/usr/bin/env bash
# run.sh: ctest's entry to the viewer's browser test (viewer_test.js). Exits 77 (ctest's
# SKIP_RETURN_CODE), saying what is missing, when node, chromium or the node modules are absent.
#   tests/browser/run.sh ICRENDER_BIN SCENE SCREENSHOT.png
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
if ! command -v node >/dev/null; then
  echo "SKIPPED: no node (install Node.js, then npm ci in tests/browser)" >&2
  exit 77
fi
NODE_PATH="$here/node_modules" exec node "$here/viewer_test.js" "$@"
