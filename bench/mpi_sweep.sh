#!/usr/bin/env bash
# MPI throughput on a frequency sweep (bench/RESULTS.md "MPI"): the USV catamaran form at
# resolution 8 (2352 panels, no symmetry), 25 wave frequencies x 4 headings, hydrodynamics only, no
# limits; wall seconds of `seabem run` with 1 rank x 1 thread, 1 rank x 2 threads and 2 ranks x 1
# thread (OpenBLAS threads = OpenMP threads in each). Usage: bash bench/mpi_sweep.sh build/apps/seabem
set -eu
seabem=$(realpath "$1")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
"$seabem" mesh generate catamaran cat.gdf --length 11.91 --breadth 1.5 --draft 0.65 --separation 4.5 --resolution 8 >/dev/null
deck() {
  printf 'MESH cat.gdf\nCOG 0 0 0.45\nFREQ RANGE 0.6 3.0 0.1\nDIRN 90 120 150 180\nSYMM none\nILID OFF\nLIMS NONE\nHYDR ONLY\nOUTD %s\n' "$1" > "$1.deck"
}
wall() {  # seconds of the command
  local t0=$EPOCHREALTIME
  "$@" >/dev/null 2>&1
  awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.2f", b - a }'
}
deck a; deck b; deck c
echo "1 rank x 1 thread:  $(OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 wall "$seabem" run a.deck --quiet --no-report) s"
echo "1 rank x 2 threads: $(OMP_NUM_THREADS=2 OPENBLAS_NUM_THREADS=2 wall "$seabem" run b.deck --quiet --no-report) s"
echo "2 ranks x 1 thread: $(OMP_NUM_THREADS=1 wall mpirun --allow-run-as-root --bind-to none -np 2 "$seabem" run c.deck --quiet --no-report) s"
