#!/usr/bin/env bash
# pipelines/paraview/house_view.py under a real pvbatch, headless (issue 24). Debian's ParaView
# Python cannot be installed beside the build dependencies (python3-paraview conflicts with
# python3-vtk9), so its packages are fetched with apt-get download and unpacked with dpkg -x
# into BUILD/paraview_pkg (kept for later runs); exit 77 (CTest: skipped) with the reason where
# apt cannot fetch them, xvfb-run is missing, or a library pvbatch needs is absent.
# Checks: a tiny 3D run with two house parts, opened from its XDMF index and from sphpost vtk's
# PVD and with the free surface of sphpost isosurface: exit 0, PNGs of the chosen times and one per
# frame, each W x H with the fluid (or its surface) coloured and the parts grey; a folder that is
# no run and a missing surface series are refused with exit 1.
set -uo pipefail
src=$1
build=$2
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
pv=$build/paraview_pkg
root=$pv/root
if [ ! -x "$root/usr/bin/pvbatch" ]; then
  rm -rf "$pv" && mkdir -p "$pv/debs" || fail "cannot make $pv"
  (cd "$pv/debs" && apt-get download paraview python3-paraview) > "$pv/download.log" 2>&1 ||
    skip "apt-get download paraview python3-paraview failed (no network or no Debian archive?): $(tail -2 "$pv/download.log")"
  for d in "$pv"/debs/*.deb; do dpkg -x "$d" "$root" || fail "dpkg -x $d"; done
fi
command -v xvfb-run > /dev/null || skip "xvfb-run not found (Debian package xvfb, which scripts/install-deps.sh installs)"
lib=$root/usr/lib/x86_64-linux-gnu
missing=$(LD_LIBRARY_PATH=$lib ldd "$root/usr/bin/pvbatch" | grep "not found")
[ -z "$missing" ] || skip "pvbatch needs libraries not installed here: $missing"
pvrun() {  # pvbatch under a virtual X server; -noreset: the server survives ParaView's first probe connection
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
    env LD_LIBRARY_PATH="$lib" PYTHONPATH="$root/usr/lib/python3/dist-packages" "$root/usr/bin/pvbatch" "$@"
}
pvpy() { env LD_LIBRARY_PATH="$lib" PYTHONPATH="$root/usr/lib/python3/dist-packages" "$root/usr/bin/pvpython" "$@"; }

work=$build/test_scratch/pipelines/paraview
rm -rf "$work" && mkdir -p "$work"
cat > "$work/case.toml" <<'CASE'
[case]
name = "view"
dim = 3
[resolution]
h = 0.02
[time]
end = 0.02
[output]
interval = 0.01
[damping]
enabled = false
[domain]
min = [-0.05, -0.05, -0.05]
max = [0.45, 0.25, 0.3]
[[wall]]
point = [0, 0, 0]
normal = [0, 0, 1]
[[wall]]
point = [0, 0, 0]
normal = [1, 0, 0]
[[wall]]
point = [0.4, 0, 0]
normal = [-1, 0, 0]
[[wall]]
point = [0, 0, 0]
normal = [0, 1, 0]
[[wall]]
point = [0, 0.2, 0]
normal = [0, -1, 0]
[[fluid]]
min = [0, 0, 0]
max = [0.15, 0.2, 0.12]
[[box]]
min = [0.28, 0.06, 0.0]
max = [0.3, 0.14, 0.08]
tag = "house_front_wall"
[[box]]
min = [0.28, 0.06, 0.08]
max = [0.36, 0.14, 0.1]
tag = "house_roof"
CASE
bin=$build/tools
"$bin/sphgeom" "$work/case.toml" -o "$work/case.h5" > /dev/null || fail "sphgeom"
OMP_NUM_THREADS=1 "$bin/sphrun" "$work/case.h5" -o "$work/run" -q || fail "sphrun"
view=$src/pipelines/paraview/house_view.py

out=$(pvrun "$view" "$work/run" --times 0,0.02 --movie --no-bar --size 320 200 --out "$work/xdmf" 2>&1) || fail "house_view.py on the XDMF: $out"
echo "$out" | grep "house_view.py:"
[[ "$out" == *"series.xdmf; 3 frames"* && "$out" == *"parts: house_front_wall, house_roof"* ]] || fail "unexpected summary: $out"
pvpy "$src/tests/pipelines/png_check.py" --grey 320 200 "$work/xdmf/view_t0.000.png" "$work/xdmf/view_t0.020.png" \
  "$work/xdmf/movie/frame_0000.png" "$work/xdmf/movie/frame_0001.png" "$work/xdmf/movie/frame_0002.png" || fail "PNGs (XDMF)"

"$bin/sphpost" vtk "$work/run" 2> /dev/null || fail "sphpost vtk"
out=$(pvrun "$view" "$work/run/vtk/series.pvd" --times 0.01 --no-bar --size 320 200 --out "$work/pvd" 2>&1) || fail "house_view.py on the PVD: $out"
echo "$out" | grep "house_view.py:"
[[ "$out" == *"parts: house_front_wall, house_roof"* ]] || fail "part names not read from the VTU field data: $out"
pvpy "$src/tests/pipelines/png_check.py" --grey 320 200 "$work/pvd/view_t0.010.png" || fail "PNG (PVD)"

"$bin/sphpost" isosurface "$work/run" 2> /dev/null || fail "sphpost isosurface"
out=$(pvrun "$view" "$work/run" --surface --times 0.02 --no-bar --size 320 200 --out "$work/surface" 2>&1) ||
  fail "house_view.py --surface: $out"
echo "$out" | grep "house_view.py:"
pvpy "$src/tests/pipelines/png_check.py" --grey 320 200 "$work/surface/view_t0.020.png" || fail "PNG (surface)"

set +e
out=$(pvrun "$view" "$work/run" --surface "$work/none.pvd" 2>&1)
rc=$?
[ "$rc" -eq 1 ] && [[ "$out" == *"none.pvd: no free-surface series"* ]] || fail "a missing surface series: exit $rc: $out"
out=$(pvrun "$view" "$work/no_such_run" 2>&1)
rc=$?
set -e
[ "$rc" -eq 1 ] && [[ "$out" == *"house_view.py: error: "*"no_such_run"* ]] || fail "a missing run: exit $rc: $out"
echo "ok"
