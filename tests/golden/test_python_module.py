"""Tests of golden/python/veridem_golden.py against docs/golden-format.md.

Small synthetic golden and candidate files are built with h5py in a temporary directory. When real
golden files exist in golden/v1, they are all loaded, and a candidate made of their own values must
pass everything while one perturbed by 10x its tolerance must fail. Given the veridem binary, the
module's JSON and exit status must equal `veridem check`'s on the same files.

Run by ctest as: /usr/bin/python3 test_python_module.py [VERIDEM_BINARY]
"""
import json
import random
import subprocess
import sys
import tempfile
import unittest
from fractions import Fraction
from pathlib import Path

import h5py
import numpy as np

REPOSITORY = Path(__file__).resolve().parents[2]
MODULE = REPOSITORY / "golden" / "python" / "veridem_golden.py"
REAL_GOLDEN = REPOSITORY / "golden" / "v1"
VERIDEM = sys.argv[1] if __name__ == "__main__" and len(sys.argv) > 1 else None
sys.path.insert(0, str(MODULE.parent))
import veridem_golden as vg  # noqa: E402

VV = "velocity-verlet-halfstep"
FLAGS = {"collision": "a head-on collision of two spheres", "force_end": "the force-end contact law"}
CONVENTIONS = {"units": "SI throughout", "ids": "particles are numbered 0 ... N-1"}
THIRD_50_DIGITS = Fraction(int("3" * 50), 10 ** 50)


def expansion_of(exact, terms):
    """t1 = fl(x), t_{k+1} = fl(x - t1 - ... - tk) (docs/output-format.md, "Exact values")."""
    result, rest = [], exact
    for _ in range(terms):
        result.append(float(rest))
        rest -= Fraction(result[-1])
    return result


def quantity(value, **attributes):
    defaults = dict(units="1", convention="none", oracle="by hand", scheme="any", comparison="elementwise",
                    horizon="stepwise", tolerance_abs=0.0, tolerance_rel=1e-12, tolerance_reason="test",
                    precision="double")
    return {"value": np.asarray(value, dtype=np.float64), **defaults, **attributes}


def write_golden(path, family, cases):
    """A golden file per docs/golden-format.md; cases is {id: {"kind", "flags", expected: {name: quantity}}}."""
    with h5py.File(path, "w") as f:
        f.attrs["schema"] = "veridem-golden"
        f.attrs["schema_version"] = np.array([1, 0], dtype=np.int64)
        f.attrs["family"] = family
        f.attrs["header"] = "synthetic golden file for the tests"
        f.attrs["generator"] = "test_python_module.py"
        for name, text in CONVENTIONS.items():
            f.require_group("conventions").attrs[name] = text
        for name, text in FLAGS.items():
            f.require_group("flags").attrs[name] = text
        for case_id, case in cases.items():
            group = f.create_group(f"cases/{case_id}")
            group.attrs["comment"] = f"case {case_id}"
            group.attrs["flags"] = case.get("flags", "")
            group.attrs["kind"] = case["kind"]
            write_inputs(group.create_group("input"))
            for name, attributes in case["expected"].items():
                write_expected(group.create_group(f"expected/{name}"), dict(attributes))


def write_inputs(group):
    group["scene"] = "seed = 1\n"
    group["parameters/k"] = 1e8
    group["parameters/k"].attrs["units"] = "N/m"
    group["parameters/k"].attrs["decimal"] = "1e8"
    group["parameters/dt"] = 0.1
    group["parameters/dt"].attrs["units"] = "s"
    group["parameters/dt"].attrs["decimal"] = "0.1"
    group["parameters/contact_end"] = "force"
    particles = group.create_group("particles/all")
    particles["box/edges"] = np.array([1.0, 1.0, 1.0])
    particles["box"].attrs["dimension"] = 3
    particles["box"].attrs["boundary"] = "periodic periodic periodic"
    particles["id"] = np.arange(2, dtype=np.int64)
    particles["position"] = np.array([[0.2, 0.5, 0.5], [0.8, 0.5, 0.5]])
    particles["velocity"] = np.array([[1.0, 0, 0], [-1.0, 0, 0]])
    particles["radius"] = np.array([0.3, 0.3])
    particles["mass"] = np.array([2.0, 2.0])


def write_expected(group, attributes):
    group["value"] = attributes.pop("value")
    expansion = attributes.pop("expansion", None)
    if expansion is not None:
        group["value_expansion"] = np.asarray(expansion, dtype=np.float64)
    for name, value in attributes.items():
        group.attrs[name] = value


def standard_cases():
    """Two collision cases and one packing case, covering schemes, shapes and rows-unordered pairs."""
    third = expansion_of(THIRD_50_DIGITS, 4)
    collisions = {
        "collision-a": {"kind": "collision", "flags": "collision", "expected": {
            "e": quantity(0.8, tolerance_abs=0.25, tolerance_rel=0.5),
            "t_c": quantity(third[0], expansion=third, units="s"),
            "position": quantity(np.arange(12.0).reshape(2, 2, 3), scheme=VV, tolerance_abs=1e-9)}},
        "collision-b": {"kind": "collision", "flags": "collision force_end", "expected": {
            "e": quantity(-2.0, tolerance_rel=0.125),
            "max_overlap": quantity([1.0, 2.0, 3.0], tolerance_abs=0.1, tolerance_rel=0.1)}},
    }
    packings = {
        "packing-1": {"kind": "packing", "expected": {
            "contact_pairs": quantity([[0, 1], [0, 2], [1, 2]], comparison="rows-unordered", tolerance_rel=0.0),
            "stress": quantity(np.eye(3), tolerance_abs=0.0)}},
    }
    return {"collisions": collisions, "packings": packings}


def golden_values(golden):
    return {case.id: {name: expected.value for name, expected in case.expected.items()} for case in golden}


class GoldenFixture(unittest.TestCase):
    """A temporary golden directory with the standard cases; candidate(...) writes a candidate there."""

    def setUp(self):
        self.temporary = tempfile.TemporaryDirectory()
        self.directory = Path(self.temporary.name)
        self.golden_dir = self.directory / "golden"
        self.golden_dir.mkdir()
        self.write_standard_golden()
        self.golden = vg.load(self.golden_dir)

    def write_standard_golden(self):
        for family, cases in standard_cases().items():
            write_golden(self.golden_dir / f"{family}.h5", family, cases)

    def tearDown(self):
        self.temporary.cleanup()

    def candidate(self, values, scheme=VV, name="candidate.h5"):
        path = self.directory / name
        vg.write_candidate(path, "test code 1.0", scheme, values)
        return path

    def check(self, values, scheme=VV):
        return vg.check(self.candidate(values, scheme), self.golden)

    def all_values(self):
        return golden_values(self.golden)


class Loading(GoldenFixture):
    def test_cases_flags_and_conventions(self):
        self.assertEqual(list(self.golden.cases), ["collision-a", "collision-b", "packing-1"])
        self.assertEqual(self.golden.flags, FLAGS)
        self.assertEqual(self.golden.conventions, CONVENTIONS)
        self.assertEqual([f.family for f in self.golden.files], ["collisions", "packings"])
        case = self.golden["collision-b"]
        self.assertEqual((case.family, case.kind, case.comment), ("collisions", "collision", "case collision-b"))
        self.assertEqual(case.flags, ("collision", "force_end"))

    def test_with_flag_and_kind(self):
        self.assertEqual([c.id for c in self.golden.with_flag("collision")], ["collision-a", "collision-b"])
        self.assertEqual([c.id for c in self.golden.with_flag("force_end")], ["collision-b"])
        self.assertEqual([c.id for c in self.golden.of_kind("packing")], ["packing-1"])
        self.assertEqual([c.id for c in self.golden.of_family("collisions")], ["collision-a", "collision-b"])

    def test_inputs(self):
        inputs = self.golden["collision-a"].inputs
        self.assertEqual(inputs.scene, "seed = 1\n")
        dt = inputs.parameters["dt"]
        self.assertEqual((dt.value, dt.units, dt.decimal), (0.1, "s", "0.1"))
        self.assertEqual(dt.exact(), Fraction(1, 10))
        self.assertNotEqual(Fraction(dt.value), Fraction(1, 10))
        self.assertEqual(inputs.parameters["contact_end"].value, "force")
        particles = inputs.particles
        self.assertEqual(particles.count, 2)
        self.assertEqual(particles.position.shape, (2, 3))
        np.testing.assert_array_equal(particles.box_edges, [1, 1, 1])
        self.assertEqual(particles.boundary, "periodic periodic periodic")

    def test_expected_attributes(self):
        e = self.golden["collision-a"].expected["e"]
        self.assertEqual(e.value.shape, ())
        self.assertEqual((e.tolerance_abs, e.tolerance_rel, e.scheme), (0.25, 0.5, "any"))
        self.assertEqual(e.attributes["oracle"], "by hand")
        self.assertEqual(e.allowed(), 0.25 + 0.5 * 0.8)
        self.assertEqual(self.golden["collision-b"].expected["e"].allowed(), 0.25)  # 0.125 |-2|

    def test_exact_sums_the_expansion_beyond_double(self):
        t_c = self.golden["collision-a"].expected["t_c"]
        exact = t_c.exact()
        self.assertIsInstance(exact, Fraction)
        self.assertEqual(exact, sum(Fraction(t) for t in expansion_of(THIRD_50_DIGITS, 4)))
        self.assertLess(abs(exact - THIRD_50_DIGITS), Fraction(1, 10 ** 60))
        self.assertGreater(abs(Fraction(float(t_c.value)) - THIRD_50_DIGITS), Fraction(1, 10 ** 20))

    def test_exact_without_expansion_is_the_double(self):
        stress = self.golden["packing-1"].expected["stress"].exact()
        self.assertEqual(stress.shape, (3, 3))
        self.assertEqual(stress[0, 0], Fraction(1))
        self.assertEqual(self.golden["collision-a"].expected["e"].exact(), Fraction(0.8))


class Judging(GoldenFixture):
    def test_golden_values_pass(self):
        report = self.check(self.all_values())
        self.assertEqual((report.passed, report.failed, report.skipped_count), (7, 0, 0))
        self.assertEqual(report.exit_status, 0)

    def test_tolerance_boundary_absolute_plus_relative(self):
        # allowed = 0.25 + 0.5 * 0.8 = 0.65; 0.8 + 0.65 = 1.45 (all sums rounded as the checker does)
        allowed = 0.25 + 0.5 * abs(0.8)
        edge = 0.8 + allowed
        while abs(edge - 0.8) > allowed:
            edge = np.nextafter(edge, 0.0)
        self.assertTrue(vg.judge("c", self.golden["collision-a"].expected["e"], edge).passed)
        self.assertFalse(vg.judge("c", self.golden["collision-a"].expected["e"], np.nextafter(edge, 2.0)).passed)

    def test_tolerance_boundary_relative_to_a_negative_golden(self):
        e = self.golden["collision-b"].expected["e"]  # -2, tolerance_rel 0.125: allowed 0.25, exact in binary
        self.assertTrue(vg.judge("c", e, -2.25).passed)
        self.assertTrue(vg.judge("c", e, -1.75).passed)
        row = vg.judge("c", e, np.nextafter(-2.25, -3.0))
        self.assertFalse(row.passed)
        self.assertEqual((row.index, row.golden, row.allowed), ([], -2.0, 0.25))

    def test_worst_element_is_the_largest_error_over_allowed(self):
        max_overlap = self.golden["collision-b"].expected["max_overlap"]  # allowed 0.2, 0.3, 0.4
        row = vg.judge("c", max_overlap, [1.15, 2.0, 3.3])  # ratios 0.75, 0, 0.75-: first is worst
        self.assertTrue(row.passed)
        self.assertEqual(row.index, [0])
        row = vg.judge("c", max_overlap, [1.1, 2.29, 3.35])  # ratios 0.5, 0.97, 0.875
        self.assertEqual((row.index, row.candidate, row.golden, row.message), ([1], 2.29, 2.0, ""))
        row = vg.judge("c", max_overlap, [1.3, 2.0, 3.5])  # ratios 1.5, 0, 1.25
        self.assertEqual((row.passed, row.index, row.message), (False, [0], "2 of 3 elements outside the tolerance"))

    def test_error_with_nothing_allowed_is_infinitely_bad(self):
        stress = self.golden["packing-1"].expected["stress"]  # tolerance 0 + 1e-12 |g|: off-diagonal allowed 0
        candidate = np.eye(3)
        candidate[0, 0] = 1 + 5e-13
        candidate[2, 1] = 1e-300
        row = vg.judge("p", stress, candidate)
        self.assertFalse(row.passed)
        self.assertEqual((row.index, row.allowed), ([2, 1], 0.0))

    def test_shape_mismatch_fails_naming_both_shapes(self):
        row = vg.judge("c", self.golden["collision-b"].expected["max_overlap"], [1.0, 2.0])
        self.assertFalse(row.passed)
        self.assertEqual(row.message, "shape (2,) differs from the golden shape (3,)")
        self.assertIsNone(row.candidate)
        self.assertIsNone(row.error)

    def test_scalar_accepts_shape_one(self):
        self.assertTrue(vg.judge("c", self.golden["collision-a"].expected["e"], [0.8]).passed)
        self.assertFalse(vg.judge("c", self.golden["collision-a"].expected["e"], [0.8, 0.8]).passed)

    def test_nan_never_passes(self):
        max_overlap = self.golden["collision-b"].expected["max_overlap"]
        row = vg.judge("c", max_overlap, [1.0, np.nan, 3.0])
        self.assertFalse(row.passed)
        self.assertEqual((row.index, row.message), ([1], "candidate is nan at index [1]"))
        self.assertIsNone(row.candidate)
        self.assertFalse(vg.judge("c", max_overlap, [1.0, np.inf, 3.0]).passed)

    def test_rows_unordered_sorts_rows_first(self):
        pairs = self.golden["packing-1"].expected["contact_pairs"]
        self.assertTrue(vg.judge("p", pairs, [[1, 2], [0, 1], [0, 2]]).passed)
        row = vg.judge("p", pairs, [[1, 2], [0, 1], [0, 3]])
        self.assertFalse(row.passed)
        self.assertEqual((row.index, row.candidate, row.golden), ([1, 1], 3.0, 2.0))  # in lexicographic order
        self.assertFalse(vg.judge("p", pairs, [[2, 1], [0, 1], [0, 2]]).passed)  # rows, not their elements

    def test_no_elements_pass(self):
        no_pairs = vg.Expected(**{**vars(self.golden["packing-1"].expected["contact_pairs"]),
                                  "value": np.zeros((0, 2))})
        row = vg.judge("p", no_pairs, np.zeros((0, 2)))
        self.assertEqual((row.passed, row.index), (True, None))
        self.assertFalse(vg.judge("p", no_pairs, np.zeros((1, 2))).passed)

    def test_integer_candidate_datasets_are_read_as_float64(self):
        path = self.candidate({})
        with h5py.File(path, "a") as f:
            f["cases/packing-1/contact_pairs"] = np.array([[0, 2], [1, 2], [0, 1]], dtype=np.int64)
        report = vg.check(path, self.golden)
        self.assertEqual([(row.quantity, row.passed) for row in report.rows], [("contact_pairs", True)])

    def test_elementwise_does_not_sort(self):
        max_overlap = self.golden["collision-b"].expected["max_overlap"]
        self.assertFalse(vg.judge("c", max_overlap, [3.0, 2.0, 1.0]).passed)

    def test_another_scheme_skips_its_quantities(self):
        report = self.check(self.all_values(), scheme="leapfrog")
        self.assertEqual([(s.case, s.quantity) for s in report.skipped], [("collision-a", "position")])
        self.assertEqual(report.skipped[0].reason, f"scheme {VV}; the candidate's is leapfrog (its value is not judged)")
        self.assertEqual((report.passed, report.failed), (6, 0))
        self.assertEqual(report.exit_status, 0)

    def test_unknown_case_and_quantity_fail(self):
        values = self.all_values()
        values["collision-z"] = {"e": 0.8}
        values["collision-a"]["e_typo"] = 0.8
        report = self.check(values)
        self.assertEqual([(u.case, u.quantity) for u in report.unknown],
                         [("collision-a", "e_typo"), ("collision-z", "e")])
        self.assertEqual(report.unknown[1].reason, "no such case in the golden files")
        self.assertEqual((report.passed, report.failed), (7, 2))
        self.assertEqual(report.exit_status, 1)

    def test_a_quantity_other_cases_of_its_kind_judge_is_skipped_not_unknown(self):
        """A collision case leaves e out where its bound exceeds 0.5 (docs/golden-format.md): writing it is no failure."""
        values = self.all_values()
        values["collision-b"]["t_c"] = 1.0  # collision-a judges t_c
        values["collision-b"]["stress"] = np.eye(3)  # no collision case does
        report = self.check(values)
        self.assertEqual([(s.case, s.quantity, s.reason) for s in report.skipped],
                         [("collision-b", "t_c", "not judged in this case (other collision cases judge it)")])
        self.assertEqual([(u.case, u.quantity, u.reason) for u in report.unknown],
                         [("collision-b", "stress", "no such quantity in the collision cases")])
        self.assertEqual(report.exit_status, 1)

    def test_partial_candidate_lists_what_it_skipped(self):
        report = self.check({"collision-b": {"e": -2.0}})
        self.assertEqual([(s.case, s.quantity, s.reason) for s in report.skipped], [
            ("collision-a", None, "not in the candidate"),
            ("collision-b", "max_overlap", "not in the candidate"),
            ("packing-1", None, "not in the candidate")])
        self.assertEqual((report.passed, report.failed, report.skipped_count), (1, 0, 3))
        self.assertEqual(report.exit_status, 0)

    def test_nothing_compared_is_a_failure(self):
        report = self.check({})
        self.assertEqual((report.passed, report.failed), (0, 0))
        self.assertEqual(report.exit_status, 1)

    def test_candidate_round_trip(self):
        path = self.candidate({"collision-a": {"e": 0.8, "position": np.zeros((2, 2, 3))}})
        candidate = vg.read_candidate(path)
        self.assertEqual((candidate.code, candidate.scheme), ("test code 1.0", VV))
        self.assertEqual(candidate.values["collision-a"]["position"].dtype, np.float64)
        with h5py.File(path) as f:
            self.assertEqual(f.attrs["format"], "veridem-candidate")
            self.assertEqual(list(f.attrs["format_version"]), [1, 0])


class Malformed(GoldenFixture):
    """Each defect raises GoldenFormatError naming the file and the object."""

    def assert_malformed(self, edit, obj, problem=""):
        path = self.golden_dir / "collisions.h5"
        with h5py.File(path, "a") as f:
            edit(f)
        with self.assertRaises(vg.GoldenFormatError) as caught:
            vg.load(self.golden_dir)
        self.assertEqual((caught.exception.file, caught.exception.object), (str(path), obj))
        self.assertIn(problem, caught.exception.problem)
        self.assertIn(str(path), str(caught.exception))

    def test_wrong_schema(self):
        self.assert_malformed(lambda f: f.attrs.__setitem__("schema", "other"), "/", "schema")

    def test_unsupported_version(self):
        self.assert_malformed(lambda f: f.attrs.__setitem__("schema_version", np.array([2, 0])), "/", "2.0")

    def test_version_of_the_wrong_type(self):
        self.assert_malformed(lambda f: f.attrs.__setitem__("schema_version", "1.0"), "/", "int64[2]")

    def test_missing_tolerance(self):
        self.assert_malformed(lambda f: f["cases/collision-a/expected/e"].attrs.__delitem__("tolerance_abs"),
                              "/cases/collision-a/expected/e", "tolerance_abs")

    def test_a_control_character_in_a_golden_scheme(self):
        """A golden quantity's scheme is printed in a skip line: a line break could forge a line of the report."""
        self.assert_malformed(lambda f: f["cases/collision-a/expected/e"].attrs.__setitem__("scheme", "leapfrog\n7 passed"),
                              "/cases/collision-a/expected/e", "attribute 'scheme' holds control characters")

    def test_tolerance_in_single_precision(self):
        self.assert_malformed(
            lambda f: f["cases/collision-a/expected/e"].attrs.__setitem__("tolerance_rel", np.float32(0.5)),
            "/cases/collision-a/expected/e", "float64")

    def test_tolerance_of_the_wrong_type(self):
        self.assert_malformed(lambda f: f["cases/collision-a/expected/e"].attrs.__setitem__("tolerance_rel", "0.1"),
                              "/cases/collision-a/expected/e", "tolerance_rel")

    def test_negative_tolerance(self):
        self.assert_malformed(lambda f: f["cases/collision-a/expected/e"].attrs.__setitem__("tolerance_rel", -1.0),
                              "/cases/collision-a/expected/e", ">= 0")

    def test_unknown_comparison(self):
        self.assert_malformed(lambda f: f["cases/collision-b/expected/e"].attrs.__setitem__("comparison", "sorted"),
                              "/cases/collision-b/expected/e", "comparison")

    def test_nan_value(self):
        def edit(f):
            f["cases/collision-b/expected/max_overlap/value"][1] = np.nan
        self.assert_malformed(edit, "/cases/collision-b/expected/max_overlap/value", "NaN")

    def test_rows_unordered_scalar(self):
        self.assert_malformed(lambda f: f["cases/collision-b/expected/e"].attrs.__setitem__("comparison", "rows-unordered"),
                              "/cases/collision-b/expected/e", "scalar")

    def test_case_without_expected_quantities(self):
        def edit(f):
            for name in list(f["cases/collision-b/expected"]):
                del f["cases/collision-b/expected"][name]
        self.assert_malformed(edit, "/cases/collision-b/expected", "no expected quantity")

    def test_file_without_cases(self):
        def edit(f):
            for name in list(f["cases"]):
                del f["cases"][name]
        self.assert_malformed(edit, "/cases", "no case")

    def test_boundary_of_two_axes(self):
        self.assert_malformed(
            lambda f: f["cases/collision-a/input/particles/all/box"].attrs.__setitem__("boundary", "periodic periodic"),
            "/cases/collision-a/input/particles/all/box", "boundary")

    def test_missing_value(self):
        self.assert_malformed(lambda f: f["cases/collision-b/expected/e"].__delitem__("value"),
                              "/cases/collision-b/expected/e/value", "missing")

    def test_position_of_the_wrong_shape(self):
        def edit(f):
            del f["cases/collision-a/input/particles/all/position"]
            f["cases/collision-a/input/particles/all/position"] = np.zeros((2, 2))
        self.assert_malformed(edit, "/cases/collision-a/input/particles/all/position", "shape")

    def test_integer_value(self):
        def edit(f):
            del f["cases/collision-b/expected/e/value"]
            f["cases/collision-b/expected/e/value"] = 2
        self.assert_malformed(edit, "/cases/collision-b/expected/e/value", "float64")

    def test_flag_not_in_the_dictionary(self):
        self.assert_malformed(lambda f: f["cases/collision-b"].attrs.__setitem__("flags", "collision typo"),
                              "/cases/collision-b", "typo")

    def test_kind_of_another_family(self):
        self.assert_malformed(lambda f: f["cases/collision-b"].attrs.__setitem__("kind", "packing"),
                              "/cases/collision-b", "kind")

    def test_expansion_that_does_not_start_with_the_value(self):
        def edit(f):
            f["cases/collision-a/expected/t_c/value_expansion"][0] = 0.5
        self.assert_malformed(edit, "/cases/collision-a/expected/t_c/value_expansion", "first term")

    def test_expansion_of_the_wrong_shape(self):
        def edit(f):
            del f["cases/collision-a/expected/t_c/value_expansion"]
            f["cases/collision-a/expected/t_c/value_expansion"] = np.zeros((2, 2))
        self.assert_malformed(edit, "/cases/collision-a/expected/t_c/value_expansion", "shape")

    def test_missing_scene(self):
        self.assert_malformed(lambda f: f["cases/collision-a/input"].__delitem__("scene"),
                              "/cases/collision-a/input/scene", "missing")

    def test_parameter_without_decimal(self):
        self.assert_malformed(lambda f: f["cases/collision-a/input/parameters/k"].attrs.__delitem__("decimal"),
                              "/cases/collision-a/input/parameters/k", "decimal")

    def test_not_an_hdf5_file(self):
        path = self.golden_dir / "broken.h5"
        path.write_text("not HDF5")
        with self.assertRaises(vg.GoldenFormatError) as caught:
            vg.load(self.golden_dir)
        self.assertEqual(caught.exception.file, str(path))

    def test_a_control_character_in_the_candidates_code_or_scheme(self):
        """code and scheme are printed in the report's first line: a line break could forge a line of it."""
        for name, text in (("code", "x\n7 passed, 0 failed, 0 skipped"), ("scheme", "leapfrog\r")):
            with self.subTest(attribute=name):
                path = self.candidate(self.all_values())
                with h5py.File(path, "a") as f:
                    f.attrs[name] = text
                with self.assertRaises(vg.GoldenFormatError) as caught:
                    vg.check(path, self.golden)
                self.assertEqual(caught.exception.object, "/")
                self.assertIn(f"attribute {name!r} holds control characters", caught.exception.problem)

    def test_duplicate_case_id(self):
        write_golden(self.golden_dir / "more.h5", "collisions", {"collision-a": standard_cases()["collisions"]["collision-a"]})
        with self.assertRaises(vg.GoldenFormatError) as caught:
            vg.load(self.golden_dir)
        self.assertEqual(caught.exception.object, "/cases/collision-a")

    def replace_value(self, **create):
        def edit(f):
            del f["cases/collision-b/expected/e/value"]
            f["cases/collision-b/expected/e"].create_dataset("value", **create)
        return edit

    def test_hostile_shapes_and_storage(self):
        value = "/cases/collision-b/expected/e/value"
        raw = self.directory / "outside.raw"
        raw.write_bytes(np.float64(-2.0).tobytes())
        for create, problem in [
                (dict(data=h5py.Empty("f8")), "null dataspace"),
                (dict(data=np.zeros((1,) * 9)), "rank 9"),
                (dict(shape=(2 ** 40,), chunks=(4096,), dtype="f8"), "elements"),
                (dict(shape=(1000,), chunks=(100,), dtype="f8"), "never written"),
                (dict(shape=(1,), dtype="f8", external=[(str(raw), 0, 8)]), "outside the file")]:
            with self.subTest(problem):
                self.write_standard_golden()
                self.assert_malformed(self.replace_value(**create), value, problem)

    def test_hostile_names_and_links(self):
        for edit, obj, problem in [
                (lambda f: f["cases"].create_group(b"bad\xff"), "/cases", "UTF-8"),
                (lambda f: f["cases"].create_group("bad\nid"), "/cases", "control characters"),
                (lambda f: f["cases"].__setitem__("loop", h5py.SoftLink("/cases/loop")), "/cases/loop", "link"),
                (lambda f: f["cases"].__setitem__("far", h5py.ExternalLink("/etc/passwd", "/")), "/cases/far", "link"),
                (lambda f: f["cases/collision-a/input"].__setitem__("scene", np.bytes_(b"\xc3\x28")),
                 "/cases/collision-a/input/scene", "UTF-8")]:
            with self.subTest(problem):
                self.write_standard_golden()
                if obj.endswith("scene"):
                    with h5py.File(self.golden_dir / "collisions.h5", "a") as f:
                        del f[obj]
                self.assert_malformed(edit, obj, problem)

    def test_candidate_of_another_format(self):
        path = self.candidate({"collision-a": {"e": 0.8}})
        with h5py.File(path, "a") as f:
            f.attrs["format"] = "veridem-golden"
        with self.assertRaises(vg.GoldenFormatError) as caught:
            vg.check(path, self.golden)
        self.assertEqual((caught.exception.file, caught.exception.object), (str(path), "/"))

    def test_candidate_quantity_of_strings(self):
        path = self.candidate({"collision-a": {}})
        with h5py.File(path, "a") as f:
            f["cases/collision-a/e"] = "0.8"
        with self.assertRaises(vg.GoldenFormatError) as caught:
            vg.check(path, self.golden)
        self.assertEqual(caught.exception.object, "/cases/collision-a/e")


class CommandLine(GoldenFixture):
    def run_module(self, *arguments):
        return subprocess.run(["/usr/bin/python3", str(MODULE), *map(str, arguments)], capture_output=True, text=True)

    def test_all_pass_exits_0_with_a_table(self):
        result = self.run_module("check", self.candidate(self.all_values()), "--golden", self.golden_dir)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("collision-a", result.stdout)
        self.assertIn("PASS", result.stdout)
        self.assertEqual(result.stdout.splitlines()[-1], "7 passed, 0 failed, 0 skipped")

    def test_a_failure_exits_1_and_json_has_the_spec_keys(self):
        values = self.all_values()
        values["collision-b"]["max_overlap"] = [1.0, 2.0]
        values["collision-z"] = {"e": 1.0}
        del values["packing-1"]
        path = self.candidate(values, scheme="leapfrog")
        result = self.run_module("check", path, "--golden", self.golden_dir, "--json")
        self.assertEqual(result.returncode, 1, result.stderr)
        out = json.loads(result.stdout)
        self.assertEqual(set(out), {"golden", "candidate", "code", "scheme", "rows", "skipped", "unknown",
                                    "passed", "failed", "skipped_count"})
        self.assertEqual((out["golden"], out["candidate"], out["code"], out["scheme"]),
                         (str(self.golden_dir), str(path), "test code 1.0", "leapfrog"))
        self.assertEqual((out["passed"], out["failed"], out["skipped_count"]), (3, 2, 2))
        rows = {(row["case"], row["quantity"]): row for row in out["rows"]}
        e = rows[("collision-a", "e")]
        self.assertEqual(set(e), {"case", "quantity", "passed", "index", "candidate", "golden", "error",
                                  "allowed", "message"})
        self.assertEqual((e["passed"], e["index"], e["golden"], e["error"], e["message"]), (True, [], 0.8, 0.0, ""))
        shape = rows[("collision-b", "max_overlap")]
        self.assertEqual([shape[k] for k in ("passed", "candidate", "golden", "error", "allowed")],
                         [False, None, None, None, None])
        self.assertIn("shape", shape["message"])
        self.assertEqual(out["skipped"], [
            {"case": "collision-a", "quantity": "position", "reason": f"scheme {VV}; the candidate's is leapfrog (its value is not judged)"},
            {"case": "packing-1", "quantity": None, "reason": "not in the candidate"}])
        self.assertEqual(out["unknown"],
                         [{"case": "collision-z", "quantity": "e", "reason": "no such case in the golden files"}])

    def test_malformed_exits_2_naming_file_and_object(self):
        with h5py.File(self.golden_dir / "packings.h5", "a") as f:
            del f["cases/packing-1/expected/stress"].attrs["units"]
        result = self.run_module("check", self.candidate(self.all_values()), "--golden", self.golden_dir)
        self.assertEqual(result.returncode, 2)
        self.assertIn("packings.h5", result.stderr)
        self.assertIn("/cases/packing-1/expected/stress", result.stderr)
        self.assertNotIn("Traceback", result.stderr)

    def test_missing_candidate_exits_2(self):
        result = self.run_module("check", self.directory / "absent.h5", "--golden", self.golden_dir)
        self.assertEqual(result.returncode, 2)
        self.assertNotIn("Traceback", result.stderr)

    def test_damaged_bytes_never_crash(self):
        """Random bytes overwritten in any file: exit 0, 1 or 2, never a signal or a traceback. With
        this seed, trial 31 makes the HDF5 library itself crash (a damaged string attribute)."""
        rng = random.Random(7)
        candidate = self.candidate(self.all_values())
        files = [candidate, self.golden_dir / "collisions.h5", self.golden_dir / "packings.h5"]
        pristine = {path: path.read_bytes() for path in files}
        for trial in range(32):
            path = files[trial % 3]
            data = bytearray(pristine[path])
            for _ in range(rng.choice([1, 2, 4, 8, 32])):
                data[rng.randrange(len(data))] = rng.randrange(256)
            path.write_bytes(bytes(data))
            result = self.run_module("check", candidate, "--golden", self.golden_dir)
            self.assertIn(result.returncode, (0, 1, 2), f"trial {trial}: {result.stderr}")
            self.assertNotIn("Traceback", result.stderr, f"trial {trial}")
            path.write_bytes(pristine[path])

    def test_list_shows_cases_flags_and_comments(self):
        result = self.run_module("list", "--golden", self.golden_dir)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("collision-b  [collision force_end]  case collision-b", result.stdout)
        self.assertIn("force_end: the force-end contact law", result.stdout)


@unittest.skipUnless(VERIDEM, "no veridem binary given")
class AgreesWithVeridemCheck(GoldenFixture):
    """The two checkers give the same JSON (every field) and exit status on the same files."""

    def assert_same(self, values, scheme=VV, edit_golden=None, edit_candidate=None):
        path = self.candidate(values, scheme)
        if edit_golden:
            with h5py.File(self.golden_dir / "collisions.h5", "a") as f:
                edit_golden(f)
        if edit_candidate:
            with h5py.File(path, "a") as f:
                edit_candidate(f)
        arguments = ["check", str(path), "--golden", str(self.golden_dir), "--json"]
        python = subprocess.run(["/usr/bin/python3", str(MODULE), *arguments], capture_output=True, text=True)
        cpp = subprocess.run([VERIDEM, *arguments], capture_output=True, text=True)
        self.assertEqual(python.returncode, cpp.returncode, python.stderr + cpp.stderr)
        if python.returncode != 2:
            self.assertEqual(json.loads(python.stdout), json.loads(cpp.stdout))
        return python.returncode

    def test_everything_passes(self):
        self.assertEqual(self.assert_same(self.all_values()), 0)

    def test_every_kind_of_failure(self):
        values = self.all_values()
        values["collision-a"]["e"] = np.nan
        values["collision-b"]["max_overlap"] = [1.0, 2.0]
        values["collision-b"]["typo"] = 1.0
        values["packing-1"]["contact_pairs"] = [[1, 2], [0, 1], [0, 3]]
        values["packing-1"]["stress"] = np.eye(3) + 1e-300
        values["no-such-case"] = {"e": 1.0}
        values["empty-case"] = {}
        self.assertEqual(self.assert_same(values, scheme="leapfrog"), 1)

    def test_worst_elements_and_shape_one_scalars(self):
        values = self.all_values()
        values["collision-a"]["e"] = [0.8]
        values["collision-b"]["max_overlap"] = [1.3, 2.0, 3.5]
        values["collision-b"]["e"] = -2.25
        self.assertEqual(self.assert_same(values), 1)

    def test_partial_and_integer_candidates(self):
        pairs = np.array([[0, 2], [1, 2], [0, 1]], dtype=np.int64)
        self.assertEqual(self.assert_same({"collision-b": {"e": -2.0}},
                                          edit_candidate=lambda f: f.__setitem__("cases/packing-1/contact_pairs", pairs)), 0)

    def test_nothing_compared(self):
        self.assertEqual(self.assert_same({}), 1)

    def test_malformed_golden_file(self):
        self.assertEqual(self.assert_same(
            self.all_values(),
            edit_golden=lambda f: f["cases/collision-a/expected/e"].attrs.__setitem__("tolerance_rel", -1.0)), 2)


@unittest.skipUnless(sorted(REAL_GOLDEN.glob("*.h5")), "no golden files in golden/v1 yet")
class RealGoldenFiles(unittest.TestCase):
    """The shipped golden files load, pass against their own values and catch a 10x-tolerance error."""

    @classmethod
    def setUpClass(cls):
        cls.golden = vg.load(REAL_GOLDEN)
        cls.temporary = tempfile.TemporaryDirectory()

    @classmethod
    def tearDownClass(cls):
        cls.temporary.cleanup()

    def check_values(self, values, scheme=VV):
        path = Path(self.temporary.name) / "self.h5"
        vg.write_candidate(path, "golden values", scheme, values)
        return vg.check(path, self.golden)

    def test_every_case_has_inputs_and_expected_quantities(self):
        self.assertGreater(len(self.golden), 0)
        for case in self.golden:
            self.assertTrue(case.inputs.scene, case.id)
            self.assertTrue(case.expected, case.id)
            for expected in case.expected.values():
                self.assertEqual(np.shape(expected.exact()), expected.value.shape)

    def test_golden_values_pass_everything(self):
        """Declared with each scheme the set knows, the golden values pass every quantity of that scheme
        and of "any", and skip exactly the others."""
        schemes = [q.scheme for case in self.golden for q in case.expected.values()]
        self.assertEqual(set(schemes), {"any", VV, "event-accurate"})
        for scheme in (VV, "event-accurate"):
            report = self.check_values(golden_values(self.golden), scheme)
            self.assertEqual(report.failures(), [])
            judged = sum(1 for s in schemes if s in ("any", scheme))
            self.assertEqual((report.failed, report.passed, report.skipped_count), (0, judged, len(schemes) - judged))

    def test_a_value_off_by_ten_tolerances_fails_naming_it(self):
        case, expected, index = self.perturbable()
        values = golden_values(self.golden)
        perturbed = np.array(expected.value, dtype=np.float64)
        perturbed[index] += 10 * expected.allowed()[index]
        values[case.id][expected.name] = perturbed
        report = self.check_values(values)
        self.assertEqual([(row.case, row.quantity) for row in report.failures()], [(case.id, expected.name)])
        self.assertEqual(report.exit_status, 1)

    def perturbable(self):
        """The first quantity with an element whose allowed error is not zero."""
        for case in self.golden:
            for expected in case.expected.values():
                allowed = np.broadcast_to(expected.allowed(), expected.value.shape)
                if expected.value.size and np.any(allowed > 0):
                    return case, expected, np.unravel_index(np.argmax(allowed > 0), expected.value.shape)
        self.skipTest("no golden value has a tolerance above zero")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
