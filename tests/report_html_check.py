# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks a run's report.html against the run's own files (tests/report_html_test.sh).

usage: report_html_check.py OUTD DOM WINDOW_WIDTH

OUTD holds the run's files and report.html; DOM is the page as headless Chromium left it
(--dump-dom, after the report's load handler ran) at a window WINDOW_WIDTH px wide. Checks, each
against the files (statistics.csv, loads.csv, summary.json), never against the report's own data:
  - every <img> is a base64 PNG with a non-zero IHDR size that the browser decoded;
  - the summary table: every cell's value is statistics.csv's (the same number, and its text the
    value to the 4 significant digits of %.4g: relative 5e-4), and every long-crested response it
    must show (motions at the CoG, the points' accelerations, the loads of the named cuts, every
    sea state and heading) is there unless it is zero at every heading (below 1e-6 of the largest
    of its kind);
  - every named cut of loads.csv has a decoded figure against lambda/L and one against omega, and
    the distribution cuts (CUTS DIST) their own figure;
  - every warning of summary.json, loads.csv and statistics.csv is in the warnings box;
  - the natural periods of summary.json are in the natural-period table (to %.4g) and in
    statistics.csv's header (to %.6g);
  - the page is narrower than 1600 px at that window (document.documentElement.scrollWidth).
"""
import base64
import csv
import html
import json
import re
import struct
import sys

ZERO = 1e-6           # the report's "zero by symmetry" threshold (docs/report.md)
DIGITS_REL = 5e-4     # %.4g keeps 4 significant digits: |text - value| <= 5e-4 |value|
MAX_WIDTH = 1600      # px, at a 1400 px window


def fail(msg):
    sys.exit("FAIL: " + msg)


def read_csv(path):
    with open(path, encoding="utf-8") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def attrs(tag):
    return {k: html.unescape(v) for k, v in re.findall(r'([\w-]+)="([^"]*)"', tag)}


def check_images(src, dom):
    imgs = re.findall(r'<img[^>]*src="data:image/png;base64,([A-Za-z0-9+/=]+)"', src)
    for i, b in enumerate(imgs):
        data = base64.b64decode(b, validate=True)
        if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
            fail("image %d is not a PNG" % i)
        w, h = struct.unpack(">II", data[16:24])
        if w == 0 or h == 0 or len(data) < 1000:
            fail("image %d is empty (%dx%d, %d bytes)" % (i, w, h, len(data)))
    decoded = re.findall(r'data-decoded="(\d+)x(\d+)"', dom)
    if len(decoded) != len(imgs):
        fail("the browser reported %d decoded images of %d (did the load handler run?)" % (len(decoded), len(imgs)))
    bad = [i for i, (w, h) in enumerate(decoded) if int(w) == 0 or int(h) == 0]
    if bad:
        fail("images %s did not decode in the browser" % bad)
    return len(imgs)


def shown_number(text):
    return 0.0 if text == "0" else float(text)


def expected_summary(stats):
    """{(ss, heading, quantity, location, component): row} that the summary table must show."""
    long_rows = [r for r in stats if r["crest"] == "long"]
    top = {}
    for r in long_rows:
        k = (r["quantity"], r["unit"])
        top[k] = max(top.get(k, 0.0), abs(float(r["significant_amplitude"])))
    wanted = [r for r in long_rows if
              (r["quantity"] == "motion" and r["location"].endswith("CoG")) or
              (r["quantity"] == "acceleration" and not r["location"].endswith("CoG")) or
              (r["quantity"] == "load" and not r["location"].startswith("dist:"))]
    by_response = {}
    for r in wanted:
        by_response.setdefault((r["sea_state"], r["quantity"], r["location"], r["component"]), []).append(r)
    out = {}
    for rows in by_response.values():
        t = top[(rows[0]["quantity"], rows[0]["unit"])]
        if max(abs(float(r["significant_amplitude"])) for r in rows) > ZERO * t:
            for r in rows:
                out[(int(r["sea_state"]), "%g" % float(r["heading_deg"]), r["quantity"], r["location"], r["component"])] = r
    return out, top


def check_summary(src, stats):
    expected, top = expected_summary(stats)
    index = {(int(r["sea_state"]), "%g" % float(r["heading_deg"]), r["crest"], r["quantity"], r["location"],
              r["component"]): r for r in stats}
    seen, worst = set(), 0.0
    for tag, text in re.findall(r'(<td data-ss="[^>]*>)([^<]*)</td>', src):
        a = attrs(tag)
        key = (int(a["data-ss"]), a["data-h"], a["data-q"], a["data-loc"], a["data-comp"])
        r = index.get(key[:2] + ("long",) + key[2:])
        if r is None:
            fail("summary cell %s is not in statistics.csv" % (key,))
        want = float(r[a["data-stat"]])
        if float(a["data-value"]) != want:
            fail("summary cell %s %s holds %s, statistics.csv %r" % (key, a["data-stat"], a["data-value"], want))
        got = shown_number(html.unescape(text))
        if text == "0":
            if abs(want) > ZERO * top[(r["quantity"], r["unit"])]:
                fail("summary cell %s %s shows 0 for %r" % (key, a["data-stat"], want))
        else:
            rel = abs(got - want) / abs(want) if want else abs(got)
            worst = max(worst, rel)
            if rel > DIGITS_REL * (1 + 1e-9):  # the rounding itself may reach 5e-4 exactly
                fail("summary cell %s %s shows %s for %r (relative %.2e > %g)" % (key, a["data-stat"], text, want, rel,
                                                                               DIGITS_REL))
        seen.add((key, a["data-stat"]))
    for key in expected:
        for stat in ("significant_amplitude", "most_probable_maximum"):
            if (key, stat) not in seen:
                fail("the summary table lacks %s of %s" % (stat, key))
    return len(seen), worst


def check_cuts(src, dom, loads):
    cuts = list(dict.fromkeys(r["cut"] for r in loads))
    named = [c for c in cuts if not c.startswith("dist:")]
    figures = [attrs(tag) for tag in re.findall(r"<figure[^>]*>", dom)]
    decoded = re.findall(r"<figure([^>]*)><img[^>]*data-decoded=\"(\d+)x(\d+)\"", dom)
    ok = {(attrs(f).get("data-cut"), attrs(f).get("data-against")) for f, w, h in decoded if int(w) > 0 and int(h) > 0}
    for c in named:
        for against in ("lambda", "omega"):
            if (c, against) not in ok:
                fail("cut %s has no decoded figure against %s (figures: %s)" % (c, against, sorted(x for x in ok if x[0])))
    if len(cuts) > len(named) and ("distribution", None) not in ok:
        fail("the distribution cuts have no figure of their own")
    return named, len(figures)


def header_warnings(path):
    with open(path, encoding="utf-8") as f:
        return [line[1:].strip()[len("warning:"):].strip() for line in f
                if line.startswith("#") and line[1:].strip().startswith("warning:")]


def check_warnings(dom, outd, summary):
    """Every warning of the run is in the box: summary.json's and those of the loads.csv and
    statistics.csv headers (statistics.csv writes ';' for ','; the box may show either form)."""
    box = re.search(r'<div class="warnings[^"]*" id="warnings"[^>]*>(.*?)</div>', dom, re.S)
    if not box:
        fail("no warnings box")
    text = html.unescape(re.sub(r"<[^>]+>", "", box.group(1)))
    relaxed = text.replace(";", ",")
    wanted = [w for w in summary.get("warnings", []) if isinstance(w, str)]
    wanted += header_warnings(outd + "/loads.csv") + header_warnings(outd + "/statistics.csv")
    for w in wanted:
        if w not in text and w.replace(";", ",") not in relaxed:
            fail("warning missing from the warnings box: %s" % w)
    return len(wanted)


def check_natural_periods(dom, summary):
    table = re.search(r'<table id="natural-periods">(.*?)</table>', dom, re.S)
    n = 0
    for d in summary.get("dofs", []):
        if d.get("natural_period") is None:
            continue
        if not table:
            fail("no natural-period table, but summary.json has natural periods")
        row = re.search(r'<tr data-dof="%s"><td[^>]*>[^<]*</td><td>([^<]*)</td>' % re.escape(d["dof"]), table.group(1))
        if not row or abs(float(row.group(1)) - d["natural_period"]) > DIGITS_REL * d["natural_period"]:
            fail("natural period of %s: table %s, summary.json %r" % (d["dof"], row and row.group(1), d["natural_period"]))
        n += 1
    return n


def check_statistics_natural_periods(outd, summary):
    """statistics.csv's header repeats summary.json's natural periods (%.6g: relative 5e-6)."""
    with open(outd + "/statistics.csv", encoding="utf-8") as f:
        lines = dict(re.findall(r"^# natural period (\S+): T_n = (\S+) s", f.read(), re.M))
    n = 0
    for d in summary.get("dofs", []):
        if d.get("natural_period") is None:
            continue
        if d["dof"] not in lines or abs(float(lines[d["dof"]]) - d["natural_period"]) > 5e-6 * d["natural_period"]:
            fail("statistics.csv natural period of %s: %s, summary.json %r" % (d["dof"], lines.get(d["dof"]),
                                                                              d["natural_period"]))
        n += 1
    return n


def main(outd, dom_path, window):
    src = open(outd + "/report.html", encoding="utf-8").read()
    dom = open(dom_path, encoding="utf-8").read()
    summary = json.load(open(outd + "/summary.json", encoding="utf-8"))
    images = check_images(src, dom)
    cells, worst = check_summary(src, read_csv(outd + "/statistics.csv"))
    named, figures = check_cuts(src, dom, read_csv(outd + "/loads.csv"))
    warnings = check_warnings(dom, outd, summary)
    periods = check_natural_periods(dom, summary)
    if check_statistics_natural_periods(outd, summary) != periods:
        fail("statistics.csv and the report show different numbers of natural periods")
    width = re.search(r'data-scroll-width="(\d+)"', dom)
    win = re.search(r'data-window-width="(\d+)"', dom)
    if not width or not win:
        fail("the page did not record its width")
    if int(win.group(1)) != int(window):
        fail("the window was %s px wide, not %s (--window-size ignored?)" % (win.group(1), window))
    if int(width.group(1)) >= MAX_WIDTH:
        fail("the page is %s px wide at a %s px window (limit %d)" % (width.group(1), window, MAX_WIDTH))
    print("PASS: %d plots decoded; %d summary cells = statistics.csv (worst relative rounding %.1e <= %g); "
          "named cuts %s each with 2 figures; %d warnings in the box; %d natural periods (report and statistics.csv); page %s px wide at %s px"
          % (images, cells, worst, DIGITS_REL, ", ".join(named), warnings, periods, width.group(1), window))


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit("usage: report_html_check.py OUTD DOM WINDOW_WIDTH")
    main(*sys.argv[1:])
