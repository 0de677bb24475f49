#!/usr/bin/python3
"""Every input the fuzzers found (tests/fuzz/regressions/) is refused cleanly
by the normal build: exit status 2, a message that names the file, no
signal, no hang (`veridem check` bounds its reading time; here 5 s).  candidate-*.h5 go to `veridem check`,
scene-*.toml to `veridem run`.

    test_regressions.py VERIDEM
"""
import os
import subprocess
import sys
import tempfile

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "regressions")
veridem = sys.argv[1]
failures = []
inputs = sorted(os.listdir(here))
for name in inputs:
    path = os.path.join(here, name)
    with tempfile.TemporaryDirectory() as out:
        if name.startswith("candidate-"):
            cmd = [veridem, "check", path, "--time-limit", "5"]  # some damaged files make HDF5 hang
        elif name.startswith("scene-"):
            cmd = [veridem, "run", path, "-o", os.path.join(out, "run.h5")]
        else:
            failures.append(f"{name}: not named candidate-* or scene-*")
            continue
        p = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=120)
        first = p.stderr.splitlines()[0] if p.stderr else ""
        if p.returncode != 2:
            failures.append(f"{name}: exit status {p.returncode}, expected 2 (a refused input)\n{p.stderr[:2000]}")
        elif path not in first:
            failures.append(f"{name}: the first line of the message does not name the file: {first!r}")
        elif name.startswith("scene-") and os.listdir(out):
            failures.append(f"{name}: a refused scene left output behind: {os.listdir(out)}")
        else:
            print(f"ok   {name}: {first}")
for f in failures:
    print("FAIL " + f)
print(f"{len(inputs) - len(failures)} of {len(inputs)} fuzzer findings refused cleanly")
sys.exit(1 if failures else 0)
