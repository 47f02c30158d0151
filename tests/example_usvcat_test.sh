#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The bundled example (README's main command) as a naval architect runs it: meshes/usvcat/usvcat.deck
# in a scratch copy. The hull floats in equilibrium at the study's displacement and LCG, so:
# - the run prints no warning about equilibrium, mass, CoG, inertia or the mass distribution;
# - the whole-body residual of the loads (loads.csv header) is below 1e-9 of the largest sectional
#   force and moment;
# - the deck's mass properties are the study's (16 062 kg, LCG 5.60 m from the AP, kxx = 0.28 B =
#   1.68 m, kyy = 0.25 L = 2.9775 m) within 1 %, and its PMAS/MDIS layout needs a correction of under
#   1 % in mass, CoG (of L) and spread to reproduce them (the correction is named in loads.csv);
# - resonance refinement (REFN ON) makes the statistics independent of the deck's grid: the same deck
#   with every other wave frequency gives the significant roll of every sea state and heading within
#   2 % (measured 2026-12-18: at most 1.4 %; without REFN the halved grid is 1.9 % off the full one),
#   and heave within 1 %.
set -u
seabem=$1
source_dir=$2
python=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$source_dir/meshes/usvcat/usvcat.deck" "$source_dir/meshes/usvcat/usvcat_closed.gdf" "$tmp/"
"$seabem" run "$tmp/usvcat.deck" --no-report > "$tmp/stdout" 2> "$tmp/stderr"
rc=$?
cat "$tmp/stderr"
[ $rc -eq 0 ] || { echo "FAIL: seabem run exited $rc"; exit 1; }
mkdir "$tmp/half"
cp "$source_dir/meshes/usvcat/usvcat_closed.gdf" "$tmp/half/"
"$python" - "$tmp/usvcat.deck" "$tmp/half/usvcat.deck" <<'PY'
import sys
out = []
for line in open(sys.argv[1]):
    w = line.split("#")[0].split()
    if w and w[0] == "WLEN":
        values = w[1:]
        line = "WLEN " + " ".join(values[::2] + ([values[-1]] if len(values) % 2 == 0 else [])) + "\n"
    out.append(line)
open(sys.argv[2], "w").write("".join(out))
PY
"$seabem" run "$tmp/half/usvcat.deck" --no-report > "$tmp/half/stdout" 2> "$tmp/half/stderr" ||
  { cat "$tmp/half/stderr"; echo "FAIL: the halved-grid run failed"; exit 1; }
"$python" - "$tmp" <<'PY'
import re, sys, pathlib
tmp = pathlib.Path(sys.argv[1])
fail = []
warnings = [l for l in (tmp / "stderr").read_text().splitlines() if "warning" in l]
bad = re.compile(r"equilibri|mass|CoG|LCG|LCB|inertia|gyration|displacement|residual|distribution", re.I)
fail += ["unexpected warning: " + w for w in warnings if bad.search(w)]
header = [l for l in (tmp / "usvcat_out" / "loads.csv").read_text().splitlines() if l.startswith("#")]
res = [l for l in header if "whole-body check" in l]
m = re.search(r"([0-9.eE+-]+) % of the largest sectional force, ([0-9.eE+-]+) % of the largest moment", res[0]) if res else None
if not m:
    fail.append("loads.csv has no whole-body check line")
else:
    force, moment = float(m.group(1)) / 100, float(m.group(2)) / 100
    print(f"whole-body residual: {force:.3g} of the largest force, {moment:.3g} of the largest moment (bound 1e-9)")
    if not (force < 1e-9 and moment < 1e-9):
        fail.append(f"whole-body residual {force:.3g} / {moment:.3g} not below 1e-9")
dist = [l for l in header if l.startswith("# mass distribution")]
m = re.search(r"masses x ([0-9.eE+-]+), shifted by \(([^)]*)\) m, distances from the CoG scaled by \(([^)]*)\)", dist[0]) if dist else None
if not m:
    fail.append("loads.csv does not name the mass-distribution correction")
else:
    factor = float(m.group(1))
    shift = max(abs(float(v)) for v in m.group(2).split(","))
    scale = max(abs(float(v) - 1) for v in m.group(3).split(","))
    print(f"layout correction: mass x {factor}, CoG shift {shift:.3g} m, spread {scale:.3g} (bounds 1 %, 0.01 L, 1 %)")
    if abs(factor - 1) > 0.01 or shift > 0.01 * 11.91 or scale > 0.01:
        fail.append("the PMAS/MDIS layout is more than 1 % from the deck's mass properties")
deck = {}
for line in (tmp / "usvcat.deck").read_text().splitlines():
    w = line.split("#")[0].split()
    if w: deck[w[0]] = [float(v) for v in w[1:]] if w[0] in ("MASS", "COG", "INER", "MOVE") else w[1:]
mass = deck["MASS"][0]
lcg_from_ap = deck["COG"][0]
kxx = (deck["INER"][0] / mass) ** 0.5
kyy = (deck["INER"][3] / mass) ** 0.5
study = {"mass": (mass, 16062), "LCG from AP": (lcg_from_ap, 5.60), "kxx": (kxx, 0.28 * 6.0), "kyy": (kyy, 0.25 * 11.91)}
for k, (v, ref) in study.items():
    print(f"{k}: deck {v:.5g}, study {ref:.5g}")
    if abs(v - ref) > 0.01 * ref: fail.append(f"{k} {v:.5g} is more than 1 % from the study's {ref:.5g}")
import csv
def significant(path):
    lines = [l for l in open(path) if not l.startswith("#")]
    rows = list(csv.DictReader(lines))
    return {(r["sea_state"], r["heading_deg"], r["component"]): float(r["significant_amplitude"])
            for r in rows if r["quantity"] == "motion" and r["location"] == "CoG" and r["crest"] == "long"}
full = significant(tmp / "usvcat_out" / "statistics.csv")
half = significant(tmp / "half" / "usvcat_out" / "statistics.csv")
for (sea, heading, dof), value in sorted(full.items()):
    bound = {"Roll": 0.02, "Heave": 0.01}.get(dof)
    if bound is None or value < 1e-3: continue
    change = half[(sea, heading, dof)] / value - 1
    print(f"sea state {sea} heading {heading} {dof}: full grid {value:.4g}, halved grid {half[(sea, heading, dof)]:.4g} ({100 * change:+.2f} %)")
    if abs(change) > bound: fail.append(f"{dof} at sea state {sea}, heading {heading}: the halved grid changes it by {100 * change:.2f} %")
if fail:
    print("FAIL:\n  " + "\n  ".join(fail)); sys.exit(1)
print("PASS")
PY
