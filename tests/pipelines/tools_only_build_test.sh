#!/usr/bin/env bash
# The pipelines' build step (Makefile.cases `build`, which every case target depends on) builds
# the three tool targets only, not the test suite; `test` still builds everything (issue 24).
# Checked on make's dry run (-n: nothing is built or installed).
set -euo pipefail
src=$1
cd "$src"
fail() { echo "FAIL: $*"; exit 1; }
for goal in build houses demo; do
  out=$(make -n -f Makefile.cases "$goal" BUILD=/nonexistent/build RESULTS=/nonexistent/results 2>&1) || true
  line=$(printf '%s\n' "$out" | grep -E '^cmake --build /nonexistent/build' | head -1)
  [ -n "$line" ] || fail "make -n $goal: no cmake --build line in: $out"
  [[ "$line" == *"--target sphgeom sphrun sphpost"* ]] || fail "make -n $goal builds more than the tools: $line"
  echo "ok: $goal: $line"
done
out=$(make -n -f Makefile.cases test BUILD=/nonexistent/build 2>&1) || true
line=$(printf '%s\n' "$out" | grep -E '^cmake --build /nonexistent/build' | head -1)
[[ -n "$line" && "$line" != *"--target"* ]] || fail "make -n test should build everything: $line"
printf '%s\n' "$out" | grep -q -- '-DBUILD_TESTING=ON' || fail "make -n test does not configure with the tests"
echo "ok: test: $line"
