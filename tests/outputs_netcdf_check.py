#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Opens a seabem NetCDF file with netCDF4-python (the library under xarray's default engine) and
xarray, and checks Capytaine's names, dimension order and index convention on the databases
written by outputs_netcdf_test:
  outputs_netcdf_check.py FILE          zero speed (PythonReaderSeesCapytaineLayout): one body,
      A(i=0, j=1) = 1, A(1, 0) = 2 at omega = 0.5; excitation(heading 0, heave) = 3 - 4i;
  outputs_netcdf_check.py --speed FILE  forward speed U = 10 m/s (PythonReaderSeesSpeedLayout):
      omegas 1.2 (f = 0) and 0.6 (f = 1), headings 180 deg (h = 0) and 0 deg (h = 1); pair (f, h)
      has A(i, j) = 1000 (f + 1) + 100 h + 10 i + j, B(i, j) = 50000 + A(i, j) + 0.5 i and
      omega_e = omega - (omega^2 / g) U cos(beta); pair (f = 1, h = 1) left out (NaN).
Exit 0 = pass, 1 = fail, 77 = skip."""
import sys

try:
    import netCDF4
    import numpy as np
except ImportError:
    sys.exit(77)

try:
    import xarray as xr
except ImportError:
    xr = None

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)


def check_zero_speed(path):
    ds = netCDF4.Dataset(path)
    v = ds.variables
    check(v["added_mass"].dimensions == ("omega", "radiating_dof", "influenced_dof"), "added_mass dims %s" % (v["added_mass"].dimensions,))
    check(v["excitation_force"].dimensions == ("complex", "omega", "wave_direction", "influenced_dof"), "excitation dims")
    check(v["RAO"].dimensions == ("complex", "omega", "wave_direction", "radiating_dof"), "RAO dims")
    check(v["hydrostatic_stiffness"].dimensions == ("influenced_dof", "radiating_dof"), "stiffness dims")
    check("encounter_omega" not in v, "encounter_omega at zero speed")
    rad = list(v["radiating_dof"][:])
    check(rad == ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"], "radiating_dof %s" % rad)
    check(list(v["complex"][:]) == ["re", "im"], "complex coordinate")
    check(all(isinstance(s, str) for s in rad), "dof names are str")
    omega = np.asarray(v["omega"][:])
    check(np.allclose(omega, [0.5]), "omega %s" % omega)
    w = 0
    # added_mass[w, radiating j, influenced i] = A_ij: force on Surge (i = 0) from Sway motion (j = 1) = 1.
    A = np.asarray(v["added_mass"][:])
    check(A[w, rad.index("Sway"), rad.index("Surge")] == 1.0, "A[Sway, Surge] = %r, expected A_01 = 1" % A[w, 1, 0])
    check(A[w, rad.index("Surge"), rad.index("Sway")] == 2.0, "A[Surge, Sway] = %r, expected A_10 = 2" % A[w, 0, 1])
    X = np.asarray(v["excitation_force"][:])
    x = X[0, w, 0, rad.index("Heave")] + 1j * X[1, w, 0, rad.index("Heave")]
    check(x == 3 - 4j, "excitation heave %r, expected 3-4j" % x)
    check(np.isclose(float(v["wave_direction"][0]), np.pi), "wave_direction in radians")
    check("exp(-i omega t)" in ds.getncattr("time_convention"), "time_convention attribute")
    coords = v["added_mass"].getncattr("coordinates").split()
    check("rho" in coords and "period" in coords, "coordinates attribute %s" % coords)
    ds.close()
    if xr is None:
        return
    # As a Capytaine user would open it: coordinates decoded, then Capytaine's
    # merge_complex_values step (re + 1j im along the 'complex' dimension).
    xds = xr.open_dataset(path)
    for name in ("period", "wavenumber", "wavelength", "rho", "g", "water_depth", "forward_speed", "body_name"):
        check(name in xds.coords, "xarray: %s is not a coordinate" % name)
    a = float(xds["added_mass"].sel(omega=0.5, radiating_dof="Sway", influenced_dof="Surge"))
    check(a == 1.0, "xarray: added_mass(radiating Sway, influenced Surge) = %r, expected A_01 = 1" % a)
    xe = xds["excitation_force"]
    xc = xe.sel(complex="re") + 1j * xe.sel(complex="im")
    check(complex(xc.sel(omega=0.5, influenced_dof="Heave").isel(wave_direction=0)) == 3 - 4j, "xarray: excitation heave")
    xds.close()


def speed_added_mass(f, h, i, j):
    return 1000.0 * (f + 1) + 100.0 * h + 10.0 * i + j


def check_speed(path):
    ds = netCDF4.Dataset(path)
    v = ds.variables
    for name in ("added_mass", "radiation_damping"):
        check(v[name].dimensions == ("omega", "wave_direction", "radiating_dof", "influenced_dof"), "%s dims %s" % (name, v[name].dimensions))
    check(v["encounter_omega"].dimensions == ("omega", "wave_direction"), "encounter_omega dims")
    check(np.allclose(np.asarray(v["omega"][:]), [0.6, 1.2]), "omega axis %s (no limits at speed)" % v["omega"][:])
    ds.close()
    if xr is None:
        return
    xds = xr.open_dataset(path)
    for name in ("encounter_omega", "encounter_wave_direction", "forward_speed"):
        check(name in xds.coords, "xarray: %s is not a coordinate" % name)
    check(float(xds.forward_speed) == 10.0, "xarray: forward_speed %r" % float(xds.forward_speed))
    head, following = np.pi, 0.0

    def sel(da, omega, beta, **dofs):
        return da.sel(wave_direction=beta, method="nearest").sel(omega=omega, **dofs)

    # Influenced Surge (i = 0), radiating Sway (j = 1): A_01; its transpose A_10 the other way round.
    a = float(sel(xds.added_mass, 0.6, head, radiating_dof="Sway", influenced_dof="Surge"))
    check(a == speed_added_mass(1, 0, 0, 1), "xarray: added_mass(0.6, head, Sway -> Surge) = %r, expected 2001" % a)
    a = float(sel(xds.added_mass, 0.6, head, radiating_dof="Surge", influenced_dof="Sway"))
    check(a == speed_added_mass(1, 0, 1, 0), "xarray: added_mass(0.6, head, Surge -> Sway) = %r, expected 2010" % a)
    a = float(sel(xds.added_mass, 1.2, following, radiating_dof="Pitch", influenced_dof="Heave"))
    check(a == speed_added_mass(0, 1, 2, 4), "xarray: added_mass(1.2, following, Pitch -> Heave) = %r, expected 1124" % a)
    b = float(sel(xds.radiation_damping, 1.2, following, radiating_dof="Pitch", influenced_dof="Heave"))
    check(b == 50000.0 + 1124.0 + 1.0, "xarray: radiation_damping(1.2, following, Pitch -> Heave) = %r" % b)
    left_out = sel(xds.added_mass, 0.6, following).values
    check(np.isnan(left_out).all(), "xarray: the pair left out is not NaN")
    we = float(sel(xds.encounter_omega, 1.2, following))
    check(np.isclose(we, 1.2 - 1.2 ** 2 / 9.81 * 10.0, rtol=0, atol=1e-12) and we < 0, "xarray: encounter_omega(1.2, following) = %r" % we)
    we = float(sel(xds.encounter_omega, 0.6, head))
    check(np.isclose(we, 0.6 + 0.6 ** 2 / 9.81 * 10.0, rtol=0, atol=1e-12), "xarray: encounter_omega(0.6, head) = %r" % we)
    bd = float(sel(xds.encounter_wave_direction, 1.2, following))
    check(np.isclose(bd, np.pi), "xarray: encounter_wave_direction(1.2, following) = %r, expected pi" % bd)
    check("omega - k U cos(beta)" in xds.encounter_omega.attrs.get("sign_convention", ""), "xarray: sign_convention attribute")
    xds.close()


if sys.argv[1] == "--speed":
    check_speed(sys.argv[2])
else:
    check_zero_speed(sys.argv[1])
if xr is None:
    print("note: xarray not available, netCDF4 checks only")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
