#!/usr/bin/env bash
# The malformed-input corpus of `seabem run` (docs/deck.md, "Reading" and "Checks"): each case is a
# deck (and its mesh) written here into a folder of its own, with OUTD out. An input error must
# exit with code 2 within the time bound, name the file and line at fault, say "seabem: error:"
# once, and leave OUTD empty or absent. Warnings must be printed and, for a run that finishes,
# stored in summary.json's "warnings" list.
set -u
seabem=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
passes=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

# A 1 x 1 x 1 box below z = 0, open at the waterline (5 panels): the corpus's good mesh.
box_gdf() {
  cat <<'G'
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
}

# case NAME DECK_TEXT: a folder $tmp/NAME with box.gdf and NAME.deck; prints the deck's path.
case_dir() {
  local name=$1 text=$2
  mkdir -p "$tmp/$name"
  box_gdf >"$tmp/$name/box.gdf"
  printf '%b' "$text" >"$tmp/$name/$name.deck"
  echo "$tmp/$name/$name.deck"
}

# run_deck DECK: runs it (at most 60 s), stdout/stderr into $tmp/out, $tmp/err; sets rc.
run_deck() {
  timeout 60 "$seabem" run "$1" --quiet --no-report --threads 1 >"$tmp/out" 2>"$tmp/err"
  rc=$?
}

outd_empty() { [ ! -e "$1" ] || [ -z "$(ls -A "$1")" ]; }

# expect_bad NAME CODE PATTERN DECK_TEXT: exit CODE, stderr matching PATTERN (which names file:line),
# one "seabem: error:", OUTD ($tmp/NAME/out) empty or absent afterwards.
expect_bad() {
  local name=$1 code=$2 pattern=$3 deck
  deck=$(case_dir "$name" "$4")
  run_deck "$deck"
  if [ "$rc" -ne "$code" ]; then
    fail "$name: exit code $rc, expected $code:"; cat "$tmp/err"; return
  fi
  if ! grep -Eq "$pattern" "$tmp/err"; then
    fail "$name: stderr does not match /$pattern/:"; cat "$tmp/err"; return
  fi
  if [ "$(grep -o 'seabem: error:' "$tmp/err" | wc -l)" -ne 1 ]; then
    fail "$name: 'seabem: error:' not printed exactly once:"; cat "$tmp/err"; return
  fi
  if ! outd_empty "$tmp/$name/out"; then
    fail "$name: OUTD not empty: $(ls -A "$tmp/$name/out")"; return
  fi
  passes=$((passes + 1))
}

# expect_good NAME PATTERN DECK_TEXT: exit 0 and a warning matching PATTERN on stderr and in
# summary.json's "warnings" (when the run writes one).
expect_warning() {
  local name=$1 pattern=$2 deck
  deck=$(case_dir "$name" "$3")
  run_deck "$deck"
  if [ "$rc" -ne 0 ]; then
    fail "$name: exit code $rc, expected 0:"; cat "$tmp/err"; return
  fi
  if ! grep -Eq "seabem: warning: .*$pattern" "$tmp/err"; then
    fail "$name: no warning matching /$pattern/:"; cat "$tmp/err"; return
  fi
  local summary="$tmp/$name/out/summary.json"
  if [ -e "$summary" ] && ! python3 -c 'import json, re, sys
w = json.load(open(sys.argv[1]))["warnings"]
sys.exit(0 if any(re.search(sys.argv[2], x) for x in w) else 1)' "$summary" "$pattern"; then
    fail "$name: summary.json warnings lack /$pattern/"; return
  fi
  passes=$((passes + 1))
}

# ---- 1. every output path inside OUTD --------------------------------------------------------
expect_bad job-parent 2 'job-parent\.deck:1:5: .*file stem' 'JOB ../x\nMESH box.gdf\nFREQ 1\nOUTD out\n'
expect_bad job-absolute 2 'job-absolute\.deck:1:5: .*file stem' "JOB $tmp/abs\nMESH box.gdf\nFREQ 1\nOUTD out\n"
expect_bad job-dotdot 2 'job-dotdot\.deck:1:5: .*file stem' 'JOB ..\nMESH box.gdf\nFREQ 1\nOUTD out\n'
expect_bad outd-empty 2 'outd-empty\.deck:3:6: .*empty' 'MESH box.gdf\nFREQ 1\nOUTD ""\n'
check_no_escape() { [ ! -e "$tmp/x.1" ] && [ ! -e "$tmp/x.nc" ] && [ ! -e "$tmp/abs.1" ]; }
check_no_escape && passes=$((passes + 1)) || fail "files written outside OUTD"
# OUTD names a file: an error at the OUTD card, the file left as it was (empty).
d=$(case_dir outd-file 'MESH box.gdf\nFREQ 1\nOUTD out\n')
: >"$tmp/outd-file/out"
run_deck "$d"
[ "$rc" -eq 2 ] && grep -Eq 'outd-file\.deck:3:1: OUTD: .*exists and is not a folder' "$tmp/err" && [ ! -s "$tmp/outd-file/out" ] \
  && passes=$((passes + 1)) || { fail "outd-file: exit $rc"; cat "$tmp/err"; }

# ---- 2. no non-finite result: overflowing inputs are clean errors at their card -----------------
expect_bad dirn-huge 2 'dirn-huge\.deck:3:6: DIRN: expected directions from -360 to 360' \
  'MESH box.gdf\nFREQ 1\nDIRN 1e308\nOUTD out\n'
expect_bad dens-tiny 2 'dens-tiny\.deck:1:6: DENS: expected a density .* but found 1e-300' 'DENS 1e-300\nMESH box.gdf\nFREQ 1\nOUTD out\n'
expect_bad gyra-huge 2 'gyra-huge\.deck:3:1: GYRA: .*not finite' 'MESH box.gdf\nFREQ 1\nGYRA 1e308 1 1\nOUTD out\n'
expect_bad range-overflow 2 'range-overflow\.deck:2:.*at most 1000000 values' \
  'MESH box.gdf\nFREQ RANGE 0.1 1e300 1e-300\nOUTD out\n'
expect_bad freq-inf 2 'freq-inf\.deck:2:6: ' 'MESH box.gdf\nFREQ 1e400\nOUTD out\n'
expect_bad omega-tiny 2 'omega-tiny\.deck:2:1: FREQ: .*1e-09' 'MESH box.gdf\nFREQ 1e-9\nOUTD out\n'
expect_bad omega-huge 2 'omega-huge\.deck:2:1: FREQ: .*1e\+06' 'MESH box.gdf\nFREQ 1e6\nOUTD out\n'
expect_bad perd-huge 2 'perd-huge\.deck:2:1: PERD: ' 'MESH box.gdf\nPERD 1e9\nOUTD out\n'

# PNLA (pseudo-nonlinear strip theory): amplitudes > 0, 4-360 phase steps; a panel run warns.
expect_bad pnla-negative 2 'pnla-negative\.deck:3:6: PNLA: ' 'MESH box.gdf\nFREQ 1\nPNLA -0.1\nOUTD out\n'
expect_bad pnla-steps 2 'pnla-steps\.deck:3:.*PNLA: expected phase steps from 4 to 360' \
  'MESH box.gdf\nFREQ 1\nPNLA 0.1 STEPS 2\nOUTD out\n'
expect_bad pnla-empty 2 'pnla-empty\.deck:3:.*PNLA: expected wave amplitudes' 'MESH box.gdf\nFREQ 1\nPNLA STEPS 8\nOUTD out\n'
expect_warning pnla-panel 'PNLA is strip theory' 'MESH box.gdf\nFREQ 1\nPNLA 0.1\nOUTD out\n'

# ---- 3. physical sense ---------------------------------------------------------------------
expect_bad cog-far 2 'cog-far\.deck:3:1: COG: .*outside the body' 'MESH box.gdf\nFREQ 1\nCOG 0 0 1e300\nOUTD out\n'
# A mass of 1e308 kg (MCHK OFF: intended) overflows the equation of motion: an error naming the
# frequency, heading and DOF, exit 1, and no RAO file.
d=$(case_dir mass-huge 'MESH box.gdf\nFREQ 1\nMCHK OFF\nMASS 1e308\nOUTD out\n')
run_deck "$d"
[ "$rc" -eq 1 ] && grep -Eq 'seabem: error: the [A-Za-z]+ RAO at omega = 1 rad/s, heading 180 deg is not finite' "$tmp/err" \
  && [ ! -e "$tmp/mass-huge/out/rao.csv" ] && passes=$((passes + 1)) || { fail "mass-huge: exit $rc"; cat "$tmp/err"; }
expect_bad gyra-zero 2 'gyra-zero\.deck:3:1: GYRA: .*not positive definite' \
  'MESH box.gdf\nFREQ 1\nGYRA 0 0 0\nOUTD out\n'
expect_bad iner-negative 2 'iner-negative\.deck:3:1: INER: .*not positive definite' \
  'MESH box.gdf\nFREQ 1\nINER -10 0 0 10 0 10\nOUTD out\n'
expect_bad gyra-far 2 'gyra-far\.deck:3:1: GYRA: .*more than 10 times' 'MESH box.gdf\nFREQ 1\nGYRA 100 100 100\nOUTD out\n'
expect_bad format-word 2 'format-word\.deck:1:14: .*agree with the file.s extension \.gdf' \
  'MESH box.gdf stl\nFREQ 1\nOUTD out\n'
expect_bad hex 2 'hex\.deck:1:6: .*decimal number.*0x401' 'DENS 0x401\nMESH box.gdf\nFREQ 1\nOUTD out\n'
expect_bad bodies-overlap 2 "bodies-overlap\.deck: bodies 'a' and 'b' overlap" \
  'BODY a\nMESH box.gdf\nBODY b\nMESH box.gdf\nMOVE 0.3 0.2 0\nFREQ 1\nOUTD out\n'
expect_bad bodies-same-place 2 "bodies-same-place\.deck: bodies 'a' and 'b' overlap" \
  'BODY a\nMESH box.gdf\nBODY b\nMESH box.gdf\nFREQ 1\nOUTD out\n'
expect_bad self-crossing 2 "self-crossing\.deck: body 'body': [0-9]+ pairs of its panels cross" \
  'MESH box.gdf\nMESH box.gdf\nMOVE 0.3 0.2 0\nFREQ 1\nOUTD out\n'
# Two bodies side by side (0.5 m apart) and a box on the other's face (touching, not crossing): no error.
expect_warning bodies-apart 'CoG|frequencies' \
  'BODY a\nMESH box.gdf\nBODY b\nMESH box.gdf\nMOVE 0 1.5 0\nFREQ 1 1\nOUTD out\n'
# An unknown extension: the format word says how to read it.
d=$(case_dir unknown-ext 'MESH box.hull gdf\nFREQ 1\nOUTD out\n')
mv "$(dirname "$d")/box.gdf" "$(dirname "$d")/box.hull"
run_deck "$d"
[ "$rc" -eq 0 ] && passes=$((passes + 1)) || { fail "unknown-ext: exit $rc"; cat "$tmp/err"; }
# Unit plausibility: a 2 m box written in millimetres (2000 units) read as metres, and a 1 mm box.
d=$(case_dir hull-mm 'MESH box.gdf\nFREQ 0.05\nOUTD out\n')
sed -i -e '5,$s/0\.5/1000/g' -e '5,$s/-1 /-2000 /g; 5,$s/-1$/-2000/' "$(dirname "$d")/box.gdf"
run_deck "$d"
grep -Eq 'seabem: warning: MESH box.gdf \(line 1\): the hull is 2000 m across.*millimetres' "$tmp/err" \
  && passes=$((passes + 1)) || { fail "hull-mm: no millimetre warning (exit $rc)"; cat "$tmp/err"; }
expect_warning hull-tiny 'the hull is 0.001 m across after the unit word.s scale 0.001, smaller than 1 cm' \
  'MESH box.gdf mm\nFREQ 1\nOUTD out\n'
# A fully submerged closed cube (C33 = 0): a warning before the solve.
d=$(case_dir submerged 'MESH cube.gdf\nFREQ 1\nHYDR ONLY\nOUTD out\n')
cat >"$(dirname "$d")/cube.gdf" <<'G'
cube
1.0 9.81
0 0
6
-0.5 -0.5 -3   -0.5 0.5 -3   0.5 0.5 -3   0.5 -0.5 -3
-0.5 -0.5 -2    0.5 -0.5 -2   0.5 0.5 -2  -0.5 0.5 -2
-0.5 -0.5 -3    0.5 -0.5 -3   0.5 -0.5 -2 -0.5 -0.5 -2
0.5 -0.5 -3     0.5 0.5 -3    0.5 0.5 -2   0.5 -0.5 -2
0.5 0.5 -3     -0.5 0.5 -3   -0.5 0.5 -2   0.5 0.5 -2
-0.5 0.5 -3    -0.5 -0.5 -3  -0.5 -0.5 -2  -0.5 0.5 -2
G
run_deck "$d"
grep -q 'fully submerged (no waterplane: C33 = 0)' "$tmp/err" && passes=$((passes + 1)) \
  || { fail "submerged: no C33 warning (exit $rc)"; cat "$tmp/err"; }
# Resolution: 1.4 m panels at a period of 1.2 s (lambda/6 = 0.37 m), given as PERD: a warning naming the
# frequency above which the results are unreliable, in summary.json too.
expect_warning resolution-perd 'larger than lambda/6 .*unreliable' 'MESH box.gdf\nPERD 1.2 6\nOUTD out\n'

# ---- 4. duplicates and bounds --------------------------------------------------------------
expect_bad dens-twice 2 'dens-twice\.deck:3:1: .*second time.*line 1' 'DENS 1025\nMESH box.gdf\nDENS 1000\nFREQ 1\nOUTD out\n'
expect_bad job-twice 2 'job-twice\.deck:2:1: .*second time.*line 1' 'JOB a\nJOB b\nMESH box.gdf\nFREQ 1\nOUTD out\n'
expect_bad mass-twice 2 "mass-twice\.deck:3:1: .*second time for body.*line 2" \
  'MESH box.gdf\nMASS 1025\nMASS 1000\nFREQ 1\nOUTD out\n'
expect_bad mesh-twice 2 'mesh-twice\.deck:2:1: MESH: box.gdf is already a mesh.*line 1' \
  'MESH box.gdf\nMESH box.gdf\nFREQ 1\nOUTD out\n'
expect_bad too-many 2 'too-many\.deck:2:1: FREQ: 1901 distinct frequencies, more than the bound of 1000 \(NFRQ\)' \
  'MESH box.gdf\nFREQ RANGE 0.1 19.1 0.01\nOUTD out\n'
expect_bad nfrq-bad 2 'nfrq-bad\.deck:3:6: ' 'MESH box.gdf\nFREQ 1\nNFRQ 0\nOUTD out\n'
# FREQ 1 1 1: solved once, with a warning; coefficients.csv holds one frequency.
expect_warning freq-repeated '2 repeated frequencies merged' 'MESH box.gdf\nFREQ 1 1 1\nOUTD out\n'
n=$(grep -v '^#' "$tmp/freq-repeated/out/coefficients.csv" | tail -n +2 | cut -d, -f1 | sort -u | wc -l)
[ "$n" -eq 1 ] && passes=$((passes + 1)) || fail "freq-repeated: $n frequencies in coefficients.csv"

# ---- 5. encodings ----------------------------------------------------------------------------
for enc in bom-lf bom-crlf cr-only; do
  case $enc in
  bom-lf) text='\xef\xbb\xbfMESH box.gdf\nFREQ 1\nOUTD out\n' ;;
  bom-crlf) text='\xef\xbb\xbfMESH box.gdf\r\nFREQ 1\r\nOUTD out\r\n' ;;
  cr-only) text='MESH box.gdf\rFREQ 1\rOUTD out\r' ;;
  esac
  run_deck "$(case_dir "$enc" "$text")"
  [ "$rc" -eq 0 ] && [ -e "$tmp/$enc/out/rao.csv" ] && passes=$((passes + 1)) || { fail "$enc: exit $rc"; cat "$tmp/err"; }
done
expect_bad cr-only-line 2 'cr-only-line\.deck:3:1: unknown card' 'MESH box.gdf\rFREQ 1\rDPHT 20\rOUTD out\r'

# ---- 6. readers: header counts checked against the file size, fast, naming the file ----------
mesh_case() {  # mesh_case NAME FILE PATTERN: the deck's MESH FILE must fail with PATTERN within 10 s
  local name=$1 file=$2 pattern=$3 start
  start=$(date +%s)
  expect_bad "$name" 2 "$pattern" "MESH $file\nFREQ 1\nOUTD out\n"
  [ $(($(date +%s) - start)) -le 10 ] || fail "$name: took more than 10 s"
}
mkdir -p "$tmp/gdf-npan"
printf 'x\n1 9.81\n0 0\n2000000000\n0 0 0 1 0 0 1 1 0 0 1 0\n' >"$tmp/gdf-npan/huge.gdf"
mesh_case gdf-npan huge.gdf 'huge\.gdf:4:1: .*declares 2000000000 panels'
mkdir -p "$tmp/gdf-npan-mid"
printf 'x\n1 9.81\n0 0\n10000000\n0 0 0 1 0 0 1 1 0 0 1 0\n' >"$tmp/gdf-npan-mid/mid.gdf"
mesh_case gdf-npan-mid mid.gdf 'mid\.gdf:4:1: .*declares 10000000 panels'
mkdir -p "$tmp/vtk-points"
printf '# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 100000000 float\n0 0 0\n' >"$tmp/vtk-points/p.vtk"
mesh_case vtk-points p.vtk 'p\.vtk:5:8: .*declares 100000000 points'
mkdir -p "$tmp/ply-count"
printf 'ply\nformat ascii 1.0\nelement vertex 100000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n' \
  >"$tmp/ply-count/v.ply"
mesh_case ply-count v.ply 'v\.ply:7: .*100000000 vertex'
mkdir -p "$tmp/ply-binary"
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 100000000\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0123456789' \
  >"$tmp/ply-binary/b.ply"
mesh_case ply-binary b.ply 'b\.ply:9: .*100000000 vertex'
mkdir -p "$tmp/off-garbage"
head -c 3000 /dev/urandom | base64 >"$tmp/off-garbage/g.off"
mesh_case off-garbage g.off 'g\.off:1:1: expected .OFF.'
mkdir -p "$tmp/off-count"
printf 'OFF\n100000000 1 0\n0 0 0\n' >"$tmp/off-count/c.off"
mesh_case off-count c.off 'c\.off:2:1: .*100000001 vertices and faces'

# ---- 7. post-processing inputs checked before the solve ------------------------------------
expect_bad seas-one 2 'seas-one\.deck:3:1: SEAS: .*at least 2' 'MESH box.gdf\nFREQ 1\nSEAS PM 1\nOUTD out\n'
expect_bad dpth-draft 2 'dpth-draft\.deck:3:1: DPTH: .*not deeper than the draft' 'MESH box.gdf\nFREQ 1\nDPTH 0.5\nOUTD out\n'

# ---- 8. mesh warnings reach the run and summary.json ----------------------------------------
# A box with a degenerate (zero-area) sixth panel and inward normals: every warning `mesh info` prints
# must be printed by the run, prefixed with the MESH card, and stored in summary.json.
d=$(case_dir mesh-warning 'MESH box6.gdf\nFREQ 1\nOUTD out\n')
{ box_gdf | sed '4s/5/6/'; echo '0.5 0.5 -1  0.5 0.5 -1  0.5 0.5 -1  0.5 0.5 -1'; } >"$(dirname "$d")/box6.gdf"
"$seabem" mesh info "$(dirname "$d")/box6.gdf" >"$tmp/info" 2>&1
sed -n 's/^  warning: //p' "$tmp/info" >"$tmp/info_warnings"
grep -q degenerate "$tmp/info_warnings" && grep -q 'normals pointed into' "$tmp/info_warnings" \
  && passes=$((passes + 1)) || { fail "mesh-warning: mesh info warnings:"; cat "$tmp/info"; }
run_deck "$d"
[ "$rc" -eq 0 ] && passes=$((passes + 1)) || { fail "mesh-warning: exit $rc"; cat "$tmp/err"; }
while IFS= read -r w; do
  grep -qF "seabem: warning: MESH box6.gdf (line 1): $w" "$tmp/err" || fail "mesh-warning: run did not print '$w'"
  python3 -c 'import json, sys
sys.exit(0 if sys.argv[2] in json.load(open(sys.argv[1]))["warnings"] else 1)' \
    "$tmp/mesh-warning/out/summary.json" "MESH box6.gdf (line 1): $w" || fail "mesh-warning: '$w' not in summary.json"
done <"$tmp/info_warnings"

# An AQWA deck refused at an element line (a panel removed: a hole): its OUTD, where the run wrote the
# deck's meshes before the checks, is removed again.
mkdir -p "$tmp/aqwa"
sed '57s/.*/* element removed/' "$(dirname "$0")/data/aqwa/box_barge.dat" >"$tmp/aqwa/hole.dat"
run_deck "$tmp/aqwa/hole.dat"
[ "$rc" -eq 2 ] && grep -q 'hole\.dat:55:21: bad panels' "$tmp/err" && [ ! -e "$tmp/aqwa/hole_out" ] && outd_empty "$tmp/aqwa/out" \
  && passes=$((passes + 1)) || { fail "aqwa-hole: exit $rc, OUTD: $(ls -R "$tmp/aqwa" | tr '\n' ' ')"; cat "$tmp/err"; }

echo "bad_inputs: $passes passed, $fails failed"
[ $fails -eq 0 ]
