"""Running a candidate script (scripts/lammps-candidate, scripts/liggghts-candidate) and judging what it
writes with `veridem check`, for the tests of the codes veridem judges."""
import json
import subprocess


def judged(test, script, output, veridem, golden, *options):
    """Runs `script -o output`, then `veridem check --json`: the check's report. Fails `test` if the script
    fails, a case fails to run, or the check cannot judge the file."""
    run = subprocess.run([str(script), "-o", str(output), "--veridem", veridem, *options], capture_output=True, text=True)
    test.assertEqual(run.returncode, 0, run.stdout + run.stderr)
    test.assertNotIn("FAILED TO RUN", run.stderr)
    check = subprocess.run([veridem, "check", str(output), "--golden", str(golden), "--json"],
                           capture_output=True, text=True)
    test.assertIn(check.returncode, (0, 1), check.stderr)
    return json.loads(check.stdout)


def failures(report):
    """(case, quantity) of every failed row."""
    return {(row["case"], row["quantity"]) for row in report["rows"] if not row["passed"]}
