#!/usr/bin/env bash
# Installs the Debian packages this project needs; skips those already present.
# Usage: scripts/install-deps.sh   (as root, or with sudo available)
set -euo pipefail
pkgs=(
  cmake g++ make pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libassimp-dev assimp-testmodels
  libhdf5-dev
  libvtk9-dev
  libeigen3-dev
  libgtest-dev
  libtomlplusplus-dev libcli11-dev libfmt-dev
  gnuplot-nox time
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
