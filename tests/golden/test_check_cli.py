"""`veridem check` end to end on the synthetic fixture (golden_fixture.py):
the table, the summary line, the JSON object of docs/golden-format.md and
the exit statuses (a report that cannot be written, a reader that leaves or
reads slowly); and the same judgement as golden/python/veridem_golden.py.

    /usr/bin/python3 test_check_cli.py VERIDEM
"""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest
from pathlib import Path

import h5py
import numpy as np

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE))
import golden_fixture  # noqa: E402

PYTHON_MODULE = HERE.parent.parent / "golden" / "python" / "veridem_golden.py"
VERIDEM = None
TOP_KEYS = ["golden", "candidate", "code", "scheme", "rows", "skipped", "unknown", "passed", "failed", "skipped_count"]
ROW_KEYS = ["case", "quantity", "passed", "index", "candidate", "golden", "error", "allowed", "message"]


class CheckCommand(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = Path(self.tmp.name)
        golden_fixture.write_golden(self.dir / "golden")
        self.candidate = self.dir / "candidate.h5"
        golden_fixture.write_candidate(self.candidate)

    def tearDown(self):
        self.tmp.cleanup()

    def check(self, *extra, command=None):
        command = command or [VERIDEM, "check"]
        result = subprocess.run(command + [str(self.candidate), "--golden", str(self.dir / "golden"), *extra],
                                capture_output=True, text=True, timeout=60)
        return result.returncode, result.stdout, result.stderr

    def check_json(self, command=None):
        status, out, err = self.check("--json", command=command)
        self.assertEqual(err, "")
        return status, json.loads(out)

    def set_value(self, case, quantity, value):
        with h5py.File(self.candidate, "r+") as f:
            del f[f"cases/{case}/{quantity}"]
            f[f"cases/{case}/{quantity}"] = value

    def test_a_passing_candidate(self):
        status, out, _ = self.check()
        self.assertEqual(status, 0)
        lines = out.splitlines()
        self.assertEqual(lines[1].split(), ["case", "quantity", "index", "candidate", "golden", "error", "allowed", "result"])
        self.assertEqual(lines[-1], "7 passed, 0 failed, 0 skipped")
        self.assertEqual(sum(line.endswith("PASS") for line in lines), 7)

    def test_the_json_object(self):
        status, report = self.check_json()
        self.assertEqual(status, 0)
        self.assertEqual(list(report), TOP_KEYS)
        self.assertEqual(report["code"], "synthetic 1.0")
        self.assertEqual(report["scheme"], "velocity-verlet-halfstep")
        for row in report["rows"]:
            self.assertEqual(list(row), ROW_KEYS)
        e = next(row for row in report["rows"] if row["quantity"] == "e")
        self.assertEqual((e["case"], e["passed"], e["index"], e["candidate"], e["golden"], e["error"], e["message"]),
                         ("collision-head-on", True, [], 0.8, 0.8, 0, ""))
        self.assertEqual(e["allowed"], 1e-3 * 0.8)
        self.assertEqual((report["passed"], report["failed"], report["skipped_count"]), (7, 0, 0))

    def test_a_failing_value(self):
        self.set_value("collision-head-on", "e", 0.9)
        status, out, _ = self.check()
        self.assertEqual(status, 1)
        self.assertTrue(out.splitlines()[-1].startswith("6 passed, 1 failed"))
        row = next(line for line in out.splitlines() if line.startswith("collision-head-on  e "))
        self.assertTrue(row.endswith("FAIL"))
        self.assertIn("0.9", row)

    def test_a_shape_mismatch_has_nulls(self):
        self.set_value("packing-three", "stress", np.zeros((2, 3)))
        status, report = self.check_json()
        self.assertEqual(status, 1)
        row = next(r for r in report["rows"] if r["quantity"] == "stress")
        self.assertEqual([row[k] for k in ("passed", "candidate", "golden", "error", "allowed")], [False, None, None, None, None])
        self.assertIn("(2, 3)", row["message"])
        self.assertIn("(3, 3)", row["message"])

    def test_a_narrow_float_is_named_when_its_rounding_fails_it(self):
        """The golden positions themselves, stored as float32: rounding k mm to float32 errs by up to
        9e-10 m, beyond the tolerance of 1e-12 m for the 17 of 18 that float32 cannot hold, and the
        message says why, in both checkers."""
        with h5py.File(self.candidate, "r") as f:
            position = f["cases/collision-head-on/position"][()]
        self.set_value("collision-head-on", "position", position.astype(np.float32))
        for command in (None, ["/usr/bin/python3", str(PYTHON_MODULE), "check"]):
            status, report = self.check_json(command=command)
            self.assertEqual(status, 1)
            row = next(r for r in report["rows"] if r["quantity"] == "position")
            self.assertEqual(row["message"], "17 of 18 elements outside the tolerance "
                                             "(the candidate stores it as float (32-bit); the format asks for float64)")

    def test_a_filter_the_library_lacks_is_named(self):
        """A dataset compressed with LZF, which h5py decodes and Debian's HDF5 library does not: the
        C++ checker names the filter (HDF5's own message names only its plugin folder) and exits 2,
        the Python checker judges it.  With the filter's id changed to one neither has, both refuse
        it with the same words."""
        with h5py.File(self.candidate, "r+") as f:
            position = f["cases/collision-head-on/position"][()]
            del f["cases/collision-head-on/position"]
            f.create_dataset("cases/collision-head-on/position", data=position, compression="lzf")
        python = ["/usr/bin/python3", str(PYTHON_MODULE), "check"]
        lzf_says = ('cannot read: it is stored through HDF5 filter 32000 ("lzf"), which this HDF5 library cannot '
                    'decode; write it uncompressed or with gzip (deflate)')
        status, out, err = self.check()
        self.assertEqual((status, out), (2, ""))
        self.assertIn("/cases/collision-head-on/position: " + lzf_says, err)
        self.assertEqual(self.check(command=python)[0], 0)
        data = bytearray(self.candidate.read_bytes())
        name = data.index(b"lzf\0")  # filter pipeline message: id (2 bytes), name length, flags, values, name
        self.assertEqual(data[name - 8:name - 6], (32000).to_bytes(2, "little"))
        data[name - 8:name - 6] = (32099).to_bytes(2, "little")
        self.candidate.write_bytes(data)
        for command in (None, python):
            status, out, err = self.check(command=command)
            self.assertEqual((status, out), (2, ""))
            self.assertIn("/cases/collision-head-on/position: " + lzf_says.replace("32000", "32099"), err)

    def test_another_scheme_skips(self):
        with h5py.File(self.candidate, "r+") as f:
            f.attrs["scheme"] = "leapfrog"
        status, report = self.check_json()
        self.assertEqual(status, 0)
        self.assertEqual(report["skipped"], [{"case": "collision-head-on", "quantity": "position",
                                              "reason": "scheme velocity-verlet-halfstep; the candidate's is leapfrog (its value is not judged)"}])
        self.assertEqual(report["skipped_count"], 1)
        _, out, _ = self.check()
        self.assertEqual(out.splitlines()[-1], "6 passed, 0 failed, 1 skipped")

    def test_unknown_entries_fail(self):
        with h5py.File(self.candidate, "r+") as f:
            f["cases/no-such-case/e"] = 1.0
        status, report = self.check_json()
        self.assertEqual(status, 1)
        self.assertEqual(report["unknown"], [{"case": "no-such-case", "quantity": "e", "reason": "no such case in the golden files"}])
        self.assertEqual(report["failed"], 1)

    def test_a_missing_case_is_skipped_whole(self):
        with h5py.File(self.candidate, "r+") as f:
            del f["cases/packing-three"]
        status, report = self.check_json()
        self.assertEqual(status, 0)
        self.assertEqual(report["skipped"], [{"case": "packing-three", "quantity": None, "reason": "not in the candidate"}])

    def test_nothing_compared_exits_1(self):
        with h5py.File(self.candidate, "r+") as f:
            del f["cases"]
            f.create_group("cases")
        status, out, _ = self.check()
        self.assertEqual(status, 1)
        self.assertEqual(out.splitlines()[-1], "0 passed, 0 failed, 2 skipped")

    def test_a_missing_golden_directory_exits_2(self):
        result = subprocess.run([VERIDEM, "check", str(self.candidate), "--golden", str(self.dir / "nowhere")],
                                capture_output=True, text=True, timeout=60)
        self.assertEqual(result.returncode, 2)
        self.assertIn("nowhere: no such directory", result.stderr)

    def test_a_time_limit_out_of_its_range_is_a_usage_error(self):
        for limit in ("0", "1000001"):
            status, out, err = self.check("--time-limit", limit)
            self.assertEqual((status, out), (2, ""))
            self.assertIn(f"--time-limit: Value {limit} not in range 1 to 1000000", err)

    def test_a_directory_given_as_the_candidate_is_named_as_one(self):
        (self.dir / "results").mkdir()
        result = subprocess.run([VERIDEM, "check", str(self.dir / "results"), "--golden", str(self.dir / "golden")],
                                capture_output=True, text=True, timeout=60)
        self.assertEqual(result.returncode, 2)
        self.assertIn("results: a directory, not a file", result.stderr)

    def test_a_failed_write_of_the_report_exits_2(self):
        """A full disk must not leave a cut-off report behind a success status."""
        with open("/dev/full", "w") as full:
            result = subprocess.run([VERIDEM, "check", str(self.candidate), "--golden", str(self.dir / "golden")],
                                    stdout=full, stderr=subprocess.PIPE, text=True, timeout=60)
        self.assertEqual(result.returncode, 2)
        self.assertIn("writing to the standard output failed", result.stderr)

    def test_closed_standard_streams_are_no_success(self):
        """With standard input and output closed, the pipe to the reading child took their numbers, the
        child's standard output was its own closed end of it, and the report was lost with exit 0.  Now a
        closed output is a failed write, whatever else is closed."""
        for closed in ((1,), (0, 1), (0, 1, 2)):
            with self.subTest(closed=closed):
                result = subprocess.run([VERIDEM, "check", str(self.candidate), "--golden", str(self.dir / "golden")],
                                        stderr=subprocess.PIPE, text=True, timeout=60,
                                        preexec_fn=lambda: [os.close(fd) for fd in closed])
                self.assertEqual(result.returncode, 2)
                if 2 not in closed:
                    self.assertIn("writing to the standard output failed", result.stderr)

    def test_an_unknown_outcome_is_no_success(self):
        """Started with SIGCHLD ignored (it carries across exec), the reading child's status cannot be had:
        a failing candidate must not come out as exit 0 (it did, waitpid's error unchecked)."""
        self.set_value("collision-head-on", "e", 0.9)
        result = subprocess.run([VERIDEM, "check", str(self.candidate), "--golden", str(self.dir / "golden")],
                                capture_output=True, text=True, timeout=60,
                                preexec_fn=lambda: signal.signal(signal.SIGCHLD, signal.SIG_IGN))
        self.assertEqual(result.returncode, 2)
        self.assertIn("outcome is unknown", result.stderr)

    def add_unknown_quantities(self, count):
        """A report longer than a pipe holds (64 KiB): one unknown line per quantity."""
        with h5py.File(self.candidate, "r+") as f:
            for k in range(count):
                f[f"cases/collision-head-on/not_a_quantity_{k}"] = 1.0

    def test_a_reader_that_stops_early_is_not_a_damaged_file(self):
        """`veridem check ... | head -1`: the command ends as any program whose reader left (SIGPIPE),
        not with the crash message of a damaged file."""
        self.add_unknown_quantities(3000)
        check = subprocess.Popen([VERIDEM, "check", str(self.candidate), "--golden", str(self.dir / "golden")],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.assertTrue(check.stdout.readline().startswith("candidate "))
        check.stdout.close()
        _, err = check.communicate(timeout=60)
        self.assertIn(check.returncode, (1, -13))  # the verdict, or SIGPIPE if it was still writing
        self.assertEqual(err, "")

    def test_a_slow_reader_does_not_count_against_the_time_limit(self):
        """--time-limit bounds the reading of the files; a pager read for longer is no damaged file.
        The limit, 10 s, leaves the reading (0.4 s uninstrumented on the project's machine, a few times that
        under the sanitizers) ample room; the reader waits 12 s, so the code before, whose child blocked on the
        full pipe, ran out of it."""
        self.add_unknown_quantities(3000)
        check = subprocess.Popen([VERIDEM, "check", str(self.candidate), "--golden", str(self.dir / "golden"),
                                  "--time-limit", "10"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(12)
        out, err = check.communicate(timeout=60)
        self.assertEqual((check.returncode, err), (1, ""))
        self.assertEqual(out.splitlines()[-1], "7 passed, 3000 failed, 0 skipped")

    @unittest.skipUnless(PYTHON_MODULE.exists(), "no golden/python module")
    def test_the_python_module_judges_alike(self):
        """Both checkers of docs/golden-format.md give the same rows, skips, unknowns and status."""
        self.set_value("collision-head-on", "e", 0.8 * (1 + 2e-3))
        self.set_value("packing-three", "stress", np.full((3, 3), np.nan))
        # A second collision case that does not judge e, which the first judges:
        # the candidate's e there is skipped, not unknown.
        with h5py.File(self.dir / "golden" / "collisions.h5", "r+") as f:
            f.copy("cases/collision-head-on", "cases/collision-second")
            del f["cases/collision-second/expected/e"]
        with h5py.File(self.candidate, "r+") as f:
            f.copy("cases/collision-head-on", "cases/collision-second")
            f.attrs["scheme"] = "leapfrog"
            f["cases/typo/e"] = 1.0
        cpp_status, cpp = self.check_json()
        py_status, py = self.check_json(command=["/usr/bin/python3", str(PYTHON_MODULE), "check"])
        self.assertEqual(cpp_status, py_status)
        for report in (cpp, py):
            for row in report["rows"]:
                del row["message"]  # worded differently
            for entry in report["unknown"]:
                del entry["reason"]
        self.assertEqual(cpp["rows"], py["rows"])
        self.assertEqual(cpp["skipped"], py["skipped"])
        self.assertEqual(cpp["unknown"], py["unknown"])
        self.assertIn({"case": "collision-second", "quantity": "e",
                       "reason": "not judged in this case (other collision cases judge it)"}, cpp["skipped"])
        self.assertEqual([cpp[k] for k in ("passed", "failed", "skipped_count")], [py[k] for k in ("passed", "failed", "skipped_count")])


if __name__ == "__main__":
    VERIDEM = sys.argv.pop(1)
    unittest.main()
