#!/usr/bin/python3
"""LAMMPS against the golden set (docs/lammps.md), whenever lmp is installed.

    test_lammps.py VERIDEM [unittest options]

* `veridem export lammps` refuses the stages LAMMPS has no equivalent for,
  naming the stage, and leaves no deck behind; a deck has veridem's step
  counts and strain rates;
* the same deck under `mpirun -np 2` gives the serial results to round-off;
* scripts/lammps-candidate + `veridem check`: LAMMPS (its FIRE minimiser relaxing the
  moduli cases' strain steps) passes every case whose
  conventions it shares and fails exactly the documented ones (energy cases
  with a deforming box: LAMMPS's fix deform acts after the force, and its
  dashpot has no affine term);
* each planted error fails `veridem check` with the right case and quantity.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import h5py
import numpy as np

REPOSITORY = Path(__file__).resolve().parents[2]
GOLDEN = REPOSITORY / "golden" / "v1"
CANDIDATE_SCRIPT = REPOSITORY / "scripts" / "lammps-candidate"
VERIDEM = None  # set from the command line
LMP = shutil.which("lmp")
MPIRUN = shutil.which("mpirun")

sys.path.insert(0, str(REPOSITORY / "golden" / "python"))
sys.path.insert(0, str(REPOSITORY / "scripts"))
import script_modules  # noqa: E402
sys.path.insert(0, str(Path(__file__).resolve().parent))
import candidate_runs  # noqa: E402
import veridem_golden  # noqa: E402


def load_candidate_module():
    """scripts/lammps-candidate's readers."""
    return script_modules.load("lammps-candidate")


def mpirun_prefix(ranks):
    command = [MPIRUN, "-np", str(ranks), "--oversubscribe"]
    return command + (["--allow-run-as-root"] if os.geteuid() == 0 else [])


def deforming(scene):
    return re.search(r'^type\s*=\s*"(compress|shear)"', scene, flags=re.M) is not None


class Folder(unittest.TestCase):
    def setUp(self):
        self.folder = Path(tempfile.mkdtemp(prefix="test_lammps_"))

    def tearDown(self):
        shutil.rmtree(self.folder, ignore_errors=True)

    def export(self, scene_text, name="deck"):
        (self.folder / "scene.toml").write_text(scene_text)
        return subprocess.run([VERIDEM, "export", "lammps", str(self.folder / "scene.toml"), "-o",
                               str(self.folder / name)], capture_output=True, text=True)

    def candidate(self, name, *options):
        return candidate_runs.judged(self, CANDIDATE_SCRIPT, self.folder / f"{name}.h5", VERIDEM, GOLDEN, *options)


GAS = """seed = 5
[particles]
count = 20
density = 2000
radius = { distribution = "uniform", mean = 1e-3, width_ratio = 3 }
[box]
volume_fraction = 0.1
[effects]
linear_spring = { k = 1e8 }
normal_dashpot = { gamma = 1 }
[time_step]
tc_divisor = 50
[[stages]]
type = "randomise"
speed = 1
duration = 1e-6
"""


class Export(Folder):
    def test_a_relax_stage_is_refused_by_name_and_leaves_no_deck(self):
        run = self.export(GAS + '[[stages]]\ntype = "relax"\nmax_duration = 1e-3\n')
        self.assertEqual(run.returncode, 1)
        self.assertIn("stage 2 (relax, ", run.stderr)
        self.assertIn("has no LAMMPS equivalent", run.stderr)
        self.assertFalse((self.folder / "deck").exists())

    def test_a_shear_stage_with_probes_is_refused(self):
        run = self.export(GAS + '[[stages]]\ntype = "shear"\nstrain_rate = -10\ndeviatoric_strain = 0.01\n'
                                'probe_every = 0.005\n')
        self.assertEqual(run.returncode, 1)
        self.assertIn("stage 2 (shear, ", run.stderr)
        self.assertIn("probe_every", run.stderr)
        self.assertFalse((self.folder / "deck").exists())

    def test_an_exportable_scene_writes_the_deck(self):
        run = self.export(GAS)
        self.assertEqual(run.returncode, 0, run.stderr)
        for name in ("in.lammps", "data.lammps", "masses.txt", "export.json"):
            self.assertTrue((self.folder / "deck" / name).is_file(), name)
        info = json.loads((self.folder / "deck" / "export.json").read_text())
        self.assertEqual([s["name"] for s in info["stages"]], ["1_randomise"])


    def test_the_deck_has_veridems_step_counts_and_strain_rates(self):
        # a compress stage after a gas and a shear: its steps depend on the volume fraction the
        # earlier stages leave, which the export replays (protocol/stage_schedule.hpp)
        scene = GAS + ('[[stages]]\ntype = "compress"\nvolume_fraction = 0.2\nstrain_rate = 3000\n'
                       '[[stages]]\ntype = "shear"\nstrain_rate = 700\ndeviatoric_strain = 0.01\n'
                       '[[stages]]\ntype = "compress"\nvolume_fraction = 0.15\nstrain_rate = 2000\n')
        self.assertEqual(self.export(scene).returncode, 0)
        info = json.loads((self.folder / "deck" / "export.json").read_text())
        run = subprocess.run([VERIDEM, "run", "-q", str(self.folder / "scene.toml"), "-o", str(self.folder / "run.h5")],
                             capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stderr)
        with h5py.File(self.folder / "run.h5", "r") as f:
            names = sorted(f["stages"], key=lambda n: int(n.split("_")[0]))
            self.assertEqual([s["name"] for s in info["stages"]], names)
            for stage in info["stages"]:
                group = f["stages"][stage["name"]]
                self.assertEqual(stage["steps"], int(group.attrs["steps"][0]), stage["name"])
                strain = group["series"]["strain"][()]
                gained = np.array(stage["strain_rate"]) * stage["steps"] * info["dt"]
                np.testing.assert_allclose(strain[-1] - strain[0], gained, rtol=1e-9, atol=1e-15)


@unittest.skipUnless(LMP and MPIRUN, "lmp or mpirun not installed")
@unittest.skipUnless((GOLDEN / "packings.h5").exists(), "no golden/v1/packings.h5")
class SerialAndParallel(Folder):
    # 128 overlapping spheres from a golden packing, released with a dashpot and background
    # damping: a fixed-box run, then compression and shear (fix deform, atoms migrating between ranks).
    SCENE = f"""[start]
golden = "{GOLDEN / 'packings.h5'}"
case = "packing-128-nu0.660"
[effects]
linear_spring = {{ k = 1e8 }}
normal_dashpot = {{ gamma = 1 }}
background_dissipation = {{ gamma_b = 0.1 }}
[time_step]
seconds = 5e-9
[[stages]]
type = "run"
duration = 5e-7
[[stages]]
type = "compress"
volume_fraction = 0.661
strain_rate = 100
[[stages]]
type = "shear"
strain_rate = -100
deviatoric_strain = 0.001
[output]
sample_every = 100
"""

    def test_mpirun_np_2_gives_the_serial_results_to_round_off(self):
        self.assertEqual(self.export(self.SCENE).returncode, 0)
        shutil.copytree(self.folder / "deck", self.folder / "parallel")
        lmp = [LMP, "-in", "in.lammps", "-log", "log.lammps", "-screen", "none"]
        lc = load_candidate_module()
        for command, deck in ((lmp, "deck"), (mpirun_prefix(2) + lmp, "parallel")):
            with tempfile.TemporaryDirectory(prefix="ompi-") as session:
                subprocess.run(command, cwd=self.folder / deck, check=True, env=lc.own_mpi_session(session))
        self.assertIn("on 2 procs", (self.folder / "parallel" / "log.lammps").read_text())
        info = json.loads((self.folder / "deck" / "export.json").read_text())
        serial, parallel = (lc.read_thermo(self.folder / d / "log.lammps") for d in ("deck", "parallel"))
        self.assertEqual(len(serial), 3)
        for stage, a, b in zip(info["stages"], serial, parallel):
            self.assertEqual(a.shape, b.shape)
            np.testing.assert_array_equal(a[:, 0], b[:, 0])
            # ke and the six virial components, relative to each column's largest value
            scale = np.abs(a[:, 1:]).max(axis=0)
            self.assertLess((np.abs(a[:, 1:] - b[:, 1:]) / scale).max(), 1e-10, stage["name"])
            frames_a, frames_b = (lc.read_dump(self.folder / d / stage["dump"]) for d in ("deck", "parallel"))
            self.assertEqual([f[0] for f in frames_a], [f[0] for f in frames_b])
            for fa, fb in zip(frames_a, frames_b):
                np.testing.assert_allclose(fa[3][:, 3:6], fb[3][:, 3:6], rtol=0, atol=1e-12)  # m, box ~1e-2 m
                v_scale = np.abs(fa[3][:, 6:9]).max()
                np.testing.assert_allclose(fa[3][:, 6:9], fb[3][:, 6:9], rtol=0, atol=1e-6 * v_scale)


@unittest.skipUnless(LMP, "lmp not installed")
@unittest.skipUnless((GOLDEN / "collisions.h5").exists(), "no golden/v1/collisions.h5")
class AgainstTheGoldenSet(Folder):
    def test_lammps_passes_the_shared_conventions_and_fails_exactly_the_documented_cases(self):
        golden = veridem_golden.load(GOLDEN)
        families = [f.family for f in golden.files if f.family in ("collisions", "energy", "packings", "lattices", "moduli")]
        report = self.candidate("lammps", *[a for f in families for a in ("--family", f)])
        self.assertEqual(report["unknown"], [])
        compared = {row["case"] for row in report["rows"]}
        # every case with a quantity for LAMMPS's scheme or for any (not the event-accurate collisions)
        runnable = {c.id for c in golden if c.family in families
                    and any(q.scheme in ("any", "velocity-verlet-halfstep") for q in c.expected.values())}
        self.assertEqual(compared, runnable)
        # documented in docs/lammps.md: a deforming box (fix deform after the force, no affine dashpot term)
        documented = {c.id for c in golden if c.family == "energy" and deforming(c.inputs.scene)}
        failed_cases = {case for case, _ in candidate_runs.failures(report)}
        self.assertEqual(failed_cases, documented, "LAMMPS should fail exactly the documented cases")
        self.assertGreater(report["passed"], 250)

    def test_a_dashpot_5_percent_too_strong_fails_e_and_the_trajectory(self):
        damped, undamped = "collision-0.5+0.5mm-gamma1-gammab0-overlap-dt200", "collision-1+1mm-gamma0-gammab0-overlap-dt200"
        report = self.candidate("dashpot", "--plant", "dashpot-5pc", "--case", damped, "--case", undamped)
        self.assertEqual(candidate_runs.failures(report), {(damped, "e"), (damped, "position"), (damped, "velocity")})

    def test_masses_2_percent_too_heavy_fail_the_trajectory_and_the_overlap(self):
        case = "collision-0.5+1.5mm-gamma1-gammab0.1-force-dt200"
        report = self.candidate("mass", "--plant", "reduced-mass", "--case", case, "--case", "packing-128-nu0.800")
        # e and t_c move by less than their dt-derived tolerances (t_c +1 %, e -0.2 %), the peak overlap
        # (+1 %) by more; a static packing has no mass in it
        self.assertEqual(candidate_runs.failures(report), {(case, "max_overlap"), (case, "position"), (case, "velocity")})

    def test_the_hertz_constant_without_its_4_3_fails_every_quantity(self):
        # k_N = E* instead of (4/3) E*: delta_max and t_c grow by (4/3)^(2/5) = 1.12, so the contact outlasts
        # the case's steps (e and t_c NaN), and the peak and the trajectory are far off; linear cases are untouched
        hertz, linear = "collision-hertz-0.5+1.5mm-gamma0-gammab0-overlap-dt50", "collision-1+1mm-gamma0-gammab0-overlap-dt200"
        report = self.candidate("hertz", "--plant", "hertz-modulus", "--case", hertz, "--case", linear)
        self.assertEqual(candidate_runs.failures(report), {(hertz, q) for q in ("e", "t_c", "max_overlap", "position", "velocity")})


if __name__ == "__main__":
    VERIDEM = sys.argv.pop(1)
    unittest.main()
