# SPDX-License-Identifier: GPL-3.0-or-later
"""seabem from Python: the same runs as the ``seabem`` command line, results as xarray datasets.

    import seabem
    res = seabem.run_deck("hull.deck")                 # a seabem deck, an AQWA .dat or a WAMIT .pot
    res.dataset["added_mass"].sel(radiating_dof="Heave", influenced_dof="Heave")

    cat = seabem.generate("catamaran", length=11.91, breadth=1.5, draft=0.65, separation=4.5, resolution=6)
    res = seabem.solve(cat, omegas=[0.5, 1.0, 1.5], headings_deg=[180], depth=20, cog=(0, 0, 0.45))

Meshes are numpy arrays (``Mesh.vertices`` (V, 3) m, ``Mesh.faces`` (N, 4), -1 for a triangle's
fourth vertex; views without copies). Errors: ``seabem.InputError`` (bad input; ``.file``,
``.line``, ``.column``, ``.message``) and ``seabem.Error``. Solves release the GIL; ``progress``
is a callable f(done, total, omega, stage) or True for a tqdm bar (when tqdm is installed).
Conventions: docs/conventions.md (axes x forward, y to port, z up; exp(-i omega t); phases relative
to the incident wave at the origin; headings = direction of propagation, 180 deg = head seas).
docs/python.md has the whole interface.
"""
import math
import os
import sys
import tempfile

from ._seabem import (Error, InputError, Mesh, RunOptions, WaveSpectrum, __version__, build_id, generate, green,
                      read_mesh, response_statistics, wave_spectrum, write_mesh)
from ._seabem import run_deck as _run_deck
from ._seabem import run_text as _run_text
from ._datasets import Results, hydro_dataset, merge_complex, table_dataset, transfer_function

__all__ = ["Error", "InputError", "Mesh", "Results", "WaveSpectrum", "__version__", "build_id", "deck_text",
           "generate", "green", "hydro_dataset", "merge_complex", "read_mesh", "response_statistics", "run_deck",
           "solve", "table_dataset", "transfer_function", "wave_spectrum", "write_mesh"]


def _progress(progress):
    """A callable f(done, total, omega, stage), or None; True: a tqdm bar (or lines on stderr)."""
    if progress is None or progress is False:
        return None, None
    if callable(progress):
        return progress, None
    try:
        from tqdm import tqdm
    except ImportError:
        def say(done, total, omega, stage):
            print(f"seabem: frequency {done}/{total} omega {omega:.3f} rad/s {stage}", file=sys.stderr)
        return say, None
    bar = tqdm(unit="frequency", desc="seabem")

    def update(done, total, omega, stage):
        bar.total = total
        bar.n = done
        bar.set_postfix_str(f"omega {omega:.3f} rad/s {stage}")
        bar.refresh()
    return update, bar


def _options(resume, threads, report, memory_limit_gib, progress):
    o = RunOptions()
    o.resume, o.threads, o.report, o.memory_limit_gib = bool(resume), int(threads), bool(report), float(memory_limit_gib)
    o.quiet = True
    call, bar = _progress(progress)
    o.progress = call
    return o, bar


def _run(run, options, bar):
    try:
        records = run(options)
    finally:
        if bar is not None:
            bar.close()
    if records["exit_code"] == 130 or records["exit_code"] == 143:
        raise KeyboardInterrupt("seabem: interrupted; the finished frequencies are kept (resume=True continues)")
    return records


def run_deck(deck, *, resume=False, threads=0, report=False, memory_limit_gib=-1, progress=None):
    """``seabem run DECK``: writes the run's files into the deck's OUTD, as the command line, and
    returns them in memory as Results. report=True also writes report.html."""
    options, bar = _options(resume, threads, report, memory_limit_gib, progress)
    records = _run(lambda o: _run_deck(os.fspath(deck), o), options, bar)
    return Results(records, output_dir=records["output_dir"])


def _numbers(values):
    return " ".join(repr(float(v)) for v in values)


def deck_text(omegas, headings_deg=(180.0,), *, meshes=1, job="seabem", output_dir=".", depth=None, speed=None,
              cog=None, mass=None, radii_of_gyration=None, rho=None, g=None, symmetry=None, lid=None, solver=None,
              method=None, hydrodynamics_only=False, cards=()):
    """The seabem deck (docs/deck.md) of a solve(): one body of `meshes` MESH cards (mesh0.gdf ...,
    whose panels solve() gives in memory), frequencies (rad/s) and headings (deg), a card for each
    keyword given (None: the card is left out, so the deck's default applies), then `cards` (more
    deck lines, e.g. "CUTS X 0.5", "SEAS JONS 2 8") as written."""
    lines = [f"JOB {job}", f"OUTD {os.fspath(output_dir)}"]
    lines += [f"MESH mesh{k}.gdf" for k in range(meshes)]
    optional = [("MASS", mass, lambda v: repr(float(v))), ("COG", cog, _numbers),
                ("GYRA", radii_of_gyration, _numbers), ("DENS", rho, lambda v: repr(float(v))),
                ("ACCG", g, lambda v: repr(float(v))),
                ("DPTH", depth, lambda v: "INF" if math.isinf(v) else repr(float(v))),
                ("FWDS", speed, lambda v: repr(float(v))), ("SYMM", symmetry, str),
                ("ILID", lid, lambda v: str(v).upper()), ("SOLV", solver, lambda v: str(v).upper()),
                ("METH", method, lambda v: str(v).upper())]
    lines += [f"{card} {text(value)}" for card, value, text in optional if value is not None]
    lines += ["FREQ " + _numbers(omegas), "DIRN " + _numbers(headings_deg)]
    if hydrodynamics_only:
        lines.append("HYDR ONLY")
    lines += list(cards)
    return "\n".join(lines) + "\n"


def _with_deck_line(error, text):
    """An InputError at a line of solve()'s deck, with that line (the deck is not a file)."""
    lines = text.splitlines()
    if 0 < error.line <= len(lines):
        error.add_note(f"seabem.solve's deck, line {error.line}: {lines[error.line - 1]}")
    return error


def solve(meshes, omegas, headings_deg=(180.0,), *, output_dir=None, resume=False, threads=0, progress=None,
          memory_limit_gib=-1, **deck):
    """Radiation and diffraction of one body (a Mesh, a mesh file's path, or a list of them), then
    its RAOs, cut loads and sea-state statistics as the deck asks: the run of deck_text(omegas,
    headings_deg, **deck) with the meshes' panels in memory, so the command line's defaults apply
    (symmetry detected, lid when needed, added-mass limits, motions about the CoG). Keywords of
    deck_text, each a deck card (None: the deck's default): depth (m, inf = deep), speed (m/s along
    +x), cog (m), mass (kg), radii_of_gyration (m), rho, g, symmetry ("auto", "none", "xz", "yz",
    "xz+yz"), lid ("auto", "on", "off"), solver ("auto", "dense", "compressed", "hlu"), method
    ("panel", "strip", "strip lewis": strip theory, docs/strip.md; its RAOs, loads and statistics,
    no hydrodynamic database), hydrodynamics_only, cards (more deck lines). The files go to output_dir when given
    (resume=True reuses its solved frequencies), else to a temporary folder removed afterwards."""
    items = meshes if isinstance(meshes, (list, tuple)) else [meshes]
    panels = [m if isinstance(m, Mesh) else read_mesh(os.fspath(m)) for m in items]
    with tempfile.TemporaryDirectory(prefix="seabem-") as scratch:
        where = os.path.abspath(output_dir) if output_dir is not None else scratch
        text = deck_text(omegas, headings_deg, meshes=len(panels), output_dir=where, **deck)
        options, bar = _options(resume, threads, False, memory_limit_gib, progress)
        deck_path = os.path.join(where, "solve.deck")
        try:
            records = _run(lambda o: _run_text(text, deck_path, panels, o), options, bar)
        except InputError as e:
            if e.file == deck_path:
                raise _with_deck_line(e, text)
            raise
        return Results(records, deck=text, output_dir=where if output_dir is not None else None)
