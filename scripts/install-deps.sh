#!/usr/bin/env bash
# Installs the Debian packages this project needs; skips those already present.
# Usage: scripts/install-deps.sh   (as root, or with sudo available)
set -euo pipefail
pkgs=(
  cmake g++ make pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libassimp-dev assimp-testmodels
  libhdf5-dev
  libopenmpi-dev openmpi-bin
  libvtk9-dev
  libeigen3-dev
  libgtest-dev
  libtomlplusplus-dev libcli11-dev libfmt-dev
  gnuplot-nox time
  xvfb
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
# Debian's python3-paraview conflicts with python3-vtk9, which libvtk9-dev needs: say so, and
# what to do, instead of apt's resolver message.
if installed python3-paraview && ! installed python3-vtk9; then
  cat >&2 <<MSG
install-deps: error: python3-paraview is installed, and it conflicts with python3-vtk9, which
  libvtk9-dev (a build dependency) needs: the two cannot be installed side by side on Debian 12.
  Missing here: ${missing[*]}
  What to do: remove ParaView's Python (apt-get remove python3-paraview) and run this again; the
  ParaView GUI stays (paraview only recommends python3-paraview; reinstall it with
  --no-install-recommends). For pvbatch/pvpython beside the build dependencies, unpack Debian's
  packages into a folder instead (apt-get download paraview python3-paraview; dpkg -x), as
  tests/pipelines/paraview_view_test.sh does: README, section "ParaView, VisIt, h5py".
MSG
  exit 1
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
