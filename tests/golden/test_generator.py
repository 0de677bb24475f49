"""The golden generator and veridem judged by its own golden set.

Run by ctest as: /usr/bin/python3 test_generator.py VERIDEM_BINARY REPOSITORY_ROOT

- `veridem golden generate` refuses to change an existing value without --force and writes nothing then;
  with --force it restores the value; `veridem golden verify` names a tampered case and a broken checksum.
- veridem's own scene runner, started from each packings, energy and short-horizon protocol case's input/scene
  (docs/golden-format.md), produces a candidate that `veridem check` passes: the derived double round-off
  tolerances hold for the simulator's cell-list sums (packings) and the scene runner reproduces the
  generator's runs (energy, protocol).
- the event-accurate collision cases fail a velocity-Verlet trajectory and pass the exact one.
"""
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

VERIDEM, ROOT = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(ROOT, "golden", "python"))
import veridem_golden  # noqa: E402

CASE = "collision-0.5+0.5mm-gamma1-gammab0.1-overlap-dt50"


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


class Generator(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.golden = os.path.join(self.dir, "golden")
        shutil.copytree(os.path.join(ROOT, "golden"), self.golden, ignore=shutil.ignore_patterns("cpp", "python"))
        self.file = os.path.join(self.golden, "v1", "collisions.h5")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def veridem(self, *args):
        return subprocess.run([VERIDEM, "golden", *args, "--dir", self.golden], capture_output=True, text=True)

    def tamper(self):
        with h5py.File(self.file, "r+") as f:
            f[f"cases/{CASE}/expected/e/value"][()] = 0.9

    def test_refuses_to_change_a_value_and_writes_nothing(self):
        self.tamper()
        before = sha256(self.file)
        r = self.veridem("generate", "--only", CASE)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn(f"REFUSED {CASE}: e:", r.stdout)
        self.assertEqual(sha256(self.file), before)
        r = self.veridem("generate", "--only", CASE, "--force")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        r = self.veridem("verify", "--family", "collisions")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)

    def test_verify_names_a_tampered_case_and_a_broken_checksum(self):
        self.tamper()
        r = self.veridem("verify", "--family", "collisions")
        self.assertEqual(r.returncode, 1)
        self.assertIn(f"FAIL {CASE}: e: 1 of 1 values changed", r.stdout)
        self.assertIn("v1/collisions.h5: sha256 differs from MANIFEST", r.stdout)

    def test_verify_names_a_changed_tolerance_with_both_values(self):
        with h5py.File(self.file, "r+") as f:
            expected = f[f"cases/{CASE}/expected/e"]
            made_rel, made_abs = float(expected.attrs["tolerance_rel"]), float(expected.attrs["tolerance_abs"])
            expected.attrs["tolerance_rel"] = 0.5
            del expected.attrs["tolerance_abs"]
        r = self.veridem("verify", "--only", CASE)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn(f"FAIL {CASE}: e: tolerance_rel {made_rel:.17e}, the file has {0.5:.17e}\n", r.stdout)
        self.assertIn(f"FAIL {CASE}: e: tolerance_abs {made_abs:.17e}, the file has none\n", r.stdout)

    def test_verify_without_a_manifest_or_its_folder_is_a_usage_error(self):
        """A missing MANIFEST was read as empty, so every file was 'not in MANIFEST' (exit 1) and MANIFEST unnamed."""
        os.remove(os.path.join(self.golden, "MANIFEST"))
        r = self.veridem("verify", "--only", CASE)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn(os.path.join(self.golden, "MANIFEST") + ": no such file (--dir names the folder", r.stderr)
        r = subprocess.run([VERIDEM, "golden", "verify", "--only", CASE, "--dir", os.path.join(self.dir, "nowhere")],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn("nowhere: no such directory", r.stderr)

    def test_verify_reports_a_damaged_file_and_goes_on(self):
        """A truncated golden file is a failed verification named by its path, and the summary still prints."""
        with open(self.file, "r+b") as f:
            f.truncate(4096)
        r = self.veridem("verify", "--family", "collisions")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn(f"FAIL {self.file}: ", r.stdout)
        self.assertIn("v1/collisions.h5: sha256 differs from MANIFEST", r.stdout)
        self.assertRegex(r.stdout.splitlines()[-1], r"^golden verify: \d+ passed, \d+ failed$")

    def test_verify_names_a_file_in_v1_that_the_manifest_does_not_list(self):
        """`veridem check` reads every file of v1/, so one that verify did not check fails verify."""
        shutil.copy(self.file, os.path.join(self.golden, "v1", "extra.h5"))
        r = self.veridem("verify", "--family", "collisions")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("FAIL v1/extra.h5: in v1/ but not in MANIFEST", r.stdout)

    def test_unknown_case_is_a_usage_error(self):
        r = self.veridem("verify", "--only", "no-such-case")
        self.assertEqual(r.returncode, 2)
        self.assertIn("no golden case no-such-case", r.stderr)

    def test_unknown_family_is_refused_before_anything_is_printed(self):
        """Not after the FAIL lines of the checksums, as before."""
        self.tamper()
        r = self.veridem("verify", "--family", "no-such-family")
        self.assertEqual((r.returncode, r.stdout), (2, ""))
        self.assertIn("no golden family no-such-family", r.stderr)


SERIES = ["stress", "pressure", "stress_dev", "fabric", "fabric_v", "fabric_dev", "coordination",
          "coordination_nonrattler", "rattler_fraction", "volume_fraction", "elastic_energy", "contacts"]
PROTOCOL_SERIES = ["pressure", "stress_dev", "fabric_v", "fabric_dev", "coordination_nonrattler"]


class VeridemAgainstItsGoldenSet(unittest.TestCase):
    def run_case(self, case, directory):
        scene = os.path.join(directory, case.id + ".toml")
        with open(scene, "w") as f:
            f.write(case.inputs.scene)
        out = os.path.join(directory, case.id + ".h5")
        subprocess.run([VERIDEM, "run", scene, "-o", out, "-q"], cwd=ROOT, check=True, capture_output=True)
        with h5py.File(out) as f:
            stage = sorted(f["stages"])[0]
            return {name: f[f"stages/{stage}/series/{name}"][()] for name in f[f"stages/{stage}/series"]}

    def test_the_scene_runner_passes_packings_energy_and_the_short_horizon(self):
        golden = veridem_golden.load(os.path.join(ROOT, "golden", "v1"))
        values = {}
        with tempfile.TemporaryDirectory() as directory:
            for case in golden:
                series = None
                if case.kind == "packing":
                    series = self.run_case(case, directory)
                    values[case.id] = {name: series[name][0] for name in SERIES}
                elif case.kind == "energy":
                    series = self.run_case(case, directory)
                    values[case.id] = {name: series[name] for name in ("kinetic_energy", "elastic_energy")}
                elif case.kind == "protocol" and "short-horizon" in case.flags:
                    series = self.run_case(case, directory)
                    values[case.id] = {name: series[name] for name in PROTOCOL_SERIES}
            candidate = os.path.join(directory, "veridem.h5")
            veridem_golden.write_candidate(candidate, "veridem scene runner", "velocity-verlet-halfstep", values)
            r = subprocess.run([VERIDEM, "check", candidate, "--golden", os.path.join(ROOT, "golden", "v1")],
                               capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr)
        self.assertIn(" 0 failed", r.stdout)

    def test_event_accurate_cases_tell_a_first_order_trajectory_from_the_exact_one(self):
        """The event-accurate collision cases share their inputs with the velocity-Verlet cases: veridem's
        velocity-Verlet trajectory (the golden value of the twin case), declared event-accurate, fails
        every one of them on its velocity, while the cases' own exact trajectory passes."""
        golden = veridem_golden.load(os.path.join(ROOT, "golden", "v1"))
        events = golden.with_flag("event-accurate")
        self.assertEqual(len(events), 50)
        first_order, exact = {}, {}
        for case in events:
            twin = golden[case.id[:-len("-event-accurate")]]
            np.testing.assert_array_equal(case.inputs.particles.position, twin.inputs.particles.position)
            self.assertEqual(case.inputs.parameters["dt"].value, twin.inputs.parameters["dt"].value)
            first_order[case.id] = {q: twin.expected[q].value for q in ("position", "velocity")}
            exact[case.id] = {q: case.expected[q].value for q in ("position", "velocity")}
        with tempfile.TemporaryDirectory() as directory:
            reports = {}
            for name, values in (("first-order", first_order), ("exact", exact)):
                candidate = os.path.join(directory, name + ".h5")
                veridem_golden.write_candidate(candidate, name, "event-accurate", values)
                r = subprocess.run([VERIDEM, "check", candidate, "--golden", os.path.join(ROOT, "golden", "v1"), "--json"],
                                   capture_output=True, text=True)
                reports[name] = (r.returncode, json.loads(r.stdout))
        code, report = reports["exact"]
        self.assertEqual(code, 0)
        self.assertEqual((report["passed"], report["failed"]), (100, 0))
        code, report = reports["first-order"]
        self.assertEqual(code, 1)
        failed_velocity = {row["case"] for row in report["rows"] if row["quantity"] == "velocity" and not row["passed"]}
        self.assertEqual(failed_velocity, set(exact))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
