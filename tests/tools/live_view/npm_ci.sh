#!/usr/bin/env bash
# Installs the JavaScript test clients of the live view (package-lock.json) into tests/tools/live_view/node_modules.
# Exit 77 (skip) only when npm itself is missing; a failing `npm ci` fails.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if ! command -v npm >/dev/null || ! command -v node >/dev/null; then
  echo "SKIPPED: node/npm are not installed (Debian: nodejs npm; scripts/install-deps.sh installs them)"
  exit 77
fi
cd "$here"
npm ci --no-audit --no-fund --loglevel=error
node -e 'require("@foxglove/ws-protocol"); require("@foxglove/schemas/jsonschema"); require("ajv"); require("ws")'
echo "npm ci: $(node --version), $(npm ls --depth=0 2>/dev/null | tail -n +2 | tr -d '\n')"
