#!/bin/sh
# Installs every Debian package the build, the tests and the main job need, and any extra
# package names given as arguments (the benchmarks pass their peers this way).
# Idempotent: when everything is already installed it only checks and exits.
set -eu

PACKAGES="cmake g++ make git ca-certificates libgtest-dev libgmock-dev clang-format clang libclang-rt-14-dev
paraview paraview-dev python3-paraview python3-numpy
libeigen3-dev
libocct-data-exchange-dev libocct-modeling-algorithms-dev
libocct-modeling-data-dev libocct-foundation-dev libtbb-dev
qtbase5-dev libqt5opengl5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev qtxmlpatterns5-dev-tools
libhdf5-openmpi-dev libopenmpi-dev openmpi-bin libutfcpp-dev libboost-dev libexpat1-dev
libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
libfreetype-dev libgdal-dev libgl2ps-dev libglew-dev libjpeg-dev liblz4-dev liblzma-dev
libxml2-dev libnetcdf-dev libgl-dev libpng-dev libtheora-dev libogg-dev libtiff-dev
libx11-dev zlib1g-dev libdouble-conversion-dev
xvfb xauth
gmsh calculix-ccx $*"

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  echo "install-deps: all packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing:$missing"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
# shellcheck disable=SC2086
$SUDO apt-get install -y -q --no-install-recommends $missing
