# SPDX-License-Identifier: GPL-3.0-or-later
"""The records of a run as xarray datasets.

The hydrodynamic database is the run's NetCDF file (the bytes of JOB.nc, in memory) opened by
xarray with its complex values merged, as ``capytaine.io.xarray.merge_complex_values`` does, so it
carries Capytaine's names: added_mass, radiation_damping (omega, radiating_dof, influenced_dof; at
forward speed also wave_direction), Froude_Krylov_force, diffraction_force, excitation_force
(omega, wave_direction, influenced_dof), RAO (omega, wave_direction, radiating_dof),
hydrostatic_stiffness, inertia_matrix; coordinates omega (rad/s), wave_direction (rad),
radiating_dof, influenced_dof, period, wavenumber, wavelength, rho, g, water_depth, forward_speed.
Conventions (docs/conventions.md): exp(-i omega t), phases relative to the incident wave at the
origin, wave_direction = direction of propagation (pi = head seas), SI units.
"""
import json

import netCDF4
import numpy as np
import xarray as xr


def merge_complex(ds):
    """Every variable with a ``complex`` dimension ("re", "im") as one complex variable."""
    if "complex" not in ds.dims:
        return ds
    out = ds.copy()
    for name, var in ds.data_vars.items():
        if "complex" in var.dims:
            merged = var.sel(complex="re") + 1j * var.sel(complex="im")
            merged.attrs = var.attrs
            out[name] = merged.drop_vars("complex", errors="ignore")
    return out.drop_dims("complex", errors="ignore").drop_vars("complex", errors="ignore")


def hydro_dataset(netcdf_bytes, name="seabem.nc"):
    """The NetCDF database's bytes as a Capytaine-named dataset (complex values merged)."""
    if not netcdf_bytes:
        return None
    with netCDF4.Dataset(name, mode="r", memory=bytes(netcdf_bytes)) as nc:
        ds = xr.open_dataset(xr.backends.NetCDF4DataStore(nc)).load()
    return merge_complex(ds)


def _column(cells):
    try:
        return np.array([float(c) for c in cells])
    except ValueError:
        return np.array(cells, dtype=object)


def table_dataset(table):
    """A CSV table of the run (header lines, columns, rows as written) as a dataset over ``row``;
    numeric columns as float, the header lines (units, conventions) in attrs["header"]."""
    rows = table["rows"]
    data = {}
    for k, col in enumerate(table["columns"]):
        data[col] = ("row", _column([r[k] for r in rows]))
    return xr.Dataset(data, attrs={"header": "\n".join(table["header"])})


def transfer_function(table, index):
    """A table's complex values (its re and im columns) as a DataArray over the index columns, e.g.
    loads over ("omega", "heading_deg", "cut", "component"); the header lines in attrs["header"]."""
    frame = table.to_dataframe().set_index(list(index))
    values = (frame["re"] + 1j * frame["im"]).to_xarray()
    values.attrs["header"] = table.attrs.get("header", "")
    return values


class Results:
    """What a run made, in memory: ``dataset`` (the hydrodynamic database with the RAOs, Capytaine's
    names), ``tables`` (each CSV file of the run as a dataset: coefficients, excitation, rao, loads,
    statistics, spectra, ...), ``summary`` and ``hydrostatics`` (summary.json and
    hydrostatics.json as dicts), ``output_dir`` (where the files are, None when not kept),
    ``exit_code`` (0; 3 when some frequencies failed) and ``deck`` (the deck text of seabem.solve,
    None for run_deck)."""

    def __init__(self, records, deck=None, output_dir=None):
        self.exit_code = records["exit_code"]
        self.dataset = hydro_dataset(records["netcdf"])
        self.tables = {k: table_dataset(t) for k, t in records["tables"].items()}
        self.summary = json.loads(records["summary"]) if records["summary"] != "null" else {}
        self.hydrostatics = json.loads(records["hydrostatics"]) if records["hydrostatics"] != "null" else {}
        self.output_dir = output_dir
        self.deck = deck

    @property
    def rao(self):
        """The motion RAOs (omega, wave_direction, radiating_dof), m/m and rad/m, complex. A strip-theory
        run (method="strip") writes no database: its RAOs come from its rao table, with the same
        names (wave_direction in radians)."""
        if self.dataset is not None and "RAO" in self.dataset:
            return self.dataset["RAO"]
        if "rao" not in self.tables:
            return None
        rao = transfer_function(self.tables["rao"], ["omega", "heading_deg", "dof"])
        rao = rao.assign_coords(heading_deg=np.radians(rao["heading_deg"].values))
        return rao.rename({"heading_deg": "wave_direction", "dof": "radiating_dof"}).rename("RAO")

    @property
    def loads(self):
        """The sectional loads (CUTS) per metre of wave amplitude, complex, over (omega, heading_deg,
        cut, component): N/m and N m/m (loads.csv's header says more); None without cuts."""
        if "loads" not in self.tables:
            return None
        return transfer_function(self.tables["loads"], ["omega", "heading_deg", "cut", "component"])

    def __repr__(self):
        n = self.dataset.sizes.get("omega", 0) if self.dataset is not None else 0
        return f"<seabem.Results: {n} frequencies, tables {sorted(self.tables)}>"
