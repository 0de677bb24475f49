#!/usr/bin/python3
"""Every input the fuzzers found (tests/fuzz/regressions/) is refused cleanly
by the normal build: exit status 2, a message that names the file, no
signal, no hang (`veridem check` and `veridem run` bound their reading time;
here 5 s), no output left and nothing already saved changed.
candidate-*.h5 go to `veridem check`, scene-*.toml to `veridem run`,
checkpoint-*.h5 to `veridem run --resume` as the checkpoint of
tests/fuzz/run-seeds/scene.toml, start-*.h5 to `veridem run` as a scene's
[start] file.

    test_regressions.py VERIDEM
"""
import os
import shutil
import subprocess
import sys
import tempfile

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "regressions")
seed_scene = os.path.join(os.path.dirname(os.path.abspath(__file__)), "run-seeds", "scene.toml")
START_SCENE = """[start]
file = "{}"
[effects]
linear_spring = {{ k = 1e8 }}
[[stages]]
type = "relax"
max_duration = 1e-5
"""
veridem = sys.argv[1]
failures = []
inputs = sorted(os.listdir(here))
for name in inputs:
    path = os.path.join(here, name)
    with tempfile.TemporaryDirectory() as out:
        named, kept = path, []  # the file the message must name; files that must stay as they were
        if name.startswith("candidate-"):
            cmd = [veridem, "check", path, "--time-limit", "5"]  # some damaged files make HDF5 hang
        elif name.startswith("scene-"):
            cmd = [veridem, "run", path, "-o", os.path.join(out, "run.h5")]
        elif name.startswith("checkpoint-"):
            named = os.path.join(out, "run.checkpoint.h5")
            shutil.copy(path, named)
            kept = [named]
            cmd = [veridem, "run", seed_scene, "-o", os.path.join(out, "run.h5"), "--resume", "--read-time-limit", "5"]
        elif name.startswith("start-"):
            named = os.path.join(out, "start.h5")
            shutil.copy(path, named)
            with open(os.path.join(out, "start.toml"), "w") as f:
                f.write(START_SCENE.format(named))
            kept = [named, os.path.join(out, "start.toml")]
            cmd = [veridem, "run", os.path.join(out, "start.toml"), "-o", os.path.join(out, "run.h5"), "--read-time-limit", "5"]
        else:
            failures.append(f"{name}: not named candidate-*, scene-*, checkpoint-* or start-*")
            continue
        before = {k: open(k, "rb").read() for k in kept}
        p = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=120)
        # veridem's first line (under scripts/run-sanitized-tests the sanitizer runtime may print
        # "==PID==WARNING: ..." lines of its own first)
        lines = [line for line in p.stderr.splitlines() if not line.startswith("==")]
        first = lines[0] if lines else ""
        left = sorted(set(os.listdir(out)) - {os.path.basename(k) for k in kept})
        if p.returncode != 2:
            failures.append(f"{name}: exit status {p.returncode}, expected 2 (a refused input)\n{p.stderr[:2000]}")
        elif named not in first:
            failures.append(f"{name}: the first line of the message does not name the file: {first!r}")
        elif not name.startswith("candidate-") and left:
            failures.append(f"{name}: a refused run left output behind: {left}")
        elif any(open(k, "rb").read() != before[k] for k in kept):
            failures.append(f"{name}: a refused run changed a file that was there before")
        else:
            print(f"ok   {name}: {first}")
for f in failures:
    print("FAIL " + f)
print(f"{len(inputs) - len(failures)} of {len(inputs)} fuzzer findings refused cleanly")
sys.exit(1 if failures else 0)
