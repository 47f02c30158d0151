# SPDX-License-Identifier: GPL-3.0-or-later
"""seabem report: OUTD/report.html from the results of a run (docs/report.md).

Embedded into the seabem binary at build time and run as `/usr/bin/python3 script DOCUMENT OUTD`
by `seabem run` and `seabem report OUTD`: DOCUMENT is the JSON data document seabem builds (the
run's tables, hydrostatics and summary; from memory after a run, from the output files for
`seabem report`); the script reads nothing else and writes OUTD/report.html. Needs numpy and
matplotlib (Debian python3-matplotlib). Self-contained HTML: every plot is a base64 PNG. Lines
starting 'warning: ' on stdout are passed on by seabem.

The page opens on the answer: what was run, every warning of the run, the natural periods and the
significant amplitudes and most probable maxima per sea state and heading; the plots follow.
"""
import base64
import html
import io
import json
import math
import os
import re
import sys

try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FormatStrFormatter, LogLocator, NullFormatter
except ImportError as exc:  # pragma: no cover - depends on the machine
    sys.stderr.write("seabem report needs numpy and matplotlib for %s (Debian: apt-get install "
                     "python3-matplotlib): %s\n" % (sys.executable, exc))
    sys.exit(4)

DOFS = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
ROTATIONS = ("Roll", "Pitch", "Yaw")
# A curve (or a whole panel) whose largest value is below this fraction of the largest of its kind
# is zero by symmetry (e.g. roll in head seas of a port/starboard-symmetric hull) and left out.
ZERO = 1e-6
# lambda/L (or omega) ranges wider than this ratio get a logarithmic axis.
LOG_RANGE = 10.0
plt.rcParams.update({"figure.dpi": 90, "font.size": 8, "axes.grid": True, "grid.alpha": 0.3,
                     "legend.fontsize": 7, "axes.titlesize": 9})


def warn(msg):
    print("warning: " + msg, flush=True)


def doc_table(doc, name, missing=None):
    """The document's table `name` as (header lines, rows as dicts with floats where numeric);
    (None, None) when the run has no such table (with the warning `missing` % output folder)."""
    t = doc["tables"].get(name)
    if t is None:
        if missing:
            warn(missing % doc["output_dir"])
        return None, None
    rows = []
    for cells in t["rows"]:
        d = {}
        for k, v in zip(t["columns"], cells):
            try:
                d[k] = float(v)
            except (TypeError, ValueError):
                d[k] = v
        rows.append(d)
    return [h.strip() for h in t["header"]], rows


def png(fig):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", bbox_inches="tight")
    plt.close(fig)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def esc(s):
    return html.escape(str(s), quote=True)


class Report:
    def __init__(self):
        self.parts = []
        self.toc = []
        self.figures = 0

    def section(self, title):
        anchor = "s%d" % (len(self.toc) + 1)
        self.toc.append((anchor, title))
        self.parts.append('<h2 id="%s">%s</h2>' % (anchor, esc(title)))

    def raw(self, s):
        self.parts.append(s)

    def sub(self, title):
        self.parts.append("<h3>%s</h3>" % esc(title))

    def text(self, s):
        self.parts.append("<p>%s</p>" % esc(s))

    def pre(self, lines):
        self.parts.append("<pre>%s</pre>" % esc("\n".join(lines)))

    def figure(self, fig, caption, attrs=None):
        """A plot as a base64 PNG; attrs (dict) become data-* attributes of the <figure>."""
        self.figures += 1
        data = "".join(' data-%s="%s"' % (k, esc(v)) for k, v in (attrs or {}).items())
        self.parts.append('<figure%s><img class="plot" alt="%s" src="data:image/png;base64,%s">'
                          "<figcaption>Figure %d. %s</figcaption></figure>"
                          % (data, esc(caption), png(fig), self.figures, esc(caption)))

    def table(self, head, rows, caption=None):
        out = ['<div class="scroll"><table>']
        if caption:
            out.append("<caption>%s</caption>" % esc(caption))
        out.append("<tr>" + "".join("<th>%s</th>" % esc(h) for h in head) + "</tr>")
        for r in rows:
            out.append("<tr>" + "".join("<td>%s</td>" % esc(fmt(c)) for c in r) + "</tr>")
        out.append("</table></div>")
        self.parts.append("\n".join(out))

    def html(self, title):
        toc = " ".join('<a href="#%s">%s</a>' % (a, esc(t)) for a, t in self.toc)
        return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
                "<title>%s</title><style>%s</style></head><body><h1>%s</h1><nav>%s</nav>%s"
                "<script>%s</script></body></html>\n"
                % (esc(title), CSS, esc(title), toc, "\n".join(self.parts), SCRIPT))


CSS = """
body{font-family:sans-serif;max-width:1200px;margin:1em auto;padding:0 1em;color:#222}
h1{font-size:1.5em;margin-bottom:0.3em}h2{font-size:1.2em;border-bottom:1px solid #ccc;margin-top:2em}
h3{font-size:1em;margin:1.2em 0 0.3em}
nav{font-size:0.85em;line-height:1.6}nav a{margin-right:1em;white-space:nowrap}
.scroll{overflow-x:auto;max-width:100%}
table{border-collapse:collapse;margin:0.5em 0;font-size:0.85em}
td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}th{background:#eee}
td.l,th.l{text-align:left}tr.group td{background:#f4f4f4;text-align:left;font-weight:bold}
caption{text-align:left;font-weight:bold;padding:4px 0}
table.run td{text-align:left;vertical-align:top;overflow-wrap:anywhere}table.run td:first-child{font-weight:bold;white-space:nowrap}
p.note{font-size:0.85em;color:#444;margin-top:0}
.warnings{border:2px solid #d9a400;background:#fff8e0;padding:0.4em 1em;margin:1em 0;overflow-wrap:anywhere}
.warnings.none{border-color:#6a6;background:#eef8ee}
.warnings h2{border:none;margin:0.2em 0;font-size:1.1em}.warnings li{margin:0.2em 0}
pre{background:#f6f6f6;padding:0.5em;font-size:0.8em;overflow-x:auto}
details{margin:0.5em 0}summary{cursor:pointer}
figure{margin:1em 0}img.plot{max-width:100%}figcaption{font-size:0.85em;color:#555}
"""
# Records each image's decoded size in the DOM (data-decoded="WxH") and the page's width
# (data-scroll-width, px): the headless-browser test reads them from --dump-dom.
SCRIPT = """
window.addEventListener('load', function () {
  var n = 0;
  for (var i = 0; i < document.images.length; ++i) {
    var im = document.images[i];
    im.setAttribute('data-decoded', im.naturalWidth + 'x' + im.naturalHeight);
    if (im.naturalWidth > 0 && im.naturalHeight > 0) ++n;
  }
  document.body.setAttribute('data-images-decoded', String(n));
  document.body.setAttribute('data-scroll-width', String(document.documentElement.scrollWidth));
  document.body.setAttribute('data-window-width', String(window.innerWidth));
});
"""


def fmt(v):
    if isinstance(v, float):
        if math.isnan(v):
            return "-"
        if v == 0:
            return "0"
        a = abs(v)
        return "%.4g" % v if 1e-3 <= a < 1e6 else "%.3e" % v
    return str(v)


def unique(seq):
    out = []
    for s in seq:
        if s not in out:
            out.append(s)
    return out


def grid(n):
    cols = 3 if n > 4 else n
    rows = (n + cols - 1) // cols
    return rows, cols


def subplot_grid(n, height=2.6):
    """A figure with n plots on a grid (3 columns beyond 4): (figure, list of the n axes); the unused
    cells of the grid are switched off."""
    nr, nc = grid(max(n, 1))
    fig, axes = plt.subplots(nr, nc, figsize=(3.6 * nc, height * nr), squeeze=False)
    cells = [axes[i // nc][i % nc] for i in range(nr * nc)]
    for ax in cells[n:]:
        ax.axis("off")
    return fig, cells[:n]


def peak(values):
    vals = [abs(v) for v in values if isinstance(v, float) and v == v]
    return max(vals) if vals else 0.0


def is_rotation(dof):
    return dof.split("__")[-1] in ROTATIONS


def is_force(component):
    return "force" in component or "shear" in component


def log_axis(ax, values):
    """A logarithmic x axis with plain tick labels (0.3, 1, 3, 10) when the range is wide."""
    v = [x for x in values if x > 0]
    if v and max(v) / min(v) > LOG_RANGE:
        ax.set_xscale("log")
        ax.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        ax.xaxis.set_major_formatter(FormatStrFormatter("%g"))
        ax.xaxis.set_minor_formatter(NullFormatter())


# ---------------------------------------------------------------------------------------------
# The data all sections share


class Context:
    """The run's tables and the quantities the sections share: L, V, the wave numbers, the
    warnings, whether the hull is port/starboard symmetric."""

    def __init__(self, doc):
        self.doc = doc
        self.summary = doc.get("summary") or {}
        self.run = self.summary.get("run") or {}
        self.hydro = doc.get("hydrostatics") or {}
        self.bodies = self.hydro.get("bodies", [])
        self.rao_header, self.rao = doc_table(doc, "rao")
        self.loads_header, self.loads = doc_table(doc, "loads")
        self.stats_header, self.stats = doc_table(doc, "statistics")
        b0 = self.bodies[0] if self.bodies else {}
        self.length = float(self.summary.get("reference_length") or b0.get("waterline_length") or 1.0)
        self.volume = float(b0.get("volume") or 0.0)
        self.kmap = wave_numbers(doc)
        self.g = float(self.run.get("g") or 9.81)

    def lam(self, omegas):
        """lambda / L of wave frequencies (the run's wave numbers; deep water without them)."""
        return wavelength(omegas, self.kmap, self.g) / self.length

    def title(self):
        if self.run.get("job"):
            t = "job '%s'" % self.run["job"]
            return "seabem report: " + t + (" (%s)" % self.run["title"] if self.run.get("title") else "")
        if self.rao_header:
            first = self.rao_header[0]
            return "seabem report: " + (first.split("—", 1)[-1].strip() if "—" in first else first)
        return "seabem report"


def wave_numbers(doc):
    _, rows = doc_table(doc, "coefficients")
    if rows is None:
        return {}
    return {r["omega"]: r["wavenumber"] for r in rows if isinstance(r.get("wavenumber"), float)}


def wavelength(omegas, kmap, g=9.81):
    out = []
    keys = np.array(sorted(kmap)) if kmap else None
    for w in omegas:
        k = kmap.get(w)
        if k is None and kmap:
            j = int(np.argmin(np.abs(keys - w)))
            k = kmap[keys[j]] if abs(keys[j] - w) < 1e-9 * max(1.0, w) else None
        out.append(2 * math.pi / k if k else 2 * math.pi * g / (w * w))
    return np.array(out)


def norm_warning(w):
    return re.sub(r"\s+", " ", w.replace(";", ",")).strip().lower()


def run_warnings(ctx):
    """Every warning of the run, once: summary.json's list (the stages up to the motions), the
    hydrostatics warnings of each body, and the 'warning:' lines of the loads.csv and statistics.csv
    headers (the post-processing stages; current after `report --deck`)."""
    found = []
    for w in ctx.summary.get("warnings") or []:
        if isinstance(w, dict):
            w = w.get("message") or w.get("text") or json.dumps(w, sort_keys=True)
        found.append(str(w))
    for b in ctx.bodies:
        found += ["body '%s': %s" % (b.get("name", "body"), w) if len(ctx.bodies) > 1 else w
                  for w in b.get("warnings", [])]
    for h in (ctx.loads_header or []) + (ctx.stats_header or []):
        if h.startswith("warning:"):
            found.append(h[len("warning:"):].strip())
    failed = ctx.summary.get("failed_frequencies")
    if failed:
        found.append("%d frequencies failed (see the run's output): their results are missing" % failed)
    out, seen = [], []
    for w in found:
        n = norm_warning(w)
        if not any(n == s or n in s or s in n for s in seen):
            seen.append(n)
            out.append(w)
    return out


# ---------------------------------------------------------------------------------------------
# First screen: what was run, the warnings, the natural periods, the significant responses


def range_text(values, unit, digits="%.3g"):
    v = sorted(values)
    if not v:
        return "-"
    return (digits % v[0] if len(v) == 1 else (digits + " .. " + digits) % (v[0], v[-1])) + " " + unit


def run_rows(ctx):
    """(label, html) rows of the 'What was run' table, from summary.json's "run" record (and the
    tables when an older run folder has none)."""
    run, s, rows = ctx.run, ctx.summary, []
    add = lambda k, v: rows.append((k, esc(v)))
    add("Deck", run.get("deck") or (ctx.rao_header[1].split(":", 1)[-1].strip() if ctx.rao_header else "not recorded"))
    add("Output folder", ctx.doc["output_dir"])
    for b in run.get("bodies", []):
        add("Mesh" + (" of '%s'" % b["name"] if len(run["bodies"]) > 1 else ""),
            "%s: %d wetted panels" % (", ".join(b.get("meshes", [])), b.get("wetted_panels", 0)))
    if not run.get("bodies"):
        for b in ctx.bodies:
            add("Mesh of '%s'" % b.get("name", "body"), "%d wetted panels (mesh file not recorded)" % b.get("panels", 0))
    if "solved_panels" in run:
        sym = {"xz": "xz plane (port/starboard): half the hull solved", "yz": "yz plane (fore/aft): half solved",
               "xz+yz": "xz and yz planes: a quarter solved", "none": "none used"}.get(run.get("symmetry"), run.get("symmetry"))
        add("Symmetry", "%s (SYMM %s); %d panels solved%s" % (sym, run.get("symmetry_card", "auto"), run["solved_panels"],
            ", %d of them lid" % run["lid_panels"] if run.get("lid_panels") else ""))
        solver = s.get("solver") or {}
        if solver:
            add("Linear systems", "%d unknowns, %d symmetry classes per frequency" % (solver.get("unknowns", 0),
                                                                                     solver.get("symmetry_classes", 0)))
    lid = run.get("lid")
    if lid:
        add("Irregular-frequency lid", ("on" if lid.get("on") else "off") + (": " + lid["reason"] if lid.get("reason") else ""))
    if "depth" in run:
        add("Water depth", "deep water" if run["depth"] is None else "%g m" % run["depth"])
    if "speed" in s:
        add("Speed", "%g m/s (Fn = %.3g on L = %g m); forward-speed method %s" % (
            s["speed"], s.get("froude_number", 0.0), ctx.length, s.get("forward_speed_method", "-")))
    heads = run.get("headings_deg") or sorted(unique(r["heading_deg"] for r in ctx.rao or []))
    add("Headings", "%s deg (direction of wave propagation: 180 = head seas, 90 = waves towards port)"
        % ", ".join("%g" % h for h in heads))
    freq = run.get("frequencies") or {}
    omegas = freq.get("omega") or sorted(unique(r["omega"] for r in ctx.rao or []))
    if omegas:
        add("Wave frequencies", "%d: omega %s, lambda/L %s (L = %g m)%s" % (
            len(omegas), range_text(omegas, "rad/s"), range_text(list(ctx.lam(omegas)), ""), ctx.length,
            "; given as %s" % freq["given_as"] if freq.get("given_as") else ""))
    green = run.get("green_function")
    if green:
        lines = green.split("\n")
        wave = [l for l in lines if l.startswith("green.wave:")]
        head = wave[0][len("green.wave:"):].strip() if wave else lines[0]
        head = re.sub(r",? *\b(K|k0) = [^,;]* 1/m", "", head)  # the wave numbers of one frequency
        rows.append(("Green function", "%s<details><summary>all settings (at the lowest frequency)</summary>"
                     "<pre>%s</pre></details>" % (esc(head), esc(green))))
    for b in ctx.bodies:
        add("Mass of '%s'" % b.get("name", "body"), "%.6g kg (rho V = %.6g kg), CoG (%s) m, centre of buoyancy (%s) m" % (
            float(b.get("mass", 0)), float(b.get("displacement", 0)),
            ", ".join("%.3f" % x for x in b.get("cog", [])), ", ".join("%.3f" % x for x in b.get("centre_of_buoyancy", []))))
    return rows


def overview_run(ctx):
    body = "".join("<tr><td>%s</td><td>%s</td></tr>" % (esc(k), v) for k, v in run_rows(ctx))
    return '<div><table class="run" id="run"><caption>What was run</caption>%s</table></div>' % body


def overview_warnings(ctx):
    ws = run_warnings(ctx)
    if not ws:
        return '<div class="warnings none" id="warnings" data-count="0"><h2>Warnings</h2><p>The run gave no warnings.</p></div>'
    items = "".join("<li>%s</li>" % esc(w) for w in ws)
    return ('<div class="warnings" id="warnings" data-count="%d"><h2>Warnings (%d)</h2><ul>%s</ul></div>'
            % (len(ws), len(ws), items))


def overview_natural_periods(ctx):
    dofs = [d for d in ctx.summary.get("dofs", []) if d.get("natural_period") is not None]
    if not dofs:
        return "<div><p>Natural periods: not available (no summary.json, or no restoring in any DOF).</p></div>"
    rows = []
    for d in dofs:
        rot = is_rotation(d["dof"])
        amp = d.get("rao_peak", float("nan")) * (180 / math.pi if rot else 1.0)
        rows.append('<tr data-dof="%s"><td class="l">%s</td><td>%.4g</td><td>%.4g</td><td>%.4g %s</td><td>%.3f</td><td>%g</td></tr>'
                    % (esc(d["dof"]), esc(d["dof"]), d["natural_period"], d["natural_frequency"], amp,
                       "deg/m" if rot else "m/m", d.get("rao_peak_omega", float("nan")), d.get("rao_peak_heading_deg", 0)))
    cond = ctx.summary.get("natural_period_condition") or "undamped"
    return ('<div><table id="natural-periods"><caption>Natural periods</caption><tr><th class="l">DOF</th>'
            "<th>T<sub>n</sub> (s)</th><th>&omega;<sub>n</sub> (rad/s)</th><th>largest RAO</th><th>at &omega; (rad/s)</th>"
            "<th>heading (deg)</th></tr>%s</table><p class=\"note\">%s; %s.</p></div>"
            % ("".join(rows), esc(cond), esc(ctx.summary.get("natural_frequency_definition", ""))))


def summary_series(ctx):
    """The responses of the summary table, in order: motions at the CoG, then the accelerations of
    the points, then the loads of the named cuts (the distribution cuts have their own figure)."""
    long_rows = [r for r in ctx.stats if r["crest"] == "long"]
    groups = []
    motion = [r for r in long_rows if r["quantity"] == "motion" and str(r["location"]).endswith("CoG")]
    groups += [("Motions at %s" % loc, "motion", loc) for loc in unique(r["location"] for r in motion)]
    accel = [r for r in long_rows if r["quantity"] == "acceleration" and not str(r["location"]).endswith("CoG")]
    groups += [("Accelerations at point '%s'" % loc, "acceleration", loc) for loc in unique(r["location"] for r in accel)]
    loads = [r for r in long_rows if r["quantity"] == "load" and not str(r["location"]).startswith("dist:")]
    groups += [("Loads at cut %s" % loc, "load", loc) for loc in unique(r["location"] for r in loads)]
    return long_rows, groups


def summary_cell(r, stat, kind_max):
    v = r[stat] if r else float("nan")
    shown = "0" if r and abs(v) <= ZERO * kind_max else fmt(v)
    if not r:
        return "<td>-</td>"
    return ('<td data-ss="%d" data-h="%s" data-q="%s" data-loc="%s" data-comp="%s" data-stat="%s" data-value="%r">%s</td>'
            % (int(r["sea_state"]), "%g" % r["heading_deg"], esc(r["quantity"]), esc(r["location"]), esc(r["component"]),
               stat, v, shown))


def overview_statistics(rep, ctx):
    """Per sea state: significant amplitude 2 sqrt(m0) and most probable maximum of the motions, the
    points' accelerations and the named cuts' loads, one column pair per heading (long-crested)."""
    if not ctx.stats:
        rep.text("No sea-state statistics (no SEAS card).")
        return
    long_rows, groups = summary_series(ctx)
    headings = sorted(unique(r["heading_deg"] for r in long_rows))
    index = {(r["sea_state"], r["heading_deg"], r["quantity"], r["location"], r["component"]): r for r in long_rows}
    kind_max = {}
    for r in long_rows:
        key = (r["quantity"], r["unit"])
        kind_max[key] = max(kind_max.get(key, 0.0), abs(r["significant_amplitude"]))
    duration = long_rows[0].get("duration_h", 3.0) if long_rows else 3.0
    for s, label in unique((r["sea_state"], r["label"]) for r in long_rows):
        first = next(r for r in long_rows if r["sea_state"] == s)
        out = ['<div class="scroll"><table class="summary" data-ss="%d"><caption>Sea state %d: %s (Hs %g m, Tp %.3g s), '
               "long-crested: significant amplitude 2&radic;m<sub>0</sub> and most probable maximum in %g h</caption>"
               % (int(s), int(s), esc(first["spectrum"]), first["hs"], first["tp"], duration)]
        out.append('<tr><th class="l" rowspan="2">response</th><th class="l" rowspan="2">unit</th>' +
                   "".join('<th colspan="2">%g deg</th>' % h for h in headings) + "</tr>")
        out.append("<tr>" + "<th>sig.</th><th>MPM</th>" * len(headings) + "</tr>")
        for title, q, loc in groups:
            comps = unique(r["component"] for r in long_rows if r["quantity"] == q and r["location"] == loc)
            body = []
            for c in comps:
                cells = [index.get((s, h, q, loc, c)) for h in headings]
                real = [x for x in cells if x]
                if not real:
                    continue
                top = kind_max.get((q, real[0]["unit"]), 0.0)
                if max(abs(x["significant_amplitude"]) for x in real) <= ZERO * top:
                    continue  # zero at every heading (symmetry)
                line = '<tr><td class="l">%s</td><td class="l">%s</td>' % (esc(c), esc(real[0]["unit"]))
                line += "".join(summary_cell(x, st, top) for x in cells for st in ("significant_amplitude", "most_probable_maximum"))
                body.append(line + "</tr>")
            if body:
                out.append('<tr class="group"><td colspan="%d">%s</td></tr>' % (2 + 2 * len(headings), esc(title)))
                out += body
        out.append("</table></div>")
        rep.raw("\n".join(out))
    rep.text("sig. = significant amplitude 2 sqrt(m0) (half the significant double amplitude); MPM = most probable "
             "maximum sqrt(2 m0 ln(T/Tz)) (statistics.csv, docs/report.md). '0': below %g of the largest value of its kind "
             "(zero by symmetry); rows zero at every heading are left out. Short-crested values and velocities are in "
             "the tables of the statistics section." % ZERO)


def first_screen(rep, ctx):
    rep.raw(overview_run(ctx))
    rep.raw(overview_warnings(ctx))
    rep.raw(overview_natural_periods(ctx))
    rep.section("Significant responses per sea state and heading")
    overview_statistics(rep, ctx)


# ---------------------------------------------------------------------------------------------
# Plots


def curves(rows, group, value, xkey="omega"):
    """{value of column `group`: (x array, y array)} of the rows, sorted by x."""
    out = {}
    for g in unique(r[group] for r in rows):
        sel = sorted((r for r in rows if r[group] == g), key=lambda r: r[xkey])
        out[g] = (np.array([r[xkey] for r in sel]), np.array([value(r) for r in sel]))
    return out


def visible(series, top):
    """The curves of a panel that are not zero by symmetry (largest |y| above ZERO of top)."""
    return {k: v for k, v in series.items() if peak(list(map(float, v[1]))) > ZERO * top}


def rao_panels(ctx):
    """{dof: {heading: (omega, amplitude, phase)}} without the curves and DOFs zero by symmetry;
    rotations in deg/m. Also the left-out (dof, heading) pairs."""
    rows = ctx.rao
    amp = lambda r: r["amplitude_deg"] if r.get("unit") == "rad/m" else r["amplitude"]
    kind_top = {}
    for r in rows:
        k = is_rotation(r["dof"])
        kind_top[k] = max(kind_top.get(k, 0.0), abs(amp(r)))
    panels, dropped = {}, []
    for d in unique(r["dof"] for r in rows):
        sel = [r for r in rows if r["dof"] == d]
        series = {}
        for h in sorted(unique(r["heading_deg"] for r in sel)):
            hs = sorted((r for r in sel if r["heading_deg"] == h), key=lambda r: r["omega"])
            a = np.array([amp(r) for r in hs])
            if peak(list(a)) <= ZERO * kind_top[is_rotation(d)]:
                dropped.append("%s at %g deg" % (d, h))
                continue
            series[h] = (np.array([r["omega"] for r in hs]), a, np.array([r["phase_deg"] for r in hs]))
        if series:
            panels[d] = series
    return panels, dropped


def section_raos(rep, ctx):
    if ctx.rao is None:
        warn("no rao.csv in %s: no RAO plots" % ctx.doc["output_dir"])
        return
    rep.section("Motion RAOs")
    panels, dropped = rao_panels(ctx)
    speed = ctx.rao[0].get("speed", 0.0) if ctx.rao else 0.0
    rep.text("%d wave frequencies, headings %s deg, speed %s m/s; per metre of wave amplitude, rotations in deg/m. "
             "Curves zero by symmetry are left out%s." % (
                 len(unique(r["omega"] for r in ctx.rao)), ", ".join(fmt(h) for h in sorted(unique(r["heading_deg"] for r in ctx.rao))),
                 fmt(speed), (": " + ", ".join(dropped)) if dropped else " (none here)"))
    for what in ("lambda", "amplitude", "phase"):
        fig, axes = subplot_grid(len(panels))
        for ax, (d, series) in zip(axes, panels.items()):
            xs = []
            for h, (w, a, ph) in series.items():
                if what == "lambda":
                    lam = ctx.lam(w)
                    o = np.argsort(lam)
                    ax.plot(lam[o], a[o], ".-", label="%g deg" % h)
                    xs += list(lam)
                else:
                    ax.plot(w, a if what == "amplitude" else ph, ".-", label="%g deg" % h)
            if what == "lambda":
                log_axis(ax, xs)
            unit = "deg/m" if is_rotation(d) else "m/m"
            ax.set_title(d)
            ax.set_xlabel("lambda / L (-)" if what == "lambda" else "wave frequency omega (rad/s)")
            ax.set_ylabel("phase lag (deg)" if what == "phase" else "|RAO| (%s)" % unit)
            ax.legend(title="heading")
        fig.tight_layout()
        cap = {"amplitude": "RAO amplitude against the wave frequency, per heading",
               "phase": "RAO phase (lag, deg) against the wave frequency, per heading",
               "lambda": "RAO amplitude against wavelength / L (L = %s m), per heading" % fmt(ctx.length)}
        rep.figure(fig, cap[what], {"plot": "rao-" + what})


def coefficient_unit(a, b, key):
    n = int(is_rotation(a)) + int(is_rotation(b))
    return {"added_mass": ("kg", "kg m", "kg m^2"), "damping": ("N s/m", "N s", "N m s")}[key][n]


def section_coefficients(rep, ctx):
    _, rows = doc_table(ctx.doc, "coefficients", "no coefficients.csv in %s")
    if rows is None:
        return
    dofs = unique(r["dof_i"] for r in rows)
    rep.section("Added mass and radiation damping")
    speed = "heading_deg" in (rows[0] if rows else {})
    xkey = "encounter_omega" if speed else "omega"
    pairs = [(d, d) for d in dofs]
    for a, b in (("Surge", "Pitch"), ("Sway", "Roll"), ("Heave", "Pitch"), ("Sway", "Yaw"), ("Roll", "Yaw")):
        if a in dofs and b in dofs:
            pairs.append((a, b))
    for key, name in (("added_mass", "Added mass"), ("damping", "Radiation damping")):
        data = {}
        for a, b in pairs:
            pts = {}
            for r in rows:
                if r["dof_i"] == a and r["dof_j"] == b and r[key] == r[key]:
                    pts[round(abs(r[xkey]), 10)] = r[key]
            data[(a, b)] = sorted(pts.items())
        top = {n: peak([v for (a, b), p in data.items() if int(is_rotation(a)) + int(is_rotation(b)) == n for _, v in p])
               for n in (0, 1, 2)}
        shown = [(a, b) for (a, b) in pairs if peak([v for _, v in data[(a, b)]]) > ZERO * top[int(is_rotation(a)) + int(is_rotation(b))]]
        fig, axes = subplot_grid(len(shown), 2.4)
        for ax, (a, b) in zip(axes, shown):
            ax.plot([w for w, _ in data[(a, b)]], [v for _, v in data[(a, b)]], ".-")
            ax.set_title("%s %s-%s" % (name, a, b))
            ax.set_xlabel("|encounter frequency omega_e| (rad/s)" if speed else "omega (rad/s)")
            ax.set_ylabel("%s (%s)" % ("A" if key == "added_mass" else "B", coefficient_unit(a, b, key)))
        fig.tight_layout()
        rep.figure(fig, "%s against %s: diagonal terms and the main couplings (terms zero by symmetry left out)"
                   % (name, "the encounter frequency (forward-speed solution)" if speed else "omega"), {"plot": key})


def section_excitation(rep, ctx):
    _, rows = doc_table(ctx.doc, "excitation", "no excitation.csv in %s")
    if rows is None:
        return
    rep.section("Wave excitation")
    top = {k: peak([r["abs"] for r in rows if is_rotation(r["dof"]) == k]) for k in (False, True)}
    panels = {}
    for d in unique(r["dof"] for r in rows):
        series = visible(curves([r for r in rows if r["dof"] == d], "heading_deg", lambda r: r["abs"]),
                         top[is_rotation(d)])
        if series:
            panels[d] = series
    fig, axes = subplot_grid(len(panels))
    for ax, (d, series) in zip(axes, panels.items()):
        for h, (w, f) in sorted(series.items()):
            ax.plot(w, f, ".-", label="%g deg" % h)
        ax.set_title(d)
        ax.set_xlabel("wave frequency omega (rad/s)")
        ax.set_ylabel("|M| (N m/m)" if is_rotation(d) else "|F| (N/m)")
        ax.legend(title="heading")
    fig.tight_layout()
    rep.figure(fig, "Excitation force amplitude (Froude-Krylov + diffraction) per metre of wave amplitude, per heading "
               "(curves zero by symmetry left out)", {"plot": "excitation"})


def is_distribution_cut(cut):
    return str(cut).startswith("dist:")


def load_value(r):
    """The nondimensional amplitude of docs/loads.md (nd_abs: forces |F| L / (rho g V A), moments
    |M| / (rho g V A)); the dimensional one for tables without it."""
    v = r.get("nd_abs")
    return v if isinstance(v, float) else r["abs"]


def load_label(component, nondimensional):
    if nondimensional:
        return "|F| L / (rho g V A) (-)" if is_force(component) else "|M| / (rho g V A) (-)"
    return "|F| (N/m)" if is_force(component) else "|M| (N m/m)"


def cut_figure(rep, ctx, cut, crows, against, nd):
    """One named cut: every component not zero by symmetry, one curve per heading, against lambda/L
    or the wave frequency."""
    top = {k: peak([load_value(r) for r in crows if is_force(r["component"]) == k]) for k in (False, True)}
    panels = {}
    for c in unique(r["component"] for r in crows):
        series = visible(curves([r for r in crows if r["component"] == c], "heading_deg", load_value),
                         top[is_force(c)])
        if series:
            panels[c] = series
    if not panels:
        return
    fig, axes = subplot_grid(len(panels))
    for ax, (c, series) in zip(axes, panels.items()):
        xs = []
        for h, (w, v) in sorted(series.items()):
            x = ctx.lam(w) if against == "lambda" else w
            o = np.argsort(x)
            ax.plot(x[o], v[o], ".-", label="%g deg" % h)
            xs += list(x)
        if against == "lambda":
            log_axis(ax, xs)
        ax.set_title(c)
        ax.set_xlabel("lambda / L (-)" if against == "lambda" else "wave frequency omega (rad/s)")
        ax.set_ylabel(load_label(c, nd))
        ax.legend(title="heading")
    fig.tight_layout()
    kind = crows[0].get("kind", "transverse")
    left = sorted(set(unique(r["component"] for r in crows)) - set(panels))
    rep.figure(fig, "Cut %s (%s): %sload RAOs against %s, per heading%s" % (
        cut, kind, "nondimensional " if nd else "", "lambda/L" if against == "lambda" else "the wave frequency",
        "; zero by symmetry, left out: " + ", ".join(left) if left else ""), {"cut": cut, "against": against})


def distribution_figure(rep, ctx, drows, nd):
    """The distribution cuts (CUTS DIST): the largest load RAO over the solved frequencies against
    the cut position, per heading and component."""
    comps = unique(r["component"] for r in drows)
    positions = sorted(unique(r["position"] for r in drows))
    headings = sorted(unique(r["heading_deg"] for r in drows))
    env = {(c, h): [peak([load_value(r) for r in drows if r["component"] == c and r["heading_deg"] == h and r["position"] == p])
                    for p in positions] for c in comps for h in headings}
    top = {k: peak([v for (c, h), e in env.items() if is_force(c) == k for v in e]) for k in (False, True)}
    shown = [c for c in comps if peak([v for h in headings for v in env[(c, h)]]) > ZERO * top[is_force(c)]]
    fig, axes = subplot_grid(len(shown))
    for ax, c in zip(axes, shown):
        for h in headings:
            if peak(env[(c, h)]) > ZERO * top[is_force(c)]:
                ax.plot(positions, env[(c, h)], ".-", label="%g deg" % h)
        ax.set_title(c)
        ax.set_xlabel("cut position x (m)")
        ax.set_ylabel("max " + load_label(c, nd))
        ax.legend(title="heading")
    fig.tight_layout()
    rep.figure(fig, "Load distribution along the hull (%d distribution cuts, CUTS DIST): largest %sload RAO over the "
               "solved frequencies, per heading" % (len(positions), "nondimensional " if nd else ""), {"cut": "distribution"})


def section_loads(rep, ctx):
    rows = ctx.loads
    if not rows:
        if rows is not None:
            warn("loads.csv is empty")
        return
    rep.section("Sectional loads")
    nd = isinstance(rows[0].get("nd_abs"), float)
    rep.text("Load RAOs per metre of wave amplitude%s, load of the aft (transverse cuts) or starboard (centreplane) part; "
             "every named cut against lambda/L and against the wave frequency; components zero by symmetry left out."
             % (", nondimensional as in docs/loads.md: forces |F| L / (rho g V A), moments |M| / (rho g V A) with "
                "L = %s m, V = %s m^3, A the wave amplitude" % (fmt(ctx.length), fmt(ctx.volume)) if nd else ""))
    named = [c for c in unique(r["cut"] for r in rows) if not is_distribution_cut(c)]
    for cut in named:
        crows = [r for r in rows if r["cut"] == cut]
        rep.sub("Cut %s (%s, at %s m)" % (cut, crows[0].get("kind", "transverse"), fmt(crows[0]["position"])))
        for against in ("lambda", "omega"):
            cut_figure(rep, ctx, cut, crows, against, nd)
    drows = [r for r in rows if is_distribution_cut(r["cut"])]
    if len(unique(r["position"] for r in drows)) >= 2:
        rep.sub("Distribution cuts")
        distribution_figure(rep, ctx, drows, nd)
    if ctx.loads_header:
        rep.raw("<details><summary>loads.csv header (frame, mass distribution, whole-body check)</summary>")
        rep.pre(ctx.loads_header)
        rep.raw("</details>")


def section_hydrostatics(rep, ctx):
    if not ctx.hydro:
        warn("no hydrostatics.json in %s" % ctx.doc["output_dir"])
        return
    rep.section("Hydrostatics and mass properties")
    for b in ctx.bodies:
        rows = []
        for k in sorted(b):
            v = b[k]
            if isinstance(v, (int, float)):
                rows.append((k, float(v)))
            elif isinstance(v, list) and v and all(isinstance(x, (int, float)) for x in v):
                rows.append((k, ", ".join(fmt(float(x)) for x in v)))
        rep.table(["quantity", "value"], rows, "Body '%s' (SI units, about the CoG)" % b.get("name", "body"))
        for key, cap in (("hydrostatic_stiffness", "Hydrostatic stiffness (N/m, N, N m)"),
                         ("inertia_matrix", "Mass matrix (kg, kg m, kg m^2)")):
            if key in b:
                rep.table([""] + DOFS, [[DOFS[i]] + [float(x) for x in row] for i, row in enumerate(b[key])], cap)
    if "conventions" in ctx.hydro:
        rep.text("Conventions: " + ctx.hydro["conventions"])


def section_mesh_convergence(rep, ctx):
    """MCNV: the levels, their cost, and the largest estimated discretisation error per kind."""
    mc = ctx.summary.get("mesh_convergence")
    if not mc:
        return
    rep.section("Mesh convergence")
    levels = mc.get("levels", [])
    rep.table(["level", "panels", "panel size h (m)", "wall time (s)"],
              [[i + 1, l.get("panels"), l.get("panel_size_m"), l.get("seconds")] for i, l in enumerate(levels)],
              "Levels, coarse to fine (the last is the run's own mesh, that of every other result)")
    rows = []
    for kind, w in sorted((mc.get("largest_error_share") or {}).items()):
        rows.append([kind, w.get("quantity", ""), 100.0 * float(w.get("share", 0.0)), w.get("omega_rad_s")])
    rep.table(["kind", "quantity", "estimated error (% of its largest value)", "at omega (rad/s)"], rows,
              "The largest estimated discretisation error of the run's mesh per kind (Richardson extrapolation "
              "over the levels, mesh_convergence.csv)")
    rep.text("%d of %d quantities exceed the tolerance of %g %% of their largest value (docs/meshing.md)."
             % (int(mc.get("quantities_over_tolerance", 0)), int(mc.get("quantities", 0)),
                100.0 * float(mc.get("tolerance", 0.0))))


def section_spectra(rep, ctx):
    _, rows = doc_table(ctx.doc, "spectra")
    if rows is None:
        return
    rep.section("Wave spectra")
    fig, ax = plt.subplots(figsize=(6.5, 3.2))
    for s in unique(r["sea_state"] for r in rows):
        sel = [r for r in rows if r["sea_state"] == s]
        ax.plot([r["omega"] for r in sel], [r["density"] for r in sel], label="%d: %s" % (s, sel[0]["label"]))
    ax.set_xlabel("wave frequency omega (rad/s)")
    ax.set_ylabel("S (m^2 s/rad)")
    ax.legend()
    fig.tight_layout()
    rep.figure(fig, "One-sided wave spectra used for the statistics (wave frequency)", {"plot": "spectra"})


def statistics_table(rep, qrows, seas, headings, stat, caption):
    """Rows = responses (location, component, unit), columns = (sea state, heading): narrow however
    many cuts the run has; wide tables scroll inside their box."""
    index = {(r["sea_state"], r["heading_deg"], r["location"], r["component"]): r for r in qrows}
    cols = [(s, label, h) for s, label in seas for h in headings if any(k[0] == s and k[1] == h for k in index)]
    table = []
    for loc, c, u in unique((r["location"], r["component"], r["unit"]) for r in qrows):
        line = [loc, c, u]
        for s, _, h in cols:
            r = index.get((s, h, loc, c))
            line.append(r[stat] if r else float("nan"))
        table.append(line)
    rep.table(["location", "component", "unit"] + ["SS %d, %g deg" % (int(s), h) for s, _, h in cols], table, caption)


def section_statistics(rep, ctx):
    rows = ctx.stats
    if not rows:
        return
    rep.section("Sea-state statistics")
    rep.raw("<details><summary>statistics.csv header (definitions, spectra, duration)</summary>")
    rep.pre(ctx.stats_header)
    rep.raw("</details>")
    seas = unique((r["sea_state"], r["label"]) for r in rows)
    rep.text("Sea states: " + "; ".join("SS %d = %s" % (int(s), label) for s, label in seas) + ".")
    headings = sorted(unique(r["heading_deg"] for r in rows))
    for crest in unique(r["crest"] for r in rows):
        cname = "long-crested" if crest == "long" else "short-crested"
        for quantity in unique(r["quantity"] for r in rows):
            qrows = [r for r in rows if r["crest"] == crest and r["quantity"] == quantity]
            if not qrows:
                continue
            rep.raw("<details><summary>%s, %s: significant amplitude, Tz, most probable maximum</summary>"
                    % (esc(quantity), cname))
            statistics_table(rep, qrows, seas, headings, "significant_amplitude",
                             "Significant amplitude 2 sqrt(m0), %s, %s" % (quantity, cname))
            statistics_table(rep, qrows, seas, headings, "zero_upcrossing_period",
                             "Zero-up-crossing period Tz (s), %s, %s" % (quantity, cname))
            statistics_table(rep, qrows, seas, headings, "most_probable_maximum",
                             "Most probable maximum (duration in the header), %s, %s" % (quantity, cname))
            rep.raw("</details>")
    polar_motions(rep, rows, seas)
    section_load_statistics(rep, ctx, rows, seas, headings)
    polar_points(rep, rows, seas)


def polar_axes(fig, nr, nc, i, top):
    ax = fig.add_subplot(nr, nc, i + 1, projection="polar")
    ax.set_theta_zero_location("N")
    ax.set_theta_direction(1)
    ax.set_ylim(0, 1.1 * top if top > 0 else 1.0)  # radius from zero, not autoscaled
    return ax


def polar_motions(rep, rows, seas):
    """Significant motion amplitude against heading, one curve per sea state."""
    mrows = [r for r in rows if r["crest"] == "long" and r["quantity"] == "motion"]
    comps = unique((r["location"], r["component"], r["unit"]) for r in mrows)
    if not comps:
        return
    nr, nc = grid(len(comps))
    fig = plt.figure(figsize=(3.4 * nc, 3.2 * nr))
    for i, (loc, c, unit) in enumerate(comps):
        sel_all = [r for r in mrows if r["location"] == loc and r["component"] == c]
        ax = polar_axes(fig, nr, nc, i, peak([r["significant_amplitude"] for r in sel_all]))
        for s, label in seas:
            sel = sorted((r for r in sel_all if r["sea_state"] == s), key=lambda r: r["heading_deg"])
            ax.plot(np.radians([r["heading_deg"] for r in sel]), [r["significant_amplitude"] for r in sel], "o-", label=label)
        ax.set_title("%s %s: significant amplitude (%s)" % (loc, c, unit), pad=12)
        if i == 0:
            ax.legend(fontsize=6, loc="lower left", bbox_to_anchor=(-0.3, -0.35))
    fig.tight_layout()
    rep.figure(fig, "Significant amplitude against heading (0 deg = following seas at the top, 180 deg = head "
               "seas, counter-clockwise towards 90 deg = waves towards port), long-crested, per sea state", {"plot": "polar-motions"})


def polar_points(rep, rows, seas):
    arows = [r for r in rows if r["crest"] == "long" and r["quantity"] == "acceleration" and not str(r["location"]).endswith("CoG")]
    series = unique((r["location"], r["component"]) for r in arows)
    if not series:
        return
    fig = plt.figure(figsize=(4.2, 3.6))
    ax = polar_axes(fig, 1, 1, 0, peak([r["significant_amplitude"] for r in arows]))
    for s, label in seas:
        for loc, c in series:
            sel = sorted((r for r in arows if r["location"] == loc and r["component"] == c and r["sea_state"] == s),
                         key=lambda r: r["heading_deg"])
            ax.plot(np.radians([r["heading_deg"] for r in sel]), [r["significant_amplitude"] for r in sel], "o-",
                    label="%s %s %s" % (label, loc, c))
    ax.set_title("significant acceleration (m/s^2)", pad=12)
    ax.legend(fontsize=6, loc="lower left", bbox_to_anchor=(-0.4, -0.5))
    fig.tight_layout()
    rep.figure(fig, "Significant acceleration (m/s^2) at the points against heading, long-crested", {"plot": "polar-points"})


def section_load_statistics(rep, ctx, rows, seas, headings):
    """Significant sectional loads against the cut position: the distribution cuts (or, without them,
    every transverse cut)."""
    if not ctx.loads:
        return
    transverse = {r["cut"]: r["position"] for r in ctx.loads if r.get("kind", "transverse") == "transverse"}
    dist = {c: p for c, p in transverse.items() if is_distribution_cut(c)}
    position = dist if len(dist) >= 2 else transverse
    lrows = [r for r in rows if r["crest"] == "long" and r["quantity"] == "load" and r["location"] in position]
    comps = unique(r["component"] for r in lrows)
    if len(set(position.values())) < 2 or not comps:
        return
    top = {k: peak([r["significant_amplitude"] for r in lrows if is_force(r["component"]) == k]) for k in (False, True)}
    comps = [c for c in comps if peak([r["significant_amplitude"] for r in lrows if r["component"] == c]) > ZERO * top[is_force(c)]]
    fig, axes = subplot_grid(len(comps))
    for ax, c in zip(axes, comps):
        for s, label in seas:
            for h in headings:
                sel = sorted((r for r in lrows if r["component"] == c and r["sea_state"] == s and r["heading_deg"] == h),
                             key=lambda r: position[r["location"]])
                if sel:
                    ax.plot([position[r["location"]] for r in sel], [r["significant_amplitude"] for r in sel], ".-",
                            label="%s, %g deg" % (label, h))
        ax.set_title(c)
        ax.set_xlabel("cut position x (m)")
        ax.set_ylabel("significant %s (%s)" % ("force" if is_force(c) else "moment", "N" if is_force(c) else "N m"))
        ax.legend(fontsize=5)
    fig.tight_layout()
    rep.figure(fig, "Significant sectional loads 2 sqrt(m0) along the hull (%s), long-crested, per sea state and heading"
               % ("distribution cuts" if position is dist else "transverse cuts"), {"plot": "load-statistics"})


def strip_pseudo_nonlinear(rep, ctx):
    """The pseudo-nonlinear strip theory (PNLA, OUTD/strip/pseudo_nonlinear.csv): heave and pitch
    per metre of wave amplitude against the wave frequency, one line per amplitude, the linear strip
    RAO dashed."""
    _, rows = doc_table(ctx.doc, "strip_pseudo_nonlinear")
    if not rows:
        return
    dofs = unique(r["dof"] for r in rows)
    headings = unique(r["heading_deg"] for r in rows)
    panels = [(d, h) for d in dofs for h in headings]
    fig, axes = subplot_grid(len(panels))
    for ax, (d, h) in zip(axes, panels):
        sel = [r for r in rows if r["dof"] == d and r["heading_deg"] == h]
        scale = 180 / math.pi if is_rotation(d) else 1.0
        for k, a in enumerate(sorted(set(r["wave_amplitude"] for r in sel))):
            line = sorted((r for r in sel if r["wave_amplitude"] == a), key=lambda r: r["omega"])
            ax.plot([r["omega"] for r in line], [scale * r["amplitude"] for r in line], ".-", color="C%d" % k,
                    label="a = %g m" % a)
        line = sorted({r["omega"]: r for r in sel}.values(), key=lambda r: r["omega"])
        ax.plot([r["omega"] for r in line], [scale * r["linear_amplitude"] for r in line], "k--", label="linear")
        ax.set_title("%s, heading %g deg" % (d, h))
        ax.set_xlabel("wave frequency omega (rad/s)")
        ax.set_ylabel("|first harmonic| / a (%s)" % ("deg/m" if is_rotation(d) else "m/m"))
        ax.legend()
    fig.tight_layout()
    rep.figure(fig, "Pseudo-nonlinear strip theory (PNLA): heave and pitch per metre of wave amplitude at each "
               "amplitude, the sections on the instantaneous waterline; dashed: the linear strip RAO",
               {"plot": "strip-pseudo-nonlinear"})
    bad = sum(1 for r in rows if str(r.get("converged")) not in ("1", "1.0"))
    if bad:
        rep.text("%d rows of pseudo_nonlinear.csv did not converge (converged = 0)." % bad)


def section_strip(rep, ctx):
    """Strip theory beside the panel method (OUTD/strip/, written by seabem strip): the RAOs, the
    vertical bending moment at the common cuts, and the significant motions of the sea states."""
    _, srao = doc_table(ctx.doc, "strip_rao")
    if srao is None or ctx.rao is None:
        return
    rep.section("Strip theory against the panel method")
    rep.text("seabem strip's results (OUTD/strip/, docs/strip.md) beside this run's: the same deck, 2-D sections cut "
             "from the same hull with the Salvesen-Tuck-Faltinsen speed terms. Solid lines: panel method; dashed: "
             "strip theory. Strip theory misses 3-D end effects (largest at low frequency and in pitch) and, on a "
             "catamaran, sees the 2-D trapped wave between the demihulls.")
    amp = lambda r: r["amplitude_deg"] if r.get("unit") == "rad/m" else r["amplitude"]
    common = lambda key, a, b: sorted(set(r[key] for r in a) & set(r[key] for r in b), key=str)
    dofs = [d for d in unique(r["dof"] for r in ctx.rao) if d in set(r["dof"] for r in srao)]
    headings = sorted(set(r["heading_deg"] for r in ctx.rao) & set(r["heading_deg"] for r in srao))
    top = max([abs(amp(r)) for r in ctx.rao] + [0.0])
    dofs = [d for d in dofs if max(abs(amp(r)) for r in ctx.rao if r["dof"] == d) > ZERO * top or
            max(abs(amp(r)) for r in srao if r["dof"] == d) > ZERO * top]
    if dofs and headings:
        fig, axes = subplot_grid(len(dofs))
        for ax, d in zip(axes, dofs):
            for k, h in enumerate(headings):
                both = [r for rows in (ctx.rao, srao) for r in rows if r["dof"] == d and r["heading_deg"] == h]
                if max([abs(amp(r)) for r in both] + [0.0]) <= ZERO * top:
                    continue  # zero by symmetry
                for rows, style, name in ((ctx.rao, ".-", "panel"), (srao, "--", "strip")):
                    sel = sorted((r for r in rows if r["dof"] == d and r["heading_deg"] == h), key=lambda r: r["omega"])
                    ax.plot([r["omega"] for r in sel], [amp(r) for r in sel], style, color="C%d" % k,
                            label="%s %g deg" % (name, h))
            ax.set_title(d)
            ax.set_xlabel("wave frequency omega (rad/s)")
            ax.set_ylabel("|RAO| (%s)" % ("deg/m" if is_rotation(d) else "m/m"))
            ax.legend()
        fig.tight_layout()
        rep.figure(fig, "RAO amplitude, panel method (solid) and strip theory (dashed), per heading",
                   {"plot": "strip-rao"})
    _, sloads = doc_table(ctx.doc, "strip_loads")
    if ctx.loads and sloads:
        component = "vertical bending moment"
        pl = [r for r in ctx.loads if r["component"] == component]
        sl = [r for r in sloads if r["component"] == component]
        cuts = [c for c in common("cut", pl, sl) if not is_distribution_cut(c)]
        if cuts:
            fig, axes = subplot_grid(len(cuts))
            for ax, c in zip(axes, cuts):
                for k, h in enumerate(sorted(set(r["heading_deg"] for r in pl if r["cut"] == c))):
                    for rows, style, name in ((pl, ".-", "panel"), (sl, "--", "strip")):
                        sel = sorted((r for r in rows if r["cut"] == c and r["heading_deg"] == h),
                                     key=lambda r: r["omega"])
                        ax.plot([r["omega"] for r in sel], [r["abs"] for r in sel], style, color="C%d" % k,
                                label="%s %g deg" % (name, h))
                ax.set_title("%s, cut %s" % (component, c))
                ax.set_xlabel("wave frequency omega (rad/s)")
                ax.set_ylabel("N m / m")
                ax.legend()
            fig.tight_layout()
            rep.figure(fig, "Vertical bending moment per metre of wave amplitude, panel method (solid) and strip "
                       "theory (dashed)", {"plot": "strip-loads"})
    strip_pseudo_nonlinear(rep, ctx)
    _, sstats = doc_table(ctx.doc, "strip_statistics")
    if ctx.stats and sstats:
        key = lambda r: (r["sea_state"], r["heading_deg"], r["crest"], r["quantity"], r["location"], r["component"])
        strip_by = {key(r): r for r in sstats}
        rows = []
        unit_top = {}
        for r in ctx.stats:
            unit_top[r["unit"]] = max(unit_top.get(r["unit"], 0.0), abs(r["significant_amplitude"]))
        for r in ctx.stats:
            o = strip_by.get(key(r))
            if (o is None or r["quantity"] != "motion" or r["crest"] != "long" or  # zero by symmetry: left out
                    not max(abs(r["significant_amplitude"]), abs(o["significant_amplitude"])) > ZERO * unit_top[r["unit"]]):
                continue
            a, b = r["significant_amplitude"], o["significant_amplitude"]
            rows.append(["%d" % int(r["sea_state"]), fmt(r["heading_deg"]), r["component"], r["unit"], fmt(a), fmt(b),
                         fmt(b / a) if a else "-"])
        if rows:
            rep.table(["sea state", "heading (deg)", "DOF", "unit", "panel", "strip", "strip / panel"], rows,
                      "Significant motion amplitudes 2 sqrt(m0), long-crested, panel method and strip theory")


def section_conventions(rep, ctx):
    rep.section("Conventions and file headers")
    rep.text("RAOs are per metre of wave amplitude; rotations in rad/m in rao.csv (plotted in deg/m). Headings are "
             "the direction of wave propagation (180 deg = head seas, 90 deg = waves towards +y/port). "
             "Phases are lags for exp(-i omega t) relative to the incident wave crest at the origin. "
             "lambda/L uses the wave numbers of coefficients.csv (finite depth) when present, otherwise "
             "deep water; L = %s m (LENG, else the waterline length of the first body)." % fmt(ctx.length))
    rep.text("This report: seabem %s (git %s). The results: %s." % (
        ctx.doc.get("seabem_version", "?"), ctx.doc.get("seabem_revision", "?"),
        ctx.summary.get("provenance", "provenance not recorded (summary.json of an older seabem)")))
    if ctx.rao_header:
        rep.pre(ctx.rao_header)


def main(argv):
    if len(argv) != 3:
        sys.stderr.write("usage: seabem_report.py DOCUMENT OUTD\n")
        return 2
    with open(argv[1], encoding="utf-8") as f:
        doc = json.load(f)
    outd = argv[2]
    if not os.path.isdir(outd):
        sys.stderr.write("seabem report: %s is not a folder\n" % outd)
        return 2
    rep = Report()
    ctx = Context(doc)
    first_screen(rep, ctx)
    section_raos(rep, ctx)
    section_loads(rep, ctx)
    section_statistics(rep, ctx)
    section_spectra(rep, ctx)
    section_excitation(rep, ctx)
    section_coefficients(rep, ctx)
    section_hydrostatics(rep, ctx)
    section_mesh_convergence(rep, ctx)
    section_strip(rep, ctx)
    section_conventions(rep, ctx)
    out = os.path.join(outd, "report.html")
    tmp = out + ".tmp.%d" % os.getpid()
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(rep.html(ctx.title()))
    os.replace(tmp, out)
    print("%d figures" % rep.figures)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
