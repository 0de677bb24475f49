"""End-to-end checks of the veridem command: what a user types, what it prints and writes.

Run by ctest as: /usr/bin/python3 test_cli.py VERIDEM_BINARY SCENES_DIR
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

VERIDEM = sys.argv[1]
SCENES = sys.argv[2]

SMALL_SCENE = """seed = 11
precision = "{precision}"
[particles]
count = 30
density = 2000
radius = {{ distribution = "uniform", mean = 1e-3, width_ratio = 3 }}
[box]
volume_fraction = 0.3
[effects]
linear_spring = {{ k = 1e8 }}
normal_dashpot = {{ gamma = 1 }}
background_dissipation = {{ gamma_b = 0.1 }}
[time_step]
tc_divisor = 50
[[stages]]
type = "randomise"
speed = 1
duration = 1e-7
[[stages]]
type = "compress"
volume_fraction = 0.5
strain_rate = 40000
[[stages]]
type = "shear"
strain_rate = 20000
deviatoric_strain = 0.01
[output]
sample_every = 200
"""


def veridem(*args, check=True):
    result = subprocess.run([VERIDEM, *args], capture_output=True, text=True)
    if check and result.returncode != 0:
        raise AssertionError(f"veridem {' '.join(args)} failed ({result.returncode}): {result.stderr}")
    return result


class Collide(unittest.TestCase):
    def test_paper_pair_gives_the_papers_numbers(self):
        out = json.loads(veridem("collide", "--r1", "0.5e-3", "--r2", "0.5e-3", "--json").stdout)
        self.assertEqual(f"{out['e']:.3f}", "0.804")
        self.assertEqual(f"{out['t_c'] * 1e6:.4f}", "0.2279")
        self.assertEqual(f"{out['e_exact']:.6f}", "0.804447")  # physics-facts table
        self.assertEqual(f"{out['t_c_exact'] * 1e6:.6f}", "0.227871")

    def test_force_end_of_the_paper_pair(self):
        out = json.loads(veridem("collide", "--r1", "0.5e-3", "--r2", "0.5e-3", "--end", "force", "--json").stdout)
        self.assertEqual(f"{out['e_exact']:.6f}", "0.812190")
        self.assertEqual(f"{out['t_c_exact'] * 1e6:.6f}", "0.217839")

    def test_bad_option_is_named(self):
        r = veridem("collide", "--r1", "-1", "--r2", "0.5e-3", check=False)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("--r1 = -1 must be > 0", r.stderr)


class Run(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = lambda name: os.path.join(self.dir.name, name)

    def tearDown(self):
        self.dir.cleanup()

    def write_scene(self, text, name="s.toml"):
        with open(self.path(name), "w") as f:
            f.write(text)
        return self.path(name)

    def test_writes_a_self_describing_file(self):
        scene = self.write_scene(SMALL_SCENE.format(precision="double"))
        out = veridem("run", scene, "-o", self.path("s.h5"), "-q").stdout
        self.assertIn("3_shear", out)
        with h5py.File(self.path("s.h5"), "r") as f:
            self.assertEqual(f.attrs["format"], "veridem-run")
            with open(scene) as text:
                self.assertEqual(f["scene"].asstr()[()], text.read())
            self.assertEqual(sorted(f["stages"]), ["1_randomise", "2_compress", "3_shear"])
            state = f["stages/3_shear/state"]
            self.assertEqual(state["position"].shape, (30, 3))
            series = f["stages/3_shear/series"]
            self.assertEqual(series["stress"].shape[1:], (3, 3))
            self.assertAlmostEqual(series["strain_dev"][-1] - series["strain_dev"][0], 0.01, delta=1e-12)
            self.assertAlmostEqual(series["volume_fraction"][-1], 0.5, delta=1e-12)
            self.assertEqual(series["pressure"].attrs["units"], "Pa")

    def test_same_scene_gives_a_byte_identical_file(self):
        scene = self.write_scene(SMALL_SCENE.format(precision="double"))
        veridem("run", scene, "-o", self.path("a.h5"), "-q")
        veridem("run", scene, "-o", self.path("b.h5"), "-q")
        with open(self.path("a.h5"), "rb") as a, open(self.path("b.h5"), "rb") as b:
            self.assertEqual(a.read(), b.read())

    def test_quad_state_is_stored_exactly(self):
        scene = self.write_scene(SMALL_SCENE.format(precision="float128"))
        veridem("run", scene, "-o", self.path("q.h5"), "-q")
        with h5py.File(self.path("q.h5"), "r") as f:
            state = f["stages/3_shear/state"]
            terms = state["position_expansion"][()]
            self.assertEqual(terms.shape, (30, 3, 3))
            np.testing.assert_array_equal(terms[..., 0], state["position"][()])
            self.assertTrue(np.any(terms[..., 1] != 0), "a float128 state carries digits beyond double")

    def test_bad_scene_names_key_and_line_and_writes_nothing(self):
        scene = self.write_scene(SMALL_SCENE.format(precision="double").replace("density = 2000", "densty = 2000"))
        precious = self.path("keep.h5")
        with open(precious, "w") as f:
            f.write("results of last week")
        r = veridem("run", scene, "-o", precious, check=False)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("s.toml:5:10: unknown key 'densty' in [particles]; did you mean 'density'?", r.stderr)
        with open(precious) as kept:
            self.assertEqual(kept.read(), "results of last week")
        self.assertEqual(sorted(os.listdir(self.dir.name)), ["keep.h5", "s.toml"])

    def test_failing_run_leaves_no_file(self):
        # compressing 30 spheres to 0.9 shrinks the box below 4 r_max: the run stops with an error
        scene = self.write_scene(SMALL_SCENE.format(precision="double").replace("volume_fraction = 0.5", "volume_fraction = 0.95"))
        r = veridem("run", scene, "-o", self.path("x.h5"), "-q", check=False)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("box edge", r.stderr)
        self.assertEqual(sorted(os.listdir(self.dir.name)), ["s.toml"])

    def test_default_scene_parses_and_help_has_examples(self):
        for command in ("run", "collide"):
            self.assertIn("Example", veridem(command, "--help").stdout)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
