"""`veridem run` stopped by its guard (docs/hard-cases.md): the message names
the step, the stage, the time and the particles; the exit code is non-zero;
the state is dumped beside the output under a name that overwrites nothing;
the output itself is not written.

Run by ctest as: /usr/bin/python3 test_guard_cli.py VERIDEM_BINARY

The scene: 30 spheres (r = 0.5 .. 1.5 mm), dt = t_c / 1.6 = 0.98 of the
stability limit 2 / omega0 of the lightest pair, so the scene check accepts
it (docs/hard-cases.md, "Time step").  The gas survives; compressed to a
packing at volume fraction 0.7, whose fastest modes are faster than any one
pair's, it blows up in the run stage and the overlap guard stops it.
"""
import os
import re
import subprocess
import sys
import tempfile
import unittest

import h5py

VERIDEM = sys.argv[1]

VIOLENT_SCENE = """seed = 11
precision = "{precision}"
[particles]
count = 30
density = 2000
radius = { distribution = "uniform", mean = 1e-3, width_ratio = 3 }
[box]
volume_fraction = 0.3
[effects]
linear_spring = { k = 1e8 }
[time_step]
tc_divisor = 1.6
[[stages]]
type = "randomise"
speed = 1
duration = 1e-7
[[stages]]
type = "compress"
volume_fraction = 0.7
strain_rate = 1e4
[[stages]]
type = "run"
duration = 1e-4
[output]
sample_every = 100
"""


class GuardStopsTheRun(unittest.TestCase):
    def run_violent(self, folder, precision="double"):
        scene = os.path.join(folder, "violent.toml")
        with open(scene, "w") as f:
            f.write(VIOLENT_SCENE.replace("{precision}", precision))
        out = os.path.join(folder, "violent.h5")
        return subprocess.run([VERIDEM, "run", scene, "-o", out, "-q"], capture_output=True, text=True), out

    def test_message_exit_code_and_dump(self):
        with tempfile.TemporaryDirectory() as folder:
            result, out = self.run_violent(folder)
            self.assertEqual(result.returncode, 1, result.stderr)
            print(result.stderr, end="")
            first = result.stderr.splitlines()[0]
            match = re.match(r"veridem: error: run stopped at step (\d+) of stage 3_run \(t = (\S+) s\): "
                             r"particles (\d+) and (\d+) overlap by (\S+) times the smaller radius: the smaller centre is "
                             r"inside the larger sphere, beyond the model's limit", first)
            self.assertIsNotNone(match, first)
            step, fraction = int(match.group(1)), float(match.group(5))
            self.assertGreater(step, 0)
            self.assertGreater(fraction, 1)
            dump = os.path.join(folder, "violent.fault.h5")
            self.assertIn(f"the stages so far and the state at that step are in {dump}", result.stderr)
            self.assertIn(f"{out} was not written", result.stderr)
            self.assertFalse(os.path.exists(out))
            with h5py.File(dump, "r") as h5:
                self.assertIn("overlap by", h5.attrs["fault"])
                self.assertEqual(list(h5["stages"]), ["1_randomise", "2_compress", "3_run"])
                stopped = h5["stages/3_run"]
                self.assertEqual(int(stopped.attrs["steps"][0]), step)
                self.assertTrue(stopped.attrs["outcome"].startswith("stopped: run stopped at step"))
                self.assertEqual(stopped["state/position"].shape, (30, 3))

    def test_nothing_saved_is_overwritten(self):
        with tempfile.TemporaryDirectory() as folder:
            saved = {}
            for name in ("violent.h5", "violent.fault.h5"):
                with open(os.path.join(folder, name), "w") as f:
                    f.write("saved earlier\n")
                saved[name] = "saved earlier\n"
            result, _ = self.run_violent(folder)
            self.assertEqual(result.returncode, 1, result.stderr)
            for name, text in saved.items():
                with open(os.path.join(folder, name)) as f:
                    self.assertEqual(f.read(), text, name)
            self.assertIn("violent.fault-2.h5", result.stderr)
            self.assertTrue(os.path.exists(os.path.join(folder, "violent.fault-2.h5")))

    def test_wide_precision_dumps_too(self):
        with tempfile.TemporaryDirectory() as folder:
            result, _ = self.run_violent(folder, "float128")
            self.assertEqual(result.returncode, 1, result.stderr)
            with h5py.File(os.path.join(folder, "violent.fault.h5"), "r") as h5:
                self.assertEqual(h5.attrs["precision"], "float128")
                self.assertIn("position_expansion", h5["stages/3_run/state"])


class MemoryRefusal(unittest.TestCase):
    """A scene that needs more memory than the machine has is refused before
    anything is allocated (docs/hard-cases.md, "Memory"): 2e9 particles need
    about 2e9 x 392 B = 784 GB in double, beyond any machine this runs on."""

    def test_huge_scene_is_refused_with_the_estimate(self):
        with tempfile.TemporaryDirectory() as folder:
            scene = os.path.join(folder, "huge.toml")
            with open(scene, "w") as f:
                f.write(VIOLENT_SCENE.replace("{precision}", "double").replace("count = 30", "count = 2000000000"))
            out = os.path.join(folder, "huge.h5")
            run = subprocess.run([VERIDEM, "run", scene, "-o", out, "-q"], capture_output=True, text=True, timeout=60)
            self.assertNotEqual(run.returncode, 0)
            self.assertIn(scene + ": a run of 2000000000 particles in double needs about 784 GB", run.stderr)
            self.assertIn("GB available: refused before it starts", run.stderr)
            self.assertEqual(os.listdir(folder), ["huge.toml"])

    def test_a_scene_that_sorts_in_space_is_estimated_with_the_sort(self):
        # 2e9 x (392 + 64) B = 912 GB: the sort's ids, keys and scratch (protocol/memory_estimate.hpp)
        with tempfile.TemporaryDirectory() as folder:
            scene = os.path.join(folder, "huge.toml")
            text = VIOLENT_SCENE.replace("{precision}", "double").replace("count = 30", "count = 2000000000")
            with open(scene, "w") as f:
                f.write(text.replace("[[stages]]", "[pair_search]\nsort_every = 1000\n[[stages]]", 1))
            run = subprocess.run([VERIDEM, "run", scene, "-o", os.path.join(folder, "huge.h5"), "-q"],
                                 capture_output=True, text=True, timeout=60)
            self.assertNotEqual(run.returncode, 0)
            self.assertIn(": a run of 2000000000 particles in double needs about 912 GB (392 bytes per particle in double, "
                          "64 more to sort in space", run.stderr)
            self.assertEqual(os.listdir(folder), ["huge.toml"])


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
