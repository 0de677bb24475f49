"""The full-scale reproduction's record, docs/data/reproduction-full.h5, against docs/reproduction.md.

Run by ctest as: /usr/bin/python3 test_reproduction_record.py

`veridem reproduce --scale full` takes 1 h 10 min on 2 cores (docs/reproduction.md), too long
for a test. Its record (scripts/reproduction-record) keeps every number the
claims are computed from; test_reproduce.py shows, at the reduced scale,
that a record gives the same claims as its folder. This test:
* recomputes the claims table and the probes' summary from the record and
  finds each of their lines in docs/reproduction.md's "Full scale", so a table that the
  record does not give fails;
* names the record's veridem commit in docs/reproduction.md;
* checks on the record itself, without plot-reproduction, what each probe
  must satisfy: 3 samples x 4 paths x 16 probes, every one relaxed, and the
  Hessian route's cross moduli obeying A2 = (3/2) A1 + sigma_dev^s to
  10 tau P, with a stress term large enough to test it, and where a probe
  changed no contact, the two routes agreeing to 20 tau P / e
  (tests/support/moduli_checks.py derives both bounds).
"""
import re
import subprocess
import sys
import unittest
from pathlib import Path

import h5py
import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "support"))
from docs_pages import section  # noqa: E402
from moduli_checks import check_cross_moduli_identity, check_probe_matches_hessian  # noqa: E402

RECORD = ROOT / "docs" / "data" / "reproduction-full.h5"
DOC = ROOT / "docs" / "reproduction.md"


class FullScaleRecord(unittest.TestCase):
    def test_the_docs_show_the_claims_of_the_record(self):
        claims = subprocess.run([ROOT / "scripts" / "reproduction-record", "claims", RECORD], capture_output=True,
                                text=True)
        self.assertEqual(claims.returncode, 0, claims.stderr)
        lines = [line for line in claims.stdout.splitlines() if line]
        self.assertGreater(len(lines), 15)
        full = section(DOC.read_text(), "Full scale").splitlines()
        self.assertEqual([line for line in lines if line not in full], [])

    def test_the_docs_name_the_commit_that_measured_it(self):
        with h5py.File(RECORD, "r") as f:
            self.assertEqual(f.attrs["scale"], "full")
            commits = re.findall(r"commit ([0-9a-f]{12})", f.attrs["generator"])
        self.assertEqual(len(commits), 1, "one veridem made every run of the record")
        self.assertIn(commits[0][:7], DOC.read_text())

    def test_every_probe_relaxed_and_obeys_the_cross_moduli_identity(self):
        probes = 0
        with h5py.File(RECORD, "r") as f:
            self.assertEqual(sorted(f), ["sample-1", "sample-2", "sample-3"])
            for sample in f.values():
                self.assertEqual(sorted(sample), ["0.706", "0.751", "0.800", "0.812"])
                for v, path in sample.items():
                    self.assertTrue(np.all(path["probes/relaxed"][()] == 1), f"{sample.name}/{v}")
                    probes += check_cross_moduli_identity(self, path["probes"], path.attrs["tau"], f"{sample.name}/{v}")
        self.assertEqual(probes, 3 * 4 * 16)

    def test_the_two_routes_agree_where_no_contact_changed(self):
        compared = 0
        with h5py.File(RECORD, "r") as f:
            for sample in f.values():
                for v, path in sample.items():
                    compared += check_probe_matches_hessian(self, path["probes"], path.attrs["tau"],
                                                            path.attrs["amplitude"], f"{sample.name}/{v}")
        self.assertEqual(compared, 30)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
