#!/usr/bin/env bash
# CLI error paths: every bad input gives a clear message naming the file (and the line where there
# is one), "seabem: error:" printed once, and the documented exit code (docs/conventions.md,
# `seabem --help`): 2 bad input, 1 numerical/internal error, 64 bad command line, 130 interrupted,
# never a crash or a silent result. Also: `seabem --version` and the output headers state the same
# version.
set -u
seabem=$1
shared=${2:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0

# expect_code NAME CODE PATTERN CMD...: the command must exit CODE, stderr must match PATTERN and
# say "seabem: error:" exactly once, never "seabem: error: seabem:".
expect_code() {
  local name=$1 code=$2 pattern=$3; shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [ $rc -ne "$code" ]; then
    echo "FAIL $name: exit code $rc, expected $code"; cat "$tmp/err"; fails=$((fails+1)); return
  fi
  if ! grep -Eq "$pattern" "$tmp/err"; then
    echo "FAIL $name: stderr does not match /$pattern/:"; cat "$tmp/err"; fails=$((fails+1)); return
  fi
  if [ "$(grep -o 'seabem: error:' "$tmp/err" | wc -l)" -ne 1 ] || grep -q 'error: seabem' "$tmp/err"; then
    echo "FAIL $name: 'seabem: error:' not printed exactly once:"; cat "$tmp/err"; fails=$((fails+1)); return
  fi
  passes=$((passes+1))
}
# expect_error NAME PATTERN CMD...: bad input data, exit code 2.
expect_error() { local name=$1; shift; expect_code "$name" 2 "$@"; }
check() { if "$@"; then passes=$((passes+1)); else echo "FAIL: $*"; fails=$((fails+1)); fi; }

# A good 1 x 1 x 1 box below z = 0 (wetted surface: 5 panels, open at z = 0), GDF.
cat > "$tmp/box.gdf" <<'G'
box
1.0 9.81
0 0
5
-0.5 -0.5 -1   0.5 -0.5 -1   0.5 0.5 -1   -0.5 0.5 -1
-0.5 -0.5 -1  -0.5 -0.5 0    0.5 -0.5 0    0.5 -0.5 -1
0.5 -0.5 -1    0.5 -0.5 0    0.5 0.5 0     0.5 0.5 -1
0.5 0.5 -1     0.5 0.5 0    -0.5 0.5 0    -0.5 0.5 -1
-0.5 0.5 -1   -0.5 0.5 0    -0.5 -0.5 0   -0.5 -0.5 -1
G
# The bottom above must be seen from the fluid (below): reverse it if needed is the reader's job; the
# test only needs that the good box passes.
"$seabem" mesh info "$tmp/box.gdf" >/dev/null 2>"$tmp/err" || { echo "FAIL good box rejected:"; cat "$tmp/err"; fails=$((fails+1)); }

expect_error missing-file 'nonexistent\.gdf' "$seabem" mesh info "$tmp/nonexistent.gdf"
: > "$tmp/empty.gdf"
expect_error empty-file 'empty\.gdf' "$seabem" mesh info "$tmp/empty.gdf"
head -6 "$tmp/box.gdf" > "$tmp/truncated.gdf"
expect_error truncated-gdf 'truncated\.gdf' "$seabem" mesh info "$tmp/truncated.gdf"
sed '5s/0.5 -0.5 -1/0.5 abc -1/' "$tmp/box.gdf" > "$tmp/text.gdf"
expect_error text-in-number 'text\.gdf:5' "$seabem" mesh info "$tmp/text.gdf"
sed '6s/-0.5 -0.5 -1/nan -0.5 -1/' "$tmp/box.gdf" > "$tmp/nan.gdf"
expect_error nan-in-gdf 'nan\.gdf:6' "$seabem" mesh info "$tmp/nan.gdf"
sed '4s/5/7/' "$tmp/box.gdf" > "$tmp/count.gdf"
expect_error wrong-count 'count\.gdf' "$seabem" mesh info "$tmp/count.gdf"
# A hole: drop one side panel (the surface is no longer closed below the waterline).
head -5 "$tmp/box.gdf" | sed '4s/5/4/' > "$tmp/hole.gdf"; sed -n 7,9p "$tmp/box.gdf" >> "$tmp/hole.gdf"
expect_error hole 'hole\.gdf.*hole' "$seabem" mesh info "$tmp/hole.gdf"
# Mixed normals: one side panel reversed.
sed '7s/.*/0.5 0.5 -1  0.5 0.5 0  0.5 -0.5 0  0.5 -0.5 -1/' "$tmp/box.gdf" > "$tmp/mixed.gdf"
expect_error mixed-normals 'mixed\.gdf.*mixed' "$seabem" mesh info "$tmp/mixed.gdf"
echo "solid x" > "$tmp/bad.stl"; echo "facet normal 0 0 1" >> "$tmp/bad.stl"; echo "outer loop" >> "$tmp/bad.stl"; echo "vertex 0 0 zz" >> "$tmp/bad.stl"
expect_error bad-stl 'bad\.stl' "$seabem" mesh info "$tmp/bad.stl"
printf '2 0\n1 0 0 -1\n' > "$tmp/trunc.dat"
expect_error truncated-nemoh 'trunc\.dat' "$seabem" mesh info "$tmp/trunc.dat"
printf 'garbage\n' > "$tmp/x.pnl"
expect_error bad-pnl 'x\.pnl' "$seabem" mesh info "$tmp/x.pnl"
# Decks.
printf 'MESH box.gdf\nFREQ 1 2\nDPHT 20\n' > "$tmp/typo.deck"
expect_error deck-typo 'typo\.deck:3:1.*did you mean DPTH' "$seabem" run "$tmp/typo.deck"
printf 'MESH box.gdf\nFREQ 0.5 x 1\n' > "$tmp/num.deck"
expect_error deck-number 'num\.deck:2:10' "$seabem" run "$tmp/num.deck"
printf 'MESH box.gdf\nFREQ 1\nDPTH 0.5\n' > "$tmp/shallow.deck"
expect_error deck-shallow 'shallow\.deck.*not deeper than the draft' "$seabem" run "$tmp/shallow.deck"
printf 'MESH box.gdf\nFREQ 1\nMASS 100\n' > "$tmp/light.deck"
expect_error deck-mass 'light\.deck.*far from the displacement' "$seabem" run "$tmp/light.deck"
printf 'MESH nothere.gdf\nFREQ 1\n' > "$tmp/nomesh.deck"
expect_error deck-missing-mesh 'nothere\.gdf' "$seabem" run "$tmp/nomesh.deck"
# A WAMIT .pot (docs/wamit_input.md): a missing .frc names the path looked for; a bad value names
# the .pot's line and column.
printf 'header\n -1\n 1 1\n 1\n 5.0\n 1\n 0.0\n 1\n box.gdf\n 0 0 0 0\n 1 1 1 1 1 1\n' > "$tmp/wam.pot"
expect_error wamit-no-frc 'no force control file.*wam\.frc' "$seabem" run "$tmp/wam.pot"
printf 'frc\n 1 0 1 1 0 0 0 0 0\n 1025.0\n 0 0 -0.1\n 1 0 0\n 0 1 0\n 0 0 x\n' > "$tmp/wam.frc"
expect_error wamit-bad-frc 'wam\.frc:7:6: expected XPRDCT' "$seabem" run "$tmp/wam.pot"
# A mass far from the displacement: the coefficients are written, the motions refused (HYDR ONLY / MCHK OFF).
[ -e "$tmp/light_out/coefficients.csv" ] || { echo "FAIL: no coefficients for a deck whose motions are refused"; fails=$((fails+1)); }
[ ! -e "$tmp/light_out/rao.csv" ] || { echo "FAIL: motions written for a refused mass"; fails=$((fails+1)); }
[ ! -e "$tmp/shallow_out/coefficients.csv" ] || { echo "FAIL: output written for a rejected deck"; fails=$((fails+1)); }
expect_error green-bad-point 'expected three numbers' "$seabem" green eval --omega 1 --field 1,2 --source 0,0,-1
expect_error report-not-a-folder 'nowhere.*not a folder' "$seabem" report "$tmp/nowhere"
# A broken invariant found later (SEABEM_REQUIRE): exit 1, its "seabem: " prefix not repeated.
expect_code require-message 1 '^seabem: error: generate_hull: dimensions must be positive' \
  "$seabem" mesh generate box "$tmp/neg.gdf" --length -1
# Command-line errors (CLI11): exit 64 with the hint.
expect_code usage-missing-deck 64 'seabem: error: deck is required' "$seabem" run
expect_code usage-unknown-option 64 'seabem: error: .*--nope' "$seabem" run --nope "$tmp/light.deck"
expect_code usage-no-subcommand 64 'seabem: error: .*subcommand' "$seabem"
grep -q 'Run with --help' "$tmp/err" || { echo "FAIL usage hint missing"; fails=$((fails+1)); }
# --help states the exit codes; --version the version, which every output header repeats.
"$seabem" --help > "$tmp/help" 2>&1
check grep -q 'Exit codes: 0 success; 1 .*; 2 .*; 3 .*; 64 .*; 130 ' "$tmp/help"
version=$("$seabem" --version)
check test "$?" -eq 0
echo "$version" | grep -Eq '^seabem [0-9]+\.[0-9]+\.[0-9]+ \(git [^ )]+\)$' || { echo "FAIL --version: '$version'"; fails=$((fails+1)); }
# The revision is the source tree's (git describe, refreshed at every build), "unknown" outside git.
source_dir=$(cd "$(dirname "$0")/.." && pwd)
if described=$(git -C "$source_dir" describe --always --dirty --abbrev=12 2>/dev/null); then
  # a tree edited since the binary was built may have turned dirty: compare the commits
  check test "${described%-dirty}" = "$(echo "$version" | sed -E 's/.*\(git ([^ )]+)\)$/\1/; s/-dirty$//')"
fi
printf 'MESH box.gdf\nFREQ 1 2\nOUTD ok_out\n' > "$tmp/ok.deck"
"$seabem" run "$tmp/ok.deck" --quiet --no-report >/dev/null 2>"$tmp/err" || { echo "FAIL good run:"; cat "$tmp/err"; fails=$((fails+1)); }
for f in rao.csv coefficients.csv excitation.csv rao_nondimensional.csv; do
  head -1 "$tmp/ok_out/$f" | grep -q "^# $version " || { echo "FAIL $f header: $(head -1 "$tmp/ok_out/$f")"; fails=$((fails+1)); }
done
number=$(echo "$version" | sed -E 's/^seabem ([0-9.]+) .*/\1/')
check grep -q "\"seabem_version\": \"$number\"" "$tmp/ok_out/summary.json"
# Provenance: line 3 of every CSV header names the build, the settings and the inputs' fingerprint,
# the same in every file, in summary.json (with the deck's own hash) and in the NetCDF attributes.
provenance=$(sed -n 3p "$tmp/ok_out/rao.csv")
echo "$provenance" | grep -Eq "^# provenance: $(echo "$version" | sed 's/[()]/\\&/g'); Green function: deep water .*solver: SOLV AUTO .*fingerprint [0-9a-f]{16} " ||
  { echo "FAIL provenance line: $provenance"; fails=$((fails+1)); }
for f in coefficients.csv excitation.csv rao_nondimensional.csv; do
  check test "$(sed -n 3p "$tmp/ok_out/$f")" = "$provenance"
done
/usr/bin/python3 - "$tmp/ok_out" "${provenance#\# }" <<'P' || { echo "FAIL provenance in summary.json / NetCDF"; fails=$((fails+1)); }
import glob, json, re, sys
out, line = sys.argv[1], sys.argv[2]
s = json.load(open(out + "/summary.json"))
assert s["provenance"] == line, (s["provenance"], line)
assert re.fullmatch(r"[0-9a-f]{16}", s["deck_hash"]), s["deck_hash"]
assert s["seabem_revision"] in line
try:
    import netCDF4
except ImportError:
    sys.exit(0)
for nc in glob.glob(out + "/*.nc"):
    assert netCDF4.Dataset(nc).provenance == line, nc
P

# Ctrl-C: the run stops after the frequency in progress, keeps the finished ones, exits 130, and
# --resume finishes the rest (a 704-panel box, 20 frequencies, solved without symmetry).
"$seabem" mesh generate box "$tmp/box704.gdf" --length 10 --breadth 2 --draft 1 --resolution 4 >/dev/null
printf 'MESH box704.gdf\nCOG 0 0 -0.5\nFREQ RANGE 0.5 1.45 0.05\nDIRN 180\nSYMM none\nOUTD int_out\n' > "$tmp/int.deck"
"$seabem" run "$tmp/int.deck" --quiet --no-report --threads 1 >/dev/null 2>"$tmp/int_err" &
pid=$!
for _ in $(seq 600); do
  ls "$tmp/int_out/frequencies"/*.json >/dev/null 2>&1 && break
  sleep 0.05
done
kill -INT $pid
wait $pid
rc=$?
done_count=$(ls "$tmp/int_out/frequencies" | wc -l)
if [ $rc -ne 130 ] || ! grep -q 'interrupted after .* of 20 frequencies.*--resume' "$tmp/int_err" || [ "$done_count" -ge 20 ]; then
  echo "FAIL interrupt: exit code $rc, $done_count frequencies:"; cat "$tmp/int_err"; fails=$((fails+1))
else
  passes=$((passes+1))
  "$seabem" run "$tmp/int.deck" --resume --no-report --threads 1 > "$tmp/int_out.log" 2>&1
  rc=$?
  check test $rc -eq 0
  check grep -q "$done_count frequencies reused from an earlier run" "$tmp/int_out.log"
  check test "$(ls "$tmp/int_out/frequencies" | wc -l)" -eq 20
fi

# AQWA decks (the box fixture, changed here): errors name the deck and the line of the element at
# fault, never an intermediate .gdf, "stoi" or line 0 (docs/aqwa_decks.md); exit code 2.
aqwa="$(dirname "$0")/data/aqwa/box_barge.dat"
sed '57s/.*/* element removed/' "$aqwa" > "$tmp/hole.dat"
expect_error aqwa-hole 'hole\.dat:55:21: bad panels of structure1.*a hole\): lines 55, 56, 59 and 65' \
  "$seabem" run --quiet --no-report "$tmp/hole.dat"
check test "$(grep -c '\.gdf' "$tmp/err")" -eq 0
sed '54s/( 1001)/( 99999999999)/' "$aqwa" > "$tmp/overflow.dat"
expect_error aqwa-overflow 'overflow\.dat:54:25: expected an integer from -2147483648 to 2147483647' \
  "$seabem" run --quiet --no-report "$tmp/overflow.dat"

echo "cli_errors: $passes passed, $fails failed"
[ $fails -eq 0 ]
