"""`veridem check` on malformed and hostile golden and candidate files.

Each case damages one thing in a valid fixture (golden_fixture.py) and
expects exit status 2 with a one-line message naming the file and the
object (HDF5 itself prints nothing), within a time limit, and never a signal.  Random byte corruption may also be
harmless, so there only "no crash, no hang" is required.

    /usr/bin/python3 test_hostile_inputs.py VERIDEM
"""
import random
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
import golden_fixture  # noqa: E402

CASE = "/cases/collision-head-on"
E = CASE + "/expected/e"


def replace(path, name, **create):
    """Replace dataset `name` with h5py's create_dataset(name, **create)."""
    with h5py.File(path, "r+") as f:
        del f[name]
        f.create_dataset(name, **create)


def set_attr(path, obj, name, value):
    with h5py.File(path, "r+") as f:
        if value is None:
            del f[obj].attrs[name]
        else:
            f[obj].attrs[name] = value


def edit(path, action):
    with h5py.File(path, "r+") as f:
        action(f)


def write_bytes(path, data):
    Path(path).write_bytes(data)


def truncate(path, fraction):
    data = Path(path).read_bytes()
    Path(path).write_bytes(data[: int(len(data) * fraction)])


def compound():
    return np.zeros((), dtype=[("a", "f8"), ("b", "i4")])


def external(path, name):
    """Dataset `name` stored in a raw file beside the HDF5 file."""
    raw = Path(path).with_suffix(".raw")
    raw.write_bytes(np.float64(0.8).tobytes())
    with h5py.File(path, "r+") as f:
        del f[name]
        f.create_dataset(name, shape=(1,), dtype="f8", external=[(str(raw), 0, 8)])  # h5py stores a scalar inline


def virtual(path, name):
    with h5py.File(path, "r+") as f:
        f.create_dataset("/source", data=np.arange(3.0))
        layout = h5py.VirtualLayout(shape=(3,), dtype="f8")
        layout[:] = h5py.VirtualSource(f["/source"])
        del f[name]
        f.create_virtual_dataset(name, layout)


# (what, which file, damage(path), substrings the message must hold)
GOLDEN = "golden"
CANDIDATE = "candidate"
CASES = [
    ("golden: not HDF5", GOLDEN, lambda p: write_bytes(p, b"this is not HDF5\n" * 100), ["not an HDF5 file"]),
    ("golden: empty file", GOLDEN, lambda p: write_bytes(p, b""), ["not an HDF5 file"]),
    ("golden: truncated to half", GOLDEN, lambda p: truncate(p, 0.5), ["cannot open", "truncated file"]),
    ("golden: truncated to 5%", GOLDEN, lambda p: truncate(p, 0.05), []),
    ("golden: wrong schema name", GOLDEN, lambda p: set_attr(p, "/", "schema", "veridem-gold"), ["/ attribute schema"]),
    ("golden: schema version 2.0", GOLDEN, lambda p: set_attr(p, "/", "schema_version", np.array([2, 0])),
     ["/ attribute schema_version", "1.x"]),
    ("golden: schema version a string", GOLDEN, lambda p: set_attr(p, "/", "schema_version", "1.0"),
     ["/ attribute schema_version", "string"]),
    ("golden: schema version of 3 numbers", GOLDEN, lambda p: set_attr(p, "/", "schema_version", np.array([1, 0, 0])),
     ["/ attribute schema_version", "3 elements"]),
    ("golden: schema version float", GOLDEN, lambda p: set_attr(p, "/", "schema_version", np.array([1.0, 0.0])),
     ["/ attribute schema_version", "float"]),
    ("golden: no header", GOLDEN, lambda p: set_attr(p, "/", "header", None), ["/ attribute header", "missing"]),
    ("golden: unknown family", GOLDEN, lambda p: set_attr(p, "/", "family", "planets"), ["/ attribute family"]),
    ("golden: header an array of 100 strings", GOLDEN, lambda p: set_attr(p, "/", "header", ["x"] * 100),
     ["/ attribute header", "100 strings"]),
    ("golden: header with a null dataspace", GOLDEN, lambda p: set_attr(p, "/", "header", h5py.Empty("S10")),
     ["/ attribute header", "null"]),
    ("golden: header not UTF-8", GOLDEN, lambda p: set_attr(p, "/", "header", np.bytes_(b"caf\xe9")),
     ["/ attribute header", "UTF-8"]),
    ("golden: kind of another family", GOLDEN, lambda p: set_attr(p, CASE, "kind", "packing"), [CASE + " attribute kind"]),
    ("golden: unlisted flag", GOLDEN, lambda p: set_attr(p, CASE, "flags", "head_on nonsense"),
     [CASE + " attribute flags", "nonsense"]),
    ("golden: no comment", GOLDEN, lambda p: set_attr(p, CASE, "comment", None), [CASE + " attribute comment", "missing"]),
    ("golden: value int64", GOLDEN, lambda p: replace(p, E + "/value", data=np.int64(1)), [E + "/value", "integer"]),
    ("golden: value float32", GOLDEN, lambda p: replace(p, E + "/value", data=np.float32(0.8)), [E + "/value", "32-bit"]),
    ("golden: value a string", GOLDEN, lambda p: replace(p, E + "/value", data="0.8"), [E + "/value", "string"]),
    ("golden: value compound", GOLDEN, lambda p: replace(p, E + "/value", data=compound()), [E + "/value", "compound"]),
    ("golden: value rank 10", GOLDEN, lambda p: replace(p, E + "/value", data=np.zeros((1,) * 10)), [E + "/value", "rank 10"]),
    ("golden: value of 2^40 elements", GOLDEN,
     lambda p: replace(p, E + "/value", shape=(2**40,), chunks=(4096,), dtype="f8"), [E + "/value", "elements"]),
    ("golden: value of 2^20 x 2^20 x 2^20 elements", GOLDEN,
     lambda p: replace(p, E + "/value", shape=(2**20,) * 3, chunks=(16, 16, 16), dtype="f8"), [E + "/value", "elements"]),
    ("golden: value of 2^23 elements never written", GOLDEN,
     lambda p: replace(p, E + "/value", shape=(2**23,), chunks=(4096,), dtype="f8"), [E + "/value", "no data"]),
    ("golden: value with a null dataspace", GOLDEN, lambda p: replace(p, E + "/value", data=h5py.Empty("f8")),
     [E + "/value", "null"]),
    ("golden: value stored externally", GOLDEN, lambda p: external(p, E + "/value"), [E + "/value", "outside the file"]),
    ("golden: value a virtual dataset", GOLDEN, lambda p: virtual(p, E + "/value"), [E + "/value", "outside the file"]),
    ("golden: value NaN", GOLDEN, lambda p: replace(p, E + "/value", data=np.nan), [E + "/value", "not finite"]),
    ("golden: value missing", GOLDEN, lambda p: edit(p, lambda f: f.__delitem__(E + "/value")), [E + "/value", "missing"]),
    ("golden: value a group", GOLDEN, lambda p: edit(p, lambda f: (f.__delitem__(E + "/value"), f.create_group(E + "/value"))),
     [E + "/value", "not a dataset"]),
    ("golden: expansion of the wrong shape", GOLDEN,
     lambda p: replace(p, CASE + "/expected/t_c/value_expansion", data=np.zeros((2, 2))),
     [CASE + "/expected/t_c/value_expansion", "shape"]),
    ("golden: expansion with no terms", GOLDEN,
     lambda p: replace(p, CASE + "/expected/t_c/value_expansion", data=np.zeros((0,))),
     [CASE + "/expected/t_c/value_expansion", "shape"]),
    ("golden: expansion not starting with the value", GOLDEN,
     lambda p: replace(p, CASE + "/expected/t_c/value_expansion", data=np.array([1.0, 0.0])),
     [CASE + "/expected/t_c/value_expansion", "first term"]),
    ("golden: negative tolerance", GOLDEN, lambda p: set_attr(p, E, "tolerance_rel", -1e-3), [E + " attribute tolerance_rel"]),
    ("golden: NaN tolerance", GOLDEN, lambda p: set_attr(p, E, "tolerance_abs", np.nan), [E + " attribute tolerance_abs"]),
    ("golden: tolerance a string", GOLDEN, lambda p: set_attr(p, E, "tolerance_abs", "0.1"),
     [E + " attribute tolerance_abs", "string"]),
    ("golden: tolerance an array", GOLDEN, lambda p: set_attr(p, E, "tolerance_abs", np.zeros(3)),
     [E + " attribute tolerance_abs", "scalar"]),
    ("golden: no tolerance", GOLDEN, lambda p: set_attr(p, E, "tolerance_abs", None), [E + " attribute tolerance_abs", "missing"]),
    ("golden: a line break in a quantity's scheme", GOLDEN,
     lambda p: set_attr(p, E, "scheme", "leapfrog\n7 passed, 0 failed, 0 skipped"), [E + " attribute scheme", "control characters"]),
    ("golden: unknown comparison", GOLDEN, lambda p: set_attr(p, E, "comparison", "sorted"), [E + " attribute comparison"]),
    ("golden: rows-unordered scalar", GOLDEN, lambda p: set_attr(p, E, "comparison", "rows-unordered"), [E, "scalar"]),
    ("golden: case id not UTF-8", GOLDEN, lambda p: edit(p, lambda f: f["cases"].create_group(b"bad\xff\xfeid")),
     ["/cases", "UTF-8"]),
    ("golden: case id with a newline", GOLDEN, lambda p: edit(p, lambda f: f["cases"].create_group("bad\nid")),
     ["/cases", "control characters"]),
    ("golden: case id of 5000 bytes", GOLDEN, lambda p: edit(p, lambda f: f["cases"].create_group("x" * 5000)),
     ["/cases", "bytes"]),
    ("golden: no cases", GOLDEN, lambda p: edit(p, lambda f: (f.__delitem__("cases"), f.create_group("cases"))),
     ["/cases", "no case"]),
    ("golden: cases a dataset", GOLDEN, lambda p: edit(p, lambda f: (f.__delitem__("cases"), f.create_dataset("cases", data=1.0))),
     ["/cases", "not a group"]),
    ("golden: a case that is a dataset", GOLDEN, lambda p: edit(p, lambda f: f.create_dataset("cases/oops", data=1.0)),
     ["/cases/oops", "not a group"]),
    ("golden: an empty case", GOLDEN, lambda p: edit(p, lambda f: f.create_group("cases/empty")), ["/cases/empty"]),
    ("golden: no expected quantity", GOLDEN,
     lambda p: edit(p, lambda f: (f.__delitem__(CASE + "/expected"), f.create_group(CASE + "/expected"))),
     [CASE + "/expected", "no expected"]),
    ("golden: a soft-link loop", GOLDEN, lambda p: edit(p, lambda f: f["cases"].__setitem__("loop", h5py.SoftLink("/cases/loop"))),
     ["/cases/loop", "soft or external link"]),
    ("golden: an external link", GOLDEN,
     lambda p: edit(p, lambda f: f["cases"].__setitem__("far", h5py.ExternalLink("/etc/passwd", "/"))),
     ["/cases/far", "soft or external link"]),
    ("golden: no /flags", GOLDEN, lambda p: edit(p, lambda f: f.__delitem__("flags")), ["/flags"]),
    ("golden: scene a number", GOLDEN, lambda p: replace(p, CASE + "/input/scene", data=1.0),
     [CASE + "/input/scene", "expected a string"]),
    ("golden: scene not UTF-8", GOLDEN, lambda p: replace(p, CASE + "/input/scene", data=np.bytes_(b"\xc3\x28")),
     [CASE + "/input/scene", "UTF-8"]),
    ("golden: particle ids not 0..N-1", GOLDEN,
     lambda p: replace(p, CASE + "/input/particles/all/id", data=np.array([0, 2], dtype=np.int64)),
     [CASE + "/input/particles/all/id"]),
    ("golden: positions of the wrong shape", GOLDEN,
     lambda p: replace(p, CASE + "/input/particles/all/position", data=np.zeros((2, 2))),
     [CASE + "/input/particles/all/position", "shape"]),
    ("golden: box of dimension 2", GOLDEN, lambda p: set_attr(p, CASE + "/input/particles/all/box", "dimension", 2),
     [CASE + "/input/particles/all/box attribute dimension"]),
    ("golden: parameter without units", GOLDEN, lambda p: set_attr(p, CASE + "/input/parameters/k", "units", None),
     [CASE + "/input/parameters/k attribute units"]),
    ("golden: a case id in two files", GOLDEN,
     lambda p: shutil.copy(p, Path(p).with_name("collisions_copy.h5")), ["case id also in"]),

    ("candidate: not HDF5", CANDIDATE, lambda p: write_bytes(p, b"\x89HDF\r\n\x1a\n" + b"\0" * 50), []),
    ("candidate: truncated", CANDIDATE, lambda p: truncate(p, 0.5), ["cannot open", "truncated file"]),
    ("candidate: wrong format name", CANDIDATE, lambda p: set_attr(p, "/", "format", "veridem-golden"), ["/ attribute format"]),
    ("candidate: format version 2.0", CANDIDATE, lambda p: set_attr(p, "/", "format_version", np.array([2, 0])),
     ["/ attribute format_version"]),
    ("candidate: no scheme", CANDIDATE, lambda p: set_attr(p, "/", "scheme", None), ["/ attribute scheme", "missing"]),
    ("candidate: a line break in code", CANDIDATE, lambda p: set_attr(p, "/", "code", "x\n7 passed, 0 failed, 0 skipped"),
     ["/ attribute code", "control characters"]),
    ("candidate: a control character in scheme", CANDIDATE, lambda p: set_attr(p, "/", "scheme", "velocity-verlet-halfstep\r"),
     ["/ attribute scheme", "control characters"]),
    ("candidate: code an integer", CANDIDATE, lambda p: set_attr(p, "/", "code", 7), ["/ attribute code", "integer"]),
    ("candidate: no /cases", CANDIDATE, lambda p: edit(p, lambda f: f.__delitem__("cases")), ["/cases", "missing"]),
    ("candidate: value a string", CANDIDATE, lambda p: replace(p, CASE + "/e", data="0.8"), [CASE + "/e", "string"]),
    ("candidate: value compound", CANDIDATE, lambda p: replace(p, CASE + "/e", data=compound()), [CASE + "/e", "compound"]),
    ("candidate: value rank 10", CANDIDATE, lambda p: replace(p, CASE + "/e", data=np.zeros((1,) * 10)), [CASE + "/e", "rank 10"]),
    ("candidate: value of 2^40 elements", CANDIDATE,
     lambda p: replace(p, CASE + "/e", shape=(2**40,), chunks=(4096,), dtype="f8"), [CASE + "/e", "elements"]),
    ("candidate: value never written", CANDIDATE,
     lambda p: replace(p, CASE + "/e", shape=(1000,), chunks=(100,), dtype="f8"), [CASE + "/e", "no data"]),
    ("candidate: a case that is a dataset", CANDIDATE, lambda p: edit(p, lambda f: f.create_dataset("cases/oops", data=1.0)),
     ["/cases/oops", "not a group"]),
    ("candidate: quantity name not UTF-8", CANDIDATE,
     lambda p: edit(p, lambda f: f[CASE].create_dataset(b"e\xff", data=1.0)), [CASE, "UTF-8"]),
    ("candidate: quantity a group", CANDIDATE, lambda p: edit(p, lambda f: f.create_group(CASE + "/nested")),
     [CASE + "/nested", "not a dataset"]),
]

# Damage that is a judgement, not a malformed file: (what, damage, exit status).
JUDGED = [
    ("candidate: integer contact pairs", lambda p: replace(p, "/cases/packing-three/contact_pairs",
                                                           data=np.array([[1, 2], [0, 2], [0, 1]], dtype=np.int64)), 0),
    ("candidate: NaN", lambda p: replace(p, CASE + "/e", data=np.nan), 1),
    ("candidate: an empty case of an unknown id", lambda p: edit(p, lambda f: f.create_group("cases/typo")), 1),
]


def run(veridem, work):
    result = subprocess.run([veridem, "check", str(work / "candidate.h5"), "--golden", str(work / "golden")],
                            capture_output=True, text=True, errors="replace", timeout=60)
    return result.returncode, result.stdout, result.stderr


def fresh(root, name):
    """A copy of the pristine fixture in root/pristine."""
    work = Path(tempfile.mkdtemp(dir=root, prefix=name.split(":")[0] + "-"))
    shutil.copytree(root / "pristine", work, dirs_exist_ok=True)
    return work


def main():
    veridem = sys.argv[1]
    failures = []
    with tempfile.TemporaryDirectory() as root:
        root = Path(root)
        golden_fixture.write_golden(root / "pristine" / "golden")
        golden_fixture.write_candidate(root / "pristine" / "candidate.h5")
        for what, target, damage, needles in CASES:
            work = fresh(root, what)
            path = work / "golden" / "collisions.h5" if target == GOLDEN else work / "candidate.h5"
            damage(str(path))
            status, _, stderr = run(veridem, work)
            message = stderr.strip()
            missing = [n for n in [path.name] + needles if n not in message]
            if status != 2 or missing or len(message.splitlines()) != 1:  # one line: HDF5 printed nothing
                failures.append(f"{what}: exit {status}, message {message!r} (lacks {missing})")
            else:
                print(f"ok   {what}: {message}")
        for what, damage, expected in JUDGED:
            work = fresh(root, what)
            damage(str(work / "candidate.h5"))
            status, stdout, stderr = run(veridem, work)
            if status != expected:
                failures.append(f"{what}: exit {status}, expected {expected}: {stderr.strip()} {stdout[-300:]}")
            else:
                print(f"ok   {what}: exit {status}")
        # Random corruption: anything but a signal or a hang is acceptable.
        rng = random.Random(20261216)
        for trial in range(40):
            work = fresh(root, "corrupt")
            path = work / ("golden/collisions.h5" if trial % 2 else "candidate.h5")
            data = bytearray(path.read_bytes())
            for _ in range(rng.choice([1, 4, 32])):
                data[rng.randrange(len(data))] = rng.randrange(256)
            path.write_bytes(bytes(data))
            status, _, stderr = run(veridem, work)
            if status not in (0, 1, 2):
                failures.append(f"corruption trial {trial} of {path.name}: exit {status} {stderr.strip()}")
        print("ok   40 randomly corrupted files: no crash")
    for failure in failures:
        print("FAIL", failure)
    print(f"{len(CASES) + len(JUDGED) + 1 - len(failures)} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
