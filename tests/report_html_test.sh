#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `seabem report`: a tiny run (the bundled cylinder mesh, 3 frequencies, 3 headings, 2 sea states, a
# point, cos^2 spreading, named cuts and distribution cuts) -> its report.html, which must equal the
# one `seabem report OUTD` rebuilds from the files -> `seabem report --deck` (statistics.csv again)
# -> report.html, rendered in headless Chromium (Debian `chromium`) at a 1400 px window. Fails on any
# console message of the page, and on any check of tests/report_html_check.py: every plot a
# base64 PNG decoded by the browser (the report's own load handler writes data-decoded="WxH"), the
# summary table's values those of statistics.csv, a figure for every named cut, every warning of
# the run in the warnings box, the natural periods (in the report and statistics.csv), the page
# narrower than 1600 px. Exits 77 (ctest SKIP) when chromium is absent.
set -u
seabem=$1
source_dir=$2
python=/usr/bin/python3
chromium=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chromium" ]; then
  echo "SKIPPED: chromium is not installed (Debian: apt-get install chromium); the report was not rendered"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cat > "$tmp/tiny.deck" <<D
# seabem deck of the report test (a comment first: a first card JOB is taken for an AQWA deck)
JOB  tiny
TITL report test: cylinder R = 1 m, T = 1 m, deep water, 2.5 % heavy
MESH $source_dir/meshes/cylinder/cylinder.gdf
COG  0 0 -0.7
MASS 3300
GYRA 0.6 0.6 0.5
FREQ 0.6 1.2 1.8
DIRN 90 135 180
SEAS SS 3
SEAS ITTC 1.5 5
POIN rim 1 0 0.5
CUTS X 0.25 0.5 0.75
CUTS Y0
CUTS DIST 8
DURA 1
SPRD 1
OUTD out
D
"$seabem" run "$tmp/tiny.deck" --quiet --threads 2 || { echo "FAIL: seabem run exited $?"; exit 1; }
# The run's report (its data document built from memory) is the one `seabem report OUTD` builds from
# the output files (io::read_run_folder): byte for byte.
[ -s "$tmp/out/report.html" ] || { echo "FAIL: the run wrote no report.html"; exit 1; }
cp "$tmp/out/report.html" "$tmp/run_report.html"
"$seabem" report "$tmp/out" --quiet || { echo "FAIL: seabem report OUTD exited $?"; exit 1; }
cmp -s "$tmp/run_report.html" "$tmp/out/report.html" || { echo "FAIL: the run's report differs from seabem report OUTD's"; exit 1; }
# Every warning of the run (summary.json "warnings") is shown in the report.
"$python" - "$tmp/out/summary.json" "$tmp/out/report.html" <<'P' || exit 1
import html, json, sys
warnings = json.load(open(sys.argv[1]))["warnings"]
page = open(sys.argv[2], encoding="utf-8").read()
missing = [w for w in warnings if html.escape(w) not in page]
if missing:
    sys.exit("FAIL: warnings of the run missing from the report: %s" % missing)
print("report: %d warnings of the run shown" % len(warnings))
P
"$seabem" report "$tmp/out" --deck "$tmp/tiny.deck" > "$tmp/report.log" 2>&1 || { echo "FAIL: seabem report:"; cat "$tmp/report.log"; exit 1; }
cat "$tmp/report.log"
for f in statistics.csv spectra.csv report.html; do
  [ -s "$tmp/out/$f" ] || { echo "FAIL: $f missing or empty"; exit 1; }
done

# MASS 3300 kg is 2.5 % above rho V (a hydrostatics warning in summary.json and a whole-body load
# residual in loads.csv's header) and 3 frequencies are coarse (statistics.csv's header): the
# warnings box has a warning of every source to show.
"$python" -c 'import json, sys; w = json.load(open(sys.argv[1])).get("warnings", []); sys.exit(0 if w else 1)' \
  "$tmp/out/summary.json" || { echo "FAIL: summary.json has no warnings: the warnings-box check would test nothing"; exit 1; }
for f in loads.csv statistics.csv; do
  grep -q '^# warning:' "$tmp/out/$f" || { echo "FAIL: $f has no warning: the warnings-box check would test less"; exit 1; }
done

width=1400
timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update \
  --disable-sync --no-first-run --user-data-dir="$tmp/profile" --enable-logging=stderr --v=0 --virtual-time-budget=10000 \
  --window-size=$width,900 --dump-dom "file://$tmp/out/report.html" > "$tmp/dom.html" 2> "$tmp/chromium.log"
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: chromium exited $rc"; tail -20 "$tmp/chromium.log"; exit 1; }
if grep -q ':CONSOLE' "$tmp/chromium.log"; then
  echo "FAIL: console messages in the page:"; grep ':CONSOLE' "$tmp/chromium.log"; exit 1
fi
for section in "What was run" "Natural periods" "Warnings" "Significant responses" "Motion RAOs" "Sectional loads" \
  "Added mass" "Wave excitation" "Wave spectra" "Sea-state statistics" "Hydrostatics"; do
  grep -q "$section" "$tmp/dom.html" || { echo "FAIL: section '$section' missing"; exit 1; }
done
"$python" "$source_dir/tests/report_html_check.py" "$tmp/out" "$tmp/dom.html" $width
