# SPDX-License-Identifier: GPL-3.0-or-later
"""seabem report: OUTD/report.html from the results of a run (docs/report.md).

Embedded into the seabem binary at build time and run as `/usr/bin/python3 script DOCUMENT OUTD`
by `seabem run` and `seabem report OUTD`: DOCUMENT is the JSON data document seabem builds (the
run's tables and hydrostatics; from memory after a run, from the output files for `seabem report`);
the script reads nothing else and writes OUTD/report.html. Needs numpy and matplotlib (Debian
python3-matplotlib). Self-contained HTML: every plot is a base64 PNG. Lines starting 'warning: '
on stdout are passed on by seabem.
"""
import base64
import html
import io
import json
import math
import os
import sys

try:
    import numpy as np
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as exc:  # pragma: no cover - depends on the machine
    sys.stderr.write("seabem report needs numpy and matplotlib for %s (Debian: apt-get install "
                     "python3-matplotlib): %s\n" % (sys.executable, exc))
    sys.exit(4)

DOFS = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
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


class Report:
    def __init__(self):
        self.parts = []
        self.toc = []
        self.figures = 0

    def section(self, title):
        anchor = "s%d" % (len(self.toc) + 1)
        self.toc.append((anchor, title))
        self.parts.append('<h2 id="%s">%s</h2>' % (anchor, html.escape(title)))

    def text(self, s):
        self.parts.append("<p>%s</p>" % html.escape(s))

    def pre(self, lines):
        self.parts.append("<pre>%s</pre>" % html.escape("\n".join(lines)))

    def figure(self, fig, caption):
        self.figures += 1
        self.parts.append('<figure><img class="plot" alt="%s" src="data:image/png;base64,%s">'
                          "<figcaption>Figure %d. %s</figcaption></figure>"
                          % (html.escape(caption, quote=True), png(fig), self.figures, html.escape(caption)))

    def table(self, head, rows, caption=None):
        out = ["<table>"]
        if caption:
            out.append("<caption>%s</caption>" % html.escape(caption))
        out.append("<tr>" + "".join("<th>%s</th>" % html.escape(str(h)) for h in head) + "</tr>")
        for r in rows:
            out.append("<tr>" + "".join("<td>%s</td>" % html.escape(fmt(c)) for c in r) + "</tr>")
        out.append("</table>")
        self.parts.append("\n".join(out))

    def html(self, title):
        toc = "".join('<li><a href="#%s">%s</a></li>' % (a, html.escape(t)) for a, t in self.toc)
        return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                "<title>%s</title><style>%s</style></head><body><h1>%s</h1><nav><ol>%s</ol></nav>%s"
                "<script>%s</script></body></html>\n"
                % (html.escape(title), CSS, html.escape(title), toc, "\n".join(self.parts), SCRIPT))


CSS = """
body{font-family:sans-serif;max-width:1200px;margin:1em auto;padding:0 1em;color:#222}
h1{font-size:1.5em}h2{font-size:1.2em;border-bottom:1px solid #ccc;margin-top:2em}
table{border-collapse:collapse;margin:0.5em 0;font-size:0.85em}
td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}th{background:#eee}
caption{text-align:left;font-weight:bold;padding:4px 0}
pre{background:#f6f6f6;padding:0.5em;font-size:0.8em;overflow-x:auto}
figure{margin:1em 0}img.plot{max-width:100%}figcaption{font-size:0.85em;color:#555}
"""
# Records each image's decoded size in the DOM (data-decoded="WxH"): the headless-browser test
# reads it from --dump-dom.
SCRIPT = """
window.addEventListener('load', function () {
  var n = 0;
  for (var i = 0; i < document.images.length; ++i) {
    var im = document.images[i];
    im.setAttribute('data-decoded', im.naturalWidth + 'x' + im.naturalHeight);
    if (im.naturalWidth > 0 && im.naturalHeight > 0) ++n;
  }
  document.body.setAttribute('data-images-decoded', String(n));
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
    nr, nc = grid(n)
    fig, axes = plt.subplots(nr, nc, figsize=(3.6 * nc, height * nr), squeeze=False)
    cells = [axes[i // nc][i % nc] for i in range(nr * nc)]
    for ax in cells[n:]:
        ax.axis("off")
    return fig, cells[:n]


# ---------------------------------------------------------------------------------------------

def section_conventions(rep, doc, rao_header):
    rep.section("Run and conventions")
    rep.text("Output folder: %s" % doc["output_dir"])
    if rao_header:
        rep.pre(rao_header)
    rep.text("RAOs are per metre of wave amplitude; rotations in rad/m (plotted in deg/m). Headings are "
             "the direction of wave propagation (180 deg = head seas, 90 deg = waves towards +y/port). "
             "Phases are lags for exp(-i omega t) relative to the incident wave crest at the origin. "
             "lambda/L uses the wave number of coefficients.csv (finite depth) when present, otherwise "
             "deep water, and L = the waterline length of the first body.")


def section_warnings(rep, doc):
    warnings = doc.get("warnings") or []
    if not warnings:
        return
    rep.section("Warnings of the run")
    for w in warnings:
        rep.text("Warning: " + w)


def section_hydrostatics(rep, doc):
    hydro = doc.get("hydrostatics")
    if not hydro:
        warn("no hydrostatics.json in %s" % doc["output_dir"])
        return None
    rep.section("Hydrostatics and mass properties")
    length = None
    for b in hydro.get("bodies", []):
        rows = []
        for k in sorted(b):
            v = b[k]
            if isinstance(v, (int, float)):
                rows.append((k, float(v)))
            elif isinstance(v, list) and v and all(isinstance(x, (int, float)) for x in v):
                rows.append((k, ", ".join(fmt(float(x)) for x in v)))
        rep.table(["quantity", "value"], rows, "Body '%s' (SI units, about the CoG)" % b.get("name", "body"))
        for key, cap in (("hydrostatic_stiffness", "Hydrostatic stiffness (N/m, N, N m)"),
                         ("inertia_matrix", "Mass matrix (kg, kg m^2)")):
            if key in b:
                rep.table([""] + DOFS, [[DOFS[i]] + [float(x) for x in row] for i, row in enumerate(b[key])], cap)
        for w in b.get("warnings", []):
            rep.text("Warning: " + w)
        if length is None and "waterline_length" in b:
            length = float(b["waterline_length"])
    if "conventions" in hydro:
        rep.text("Conventions: " + hydro["conventions"])
    return length


def wave_numbers(doc):
    _, rows = doc_table(doc, "coefficients")
    if rows is None:
        return {}
    return {r["omega"]: r["wavenumber"] for r in rows if isinstance(r.get("wavenumber"), float)}


def wavelength(omegas, kmap, g=9.81):
    out = []
    for w in omegas:
        k = kmap.get(w)
        if k is None and kmap:
            keys = np.array(sorted(kmap))
            j = int(np.argmin(np.abs(keys - w)))
            k = kmap[keys[j]] if abs(keys[j] - w) < 1e-9 * max(1.0, w) else None
        out.append(2 * math.pi / k if k else 2 * math.pi * g / (w * w))
    return np.array(out)


def section_raos(rep, doc, length):
    header, rows = doc_table(doc, "rao", "no rao.csv in %s: no RAO plots")
    if rows is None:
        return []
    dofs = unique(r["dof"] for r in rows)
    headings = sorted(unique(r["heading_deg"] for r in rows))
    kmap = wave_numbers(doc)
    rep.section("Motion RAOs")
    speed = rows[0].get("speed", 0.0) if rows else 0.0
    rep.text("%d frequencies, headings %s deg, speed %s m/s. Rotations in deg/m." % (
        len(unique(r["omega"] for r in rows)), ", ".join(fmt(h) for h in headings), fmt(speed)))
    for what in ("amplitude", "phase", "lambda"):
        fig, axes = subplot_grid(len(dofs))
        for i, d in enumerate(dofs):
            ax = axes[i]
            for h in headings:
                sel = sorted((r for r in rows if r["dof"] == d and r["heading_deg"] == h), key=lambda r: r["omega"])
                w = np.array([r["omega"] for r in sel])
                rot = sel and sel[0].get("unit", "") == "rad/m"
                amp = np.array([r["amplitude_deg"] if rot else r["amplitude"] for r in sel])
                if what == "amplitude":
                    ax.plot(w, amp, ".-", label="%g deg" % h)
                elif what == "phase":
                    ax.plot(w, [r["phase_deg"] for r in sel], ".-", label="%g deg" % h)
                else:
                    lam = wavelength(w, kmap) / (length or 1.0)
                    o = np.argsort(lam)
                    ax.plot(lam[o], amp[o], ".-", label="%g deg" % h)
            unit = "deg/m" if (i % 6) >= 3 else "m/m"
            ax.set_title(d)
            ax.set_xlabel("lambda / L" if what == "lambda" else "omega (rad/s)")
            ax.set_ylabel("phase (deg)" if what == "phase" else "|RAO| (%s)" % unit)
            if i == 0:
                ax.legend(title="heading")
        fig.tight_layout()
        cap = {"amplitude": "RAO amplitude against wave frequency, per heading",
               "phase": "RAO phase (lag, deg) against wave frequency, per heading",
               "lambda": "RAO amplitude against wavelength / waterline length (L = %s m), per heading" % fmt(length or 1.0)}
        rep.figure(fig, cap[what])
    return header


def section_coefficients(rep, doc):
    _, rows = doc_table(doc, "coefficients", "no coefficients.csv in %s")
    if rows is None:
        return
    dofs = unique(r["dof_i"] for r in rows)
    rep.section("Added mass and radiation damping")
    pairs = [(d, d) for d in dofs]
    for a, b in (("Surge", "Pitch"), ("Sway", "Roll"), ("Heave", "Pitch"), ("Sway", "Yaw"), ("Roll", "Yaw")):
        if a in dofs and b in dofs:
            pairs.append((a, b))
    units = {"added_mass": "kg, kg m, kg m^2", "damping": "N s/m, N s, N m s"}
    for key, name in (("added_mass", "Added mass"), ("damping", "Radiation damping")):
        fig, axes = subplot_grid(len(pairs), 2.4)
        for i, (a, b) in enumerate(pairs):
            ax = axes[i]
            sel = sorted((r for r in rows if r["dof_i"] == a and r["dof_j"] == b), key=lambda r: r["omega"])
            ax.plot([r["omega"] for r in sel], [r[key] for r in sel], ".-")
            ax.set_title("%s %s-%s" % (name, a, b))
            ax.set_xlabel("omega (rad/s)")
        fig.tight_layout()
        rep.figure(fig, "%s (%s) against omega: diagonal terms and the main couplings" % (name, units[key]))


def section_excitation(rep, doc):
    _, rows = doc_table(doc, "excitation", "no excitation.csv in %s")
    if rows is None:
        return
    dofs = unique(r["dof"] for r in rows)
    headings = sorted(unique(r["heading_deg"] for r in rows))
    rep.section("Wave excitation")
    fig, axes = subplot_grid(len(dofs))
    for i, d in enumerate(dofs):
        ax = axes[i]
        for h in headings:
            sel = sorted((r for r in rows if r["dof"] == d and r["heading_deg"] == h), key=lambda r: r["omega"])
            ax.plot([r["omega"] for r in sel], [r["abs"] for r in sel], ".-", label="%g deg" % h)
        ax.set_title(d)
        ax.set_xlabel("omega (rad/s)")
        ax.set_ylabel("|F| (N/m or N m/m)")
        if i == 0:
            ax.legend(title="heading")
    fig.tight_layout()
    rep.figure(fig, "Excitation force amplitude (Froude-Krylov + diffraction) per metre of wave amplitude, per heading")


def section_loads(rep, doc):
    header, rows = doc_table(doc, "loads")
    if not rows:
        if rows is not None:
            warn("loads.csv is empty")
        return
    rep.section("Sectional loads")
    if header:
        rep.pre(header)
    headings = sorted(unique(r["heading_deg"] for r in rows))
    kinds = unique(r.get("kind", "transverse") for r in rows)
    for kind in kinds:
        krows = [r for r in rows if r.get("kind", "transverse") == kind]
        comps = unique(r["component"] for r in krows)
        cuts = unique(r["cut"] for r in krows)
        shown = cuts if len(cuts) <= 8 else [cuts[int(round(i))] for i in np.linspace(0, len(cuts) - 1, 8)]
        for h in headings:
            fig, axes = subplot_grid(len(comps))
            for i, c in enumerate(comps):
                ax = axes[i]
                for cut in shown:
                    sel = sorted((r for r in krows if r["component"] == c and r["cut"] == cut and r["heading_deg"] == h),
                                 key=lambda r: r["omega"])
                    ax.plot([r["omega"] for r in sel], [r["abs"] for r in sel], ".-", label=str(cut))
                ax.set_title(c)
                ax.set_xlabel("omega (rad/s)")
                ax.set_ylabel("N/m" if "force" in c else "N m/m")
                if i == 0:
                    ax.legend(title="cut")
            fig.tight_layout()
            rep.figure(fig, "Load RAOs at the %s cuts, heading %g deg (amplitude per metre of wave amplitude)" % (kind, h))
        positions = unique(r["position"] for r in krows)
        if len(positions) >= 2:
            fig, axes = subplot_grid(len(comps))
            for i, c in enumerate(comps):
                ax = axes[i]
                for h in headings:
                    env = []
                    for p in sorted(positions):
                        vals = [r["abs"] for r in krows if r["component"] == c and r["position"] == p and r["heading_deg"] == h]
                        env.append(max(vals) if vals else float("nan"))
                    ax.plot(sorted(positions), env, ".-", label="%g deg" % h)
                ax.set_title(c)
                ax.set_xlabel("cut position (m)")
                if i == 0:
                    ax.legend(title="heading")
            fig.tight_layout()
            rep.figure(fig, "Load distribution along the hull (%s cuts): maximum over the solved frequencies of the "
                       "load RAO amplitude, per heading" % kind)


def section_spectra(rep, doc):
    header, rows = doc_table(doc, "spectra")
    if rows is None:
        return
    rep.section("Wave spectra")
    fig, ax = plt.subplots(figsize=(6.5, 3.2))
    for s in unique(r["sea_state"] for r in rows):
        sel = [r for r in rows if r["sea_state"] == s]
        ax.plot([r["omega"] for r in sel], [r["density"] for r in sel], label="%d: %s" % (s, sel[0]["label"]))
    ax.set_xlabel("omega (rad/s)")
    ax.set_ylabel("S (m^2 s/rad)")
    ax.legend()
    fig.tight_layout()
    rep.figure(fig, "One-sided wave spectra used for the statistics (wave frequency)")


def section_statistics(rep, doc):
    header, rows = doc_table(doc, "statistics")
    if not rows:
        return
    rep.section("Sea-state statistics")
    rep.pre(header)
    seas = unique((r["sea_state"], r["label"]) for r in rows)
    headings = sorted(unique(r["heading_deg"] for r in rows))
    for crest in unique(r["crest"] for r in rows):
        cname = "long-crested" if crest == "long" else "short-crested"
        for quantity in unique(r["quantity"] for r in rows):
            qrows = [r for r in rows if r["crest"] == crest and r["quantity"] == quantity]
            series = unique((r["location"], r["component"], r["unit"]) for r in qrows)
            if not series:
                continue
            index = {(r["sea_state"], r["heading_deg"], r["location"], r["component"]): r for r in qrows}
            table = []
            for s, label in seas:
                for h in headings:
                    if not any((s, h, loc, c) in index for loc, c, _ in series):
                        continue
                    line = [label, h]
                    for loc, c, _ in series:
                        r = index.get((s, h, loc, c))
                        line.append(r["significant_amplitude"] if r else float("nan"))
                    table.append(line)
            head = ["sea state", "heading (deg)"] + ["%s %s (%s)" % (loc, c, u) for loc, c, u in series]
            rep.table(head, table, "Significant amplitude 2 sqrt(m0), %s, %s" % (quantity, cname))
            if quantity == "motion" and crest == "long":
                mpm = []
                for s, label in seas:
                    for h in headings:
                        line = [label, h]
                        for loc, c, _ in series:
                            r = index.get((s, h, loc, c))
                            line += [r["zero_upcrossing_period"], r["most_probable_maximum"]] if r else [float("nan")] * 2
                        mpm.append(line)
                rep.table(["sea state", "heading (deg)"] + [x for loc, c, u in series for x in ("%s Tz (s)" % c, "%s MPM (%s)" % (c, u))],
                          mpm, "Zero-up-crossing period and most probable maximum (duration in the header), motions at the CoG")
    # Polar plots: significant motion amplitude against heading, one curve per sea state.
    mrows = [r for r in rows if r["crest"] == "long" and r["quantity"] == "motion"]
    comps = unique((r["location"], r["component"]) for r in mrows)
    if comps and len(headings) >= 1:
        nr, nc = grid(len(comps))
        fig = plt.figure(figsize=(3.4 * nc, 3.2 * nr))
        for i, (loc, c) in enumerate(comps):
            ax = fig.add_subplot(nr, nc, i + 1, projection="polar")
            ax.set_theta_zero_location("N")
            ax.set_theta_direction(1)
            top = 0.0
            for s, label in seas:
                sel = sorted((r for r in mrows if r["location"] == loc and r["component"] == c and r["sea_state"] == s),
                             key=lambda r: r["heading_deg"])
                th = np.radians([r["heading_deg"] for r in sel])
                amp = [r["significant_amplitude"] for r in sel]
                top = max([top] + [a for a in amp if a == a])
                ax.plot(th, amp, "o-", label=label)
            ax.set_ylim(0, 1.1 * top if top > 0 else 1.0)  # radius from zero, not autoscaled
            ax.set_title("%s %s (%s)" % (loc, c, sel[0]["unit"] if sel else ""), pad=12)
            if i == 0:
                ax.legend(fontsize=6, loc="lower left", bbox_to_anchor=(-0.3, -0.35))
        fig.tight_layout()
        rep.figure(fig, "Significant amplitude against heading (0 deg = following seas at the top, 180 deg = head "
                   "seas, counter-clockwise towards 90 deg = waves towards port), long-crested, per sea state")
    section_load_statistics(rep, doc, rows, seas, headings)
    arows = [r for r in rows if r["crest"] == "long" and r["quantity"] == "acceleration" and r["location"] != "CoG"]
    series = unique((r["location"], r["component"]) for r in arows)
    if series:
        fig = plt.figure(figsize=(4.2, 3.6))
        ax = fig.add_subplot(1, 1, 1, projection="polar")
        ax.set_theta_zero_location("N")
        top = max([r["significant_amplitude"] for r in arows if r["significant_amplitude"] == r["significant_amplitude"]] + [0.0])
        ax.set_ylim(0, 1.1 * top if top > 0 else 1.0)
        for s, label in seas:
            for loc, c in series:
                sel = sorted((r for r in arows if r["location"] == loc and r["component"] == c and r["sea_state"] == s),
                             key=lambda r: r["heading_deg"])
                ax.plot(np.radians([r["heading_deg"] for r in sel]), [r["significant_amplitude"] for r in sel], "o-",
                        label="%s %s %s" % (label, loc, c))
        ax.legend(fontsize=6, loc="lower left", bbox_to_anchor=(-0.4, -0.5))
        fig.tight_layout()
        rep.figure(fig, "Significant acceleration (m/s^2) at the points against heading, long-crested")


def section_load_statistics(rep, doc, rows, seas, headings):
    """Significant sectional loads against the cut position (transverse cuts of loads.csv)."""
    _, loads = doc_table(doc, "loads")
    lrows = [r for r in rows if r["crest"] == "long" and r["quantity"] == "load"]
    if not lrows or loads is None:
        return
    position = {r["cut"]: r["position"] for r in loads if r.get("kind", "transverse") == "transverse"}
    lrows = [r for r in lrows if r["location"] in position]
    comps = unique(r["component"] for r in lrows)
    if len(set(position.values())) < 2 or not comps:
        return
    fig, axes = subplot_grid(len(comps))
    for i, c in enumerate(comps):
        ax = axes[i]
        for s, label in seas:
            for h in headings:
                sel = sorted((r for r in lrows if r["component"] == c and r["sea_state"] == s and r["heading_deg"] == h),
                             key=lambda r: position[r["location"]])
                if sel:
                    ax.plot([position[r["location"]] for r in sel], [r["significant_amplitude"] for r in sel], ".-",
                            label="%s, %g deg" % (label, h))
        ax.set_title(c)
        ax.set_xlabel("cut position x (m)")
        ax.set_ylabel("N" if "force" in c else "N m")
        if i == 0:
            ax.legend(fontsize=5)
    fig.tight_layout()
    rep.figure(fig, "Significant sectional loads 2 sqrt(m0) along the hull (transverse cuts), long-crested, per sea state and heading")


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
    rao_header = doc_table(doc, "rao")[0] or []
    title = "seabem report"
    if rao_header:
        title = rao_header[0].split("—", 1)[-1].strip() if "—" in rao_header[0] else rao_header[0]
        title = "seabem report: " + title
    section_conventions(rep, doc, rao_header)
    section_warnings(rep, doc)
    length = section_hydrostatics(rep, doc)
    section_raos(rep, doc, length)
    section_coefficients(rep, doc)
    section_excitation(rep, doc)
    section_loads(rep, doc)
    section_spectra(rep, doc)
    section_statistics(rep, doc)
    out = os.path.join(outd, "report.html")
    tmp = out + ".tmp.%d" % os.getpid()
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(rep.html(title))
    os.replace(tmp, out)
    print("%d figures" % rep.figures)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
