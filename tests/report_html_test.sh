#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `seabem report`: a tiny run (the bundled cylinder mesh, 3 frequencies, 2 headings, 2 sea states, a
# point, cos^2 spreading) -> its report.html, which must equal the one `seabem report OUTD` rebuilds
# from the files -> `seabem report --deck` (statistics.csv again) -> report.html, rendered in headless Chromium
# (Debian `chromium`). Fails on any console message of the page, on a missing or undecodable plot
# (every <img> must be a base64 PNG with non-zero width and height in its IHDR and decode in the
# browser: the report's own load handler writes data-decoded="WxH"). Exits 77 (ctest SKIP) when
# chromium is absent.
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
TITL report test: cylinder R = 1 m, T = 1 m, deep water
MESH $source_dir/meshes/cylinder/cylinder.gdf
COG  0 0 -0.7
GYRA 0.6 0.6 0.5
FREQ 0.6 1.2 1.8
DIRN 90 180
SEAS SS 3
SEAS ITTC 1.5 5
POIN rim 1 0 0.5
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

timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-background-networking --disable-component-update \
  --disable-sync --no-first-run --user-data-dir="$tmp/profile" --enable-logging=stderr --v=0 --virtual-time-budget=10000 \
  --dump-dom "file://$tmp/out/report.html" > "$tmp/dom.html" 2> "$tmp/chromium.log"
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: chromium exited $rc"; tail -20 "$tmp/chromium.log"; exit 1; }
if grep -q ':CONSOLE' "$tmp/chromium.log"; then
  echo "FAIL: console messages in the page:"; grep ':CONSOLE' "$tmp/chromium.log"; exit 1
fi

"$python" - "$tmp/out/report.html" "$tmp/dom.html" <<'P'
import base64, re, struct, sys
src = open(sys.argv[1], encoding="utf-8").read()
dom = open(sys.argv[2], encoding="utf-8").read()
imgs = re.findall(r'<img[^>]*src="data:image/png;base64,([A-Za-z0-9+/=]+)"', src)
# a run with statistics: RAO (3), added mass, damping, excitation, spectra, polar motions, polar
# point accelerations = at least 9 plots
if len(imgs) < 9:
    sys.exit("FAIL: only %d embedded PNG plots (expected >= 9)" % len(imgs))
for i, b in enumerate(imgs):
    data = base64.b64decode(b, validate=True)
    if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        sys.exit("FAIL: image %d is not a PNG" % i)
    w, h = struct.unpack(">II", data[16:24])
    if w == 0 or h == 0 or len(data) < 1000:
        sys.exit("FAIL: image %d is empty (%dx%d, %d bytes)" % (i, w, h, len(data)))
decoded = re.findall(r'data-decoded="(\d+)x(\d+)"', dom)
if len(decoded) != len(imgs):
    sys.exit("FAIL: the browser reported %d decoded images of %d (did the load handler run?)" % (len(decoded), len(imgs)))
bad = [i for i, (w, h) in enumerate(decoded) if int(w) == 0 or int(h) == 0]
if bad:
    sys.exit("FAIL: images %s did not decode in the browser" % bad)
for section in ("Motion RAOs", "Added mass", "Wave excitation", "Wave spectra", "Sea-state statistics", "Hydrostatics"):
    if section not in dom:
        sys.exit("FAIL: section '%s' missing" % section)
print("PASS: %d plots embedded and decoded by chromium (sizes %s)" % (len(imgs), ", ".join("x".join(d) for d in decoded)))
P
