#!/usr/bin/env bash
# README command (1): install, build and start the workbench on the bundled sample session.
# Without a display, tessera says so and renders the sample session to tessera-preview.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
exec ./build/tessera data/samples/sample.json "$@"
