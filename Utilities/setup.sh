#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
# SPDX-License-Identifier: BSD-3-Clause
# SpectralWatermark on a fresh Debian 12 (bookworm) or Debian 13 (trixie) machine, in one
# command: installs the Debian packages that release needs (only those missing), configures
# build/ in Release, builds with all cores, and runs the demo of the command-line program.
#
#   Utilities/setup.sh [--no-demo] [--build-dir DIR]
#
# Run it as root, or as a user for whom every package is already installed.
set -euo pipefail

demo=1
build_dir=build
while [ $# -gt 0 ]; do
  case "$1" in
    --no-demo) demo=0 ;;
    --build-dir) build_dir="$2"; shift ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

cd "$(dirname "$0")/.."

# The release, from /etc/os-release; its packages differ in names and in Qt (ParaView 5.11 on
# Debian 12 is built with Qt 5, ParaView 5.13 on Debian 13 with Qt 6).
release=$( (. /etc/os-release 2>/dev/null && echo "${ID:-}:${VERSION_CODENAME:-}") || true)
case "$release" in
  debian:bookworm)
    release_packages=(clang libclang-rt-14-dev
      qtbase5-dev qttools5-dev libqt5svg5-dev qtxmlpatterns5-dev-tools) ;;
  debian:trixie)
    release_packages=(clang libclang-rt-dev
      qt6-base-dev qt6-tools-dev qt6-tools-dev-tools qt6-svg-dev) ;;
  *)
    echo "setup.sh: this is ${release:-an unknown system} (from /etc/os-release); supported are" \
      "Debian 12 (bookworm) and Debian 13 (trixie)." >&2
    exit 1 ;;
esac

packages=(
  # toolchain
  build-essential cmake pkg-config git clang-format
  # the sanitizer build and the fuzzers (clang) and Qt, as the release names them
  "${release_packages[@]}"
  # ParaView and the -dev packages its CMake configuration looks for
  paraview paraview-dev python3-paraview python3-dev mpi-default-dev
  libdouble-conversion-dev libexpat1-dev libfreetype-dev libgl2ps-dev libglew-dev libjpeg-dev
  libjsoncpp-dev liblz4-dev liblzma-dev libpng-dev libtiff-dev libtheora-dev libogg-dev
  libutfcpp-dev libxml2-dev zlib1g-dev libpugixml-dev libx11-dev libgl-dev libglu1-mesa-dev
  libtbb-dev libnetcdf-dev libhdf5-dev libcgns-dev libprotobuf-dev libfmt-dev
  # the algorithms
  libeigen3-dev libspectra-dev libboost-dev libnlopt-cxx-dev libsodium-dev
  # the command-line program and the tests
  libcli11-dev nlohmann-json3-dev libgtest-dev libgmock-dev xvfb xauth
  # the checks that every public class is documented and no function grows too long, and the
  # plain-VTK build's chroot
  doxygen universal-ctags debootstrap
  # the plots of the benchmark report, and GNU time (/usr/bin/time -v) for its scale part
  python3-matplotlib time
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup.sh: these packages are missing; run as root to install them:" >&2
    echo "  ${missing[*]}" >&2
    exit 1
  fi
  echo "Installing ${#missing[@]} Debian packages: ${missing[*]}"
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "All ${#packages[@]} Debian packages are installed."
fi

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" --parallel "$(nproc)"

if [ "$demo" -eq 1 ]; then
  "$build_dir/bin/spectral-watermark" demo --out "$build_dir/demo"
fi
