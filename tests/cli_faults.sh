#!/usr/bin/env bash
# Run-level faults through the command line, on real processes (docs/conventions.md, "Runs that do
# not finish"): two runs into one output folder (the second refuses naming the first's pid), a lock
# left by a killed run taken over, SIGTERM handled as Ctrl-C (exit 143), a second Ctrl-C abandoning
# the frequency in progress within a second, the outputs of an earlier run removed, an edited cache
# entry solved again, the memory refusal before any output (--memory-limit, ulimit -v; the compressed
# operators running within a budget that refuses the dense ones), a real
# allocation failure leaving no empty file, and a full disk (a small tmpfs when mount is permitted,
# else skipped loudly; a file-size limit always) leaving the folder marked incomplete, no lock and
# no temporary or empty file; Ctrl-C during seabem strip's pseudo-nonlinear cases keeps the cases
# solved. Each check states what it expects; none compares with a number copied from an earlier run.
set -u
seabem=$(realpath "$1")
tmp=$(mktemp -d)
mnt="$tmp/small"
cleanup() {
  mountpoint -q "$mnt" 2>/dev/null && umount "$mnt"
  rm -rf "$tmp"
}
trap cleanup EXIT
fails=0; passes=0; skips=0
fail() { echo "FAIL $1"; [ -n "${2:-}" ] && [ -f "$2" ] && cat "$2"; fails=$((fails+1)); }
check() { if "$@"; then passes=$((passes+1)); else fail "$*"; fi; }
# json FILE EXPR: a value of a JSON file (python3 is a dependency of the report already).
py=/usr/bin/python3
json() { "$py" -c "import json,sys; j=json.load(open(sys.argv[1])); print($2)" "$1"; }
# wait_for_cache DIR N: until DIR/frequencies holds N entries (at most 60 s).
wait_for_cache() {
  for _ in $(seq 1200); do
    [ "$(ls "$1/frequencies" 2>/dev/null | grep -c '\.json$')" -ge "$2" ] && return 0
    sleep 0.05
  done
  return 1
}
# folder_clean DIR: no lock, no temporary and no empty file left anywhere under DIR.
folder_clean() {
  local bad
  bad=$(find "$1" \( -name seabem.lock -o -name '*.tmp.*' -o \( -type f -empty \) \) -print)
  [ -z "$bad" ] || { echo "left behind: $bad"; return 1; }
}
calc() { awk "BEGIN { print $* }"; }
holds() { awk "BEGIN { exit !($*) }"; }
# data FILE: a table without its '#' header (the header has the deck's path and the version).
data() { grep -v '^#' "$1"; }

cd "$tmp" || exit 1
"$seabem" mesh generate box box704.gdf --length 10 --breadth 2 --draft 1 --resolution 4 >/dev/null
"$seabem" mesh generate box box1584.gdf --length 10 --breadth 2 --draft 1 --resolution 6 >/dev/null
"$seabem" mesh generate box box2816.gdf --length 10 --breadth 2 --draft 1 --resolution 8 >/dev/null
deck() {  # deck NAME MESH OUTD [more cards]: 20 head-sea frequencies, no symmetry used
  local name=$1 mesh=$2 outd=$3; shift 3
  printf 'MESH %s\nCOG 0 0 -0.5\nFREQ RANGE 0.5 1.45 0.05\nDIRN 180\nSYMM none\nOUTD %s\n' "$mesh" "$outd" > "$name"
  for c in "$@"; do echo "$c" >> "$name"; done
}
opts=(--no-report --threads 1)
run() { "$seabem" run "$@" "${opts[@]}"; }  # not for a background run: $! would be the subshell's pid

# --help names the new exit code.
"$seabem" --help > help.txt 2>&1
check grep -q '143 by SIGTERM' help.txt

# 1. Two runs into one folder: the second refuses (exit 2) naming the first's pid, and writes nothing.
deck a.deck box704.gdf out_a
"$seabem" run a.deck "${opts[@]}" --quiet > /dev/null 2> a.err &
pid_a=$!
wait_for_cache out_a 1 || fail "lock: the first run wrote no frequency" a.err
check grep -q "^pid $pid_a\$" out_a/seabem.lock
run a.deck --quiet > /dev/null 2> b.err
rc=$?
if [ $rc -ne 2 ] || ! grep -q "seabem.lock: another seabem process (pid $pid_a, host .*) is writing into" b.err; then
  fail "lock: second run exit $rc, expected 2 naming pid $pid_a" b.err
else passes=$((passes+1)); fi
check grep -q "^pid $pid_a\$" out_a/seabem.lock  # the refused run left the first's lock alone

# 2. SIGTERM as Ctrl-C: the message, exit 143, the lock gone, the folder marked interrupted.
kill -TERM $pid_a
wait $pid_a
rc=$?
if [ $rc -ne 143 ] || ! grep -q 'interrupted after [0-9]* of 20 frequencies (SIGTERM).*--resume' a.err; then
  fail "SIGTERM: exit $rc, expected 143" a.err
else passes=$((passes+1)); fi
check test ! -e out_a/run.complete
check folder_clean out_a
check test "$(json out_a/summary.json 'j["state"], j["complete"]')" = "interrupted False"
solved=$(json out_a/summary.json 'j["frequencies"]["solved"]')
check test "$solved" -eq "$(ls out_a/frequencies | wc -l)"
check test "$solved" -lt 20
# seabem report refuses the incomplete folder (exit 2) and says how to go on.
"$seabem" report out_a --quiet > /dev/null 2> report.err
rc=$?
if [ $rc -ne 2 ] || ! grep -q 'did not finish (no run.complete.*--resume.*--incomplete' report.err; then
  fail "report of an incomplete folder: exit $rc, expected 2" report.err
else passes=$((passes+1)); fi
# --resume completes it: the folder is complete, the cached frequencies reused.
run a.deck --resume > resume.log 2>&1
check test $? -eq 0
check grep -q "^seabem: $solved frequencies reused from an earlier run" resume.log
check test -f out_a/run.complete
check test "$(json out_a/summary.json 'j["state"], j["complete"]')" = "complete True"
check folder_clean out_a
cp out_a/rao.csv rao_reference.csv

# 3. A run killed outright (SIGKILL) leaves its lock file: the next run takes it over with a warning
# naming the dead pid.
deck k.deck box704.gdf out_k
"$seabem" run k.deck "${opts[@]}" --quiet > /dev/null 2> k.err &
pid_k=$!
wait_for_cache out_k 1 || fail "kill: the run wrote no frequency" k.err
kill -KILL $pid_k
wait $pid_k 2>/dev/null
check grep -q "^pid $pid_k\$" out_k/seabem.lock
run k.deck --resume --quiet > /dev/null 2> k2.err
rc=$?
check test $rc -eq 0
check grep -q "seabem: warning: .*seabem.lock: took over the lock of a seabem process that no longer runs (pid $pid_k," k2.err
check folder_clean out_k
check test -f out_k/run.complete

# 4. A second Ctrl-C abandons the frequency in progress within a second (2816 panels in two symmetry
# classes, SYMM xz: about 0.35 s a frequency on two cores, the assembly checked tile by tile and the
# LUs of 1408 unknowns between blocks; the signals 0.05 s apart, both within the second frequency);
# the finished frequencies stay cached, the abandoned one not.
printf 'MESH box2816.gdf\nCOG 0 0 -0.5\nFREQ RANGE 0.5 1.45 0.05\nDIRN 180\nSYMM xz\nOUTD out_c\n' > c.deck
start=$(date +%s.%N)
"$seabem" run c.deck "${opts[@]}" --quiet > /dev/null 2> c.err &
pid_c=$!
wait_for_cache out_c 1 || fail "abandon: the run wrote no frequency" c.err
per_frequency=$(calc "$(date +%s.%N) - $start")
kill -INT $pid_c
sleep 0.05
kill -INT $pid_c
t0=$(date +%s.%N)
wait $pid_c
rc=$?
latency=$(calc "$(date +%s.%N) - $t0")
echo "second Ctrl-C: exit after $latency s (a frequency with the start-up: $per_frequency s)"
check test $rc -eq 130
check grep -q 'abandoning the frequency in progress' c.err
check holds "$latency < 1.0"
check holds "$per_frequency > 2 * $latency"  # the test can tell abandoning from finishing
check test "$(ls out_c/frequencies | wc -l)" -eq "$(json out_c/summary.json 'j["frequencies"]["solved"]')"
check test "$(ls out_c/frequencies | wc -l)" -eq 1  # the second, in progress at both signals, abandoned
check folder_clean out_c

# 5. The outputs of an earlier run that this run does not write go (named on the log); the user's
# files and the cache stay.
deck s1.deck box704.gdf out_a 'JOB first' 'CUTS X 0.5'
run s1.deck --resume > s1.log 2>&1 || fail "stale: the run with cuts failed" s1.log
check test -f out_a/loads.csv
check test -f out_a/first.nc
echo "the user's notes" > out_a/notes.txt
run a.deck --resume > s2.log 2>&1 || fail "stale: the second run failed" s2.log
for f in loads.csv first.1 first.3 first.4 first.hst first.nc; do
  check test ! -e "out_a/$f"
  check grep -q "removed the outputs of an earlier run from .*$f" s2.log
done
check test -f out_a/notes.txt
check test -f out_a/seabem.nc
check test -z "$(grep notes.txt out_a/run.complete)"  # the marker lists seabem's files only
data rao_reference.csv > r1; data out_a/rao.csv > r2
check cmp -s r1 r2

# 6. A cache entry edited into another valid JSON document is solved again with a warning, and the
# results are those of the untouched run.
entry=$(ls out_a/frequencies/*.json | sed -n 5p)
original=$(json "$entry" 'j["added_mass"][0][0]')
"$py" - "$entry" <<'P'
import json, sys
j = json.load(open(sys.argv[1]))
j["added_mass"][0][0] *= 2
json.dump(j, open(sys.argv[1], "w"))
P
run a.deck --resume > edit.log 2>&1
check test $? -eq 0
check grep -q "warning: cache entry .*/$(basename "$entry"): the content does not match its checksum.*solved again" edit.log
check grep -q '^seabem: 19 frequencies reused' edit.log
data out_a/rao.csv > r3
check cmp -s r1 r3
check test "$(json "$entry" 'j["added_mass"][0][0]')" = "$original"  # the entry solved again replaces it

# 7. Memory: a limit below the estimate is refused before any output (exit 2, no folder made); under
# ulimit -v the address-space room is what the run compares with (2816 panels without symmetry: S
# and D alone are 254 MB, more than the 400 MB of address space leave once the process's libraries
# are mapped: about 190 MiB with PETSc and MUMPS). Room for OpenBLAS's 128 MiB buffer must remain:
# without it OpenBLAS retries its allocation for ever (docs/solver.md).
run a.deck --memory-limit 0.001 --quiet > /dev/null 2> mem.err
rc=$?
if [ $rc -ne 2 ] || ! grep -q 'a.deck: .*--memory-limit allows' mem.err; then fail "memory limit: exit $rc" mem.err
else passes=$((passes+1)); fi
deck m.deck box2816.gdf out_m 'FREQ 1.0'
sed -i '/RANGE/d' m.deck
(ulimit -v 400000; run m.deck --quiet > /dev/null 2> mem2.err)
rc=$?
if [ $rc -ne 2 ] || ! grep -q 'address-space limit (ulimit -v)' mem2.err; then fail "ulimit -v: exit $rc" mem2.err
else passes=$((passes+1)); fi
check test ! -e out_m
# Without the check (--memory-limit 0), the allocation fails in every frequency: exit 3, the folder
# marked failed, no WAMIT, NetCDF or empty file.
(ulimit -v 400000; run m.deck --memory-limit 0 --quiet > /dev/null 2> mem3.err)
rc=$?
if [ $rc -ne 3 ] || ! grep -q 'no frequency was solved' mem3.err; then fail "allocation failure: exit $rc" mem3.err
else passes=$((passes+1)); fi
check test "$(json out_m/summary.json 'j["state"]')" = failed
# 8. The compressed operators (SOLV COMPRESSED) need a fraction of that: within a budget
# that refuses the dense solve of the same mesh (--memory-limit 0.25 GiB) they run; a budget below
# even their estimate is refused naming them. (Not under ulimit -v: OpenBLAS retries its 128 MiB
# buffer's allocation for ever when the address space is short.)
deck h.deck box2816.gdf out_h 'FREQ 1.0' 'SOLV DENSE'
sed -i '/RANGE/d' h.deck
run h.deck --memory-limit 0.25 --quiet > /dev/null 2> h0.err
rc=$?
if [ $rc -ne 2 ] || ! grep -q 'S and D' h0.err; then fail "dense within 0.25 GiB: exit $rc" h0.err
else passes=$((passes+1)); fi
sed -i 's/^SOLV DENSE$/SOLV COMPRESSED/' h.deck
run h.deck --memory-limit 0.25 --quiet > /dev/null 2> h.err
rc=$?
if [ $rc -ne 0 ]; then fail "compressed under ulimit -v: exit $rc" h.err; else passes=$((passes+1)); fi
check grep -q '"method": "H-matrix' out_h/summary.json
run h.deck --memory-limit 0.001 --quiet > /dev/null 2> h2.err
rc=$?
if [ $rc -ne 2 ] || ! grep -q 'compressed operators and near-field LU' h2.err; then fail "compressed memory limit: exit $rc" h2.err
else passes=$((passes+1)); fi
check test -z "$(ls out_m | grep -E '^seabem\.(1|3|4|nc|hst)$|^rao.csv$|^run.complete$')"
check folder_clean out_m

# 8. The estimate against the measured peak: 2816 panels (four symmetry classes), one frequency.
printf 'MESH box2816.gdf\nCOG 0 0 -0.5\nFREQ 1.0\nDIRN 180\nOUTD out_p\n' > p.deck
run p.deck --quiet > /dev/null 2> p.err || fail "memory estimate run failed" p.err
ratio=$(json out_p/run.complete 'j["memory"]["peak_resident_bytes"] / j["memory"]["estimated_peak_bytes"]')
echo "peak RSS / estimate at 2816 panels: $ratio"
check holds "$ratio > 0.7 && $ratio < 1.3"

# 9. A full disk: on a 192 KiB tmpfs (root and mount permitted), else skipped loudly. The run fails
# (exit 1, not 0), the folder has no run.complete, no lock, no temporary and no empty file.
mkdir -p "$mnt"
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP disk full on a tmpfs: not root"; skips=$((skips+1))
elif ! mount -t tmpfs -o size=192k tmpfs "$mnt" 2> mount.err; then
  echo "SKIP disk full on a tmpfs: mount not permitted: $(cat mount.err)"; skips=$((skips+1))
else
  cp box704.gdf "$mnt/"
  deck "$mnt/d.deck" box704.gdf out
  run "$mnt/d.deck" --quiet > /dev/null 2> disk.err
  rc=$?
  if [ $rc -eq 0 ] || ! grep -Eq 'No space left on device|disk full' disk.err; then
    fail "disk full: exit $rc, expected a failure naming the full disk" disk.err
  else passes=$((passes+1)); fi
  check test -d "$mnt/out"
  check test ! -e "$mnt/out/run.complete"
  check folder_clean "$mnt/out"
  "$seabem" report "$mnt/out" --quiet > /dev/null 2>&1
  check test $? -eq 2
  umount "$mnt"
fi
# The same through a file-size limit (ulimit -f, SIGXFSZ ignored: writes fail with EFBIG), which needs
# no privilege: a file larger than 16 KiB cannot be written.
(trap '' XFSZ; ulimit -f 16; run a.deck --resume --quiet > /dev/null 2> fsize.err)
rc=$?
if [ $rc -ne 1 ] || ! grep -q 'File too large' fsize.err; then fail "file-size limit: exit $rc, expected 1" fsize.err
else passes=$((passes+1)); fi
check test ! -e out_a/run.complete
check folder_clean out_a
check test "$(json out_a/summary.json 'j["state"]')" = failed

# seabem strip with PNLA: Ctrl-C during the pseudo-nonlinear cases stops after the case in progress;
# the strip tables and the cases solved are written (pseudo_nonlinear.csv says where it stopped), no
# run.complete (the folder is incomplete), exit 130, no lock.
printf 'MESH box704.gdf\nCOG 0 0 -0.5\nFREQ RANGE 0.8 2.0 0.1\nDIRN 180\nPNLA 0.05 0.1 0.15 0.2\nOUTD out_pnl\n' > pnl.deck
"$seabem" strip pnl.deck > pnl.out 2> pnl.err &
pid_p=$!
for _ in $(seq 1200); do grep -q 'pseudo-nonlinear strip theory (PNLA)' pnl.out && break; sleep 0.05; done
sleep 1
kill -INT $pid_p
wait $pid_p
check test $? -eq 130
check grep -q 'interrupted (SIGINT) after' pnl.err
check grep -q '^# interrupted after' out_pnl/strip/pseudo_nonlinear.csv
rows=$(data out_pnl/strip/pseudo_nonlinear.csv | tail -n +2 | wc -l)
check holds "$rows >= 2 && $rows < 2 * 13 * 4"
check test -s out_pnl/strip/rao.csv
check test ! -e out_pnl/strip/run.complete
check folder_clean out_pnl

echo "cli_faults: $passes passed, $fails failed, $skips skipped"
[ $fails -eq 0 ]
