#!/usr/bin/env bash
# scripts/install-deps.sh with ParaView's Python installed (issue 24): it stops with exit 1 and
# says what conflicts and what to do, before apt-get runs; without it, apt-get is called as
# before. dpkg-query, apt-get and sudo are fakes on PATH: nothing is installed.
set -euo pipefail
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$work/bin"
# installed: every package named in $work/installed
cat > "$work/bin/dpkg-query" <<FAKE
#!/usr/bin/env bash
pkg=\${!#}
grep -qx "\$pkg" "$work/installed" && printf 'install ok installed' && exit 0
exit 1
FAKE
cat > "$work/bin/apt-get" <<FAKE
#!/usr/bin/env bash
echo "\$*" >> "$work/apt-get.calls"
exit 0
FAKE
printf '#!/usr/bin/env bash\nexec "$@"\n' > "$work/bin/sudo"
chmod +x "$work/bin/"*

# 1: python3-paraview installed, libvtk9-dev and python3-vtk9 missing
printf '%s\n' cmake g++ python3-paraview paraview > "$work/installed"
set +e
out=$(PATH="$work/bin:$PATH" bash "$src/scripts/install-deps.sh" 2>&1)
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "exit $rc with python3-paraview installed (expected 1): $out"
[[ "$out" == *"python3-paraview is installed"* && "$out" == *"conflicts with python3-vtk9"* ]] || fail "no conflict message: $out"
[[ "$out" == *"apt-get remove python3-paraview"* && "$out" == *"README"* ]] || fail "no advice: $out"
[[ "$out" == *"libvtk9-dev"* ]] || fail "the missing packages are not named: $out"
[ ! -e "$work/apt-get.calls" ] || fail "apt-get ran: $(cat "$work/apt-get.calls")"
echo "ok: refused with: $(printf '%s' "$out" | head -1)"

# 2: no ParaView: the missing packages go to apt-get install
printf '%s\n' cmake g++ > "$work/installed"
PATH="$work/bin:$PATH" bash "$src/scripts/install-deps.sh" > "$work/out2" 2>&1 || fail "exit $? without ParaView: $(cat "$work/out2")"
grep -q "install .*libvtk9-dev" "$work/apt-get.calls" || fail "apt-get install not called with libvtk9-dev: $(cat "$work/apt-get.calls")"
echo "ok: without ParaView apt-get was called: $(tail -1 "$work/apt-get.calls" | cut -c1-80)..."
