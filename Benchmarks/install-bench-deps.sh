#!/bin/sh
# Installs the project's packages plus the peers the benchmarks run beside our mesher (gmsh,
# TetGen, Netgen's Python module), matplotlib for the histograms and GNU time for peak memory.
# Idempotent, like scripts/install-deps.sh which does the work.
set -eu
exec "$(dirname "$0")/../scripts/install-deps.sh" gmsh tetgen python3-netgen python3-matplotlib time
