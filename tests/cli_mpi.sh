#!/usr/bin/env bash
# `mpirun -np P seabem run DECK` (docs/cluster.md):
#  - 2 ranks write the files of a serial run (every number to 1e-12 relative) for a forward-speed
#    deck with sectional loads (panel pressures sent between ranks), sea states and resonance
#    refinement (its rounds distributed too);
#  - --resume under MPI reuses the frequencies left in OUTD/frequencies and solves the others;
#  - 3 ranks with fewer problems than ranks;
#  - SOLV DISTRIBUTED: every frequency solved by 2 ranks together (PETSc GMRES, MUMPS) agrees with
#    a serial SOLV COMPRESSED run to 1e-6 of each column's largest value, at forward speed with
#    loads, sea states and refinement, and its summary names the method;
#  - a bad deck under MPI ends every rank with exit 2 (no rank left waiting).
set -u
seabem=$1
mpirun=$(command -v mpirun) || { echo "mpirun not found (install openmpi-bin: scripts/seabem-dev install)"; exit 1; }
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
check() { if "$@"; then passes=$((passes+1)); else echo "FAIL: $*"; fails=$((fails+1)); fi; }
mpi() { OMP_NUM_THREADS=1 timeout 600 "$mpirun" --allow-run-as-root --oversubscribe --bind-to none -np "$@"; }
cd "$tmp"

"$seabem" mesh generate catamaran cat.gdf --length 11.91 --breadth 1.5 --draft 0.65 --separation 4.5 --resolution 5 \
  --closed --freeboard 0.6 >/dev/null
deck() {
  cat <<D
JOB  mpi
MESH cat.gdf
MOVE 5.955 0 0
COG  5.955 0 0.45
GYRA 1.7 3.0 3.0
DPTH 20
WLEN 0.5 0.8 1.0 1.3 1.6 2.0 3.0 5.0
DIRN 120 180
FWDS 1.54
CUTS X 0.5
SEAS ITTC 0.88 5.79
REFN MAX 4
${2:-}
OUTD $1
D
}
deck serial > serial.deck
deck two > two.deck
OMP_NUM_THREADS=1 "$seabem" run serial.deck --quiet --no-report > serial.log 2>&1
check test $? -eq 0
mpi 2 "$seabem" run two.deck --quiet --no-report > two.log 2>&1
check test $? -eq 0

same() {  # every CSV of OUTD $2 equals $1's to 1e-12 relative; the solver record of summary.json too
  $py - "$1" "$2" <<'P'
import csv, json, os, sys
a, b = sys.argv[1], sys.argv[2]
worst, where, files = 0.0, "", 0
for f in sorted(os.listdir(a)):
    if not f.endswith(".csv"):
        continue
    files += 1
    ra = [l for l in open(os.path.join(a, f)) if not l.startswith("#")]
    rb = [l for l in open(os.path.join(b, f)) if not l.startswith("#")]
    assert len(ra) == len(rb), (f, len(ra), len(rb))
    for la, lb in zip(ra, rb):
        for x, y in zip(la.strip().split(","), lb.strip().split(",")):
            try:
                fx, fy = float(x), float(y)
            except ValueError:
                assert x == y, (f, x, y)
                continue
            d = abs(fx - fy) / max(abs(fx), abs(fy), 1e-300) if fx != fy else 0.0
            if d > worst:
                worst, where = d, f"{f}: {x} vs {y}"
sa, sb = (json.load(open(os.path.join(d, "summary.json"))) for d in (a, b))
assert sa["solver"] == sb["solver"], (sa["solver"], sb["solver"])
assert sa["resonance_refinement"]["added_rad_s"] == sb["resonance_refinement"]["added_rad_s"]
assert files >= 7, files
print(f"{files} CSV files, largest relative difference {worst:.2e} {where}")
assert worst <= 1e-12
P
}
check same serial two
check test -f two/run.complete
check grep -q '"largest_change"' two/summary.json

# --resume under MPI: half of the solved frequencies removed, the rest reused.
ls two/frequencies/*.json | awk 'NR % 2 == 0' | xargs rm -f
mpi 2 "$seabem" run two.deck --resume --no-report > resume.log 2>&1
check test $? -eq 0
check grep -qE "[1-9][0-9]* frequencies reused from an earlier run" resume.log
check same serial two

# Three ranks, fewer new problems than ranks at the refinement rounds.
deck three > three.deck
mpi 3 "$seabem" run three.deck --quiet --no-report > three.log 2>&1
check test $? -eq 0
check same serial three

# Each frequency over both ranks (SOLV DISTRIBUTED): the tolerances of the compression (1e-6) and
# of GMRES (1e-8), not bit for bit.
close() {  # every CSV value but phases (which wrap at +-180) to 1e-6 of its column's largest
  $py - "$1" "$2" <<'P'
import os, sys
a, b = sys.argv[1], sys.argv[2]
files = 0
for f in sorted(os.listdir(a)):
    if not f.endswith(".csv"):
        continue
    files += 1
    ra = [l.strip().split(",") for l in open(os.path.join(a, f)) if not l.startswith("#")]
    rb = [l.strip().split(",") for l in open(os.path.join(b, f)) if not l.startswith("#")]
    assert len(ra) == len(rb) and ra[0] == rb[0], (f, len(ra), len(rb))
    if "m0" in ra[0]:  # statistics of responses that are round-off (1e-16 m): their periods are noise
        m0, unit = ra[0].index("m0"), ra[0].index("unit")
        top = {}
        for r in ra[1:]:
            top[r[unit]] = max(top.get(r[unit], 0.0), float(r[m0]))
        keep = [i for i, r in enumerate(ra) if i == 0 or float(r[m0]) > 1e-12 * top[r[unit]]]
        ra, rb = [ra[i] for i in keep], [rb[i] for i in keep]
    worst = 0.0
    for c, name in enumerate(ra[0]):
        if "phase" in name:
            continue
        try:
            x = [float(r[c]) for r in ra[1:]]
            y = [float(r[c]) for r in rb[1:]]
        except ValueError:
            assert [r[c] for r in ra[1:]] == [r[c] for r in rb[1:]], (f, name)
            continue
        scale = max(max(abs(v) for v in x), 1e-300)
        worst = max(worst, max(abs(u - v) for u, v in zip(x, y)) / scale)
    print(f"{f}: largest difference {worst:.1e} of its column's largest value")
    assert worst <= 1e-6, f
assert files >= 7, files
P
}
deck compressed "SOLV COMPRESSED" > compressed.deck
OMP_NUM_THREADS=1 "$seabem" run compressed.deck --quiet --no-report > compressed.log 2>&1
check test $? -eq 0
deck distributed "SOLV DISTRIBUTED" > distributed.deck
mpi 2 "$seabem" run distributed.deck --quiet --no-report > distributed.log 2>&1
check test $? -eq 0
check close compressed distributed
check grep -q '"method": ".*PETSc GMRES with MUMPS near-field LU over 2 MPI ranks' distributed/summary.json

# A bad deck: every rank ends with the input error's exit code.
printf 'MESH cat.gdf\nFREQ 1 x\n' > bad.deck
mpi 2 "$seabem" run bad.deck > bad.log 2>&1
code=$?
check test $code -eq 2
check grep -q "bad.deck:2:8" bad.log

echo "cli_mpi: $passes passed, $fails failed"
test $fails -eq 0
