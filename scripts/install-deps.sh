#!/usr/bin/env bash
# Installs the Debian 12 packages plenoscene builds with, if any is missing.
#   scripts/install-deps.sh              the build (g++) and its libraries
#   scripts/install-deps.sh sanitizers   also clang, its ASan/UBSan runtimes and llvm-symbolizer
#   scripts/install-deps.sh format       also clang-format (14)
set -euo pipefail
packages=(
  build-essential cmake pkg-config python3
  libembree-dev libtbb-dev
  libopenvdb-dev libboost-iostreams-dev libopenvdb-tools
  libopenexr-dev libimath-dev
  catch2 libcli11-dev nlohmann-json3-dev libtinyobjloader-dev libfmt-dev
  libcairo2-dev libpng-dev fonts-dejavu-core
  libhealpix-cxx-dev
  libgdal-dev
  libeigen3-dev
  python3-dev pybind11-dev python3-numpy python3-pytest
)
for extra in "$@"; do
  case "$extra" in
    sanitizers) packages+=(clang libclang-rt-14-dev llvm) ;;
    format) packages+=(clang-format) ;;
    *) echo "install-deps.sh: unknown group '$extra' (expected: sanitizers, format)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "Installing missing Debian packages: ${missing[*]}" >&2
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
