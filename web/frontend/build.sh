#!/usr/bin/env bash
# Rebuild the editor's bundle (src/motionsynth/web/static/app.js + app.css) from web/frontend/src/.
# The bundle is committed, so Python users never need npm; run this after changing the frontend.
set -euo pipefail
cd "$(dirname "$0")"
npm ci --no-audit --no-fund
npm run build
