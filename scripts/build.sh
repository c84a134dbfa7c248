#!/bin/sh
# Configures and builds the plugin, the meshing core, the Data generator and the tests in
# ./build (or $AFM_BUILD_DIR). Incremental: a second run only rebuilds what changed.
set -eu
cd "$(dirname "$0")/.."
BUILD_DIR="${AFM_BUILD_DIR:-build}"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON
cmake --build "$BUILD_DIR" -j "$(nproc)"
