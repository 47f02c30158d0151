# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python module against the command line on the same inputs, and against closed forms.

Run by ctest (python_module) with PYTHONPATH at the build tree's module, SEABEM_CLI the seabem
executable and SEABEM_SOURCE the source folder. Tolerances: 1e-12 of the largest magnitude of a
variable where the module and the command line run the same computation; the box's hydrostatics
are exact for flat panels (1e-12); the Green function's reciprocity G(x, xi) = G(xi, x) to 1e-10.
"""
import json
import math
import os
import subprocess
import tempfile
import threading
import unittest

import numpy as np
import xarray as xr

import seabem

CLI = os.environ["SEABEM_CLI"]
SOURCE = os.environ["SEABEM_SOURCE"]
HULL = os.path.join(SOURCE, "meshes", "usvcat", "usvcat_closed.gdf")
# The catamaran at 20 m depth, two frequencies, head and beam seas, a midship cut and a sea state;
# no SYMM, ILID or SOLV card: the defaults (symmetry detected) on both sides.
SETTINGS = dict(omegas=[0.8, 1.6], headings_deg=[180.0, 90.0], depth=20.0, cog=(0.0, 0.0, 0.45), mass=16062.0,
                radii_of_gyration=(1.68, 2.98, 2.98))
CARDS = ["CUTS X 0.5", "SEAS ITTC 0.88 5.79", "REFN OFF"]
CAPYTAINE_NAMES = ["added_mass", "radiation_damping", "excitation_force", "diffraction_force", "Froude_Krylov_force",
                   "omega", "wave_direction", "radiating_dof", "influenced_dof"]


def relative_difference(a, b):
    a, b = np.asarray(a), np.asarray(b)
    finite = np.isfinite(a) & np.isfinite(b)
    assert np.array_equal(np.isfinite(a), np.isfinite(b)), "NaN or inf at different places"
    scale = max(np.max(np.abs(a[finite])), np.max(np.abs(b[finite])), 1e-300) if finite.any() else 1.0
    return float(np.max(np.abs(a[finite] - b[finite])) / scale) if finite.any() else 0.0


def cli_run(folder):
    """The command line's run of the settings' deck; its NetCDF file as a dataset."""
    deck = seabem.deck_text(SETTINGS["omegas"], SETTINGS["headings_deg"], job="cli", output_dir=folder,
                            depth=SETTINGS["depth"], cog=SETTINGS["cog"], mass=SETTINGS["mass"],
                            radii_of_gyration=SETTINGS["radii_of_gyration"], cards=CARDS)
    deck = deck.replace("MESH mesh0.gdf", "MESH " + HULL)
    path = os.path.join(folder, "cli.deck")
    with open(path, "w") as f:
        f.write(deck)
    subprocess.run([CLI, "run", path, "--quiet", "--no-report"], check=True)
    return path


def read_csv_rows(path):
    with open(path) as f:
        lines = [l.rstrip("\n") for l in f if not l.startswith("#")]
    return lines[0].split(","), [l.split(",") for l in lines[1:]]


class ModuleAgainstCli(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory(prefix="seabem-py-")
        cls.deck = cli_run(cls.folder.name)
        with xr.open_dataset(os.path.join(cls.folder.name, "cli.nc")) as f:
            cls.cli = seabem.merge_complex(f.load())
        cls.solved = seabem.solve(HULL, cards=CARDS, **SETTINGS)

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def assert_same(self, a, b, tol=1e-12):
        for name in ["added_mass", "radiation_damping", "excitation_force", "diffraction_force",
                     "Froude_Krylov_force", "RAO", "hydrostatic_stiffness", "inertia_matrix"]:
            self.assertLessEqual(relative_difference(a[name].values, b[name].values), tol, name)
        for name in ["omega", "wave_direction"]:
            np.testing.assert_array_equal(a[name].values, b[name].values)

    def test_solve_equals_the_command_line(self):
        self.assert_same(self.solved.dataset, self.cli)

    def test_solve_tables_equal_the_command_line_files(self):
        for name in ["rao", "loads", "statistics", "coefficients", "excitation"]:
            columns, rows = read_csv_rows(os.path.join(self.folder.name, name + ".csv"))
            table = self.solved.tables[name]
            self.assertEqual(list(table.data_vars), columns, name)
            self.assertEqual(table.sizes["row"], len(rows), name)
            for k, col in enumerate(columns):
                cells = [r[k] for r in rows]
                try:
                    expected = np.array([float(c) for c in cells])
                except ValueError:
                    self.assertEqual(list(table[col].values), cells, f"{name}.{col}")
                    continue
                # the files hold 10 significant digits
                np.testing.assert_allclose(table[col].values, expected, rtol=1e-9, atol=0, err_msg=f"{name}.{col}")

    def test_run_deck_returns_the_files(self):
        res = seabem.run_deck(self.deck)
        self.assertEqual(res.exit_code, 0)
        self.assert_same(res.dataset, self.cli, tol=0.0)
        with open(os.path.join(self.folder.name, "summary.json")) as f:
            self.assertEqual(res.summary, json.load(f))

    def test_symmetry_default_is_the_command_lines(self):
        # The deck's default (SYMM auto) finds the catamaran's xz plane on both sides; the mesh is
        # exactly symmetric, so solving without the plane gives the same numbers to round-off.
        with open(os.path.join(self.folder.name, "summary.json")) as f:
            cli_run_record = json.load(f)["run"]
        self.assertEqual(cli_run_record["symmetry"], "xz")
        self.assertEqual(self.solved.summary["run"]["symmetry"], cli_run_record["symmetry"])
        self.assertEqual(self.solved.summary["run"]["symmetry_card"], "auto")
        plain = seabem.solve(HULL, symmetry="none", cards=CARDS, **SETTINGS)
        self.assertEqual(plain.summary["run"]["symmetry"], "none")
        self.assertLess(relative_difference(plain.dataset["added_mass"].values, self.cli["added_mass"].values), 1e-10)

    def test_capytaine_names(self):
        ds = self.solved.dataset
        for name in CAPYTAINE_NAMES:
            self.assertIn(name, ds.variables, name)
        self.assertEqual(ds["added_mass"].dims, ("omega", "radiating_dof", "influenced_dof"))
        self.assertEqual(ds["excitation_force"].dims, ("omega", "wave_direction", "influenced_dof"))
        self.assertTrue(np.iscomplexobj(ds["excitation_force"].values))
        self.assertEqual(list(ds["radiating_dof"].values), ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"])
        np.testing.assert_allclose(ds["wave_direction"].values, np.radians(SETTINGS["headings_deg"]))
        f = ds["excitation_force"].values
        self.assertLess(relative_difference(f, (ds["Froude_Krylov_force"] + ds["diffraction_force"]).values), 1e-12)


    def test_statistics_equal_the_spectra_functions(self):
        # statistics.csv's heave row (head seas, long-crested) from the module's spectra functions on
        # the returned RAO: the same computation (to the file's 10 digits).
        st = self.solved.tables["statistics"].to_dataframe()
        row = st[(st.heading_deg == 180) & (st.crest == "long") & (st.quantity == "motion") & (st.component == "Heave")]
        self.assertEqual(len(row), 1)
        omegas = np.array(SETTINGS["omegas"])
        rao = self.solved.rao.sel(omega=omegas, wave_direction=np.pi, radiating_dof="Heave").values
        s = seabem.response_statistics(omegas, rao, seabem.wave_spectrum("ITTC", hs=0.88, period=5.79), depth=20.0)
        self.assertAlmostEqual(s["significant_amplitude"] / row.significant_amplitude.item(), 1.0, delta=1e-9)
        self.assertAlmostEqual(s["m2"] / row.m2.item(), 1.0, delta=1e-9)

    def test_loads_as_transfer_functions(self):
        loads = self.solved.loads
        self.assertEqual(loads.dims, ("omega", "heading_deg", "cut", "component"))
        self.assertEqual(list(loads.cut.values), ["x/L=0.5"])
        self.assertTrue(np.all(np.isfinite(loads.values)))


class Spectra(unittest.TestCase):
    def test_unit_transfer_function_gives_the_wave(self):
        # |H| = 1: m0 is the wave's m0 over the frequency range, significant amplitude Hs/2 there.
        spectrum = seabem.wave_spectrum("JONS", hs=2.0, period=8.0, gamma=3.3)
        self.assertAlmostEqual(spectrum.m0, 2.0 ** 2 / 16, delta=1e-9)
        omega = np.linspace(0.05, 8.0, 400)
        s = seabem.response_statistics(omega, np.ones(omega.size, dtype=complex), spectrum)
        covered = 1 - s["wave_m0_missed_fraction"]
        self.assertAlmostEqual(s["significant_amplitude"] / (1.0 * math.sqrt(covered)), 1.0, delta=1e-6)
        with self.assertRaises(seabem.InputError):
            seabem.response_statistics(omega, np.ones(omega.size, dtype=complex), spectrum, kind="jerk")


class Meshes(unittest.TestCase):
    def test_arrays_in_and_views_out(self):
        v = np.array([[0, 0, -1], [1, 0, -1], [1, 1, -1], [0, 1, -1.0]])
        m = seabem.Mesh(v, np.array([[0, 1, 2], [0, 2, 3]]))
        self.assertEqual(m.panel_count, 2)
        np.testing.assert_array_equal(m.faces[:, 3], [-1, -1])
        np.testing.assert_allclose(m.areas, [0.5, 0.5])
        self.assertFalse(m.vertices.flags.writeable)
        self.assertTrue(np.shares_memory(m.vertices, m.vertices))  # two reads, one buffer: views, not copies
        with self.assertRaises(seabem.InputError):
            seabem.Mesh(v, np.array([[0, 1]]))

    def test_box_hydrostatics_are_exact(self):
        box = seabem.generate("box", length=4.0, breadth=2.0, draft=1.0, resolution=4)
        h = box.hydrostatics(cog=(0, 0, -0.2), rho=1025.0, g=9.81)
        self.assertAlmostEqual(h["volume"] / 8.0, 1.0, delta=1e-12)
        self.assertAlmostEqual(h["hydrostatic_stiffness"][2][2] / (1025 * 9.81 * 8.0), 1.0, delta=1e-12)
        # GM_T = KB + BM - KG: z_B = -0.5, BM = B^2 / (12 T) = 1/3, z_G = -0.2
        self.assertAlmostEqual(h["gm_transverse"], -0.5 + 4.0 / 12.0 + 0.2, delta=1e-12)

    def test_hydrostatics_equal_mesh_info(self):
        out = subprocess.run([CLI, "mesh", "info", HULL, "--cog", "0", "0", "0.45", "--json"], check=True,
                             capture_output=True, text=True).stdout
        info = json.loads(out)
        h = seabem.read_mesh(HULL).hydrostatics(cog=(0, 0, 0.45))
        for key in ["volume", "waterplane_area", "bm_transverse", "gm_longitudinal", "draft"]:
            self.assertLessEqual(abs(h[key] - info[key]), 1e-12 * abs(info[key]), key)
        self.assertLessEqual(relative_difference(h["hydrostatic_stiffness"], info["hydrostatic_stiffness"]), 1e-12)

    def test_bad_mesh_file_names_itself(self):
        with tempfile.NamedTemporaryFile("w", suffix=".gdf") as f:
            f.write("header\n1 9.81\n0 0\nnot-a-number\n")
            f.flush()
            with self.assertRaises(seabem.InputError) as e:
                seabem.read_mesh(f.name)
            self.assertEqual(e.exception.file, f.name)
            self.assertGreater(e.exception.line, 0)


class StripTheory(unittest.TestCase):
    def test_solve_by_strip_theory_equals_seabem_strip(self):
        """solve(method="strip") against `seabem strip` on the same deck: the RAOs (res.rao, with the
        database's names) and the loads equal the CLI's files to their 10 digits; no database."""
        with tempfile.TemporaryDirectory() as folder:
            deck = seabem.deck_text(SETTINGS["omegas"], SETTINGS["headings_deg"], job="cli", output_dir=folder,
                                    depth=SETTINGS["depth"], cog=SETTINGS["cog"], mass=SETTINGS["mass"],
                                    radii_of_gyration=SETTINGS["radii_of_gyration"], cards=CARDS)
            path = os.path.join(folder, "strip.deck")
            with open(path, "w") as f:
                f.write(deck.replace("MESH mesh0.gdf", "MESH " + HULL))
            subprocess.run([CLI, "strip", path, "--quiet"], check=True)
            res = seabem.solve(HULL, method="strip", cards=CARDS, **SETTINGS)
            self.assertIsNone(res.dataset)
            columns, rows = read_csv_rows(os.path.join(folder, "strip", "rao.csv"))
            at = {c: k for k, c in enumerate(columns)}
            checked = 0
            for r in rows:
                value = complex(float(r[at["re"]]), float(r[at["im"]]))
                got = res.rao.sel(radiating_dof=r[at["dof"]]).sel(
                    omega=float(r[at["omega"]]), wave_direction=math.radians(float(r[at["heading_deg"]])),
                    method="nearest").item()
                self.assertLess(abs(got - value), 1e-9 * max(abs(value), 1e-12) + 1e-15, r)
                checked += 1
            self.assertEqual(checked, 2 * 2 * 6)
            columns, rows = read_csv_rows(os.path.join(folder, "strip", "loads.csv"))
            at = {c: k for k, c in enumerate(columns)}
            bending = [r for r in rows if r[at["component"]] == "vertical bending moment"]
            self.assertEqual(len(bending), 4)
            for r in bending:
                got = res.loads.sel(omega=float(r[at["omega"]]), heading_deg=float(r[at["heading_deg"]]),
                                    cut=r[at["cut"]], component=r[at["component"]]).item()
                self.assertLess(abs(got - complex(float(r[at["re"]]), float(r[at["im"]]))), 1e-9 * abs(got))
            self.assertIn("statistics", res.tables)


class GreenFunction(unittest.TestCase):
    def test_equals_green_eval(self):
        for depth in ("inf", "5"):
            out = subprocess.run([CLI, "green", "eval", "--omega", "1", "--depth", depth, "--field", "1,0,-0.5",
                                  "--source", "0,0,-0.3", "--json"], check=True, capture_output=True, text=True)
            point = json.loads(out.stdout)["points"][0]
            g = seabem.green(1.0, (1, 0, -0.5), (0, 0, -0.3), depth=float(depth))
            self.assertLessEqual(abs(g["total"] - complex(*point["total"])), 1e-12 * abs(g["total"]))
            grad = np.array([complex(*c) for c in point["grad_total"]])
            self.assertLessEqual(np.max(np.abs(g["gradient"] - grad)), 1e-12 * np.max(np.abs(grad)))
        # Reciprocity G(x, xi) = G(xi, x), deep and finite depth.
        for depth in (math.inf, 5.0):
            a = seabem.green(1.3, (1, 0.4, -0.5), (0, 0, -0.3), depth=depth)["total"]
            b = seabem.green(1.3, (0, 0, -0.3), (1, 0.4, -0.5), depth=depth)["total"]
            self.assertLess(abs(a - b), 1e-10 * abs(a))


class Behaviour(unittest.TestCase):
    def test_progress_bar_with_tqdm(self):
        # progress=True drives a tqdm bar when tqdm is importable: a stand-in records what it is told.
        import sys
        import types
        told = {}

        class Bar:
            def __init__(self, **kw):
                self.n, self.total = 0, None

            def set_postfix_str(self, text):
                told["postfix"] = text

            def refresh(self):
                told["n"], told["total"] = self.n, self.total

            def close(self):
                told["closed"] = True

        saved = sys.modules.get("tqdm")
        sys.modules["tqdm"] = types.SimpleNamespace(tqdm=Bar)
        try:
            seabem.solve(seabem.generate("hemisphere", radius=1.0, resolution=6), [0.5, 1.0], progress=True)
        finally:
            if saved is None:
                del sys.modules["tqdm"]
            else:
                sys.modules["tqdm"] = saved
        self.assertEqual((told["n"], told["total"], told.get("closed")), (2, 2, True))
        self.assertIn("rad/s", told["postfix"])

    def test_deck_errors_carry_file_and_line(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "bad.deck")
            with open(path, "w") as f:
                f.write(f"MESH {HULL}\nFREQ 1.0\nDPTH -3\n")
            with self.assertRaises(seabem.InputError) as e:
                seabem.run_deck(path)
            self.assertEqual((e.exception.file, e.exception.line), (path, 3))
            self.assertIn(f"{path}:3", str(e.exception))
            self.assertFalse(os.path.exists(os.path.join(d, "bad_out", "summary.json")))

    def test_solve_errors_name_the_deck_line(self):
        with self.assertRaises(seabem.InputError) as e:
            seabem.solve(HULL, [1.0], cards=["CUTS X 2.5"])
        self.assertIn("CUTS X 2.5", "".join(getattr(e.exception, "__notes__", [])))

    def test_progress_and_the_gil(self):
        calls, ticks, stop = [], [0], threading.Event()

        def spin():
            while not stop.is_set():
                ticks[0] += 1

        t = threading.Thread(target=spin)
        t.start()
        try:
            hemi = seabem.generate("hemisphere", radius=1.0, resolution=10)
            res = seabem.solve(hemi, [0.5, 1.0, 2.0], progress=lambda *a: calls.append(a))
        finally:
            stop.set()
            t.join()
        self.assertEqual(calls[-1][:2], (3, 3))
        self.assertGreater(ticks[0], 1000)  # the thread ran during the solve: the GIL was released
        self.assertEqual(res.exit_code, 0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
