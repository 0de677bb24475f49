"""Checkpoints and `veridem run --resume` (docs/hard-cases.md, "Checkpoints
and --resume").

A run killed with SIGKILL, again and again at arbitrary moments, and resumed
each time from its last checkpoint, ends with an output file whose every
dataset and attribute is bit-identical to the output of a run never
interrupted.  The scene chains every kind of stage whose middle a
checkpoint can fall in: randomise, compress, relax (with a check interval,
so a resume must land its checks on the same steps), shear with probes
(a resume must not repeat or skip a probe), run.

Also: a checkpoint left beside the output is never overwritten by a fresh
run; --resume without one, or from a checkpoint that is truncated, damaged
or of another scene, fails with a message naming the file and writes
nothing.

Run by ctest as: /usr/bin/python3 test_checkpoint_cli.py VERIDEM_BINARY [-k PATTERN ...]
(ctest `hard_checkpoint_resume` takes the kill-and-resume tests, ctest
`hard_checkpoint_refusals` the rest; the sanitized CI step runs only the
second, docs/hard-cases.md "Sanitizers").
"""
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
import unittest

# The test reads checkpoints while veridem writes the next one: no HDF5 file
# locks on this side, so a read never blocks or fails on veridem's lock.
os.environ["HDF5_USE_FILE_LOCKING"] = "FALSE"
import h5py  # noqa: E402 (after the environment it reads)

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from h5_contents import contents  # noqa: E402

VERIDEM = sys.argv[1]

SCENE = """seed = 7
precision = "{precision}"
[particles]
count = 100
density = 2000
radius = { distribution = "uniform", mean = 1e-3, width_ratio = 3 }
[box]
volume_fraction = 0.3
[effects]
linear_spring = { k = 1e8 }
normal_dashpot = { gamma = 1 }
background_dissipation = { gamma_b = 0.1 }
[time_step]
tc_divisor = 50
[probes]
amplitude = 1e-5
unbalanced_force = 1e-6
max_duration = 0.002
[[stages]]
type = "randomise"
speed = 1
duration = 1e-5
[[stages]]
type = "compress"
volume_fraction = 0.75
strain_rate = 2000
[[stages]]
type = "relax"
max_duration = 1e-4
unbalanced_force = 1e-12
check_every = 100
[[stages]]
type = "shear"
strain_rate = 400
deviatoric_strain = 0.02
probe_every = 0.01
[[stages]]
type = "run"
duration = 2e-5
[output]
sample_every = 200
"""


def checkpoint_label(path):
    """The root attribute that says where the checkpoint is, or None while there is none."""
    try:
        with h5py.File(path, "r") as f:
            return f.attrs["checkpoint"]
    except (OSError, KeyError):
        return None


# Every test's name holds "killed_many_times" or "refused": ctest runs the two
# sets as separate tests (tests/hard/CMakeLists.txt).
class Resume(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.dir = self.folder.name

    def tearDown(self):
        self.folder.cleanup()

    def scene(self, precision="double", name="resume.toml", extra=""):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(SCENE.replace("{precision}", precision) + extra)
        return path

    def run_veridem(self, *args):
        return subprocess.run([VERIDEM, "run", *args, "-q"], capture_output=True, text=True, timeout=600)

    def killed_and_resumed(self, scene, out, rng, every, most_kills=12):
        """Runs to the end, killing the run at a random moment after each new
        checkpoint (at most `most_kills` times, then it runs to its end);
        returns the stages the kills fell in, and whether the last signal
        landed after the run had written its output."""
        checkpoint = out[:-3] + ".checkpoint.h5"
        stages_killed = []
        while True:
            resume = ["--resume"] if os.path.exists(checkpoint) else []
            before = checkpoint_label(checkpoint)
            run = subprocess.Popen([VERIDEM, "run", scene, "-o", out, "-q", "--checkpoint-every", str(every), *resume],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            deadline = time.monotonic() + 300
            while len(stages_killed) < most_kills and run.poll() is None and checkpoint_label(checkpoint) in (None, before):
                self.assertLess(time.monotonic(), deadline, "no new checkpoint within 300 s")
                time.sleep(0.02)
            if len(stages_killed) == most_kills or run.poll() is not None:  # let it finish
                self.assertEqual(run.wait(), 0)
                return stages_killed, False
            time.sleep(rng.uniform(0, 0.15))  # sometimes while the next checkpoint is written
            if run.poll() is None:
                run.send_signal(signal.SIGKILL)
            if run.wait() == 0:  # it finished before the signal
                return stages_killed, False
            self.assertEqual(run.returncode, -signal.SIGKILL)
            if os.path.exists(out):
                # The run had done its work: it renames its output into place,
                # then removes the checkpoint, then exits, and the signal fell
                # after the rename (seen in CI, on a loaded machine, after the
                # last checkpoint of the short final stage).  The output is
                # whole, so it is compared like any other.
                return stages_killed, True
            label = checkpoint_label(checkpoint)
            self.assertIsNotNone(label, "a SIGKILL left no readable checkpoint")
            stages_killed.append(label.split()[1])

    def check_resumes_bit_identical(self, precision, seed, every, extra=""):
        scene = self.scene(precision, extra=extra)
        whole = os.path.join(self.dir, "whole.h5")
        done = self.run_veridem(scene, "-o", whole, "--checkpoint-every", "0")
        self.assertEqual(done.returncode, 0, done.stderr)
        out = os.path.join(self.dir, "resumed.h5")
        stages, killed_after_output = self.killed_and_resumed(scene, out, random.Random(seed), every)
        self.assertGreaterEqual(len(stages), 2, f"only {len(stages)} kills: {stages}")
        if not killed_after_output:  # else killed between writing the output and removing the checkpoint
            self.assertFalse(os.path.exists(out[:-3] + ".checkpoint.h5"), "the checkpoint outlived the finished run")
        a, b = contents(whole), contents(out)
        self.assertEqual(sorted(a), sorted(b))
        differing = [k for k in a if a[k] != b[k]]
        self.assertEqual(differing, [], f"killed in {stages}")
        return stages

    def test_double_killed_many_times_ends_bit_identical(self):
        stages = self.check_resumes_bit_identical("double", 1, 0.05)
        print(f"\ndouble: killed {len(stages)} times, in {sorted(set(stages))}", file=sys.stderr)

    def test_long_double_killed_many_times_ends_bit_identical(self):
        stages = self.check_resumes_bit_identical("long_double", 2, 0.3)
        print(f"\nlong double: killed {len(stages)} times, in {sorted(set(stages))}", file=sys.stderr)

    def test_sorting_in_space_killed_many_times_ends_bit_identical(self):
        # The checkpoint keeps the slots' ids and the steps since the last
        # sort, so the resumed run sorts at the same steps and sums its forces
        # in the same order (partition/spatial_sort.hpp); 37 steps between
        # sorts puts sorts inside every stage, and between checkpoints.
        stages = self.check_resumes_bit_identical("double", 3, 0.05, "[pair_search]\nsort_every = 37\n")
        print(f"\ndouble, sorting: killed {len(stages)} times, in {sorted(set(stages))}", file=sys.stderr)

    def interrupted_checkpoint(self, scene, out):
        """A checkpoint of `scene` (the run killed right after writing it)."""
        checkpoint = out[:-3] + ".checkpoint.h5"
        run = subprocess.Popen([VERIDEM, "run", scene, "-o", out, "-q", "--checkpoint-every", "0.05"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        while checkpoint_label(checkpoint) is None and run.poll() is None:
            time.sleep(0.02)
        run.send_signal(signal.SIGKILL)
        run.wait()
        self.assertIsNotNone(checkpoint_label(checkpoint))
        return checkpoint

    def test_a_fresh_run_over_a_checkpoint_is_refused_and_keeps_it(self):
        scene, out = self.scene(), os.path.join(self.dir, "r.h5")
        checkpoint = self.interrupted_checkpoint(scene, out)
        with open(checkpoint, "rb") as f:
            before = f.read()
        again = self.run_veridem(scene, "-o", out)
        self.assertEqual(again.returncode, 2)
        self.assertIn(checkpoint, again.stderr)
        self.assertIn("--resume", again.stderr)
        with open(checkpoint, "rb") as f:
            self.assertEqual(f.read(), before)
        self.assertFalse(os.path.exists(out))

    def test_resume_without_a_checkpoint_is_refused(self):
        out = os.path.join(self.dir, "none.h5")
        run = self.run_veridem(self.scene(), "-o", out, "--resume")
        self.assertEqual(run.returncode, 2)
        self.assertIn("no checkpoint " + out[:-3] + ".checkpoint.h5", run.stderr)
        self.assertFalse(os.path.exists(out))

    def assert_resume_refused(self, scene, out, words):
        run = self.run_veridem(scene, "-o", out, "--resume")
        self.assertNotEqual(run.returncode, 0)
        self.assertIn(out[:-3] + ".checkpoint.h5", run.stderr)
        for w in words:
            self.assertIn(w, run.stderr)
        self.assertFalse(os.path.exists(out))

    def test_truncated_checkpoint_is_refused_by_name(self):
        scene, out = self.scene(), os.path.join(self.dir, "t.h5")
        checkpoint = self.interrupted_checkpoint(scene, out)
        with open(checkpoint, "rb") as f:
            data = f.read()
        with open(checkpoint, "wb") as f:
            f.write(data[: len(data) // 2])
        self.assert_resume_refused(scene, out, [])

    def test_damaged_checkpoint_is_refused_by_name(self):
        scene, out = self.scene(), os.path.join(self.dir, "d.h5")
        checkpoint = self.interrupted_checkpoint(scene, out)
        with h5py.File(checkpoint, "r+") as f:  # a well-formed file whose force table lost a row
            force = f["checkpoint/motion/force"][()]
            del f["checkpoint/motion/force"]
            f["checkpoint/motion/force"] = force[:-1]
        self.assert_resume_refused(scene, out, ["/checkpoint/motion/force", "shape"])

    def test_checkpoint_of_another_scene_is_refused(self):
        scene, out = self.scene(), os.path.join(self.dir, "s.h5")
        self.interrupted_checkpoint(scene, out)
        with open(scene, "a") as f:
            f.write("# edited\n")
        self.assert_resume_refused(scene, out, ["another scene"])


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1] + sys.argv[2:], verbosity=2)
