#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A deck run from Python, the same as `seabem run DECK`: the files go to the deck's OUTD and the
results come back as xarray datasets (Capytaine's names).

    PYTHONPATH=build/python python3 examples/python/deck_run.py [DECK]   (default: the barge deck)
"""
import os
import sys

import numpy as np
import xarray as xr

import seabem

here = os.path.dirname(os.path.abspath(__file__))
deck = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "meshes", "barge", "barge.deck")

res = seabem.run_deck(deck, progress=True)
ds = res.dataset
print(f"{seabem.build_id()}: {deck}")
print(f"  {ds.sizes['omega']} frequencies (with the limits 0 and inf), headings "
      f"{np.degrees(ds.wave_direction.values).round(1).tolist()} deg, files in {res.output_dir}")

# Heave added mass and damping (Capytaine's layout: added_mass[omega, radiating_dof, influenced_dof]).
heave = dict(radiating_dof="Heave", influenced_dof="Heave")
print("  omega rad/s   A33 kg        B33 kg/s      |heave RAO| m/m (head seas)")
head = ds.wave_direction.values[np.argmin(np.abs(ds.wave_direction.values - np.pi))]
for w in ds.omega.values[1:-1]:
    rao = abs(ds.RAO.sel(omega=w, wave_direction=head, radiating_dof="Heave").item())
    print(f"  {w:8.3f}   {ds.added_mass.sel(omega=w, **heave).item():12.5g}  "
          f"{ds.radiation_damping.sel(omega=w, **heave).item():12.5g}  {rao:8.4f}")

# The returned dataset is the run's NetCDF file, value for value.
with xr.open_dataset(os.path.join(res.output_dir, f"{res.summary['job']}.nc")) as f:
    on_disk = seabem.merge_complex(f.load())
same = all(np.array_equal(ds[v].values, on_disk[v].values, equal_nan=True) for v in ds.data_vars)
print(f"  the dataset equals {res.summary['job']}.nc: {same}")

if "loads" in res.tables:  # CUTS: loads.csv as a dataset over its rows
    loads = res.tables["loads"].to_dataframe()
    print(f"  loads.csv: {len(loads)} rows, columns {list(loads.columns)[:8]} ...")
sys.exit(0 if same else 1)
