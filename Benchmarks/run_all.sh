#!/bin/sh
# Runs every benchmark and copies the tables into Benchmarks/README.md.
# Usage: Benchmarks/run_all.sh [--quick]   (--quick: volume cases up to 100k tets only)
# Needs the project built (AFM_BUILD_DIR, default build/) and the peers installed
# (Benchmarks/install-bench-deps.sh).
set -eu
cd "$(dirname "$0")/.."
MAX_TETS=3000000
if [ "${1:-}" = "--quick" ]; then MAX_TETS=100000; fi
sh Benchmarks/install-bench-deps.sh
pvpython Benchmarks/surface_quality.py
/usr/bin/python3 Benchmarks/volume_speed.py --max-tets "$MAX_TETS"
/usr/bin/python3 Benchmarks/quality_vs_peers.py
/usr/bin/python3 Benchmarks/solver_accuracy.py
/usr/bin/python3 Benchmarks/update_readme.py
