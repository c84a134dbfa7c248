#!/bin/sh
# Installs the peers the benchmarks run beside our mesher (gmsh, TetGen, Netgen's Python module)
# and matplotlib for the histograms. Idempotent: when everything is present it only checks.
# The project's own packages come from scripts/install-deps.sh.
set -eu

PACKAGES="gmsh tetgen python3-netgen python3-matplotlib time"

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  echo "install-bench-deps: all packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-bench-deps: installing:$missing"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
# shellcheck disable=SC2086
$SUDO apt-get install -y -q --no-install-recommends $missing
