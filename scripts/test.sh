#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (fast and slow).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
