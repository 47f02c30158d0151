#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The report lays strip theory beside the panel method: a small catamaran deck run by `seabem run`
# and by `seabem strip` (OUTD/strip/, with the pseudo-nonlinear PNLA), then `seabem report OUTD`.
# The report must have the section with its RAO, bending-moment and pseudo-nonlinear figures, and
# its table of significant motions must hold the values of the two runs' statistics.csv (to the 4
# digits shown) with their ratio.
set -u
seabem=$1
python=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$seabem" mesh generate catamaran "$tmp/cat.gdf" --length 6 --breadth 0.8 --draft 0.35 --separation 2.4 \
  --resolution 3 > /dev/null || { echo "FAIL: mesh generate"; exit 1; }
cat > "$tmp/cat.deck" <<D
# the strip report test: a small catamaran at 1 m/s
JOB  cat
MESH $tmp/cat.gdf
COG  0 0 0.2
MASS 2189.7
GYRA 1.1 1.5 1.5
FREQ 1.5 2.5 3.5 4.5
DIRN 90 180
FWDS 1.0
SEAS ITTC 0.5 4
CUTS X 0.5
PNLA 0.02 0.06
OUTD out
D
cd "$tmp" || exit 1
"$seabem" run cat.deck --quiet --threads 2 || { echo "FAIL: seabem run exited $?"; exit 1; }
"$seabem" strip cat.deck --quiet || { echo "FAIL: seabem strip exited $?"; exit 1; }
for f in rao.csv loads.csv statistics.csv pseudo_nonlinear.csv; do
  [ -s "out/strip/$f" ] || { echo "FAIL: out/strip/$f missing"; exit 1; }
done
"$seabem" report out --quiet || { echo "FAIL: seabem report exited $?"; exit 1; }
"$python" - out <<'P' || exit 1
import csv, html, re, sys
outd = sys.argv[1]
page = open(outd + "/report.html", encoding="utf-8").read()
for needle in ("Strip theory against the panel method", 'data-plot="strip-rao"', 'data-plot="strip-loads"',
               'data-plot="strip-pseudo-nonlinear"'):
    if needle not in page:
        sys.exit("FAIL: the report has no %s" % needle)
def stats(path):
    rows = csv.DictReader(l for l in open(path) if not l.startswith("#"))
    return {(r["sea_state"], float(r["heading_deg"]), r["component"]): float(r["significant_amplitude"])
            for r in rows if r["quantity"] == "motion" and r["crest"] == "long" and r["location"] == "CoG"}
panel, strip = stats(outd + "/statistics.csv"), stats(outd + "/strip/statistics.csv")
i = page.index("Significant motion amplitudes 2 sqrt(m0), long-crested, panel method and strip theory")
table = page[page.rindex("<table", 0, i):page.index("</table>", i)]
cells = [[html.unescape(re.sub("<[^>]+>", "", c)).strip() for c in re.findall(r"<td[^>]*>(.*?)</td>", row, re.S)]
         for row in re.findall(r"<tr>(.*?)</tr>", table, re.S)]
checked = 0
for c in cells:
    if len(c) != 7:
        continue
    key = (c[0], float(c[1]), c[2])
    p, s = panel[key], strip[key]
    for shown, value in ((c[4], p), (c[5], s)):
        if abs(float(shown) - value) > 5e-4 * abs(value):
            sys.exit("FAIL: %s shows %s, the file has %g" % (key, shown, value))
    if p and abs(float(c[6]) - s / p) > 5e-4 * abs(s / p):
        sys.exit("FAIL: %s ratio %s, the files give %g" % (key, c[6], s / p))
    checked += 1
if checked < 6:  # heave, roll, pitch, sway in beam seas; heave, pitch in head seas at least
    sys.exit("FAIL: only %d rows in the strip table" % checked)
print("report: strip section with %d significant motions checked against both statistics.csv" % checked)
P
