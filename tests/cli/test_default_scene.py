"""The default scene (scenes/default.toml, the README's main job) against docs/results.md.

Run by ctest as: /usr/bin/python3 test_default_scene.py VERIDEM_BINARY

Runs the scene once (about 35 s of CPU) and checks:
* docs/results.md's table of the default scene is this run's, row for row, at the digits it prints, and so
  are the numbers its prose gives (C* at each probe, how closely the two routes agree): a stale table fails;
* no probe of the scene opened or closed a contact (the table's probe/Hessian comparison rests on it);
* on every probe, the Hessian route obeys the identity of the cross moduli, and the two routes agree, each
  within its derived bound (tests/support/moduli_checks.py).
"""
import subprocess
import sys
import tempfile
import tomllib
import unittest
from pathlib import Path

import h5py
import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "support"))
from docs_pages import scientific, section  # noqa: E402
from moduli_checks import check_cross_moduli_identity, check_probe_matches_hessian  # noqa: E402

VERIDEM = sys.argv[1]
SCENE = ROOT / "scenes" / "default.toml"


def decimals(x, places=4):
    """A number as the docs print it: fixed places, a true minus sign."""
    return f"{x:.{places}f}".replace("-", "\u2212")


def table_rows(probes, k_star):
    """The rows of docs/results.md's default-scene table: eps_dev | P/k* | sigma_dev/k* | F_dev^s |
    then B, A1, A2, G as "probe / Hessian", in k*."""
    rows = []
    for n in range(len(probes["strain_dev"])):
        cells = [f"{probes['strain_dev'][n]:g}", decimals(probes["pressure"][n] / k_star),
                 decimals(probes["stress_dev"][n] / k_star), decimals(probes["fabric_dev_signed"][n])]
        cells += [f"{decimals(probes['moduli'][n, i] / k_star)} / {decimals(probes['moduli_hessian'][n, i] / k_star)}"
                  for i in range(4)]
        rows.append("| " + " | ".join(cells) + " |")
    return rows


class DefaultScene(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory(prefix="test_default_scene_")
        cls.output = Path(cls.folder.name) / "default.h5"
        cls.outcome = subprocess.run([VERIDEM, "run", str(SCENE), "-o", str(cls.output)], capture_output=True,
                                     text=True, cwd=cls.folder.name)
        scene = tomllib.loads(SCENE.read_text())
        cls.tau, cls.amplitude = scene["probes"]["unbalanced_force"], scene["probes"]["amplitude"]
        cls.section = section((ROOT / "docs" / "results.md").read_text(), "The default scene")

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def probes(self, f):
        self.assertEqual(self.outcome.returncode, 0, self.outcome.stderr)
        return f["stages/8_shear/probes"]

    def test_the_docs_show_this_run(self):
        with h5py.File(self.output, "r") as f:
            probes, k_star = self.probes(f), float(f.attrs["k_star"])
            self.assertEqual([row for row in table_rows(probes, k_star) if row not in self.section.splitlines()], [])
            c_star = " and ".join(f"{c:.2f}" for c in probes["coordination_nonrattler"][()])
            self.assertIn(f"(C* = {c_star})", self.section)
            largest = np.max(np.abs(probes["moduli"][()] - probes["moduli_hessian"][()])) / k_star
            self.assertIn(f"agree to {scientific(largest)} k* or better", self.section)

    def test_no_probe_changed_a_contact(self):
        with h5py.File(self.output, "r") as f:
            probes = self.probes(f)
            self.assertEqual(probes["contacts_opened"][()].sum() + probes["contacts_closed"][()].sum(), 0)
            self.assertTrue(np.all(probes["relaxed"][()] == 1))

    def test_the_routes_agree_and_the_hessian_route_obeys_the_identity(self):
        with h5py.File(self.output, "r") as f:
            probes = self.probes(f)
            self.assertEqual(check_cross_moduli_identity(self, probes, self.tau, "default scene"), 2)
            self.assertEqual(check_probe_matches_hessian(self, probes, self.tau, self.amplitude, "default scene"), 2)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
