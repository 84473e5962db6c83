#!/bin/sh
# The objects of one SIMD path's pair passes, with every weak function but the entry points
# (rate_passes_on) renamed NAME.PATH: the inline and template code they hold (kernels, boundary
# models, std::vector members) is compiled for that path's CPU, and must not stand in, at link
# time, for the copies other objects call (an AVX-512 copy on an AVX2 CPU would fault).
#   own_symbols.sh NM OBJCOPY PATH OUTDIR OBJECT...
set -eu
NM=$1 OBJCOPY=$2 SUFFIX=$3 OUTDIR=$4
shift 4
mkdir -p "$OUTDIR"
for obj in "$@"; do
  out="$OUTDIR/$(basename "$obj")"
  "$NM" --defined-only "$obj" | awk -v s="$SUFFIX" '$2 == "W" && $3 !~ /rate_passes_on/ {print $3, $3 "." s}' > "$out.syms"
  "$OBJCOPY" --redefine-syms="$out.syms" "$obj" "$out"
done
