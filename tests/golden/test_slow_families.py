"""veridem's command line judged by the slow golden families (ctest label slow).

Run by ctest as: /usr/bin/python3 test_slow_families.py VERIDEM_BINARY REPOSITORY_ROOT

Each moduli case's input/scene is run with `veridem run` (from the stored
state), and `veridem moduli` measures the result by the probe route and by
the Hessian route: both candidates pass `veridem check`. The generator used
neither the command line nor the scene text, so this shows a user who
follows the case's instructions gets the golden values either way.
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

VERIDEM, ROOT = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(ROOT, "golden", "python"))
import veridem_golden  # noqa: E402

GOLDEN = os.path.join(ROOT, "golden", "v1")


class ModuliCasesByBothRoutes(unittest.TestCase):
    def test_probe_and_hessian_routes_pass(self):
        golden = [c for c in veridem_golden.load(GOLDEN) if c.kind == "packing_moduli"]
        self.assertGreaterEqual(len(golden), 4)
        with tempfile.TemporaryDirectory() as directory:
            values = {"probe": {}, "hessian": {}}
            for case in golden:
                scene = os.path.join(directory, case.id + ".toml")
                with open(scene, "w") as f:
                    f.write(case.inputs.scene)
                out = os.path.join(directory, case.id + ".h5")
                subprocess.run([VERIDEM, "run", scene, "-o", out, "-q"], cwd=ROOT, check=True, capture_output=True)
                for route in values:
                    r = subprocess.run([VERIDEM, "moduli", out, "--route", route, "--json"], check=True,
                                       capture_output=True, text=True)
                    m = json.loads(r.stdout)
                    values[route][case.id] = {q: m[q] * m["k_star"] for q in ("B", "A1", "A2", "G")}
            for route, measured in values.items():
                candidate = os.path.join(directory, route + ".h5")
                veridem_golden.write_candidate(candidate, "veridem moduli --route " + route, "any", measured)
                r = subprocess.run([VERIDEM, "check", candidate, "--golden", GOLDEN], capture_output=True, text=True)
                self.assertEqual(r.returncode, 0, route + "\n" + r.stdout[-3000:] + r.stderr)
                self.assertIn(f"{4 * len(golden)} passed, 0 failed", r.stdout)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
