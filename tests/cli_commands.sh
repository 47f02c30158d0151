#!/usr/bin/env bash
# The CLI's main commands give the documented outputs:
#  - `seabem mesh info --json` has the stable keys, and the volume of the 1 x 1 x 1 box is 1 m^3;
#  - `seabem green eval` text output: header lines all comments; `--json` reproduces the deep-water reference table
#    (../shared/reference/analytic/green_deep_water_wave_term.csv): wave part = K F(X, Y) + 2 pi i K e^-Y J0(X);
#  - `seabem mesh generate` + `mesh split` of a closed box: diffracting volume = analytical;
#  - `seabem mesh repair` of that box converted to STL: closed, same volume, exit 0;
#  - `seabem mesh remesh` of it at 0.1 m: same volume (edges kept), many more panels; `RMSH` in a
#    deck does the same inside the run.
# Exit 77 (ctest SKIP) only when the shared reference folder is absent.
set -u
seabem=$1
shared=$2
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
check() { if "$@"; then passes=$((passes+1)); else echo "FAIL: $*"; fails=$((fails+1)); fi; }

"$seabem" mesh generate box "$tmp/box.gdf" --length 2 --breadth 1 --draft 0.5 --resolution 4 --closed --freeboard 0.5 >/dev/null
"$seabem" mesh info "$tmp/box.gdf" --json --cog 0 0 0 > "$tmp/info.json"
check $py - "$tmp/info.json" <<'P'
import json, sys
d = json.load(open(sys.argv[1]))
keys = ["panels", "volume", "volume_spread", "centre_of_buoyancy", "waterplane_area", "hydrostatic_stiffness", "warnings",
        "gm_transverse", "gm_longitudinal", "bm_transverse", "quality", "hulls"]
missing = [k for k in keys if k not in d]
assert not missing, missing
assert abs(d["volume"] - 1.0) < 1e-12, d["volume"]            # 2 x 1 x 0.5 box, exact after the split
assert abs(d["waterplane_area"] - 2.0) < 1e-12
assert abs(d["centre_of_buoyancy"][2] + 0.25) < 1e-12
C = d["hydrostatic_stiffness"]
assert abs(C[2][2] - 1025 * 9.81 * 2.0) < 1e-6 * C[2][2]       # rho g Aw
P
# mesh repair: the closed box through STL comes back closed with the same hydrostatics.
"$seabem" mesh convert "$tmp/box.gdf" "$tmp/box.stl" >/dev/null
check "$seabem" mesh repair "$tmp/box.stl" "$tmp/box_repaired.gdf" > "$tmp/repair.txt"
check grep -q "the surface is closed" "$tmp/repair.txt"
"$seabem" mesh info "$tmp/box_repaired.gdf" --json --cog 0 0 0 > "$tmp/repaired.json"
check $py - "$tmp/repaired.json" <<'P'
import json, sys
d = json.load(open(sys.argv[1]))
assert abs(d["volume"] - 1.0) < 1e-9, d["volume"]
P
# mesh remesh: the closed box at 0.1 m keeps its volume (its edges are feature lines).
check "$seabem" mesh remesh "$tmp/box.gdf" "$tmp/box_remeshed.vtk" --size 0.1 > "$tmp/remesh.txt"
check grep -q "triangles out" "$tmp/remesh.txt"
"$seabem" mesh info "$tmp/box_remeshed.vtk" --json --cog 0 0 0 > "$tmp/remeshed.json"
check $py - "$tmp/remeshed.json" <<'P'
import json, sys
d = json.load(open(sys.argv[1]))
assert abs(d["volume"] - 1.0) < 1e-9, d["volume"]
assert d["panels"]["total"] > 1000, d["panels"]
P
# --max-turn: a box has only feature edges and flat faces, so nothing is curved: the same mesh, and
# the log says how many finer sizes were used (none) and the largest turn (0: flat faces).
check "$seabem" mesh remesh "$tmp/box.gdf" "$tmp/box_curv.vtk" --size 0.1 --max-turn 15 > "$tmp/remesh_curv.txt"
check grep -q "largest turn between neighbouring panels 0.0 deg (0 finer sizes for --max-turn 15)" "$tmp/remesh_curv.txt"
check test "$("$seabem" mesh remesh "$tmp/box.gdf" "$tmp/box_curv2.vtk" --size 0.1 --max-turn 90 > /dev/null 2>&1; echo $?)" -ne 0
# RMSH in a deck: the run remeshes the box first (same volume, its edges kept) and says so.
printf 'MESH box.gdf\nRMSH 0.2\nFREQ 1.5\nDIRN 180\nOUTD rmsh_out\n' > "$tmp/rmsh.deck"
check "$seabem" run "$tmp/rmsh.deck" --no-report > /dev/null 2> "$tmp/rmsh.err"
check grep -q "remeshed (RMSH 0.2)" "$tmp/rmsh.err"
check $py - "$tmp/rmsh_out/hydrostatics.json" <<'P'
import json, sys
d = json.load(open(sys.argv[1]))
b = d["bodies"][0]
assert abs(b["volume"] - 1.0) < 1e-9, b["volume"]
P
# MCNV through a deck: the box at RMSH 0.2 and a coarser level (0.4); mesh_convergence.csv has both
# levels and the extrapolation, summary.json the levels' panels (coarse to fine); with two levels
# the extrapolation is first order in the measured panel sizes.
printf 'MESH box.gdf\nRMSH 0.2\nMCNV 2 2\nFREQ 1.0 1.5\nDIRN 180\nOUTD mcnv_out\n' > "$tmp/mcnv.deck"
check "$seabem" run "$tmp/mcnv.deck" --no-report > "$tmp/mcnv.log" 2> "$tmp/mcnv.err"
check grep -q "mesh convergence (MCNV): level 1 of 2" "$tmp/mcnv.log"
check $py - "$tmp/mcnv_out" <<'P'
import csv, json, math, sys
d = sys.argv[1]
s = json.load(open(d + "/summary.json"))["mesh_convergence"]
assert len(s["levels"]) == 2 and s["levels"][0]["panels"] < s["levels"][1]["panels"], s["levels"]
rows = list(csv.DictReader(l for l in open(d + "/mesh_convergence.csv") if not l.startswith("#")))
heave = [r for r in rows if r["quantity"] == "added_mass" and r["dof_i"] == "Heave" and r["dof_j"] == "Heave"]
assert len(heave) == 2, len(heave)
for r in heave:
    a, b, e = float(r["level_1"]), float(r["level_2"]), float(r["extrapolated"])
    assert all(math.isfinite(x) for x in (a, b, e))
    h1, h2 = s["levels"][0]["panel_size_m"], s["levels"][1]["panel_size_m"]  # measured, sqrt(area / N)
    assert abs(e - (b + (b - a) * h2 / (h1 - h2))) <= 1e-6 * abs(b), (a, b, e)  # two levels: first order
P
# The report of that folder has the mesh convergence section (levels and largest errors).
check "$seabem" report "$tmp/mcnv_out" > /dev/null 2> "$tmp/mcnv_report.err"
check grep -q "<h2 id=\"s[0-9]*\">Mesh convergence</h2>" "$tmp/mcnv_out/report.html"
check grep -q "The largest estimated discretisation error of the run" "$tmp/mcnv_out/report.html"
# Text output of green eval: every header line is a comment (the settings are several lines),
# then one "field ... source ..." block per field point.
"$seabem" green eval --omega 1 --depth inf --field 1,0,-0.5 --field 2,0,-0.5 --source 0,0,-0.3 > "$tmp/green.txt"
check $py - "$tmp/green.txt" <<'P'
import sys
lines = open(sys.argv[1]).read().splitlines()
first = next(i for i, l in enumerate(lines) if l.startswith("field "))
assert first >= 3 and all(l.startswith("# ") for l in lines[:first]), lines[:first]
assert sum(l.startswith("field ") for l in lines) == 2
P
"$seabem" mesh split "$tmp/box.gdf" --prefix "$tmp/box" >/dev/null
check test -s "$tmp/box_diffracting.gdf"
check test -s "$tmp/box_nondiffracting.gdf"
"$seabem" mesh info "$tmp/box_diffracting.gdf" --json > "$tmp/wet.json"
check $py -c "import json,sys; d=json.load(open('$tmp/wet.json')); assert abs(d['volume']-1.0)<1e-12, d['volume']"

ref="$shared/reference/analytic/green_deep_water_wave_term.csv"
if [ ! -f "$ref" ]; then
  echo "SKIPPED: $ref absent (configure with -DSEABEM_SHARED_DIR=...)"; exit 77
fi
# K = omega^2/g = 1 (omega = sqrt(g)); X = K R, Y = -K (z + zeta): field (X, 0, -Y/2), source (0, 0, -Y/2).
check $py - "$seabem" "$ref" <<'P'
import csv, json, math, subprocess, sys
seabem, ref = sys.argv[1], sys.argv[2]
rows = [r for r in csv.DictReader(l for l in open(ref) if not l.startswith("#"))]
worst = 0.0
for r in rows[::7]:
    X, Y = float(r["X"]), float(r["Y"])
    if X == 0:  # field point on the source: 1/r is infinite (the wave part alone is tested elsewhere)
        continue
    out = subprocess.run([seabem, "green", "eval", "--omega", str(math.sqrt(9.81)), "--g", "9.81", "--json",
                          "--field", f"{X},0,{-Y/2}", "--source", f"0,0,{-Y/2}"], capture_output=True, text=True, check=True)
    p = json.loads(out.stdout)["points"][0]
    wave = complex(*p["wave"])
    expect = complex(float(r["F"]), 2 * math.pi * float(r["ImF"]))
    err = abs(wave - expect) / max(1.0, abs(expect))
    worst = max(worst, err)
    assert err < 1e-6, (X, Y, wave, expect)
    # The total is the sum of its parts.
    tot = complex(*p["total"]); parts = complex(*p["rankine"]) + complex(*p["image"]) + wave
    assert abs(tot - parts) < 1e-12 * abs(tot)
print(f"green eval vs reference table: worst relative error {worst:.2e} over {len(rows[::7])} points")
P
echo "cli_commands: $passes passed, $fails failed"
[ $fails -eq 0 ]
