#!/usr/bin/env bash
# One frequency over MPI ranks (bench/RESULTS.md "One frequency over ranks"): the catamaran of
# bench/compressed_bench without symmetry at a resolution (default 28: 28,784 panels), one wave
# frequency x 4 headings (6 radiation + 4 diffraction problems), hydrodynamics only, no limits, no
# lid. Wall seconds of `seabem run` and each rank's peak resident memory (GNU time's %M) for
# SOLV COMPRESSED on 1 rank x 1 and x 2 threads and SOLV DISTRIBUTED on 2 ranks x 1 thread.
# Usage: bash bench/mpi_frequency.sh build/apps/seabem [resolution]
set -eu
seabem=$(realpath "$1")
resolution=${2:-28}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
"$seabem" mesh generate catamaran cat.gdf --length 11.91 --breadth 1.5 --draft 0.65 --separation 4.5 \
  --resolution "$resolution" >/dev/null
deck() {
  printf 'MESH cat.gdf\nCOG 0 0 0.45\nFREQ 1.5\nDIRN 90 120 150 180\nSYMM none\nILID OFF\nLIMS NONE\nHYDR ONLY\nSOLV %s\nOUTD %s\n' \
    "$2" "$1" > "$1.deck"
}
measure() {  # label, then the command: wall seconds and the peak memory of each process
  local label=$1 t0=$EPOCHREALTIME
  shift
  "$@" > /dev/null 2> "$label.err" || { cat "$label.err"; exit 1; }
  local wall
  wall=$(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }')
  echo "$label: $wall s, peak memory per process $(grep -E '^[0-9]+$' "$label.err" |
    awk '{ printf "%s%.2f", (NR > 1 ? " + " : ""), $1 / 1048576 }') GiB"
}
timed() { /usr/bin/time -f "%M" "$@"; }
deck one COMPRESSED; deck two COMPRESSED; deck dist DISTRIBUTED
echo "$(( ($(wc -l < cat.gdf) - 4) / 4 )) panels (resolution $resolution)"
OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 measure "compressed, 1 rank x 1 thread" timed "$seabem" run one.deck --quiet --no-report
OMP_NUM_THREADS=2 OPENBLAS_NUM_THREADS=2 measure "compressed, 1 rank x 2 threads" timed "$seabem" run two.deck --quiet --no-report
OMP_NUM_THREADS=1 measure "distributed, 2 ranks x 1 thread" mpirun --allow-run-as-root --bind-to none -np 2 \
  /usr/bin/time -f "%M" "$seabem" run dist.deck --quiet --no-report
grep -rh '"method"\|largest_gmres' dist/ 2>/dev/null | sort -u || true
