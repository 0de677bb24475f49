"""veridem reproduce --scale reduced (docs/reproduction.md): the paper's protocol end to end.

Run by ctest as: /usr/bin/python3 test_reproduce.py VERIDEM_BINARY

* three samples of the reduced protocol complete, each with its own seed, and
  the paper's qualitative claims that the reduced scale can show hold, with
  the sample-to-sample spread as tolerance (scripts/plot-reproduction decides
  each claim; the criteria are in docs/reproduction.md);
* docs/reproduction.md shows these claims: the claims table and the probes'
  summary that plot-reproduction prints for this run are in its "Reduced
  scale" section, line for line (a stale table fails);
* on every probe, the Hessian route obeys the identity of the cross moduli,
  and where the probe changed no contact the two routes agree, each within
  its derived bound (tests/support/moduli_checks.py);
* the record of the reproduction (scripts/reproduction-record) gives the
  same claims as its folder, number for number: the record keeps all that
  the claims read, which is what lets docs/data/reproduction-full.h5 stand
  for the full-scale run (tests/cli/test_reproduction_record.py);
* an interrupted reproduction resumed with --resume ends with the same files,
  dataset for dataset, as an uninterrupted one (every dataset's bytes, every attribute);
* an occupied folder is refused and left as it was, and so is --resume with
  other options than the reproduction was begun with.
"""
import hashlib
import json
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import tomllib
import unittest
from pathlib import Path

import h5py
import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "support"))
sys.path.insert(0, str(ROOT / "scripts"))
from docs_pages import section  # noqa: E402
from moduli_checks import check_cross_moduli_identity, check_probe_matches_hessian  # noqa: E402
from h5_contents import contents  # noqa: E402
import script_modules  # noqa: E402

VERIDEM = sys.argv[1]
RECORD_SCRIPT = ROOT / "scripts" / "reproduction-record"
VOLUME_FRACTIONS = ("0.706", "0.751", "0.800", "0.812")

# The claims of the paper that 500 spheres sheared to eps_dev = 0.15 show
# (docs/reproduction.md, "Reduced scale"); the others (F_dev's order, P
# constant near jamming, A1 and A2 growing beyond their spread, A2/A1) need
# the full scale.
HOLD_AT_REDUCED_SCALE = ("stress_dev_rises_and_saturates", "stress_dev_order", "fabric_v_constant", "B_constant",
                         "B_increases_with_F_v", "B_below_affine", "A1_collapses", "A2_collapses")


def reproduce(folder, *options):
    return subprocess.run([VERIDEM, "reproduce", "--scale", "reduced", "-o", str(folder), *options],
                          capture_output=True, text=True)


def digest(folder):
    return {p.relative_to(folder): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.rglob("*")) if p.is_file()}


class Reproduce(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = Path(tempfile.mkdtemp(prefix="test_reproduce_"))
        cls.folder = cls.root / "three"
        cls.outcome = reproduce(cls.folder, "--samples", "3")
        claims = cls.folder / "figures" / "claims.json"
        cls.report = json.loads(claims.read_text()) if claims.exists() else None

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root)

    def test_three_samples_complete_with_every_output(self):
        self.assertEqual(self.outcome.returncode, 0, self.outcome.stdout + self.outcome.stderr)
        for k in (1, 2, 3):
            for name in ("prepare",) + tuple(f"shear-{v}" for v in VOLUME_FRACTIONS):
                self.assertTrue((self.folder / f"sample-{k}" / f"{name}.h5").exists(), f"sample-{k}/{name}.h5")
        for figure in ("fig1-stress", "fig2-fabric", "fig3-bulk-modulus", "fig4-A1", "fig5-A2", "fig6-shear-modulus",
                       "force-network"):
            self.assertGreater((self.folder / "figures" / f"{figure}.png").stat().st_size, 10_000, figure)
        rows = (self.folder / "timings.csv").read_text().splitlines()
        self.assertEqual(len(rows), 1 + 3 * 5, rows)
        self.assertTrue(all(",done," in row for row in rows[1:]), rows)

    def test_each_sample_has_its_own_seed_and_realisation(self):
        seeds, positions = [], []
        for k in (1, 2, 3):
            with h5py.File(self.folder / f"sample-{k}" / "prepare.h5", "r") as f:
                seeds.append(int(f.attrs["seed"]))
                positions.append(f["stages/9_compress/state/position"][()])
        self.assertEqual(seeds, [seeds[0], seeds[0] + 1, seeds[0] + 2])
        self.assertFalse(np.allclose(positions[0], positions[1]))

    def test_the_claims_the_reduced_scale_shows_hold(self):
        self.assertIsNotNone(self.report, self.outcome.stderr)
        self.assertEqual(self.report["samples"], 3)
        by_id = {c["id"]: c for c in self.report["claims"]}
        for key in HOLD_AT_REDUCED_SCALE:
            with self.subTest(claim=key):
                self.assertTrue(by_id[key]["holds"], json.dumps(by_id[key], indent=1))
        self.assertTrue(self.report["every_probe_relaxed"])

    def shear_probes(self):
        """(path, its probes/ group, its scene's [probes] table) of every shear path of the folder."""
        for path in sorted(self.folder.glob("sample-*/shear-*.h5")):
            with h5py.File(path, "r") as f:
                yield path, f["stages/2_shear/probes"], tomllib.loads(f["scene"][()].decode())["probes"]

    def test_the_hessian_route_obeys_the_identity_of_the_cross_moduli(self):
        """A2 = (3/2) A1 + sigma_dev^s at an equilibrium, to 10 tau P (support/moduli_checks.py derives the bound)."""
        checked = sum(check_cross_moduli_identity(self, probes, settings["unbalanced_force"], path)
                      for path, probes, settings in self.shear_probes())
        self.assertEqual(checked, 3 * 4 * 6)

    def test_the_two_routes_agree_where_no_contact_changed(self):
        """|probe - Hessian| <= 20 tau P / e for every modulus (support/moduli_checks.py derives the bound)."""
        compared = sum(check_probe_matches_hessian(self, probes, settings["unbalanced_force"], settings["amplitude"], path)
                       for path, probes, settings in self.shear_probes())
        self.assertGreaterEqual(compared, 10, "too few probes changed no contact to compare the routes")

    def test_the_docs_show_these_claims(self):
        self.assertIsNotNone(self.report, self.outcome.stderr)
        reduced = section((ROOT / "docs" / "reproduction.md").read_text(), "Reduced scale").splitlines()
        lines = [line for line in script_modules.load("plot-reproduction").markdown(self.report) if line]
        self.assertEqual([line for line in lines if line not in reduced], [])

    def test_the_record_gives_the_claims_of_the_folder(self):
        self.assertIsNotNone(self.report, self.outcome.stderr)
        record = self.root / "record.h5"
        written = subprocess.run([RECORD_SCRIPT, "write", self.folder, record], capture_output=True, text=True)
        self.assertEqual(written.returncode, 0, written.stderr)
        claims = subprocess.run([RECORD_SCRIPT, "claims", record, "--json"], capture_output=True, text=True)
        self.assertEqual(claims.returncode, 0, claims.stderr)
        from_folder = {key: value for key, value in self.report.items() if key != "scale"}
        self.assertEqual(json.loads(claims.stdout), from_folder)
        self.assertLess(record.stat().st_size, 1_000_000)

    def test_the_extended_xyz_has_every_sphere_and_the_box(self):
        lines = (self.folder / "visual" / "shear-0.751.xyz").read_text().splitlines()
        with h5py.File(self.folder / "sample-1" / "shear-0.751.h5", "r") as f:
            n = f["stages/2_shear/state/radius"].shape[0]
        self.assertEqual(int(lines[0]), n)
        self.assertEqual(len(lines), n + 2)
        self.assertIn('Lattice="', lines[1])
        self.assertIn("Properties=species:S:1:pos:R:3:radius:R:1:velo:R:3", lines[1])

    def test_an_occupied_folder_is_refused_and_kept(self):
        before = digest(self.folder)
        run = reproduce(self.folder, "--samples", "3")
        self.assertEqual(run.returncode, 2)
        self.assertIn("is not an empty folder", run.stderr)
        self.assertEqual(digest(self.folder), before)

    def test_resume_with_other_options_is_refused_and_kept(self):
        before = digest(self.folder)
        run = reproduce(self.folder, "--samples", "2", "--resume")
        self.assertEqual(run.returncode, 2)
        self.assertIn("--samples 3", run.stderr)
        self.assertEqual(digest(self.folder), before)

    def test_interrupted_and_resumed_equals_uninterrupted(self):
        folder = self.root / "interrupted"
        process = subprocess.Popen([VERIDEM, "reproduce", "--scale", "reduced", "--samples", "1", "-o", str(folder),
                                    "--jobs", "2", "--checkpoint-every", "1", "--no-figures"],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        checkpoint = folder / "sample-1" / "shear-0.751.checkpoint.h5"
        deadline = time.time() + 300
        while not checkpoint.exists() and time.time() < deadline and process.poll() is None:
            time.sleep(0.2)
        process.send_signal(signal.SIGTERM)
        _, err = process.communicate()
        self.assertNotEqual(process.returncode, 0, "the reproduction ended before it could be interrupted")
        self.assertIn("interrupted", err)
        self.assertTrue(checkpoint.exists(), err)
        resumed = reproduce(folder, "--samples", "1", "--resume", "--no-figures")
        self.assertEqual(resumed.returncode, 0, resumed.stdout + resumed.stderr)
        self.assertIn("runs to do", resumed.stdout)
        for name in ("prepare",) + tuple(f"shear-{v}" for v in VOLUME_FRACTIONS):
            with self.subTest(run=name):
                a = contents(folder / "sample-1" / f"{name}.h5")
                b = contents(self.folder / "sample-1" / f"{name}.h5")
                self.assertEqual(a.keys(), b.keys())
                self.assertEqual([key for key in a if a[key] != b[key]], [])
        again = reproduce(folder, "--samples", "1", "--resume", "--no-figures")
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertIn("0 runs to do", again.stdout)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
