#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A parameter sweep from Python: the USV catamaran's hull spacing varied at constant
displacement (the demihulls unchanged), the heave, roll and pitch RAOs solved for each, their
peaks tabulated and plotted (hull_spacing_sweep.png when matplotlib is there).

    PYTHONPATH=build/python python3 examples/python/hull_spacing_sweep.py [--quick]

Roll restoring grows with the square of the spacing while the roll inertia grows more slowly, so
the roll resonance moves to higher frequencies as the hulls move apart; the script checks it.
"""
import sys

import numpy as np

import seabem

quick = "--quick" in sys.argv
spacings = [3.0, 6.0] if quick else [3.0, 3.75, 4.5, 5.25, 6.0]
omegas = np.linspace(1.0, 4.0, 13 if quick else 41)
length, breadth, draft, mass = 11.91, 1.5, 0.65, 16062.0

rows = []
for s in spacings:
    # The demihull form solved for the displacement (the same for every spacing) and the LCB at midship.
    hull = seabem.generate("catamaran", length=length, breadth=breadth, draft=draft, separation=s,
                           resolution=4 if quick else 6, target_volume=mass / 1025.0, target_lcb=0.0)
    overall_beam = s + breadth
    res = seabem.solve(hull, omegas, headings_deg=[90.0, 180.0], depth=20.0, cog=(0.0, 0.0, 0.45), mass=mass,
                       radii_of_gyration=(0.28 * overall_beam, 0.25 * length, 0.25 * length), symmetry="auto")
    rao = abs(res.rao.sel(omega=omegas))
    beam, head = np.radians(90.0), np.radians(180.0)
    peak = lambda dof, beta: (float(omegas[int(rao.sel(wave_direction=beta, radiating_dof=dof).argmax())]),
                              float(rao.sel(wave_direction=beta, radiating_dof=dof).max()))
    rows.append((s, peak("Roll", beam), peak("Heave", head), peak("Pitch", head)))
    print(f"spacing {s:5.2f} m: roll peak {rows[-1][1][1]:7.4f} rad/m at {rows[-1][1][0]:.2f} rad/s (beam seas), "
          f"heave {rows[-1][2][1]:.3f} m/m at {rows[-1][2][0]:.2f}, pitch {rows[-1][3][1]:.4f} rad/m at "
          f"{rows[-1][3][0]:.2f} rad/s (head seas)")

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(12, 3.5))
    for k, name in enumerate(["roll (beam seas)", "heave (head seas)", "pitch (head seas)"]):
        ax[k].plot([r[0] for r in rows], [r[k + 1][0] for r in rows], "o-")
        ax[k].set_xlabel("hull spacing, m")
        ax[k].set_ylabel(f"{name} peak frequency, rad/s")
    fig.tight_layout()
    fig.savefig("hull_spacing_sweep.png", dpi=100)
    print("figure: hull_spacing_sweep.png")
except ImportError:
    pass

roll_peaks = [r[1][0] for r in rows]
ok = all(b >= a for a, b in zip(roll_peaks, roll_peaks[1:])) and roll_peaks[-1] > roll_peaks[0]
print("the roll resonance moves up with the spacing:", ok)
sys.exit(0 if ok else 1)
