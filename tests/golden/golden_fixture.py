"""A small synthetic golden file and a candidate that passes against it
(schema veridem-golden 1.0, docs/golden-format.md), for the C++ checker's
tests until the real golden files exist.

    /usr/bin/python3 golden_fixture.py DIR   writes DIR/golden/{collisions,packings}.h5 and DIR/candidate.h5
"""
import sys
from pathlib import Path

import h5py
import numpy as np

SCENE = """# synthetic case: two spheres approaching head-on
[particles]
count = 2
"""

# quantity -> (value, scheme, comparison, tolerance_abs, tolerance_rel)
COLLISION = {
    "e": (0.8, "any", "elementwise", 0.0, 1e-3),
    "t_c": (1.25e-4, "any", "elementwise", 1e-9, 0.0),
    "max_overlap": (3.5e-6, "any", "elementwise", 0.0, 1e-3),
    "position": (np.arange(18, dtype=float).reshape(3, 2, 3) * 1e-3, "velocity-verlet-halfstep", "elementwise", 1e-12, 0.0),
}
PACKING = {
    "contact_pairs": (np.array([[0.0, 1.0], [0.0, 2.0], [1.0, 2.0]]), "any", "rows-unordered", 0.0, 0.0),
    "stress": (np.array([[3.0, 0.1, 0.0], [0.1, 2.5, 0.0], [0.0, 0.0, 2.0]]) * 1e3, "any", "elementwise", 1e-6, 1e-9),
    "pressure": (2.5e3, "any", "elementwise", 1e-6, 1e-9),
}


def write_particles(group, n):
    rng = np.random.default_rng(7)
    all_ = group.create_group("particles/all")
    box = all_.create_group("box")
    box.attrs["dimension"] = np.int32(3)
    box.attrs["boundary"] = "periodic periodic periodic"
    box["edges"] = np.array([1e-2, 1e-2, 1e-2])
    all_["id"] = np.arange(n, dtype=np.int64)
    all_["position"] = rng.uniform(0, 1e-2, (n, 3))
    all_["velocity"] = rng.uniform(-1, 1, (n, 3))
    all_["radius"] = np.full(n, 1e-3)
    all_["mass"] = np.full(n, 1e-6)


def write_case(cases, case_id, kind, flags, quantities, n):
    case = cases.create_group(case_id)
    case.attrs["comment"] = f"synthetic {kind} case"
    case.attrs["flags"] = flags
    case.attrs["kind"] = kind
    inp = case.create_group("input")
    inp["scene"] = SCENE
    k = inp.create_dataset("parameters/k", data=1e5)
    k.attrs["units"] = "N/m"
    k.attrs["decimal"] = "1e5"
    inp["parameters/contact_end"] = "overlap"
    write_particles(inp, n)
    for name, (value, scheme, comparison, tol_abs, tol_rel) in quantities.items():
        q = case.create_group(f"expected/{name}")
        q["value"] = np.asarray(value, dtype=float)
        q.attrs.update({"units": "1", "convention": "docs/golden-format.md", "oracle": "synthetic", "scheme": scheme,
                        "comparison": comparison, "horizon": "stepwise", "tolerance_abs": float(tol_abs),
                        "tolerance_rel": float(tol_rel), "tolerance_reason": "synthetic", "precision": "double"})
    # t_c carries an exact expansion: value + a term below its last bit.
    if "t_c" in quantities:
        value = quantities["t_c"][0]
        case["expected/t_c/value_expansion"] = np.array([value, value * 2.0**-60])


def write_golden_file(path, family, case_id, kind, flag, quantities, n):
    with h5py.File(path, "w") as f:
        f.attrs["schema"] = "veridem-golden"
        f.attrs["schema_version"] = np.array([1, 0], dtype=np.int64)
        f.attrs["family"] = family
        f.attrs["header"] = "Synthetic golden file for the C++ checker's tests.\nNot physics."
        f.attrs["generator"] = "tests/golden/golden_fixture.py"
        conventions = f.create_group("conventions")
        conventions.attrs["units"] = "SI throughout: m, kg, s, N, Pa, J"
        flags = f.create_group("flags")
        flags.attrs[flag] = f"synthetic {kind} cases"
        write_case(f.create_group("cases"), case_id, kind, flag, quantities, n)


def write_golden(directory):
    """DIR/collisions.h5 (case collision-head-on) and DIR/packings.h5 (case packing-three)."""
    directory.mkdir(parents=True, exist_ok=True)
    write_golden_file(directory / "collisions.h5", "collisions", "collision-head-on", "collision", "head_on", COLLISION, 2)
    write_golden_file(directory / "packings.h5", "packings", "packing-three", "packing", "dense", PACKING, 3)


def write_candidate(path, scheme="velocity-verlet-halfstep"):
    """The golden values themselves (contact rows reversed: order must not matter)."""
    with h5py.File(path, "w") as f:
        f.attrs["format"] = "veridem-candidate"
        f.attrs["format_version"] = np.array([1, 0], dtype=np.int64)
        f.attrs["code"] = "synthetic 1.0"
        f.attrs["scheme"] = scheme
        for case_id, quantities in (("collision-head-on", COLLISION), ("packing-three", PACKING)):
            for name, (value, *_rest) in quantities.items():
                value = np.asarray(value, dtype=float)
                f[f"cases/{case_id}/{name}"] = value[::-1] if name == "contact_pairs" else value


if __name__ == "__main__":
    out = Path(sys.argv[1])
    write_golden(out / "golden")
    write_candidate(out / "candidate.h5")
