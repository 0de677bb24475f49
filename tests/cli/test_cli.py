"""End-to-end checks of the veridem command: what a user types, what it prints and writes.

Run by ctest as: /usr/bin/python3 test_cli.py VERIDEM_BINARY SCENES_DIR
"""
import json
import math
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


# Jammed after each of its two compressions (40 spheres to 0.72, then 0.75),
# then relaxed to equilibrium (a positive definite stiffness matrix).
TWO_COMPRESSIONS_SCENE = """seed = 5
[particles]
count = 40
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
[[stages]]
type = "randomise"
speed = 1
duration = 1e-7
[[stages]]
type = "compress"
volume_fraction = 0.72
strain_rate = 40000
[[stages]]
type = "compress"
volume_fraction = 0.75
strain_rate = 40000
[[stages]]
type = "relax"
max_duration = 1e-3
unbalanced_force = 1e-6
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
        self.assertEqual(f"{out['e_exact']:.6f}", "0.804447")  # docs/model.md, "Binary collision"
        self.assertEqual(f"{out['t_c_exact'] * 1e6:.6f}", "0.227871")

    def test_every_effect_combination_collides(self):
        """collide compiles the six linear models its options can name (docs/building.md, point 3): each runs.
        Without dashpot and background nothing dissipates: e_exact = 1, and velocity Verlet's energy error
        over the contact is O((omega0 dt)^2) = (pi/5000)^2 = 4e-7 at the default --dt-frac."""
        for gamma in ("0", "1"):
            for gamma_b in ("0", "0.1"):
                for end in ("overlap", "force"):
                    out = json.loads(veridem("collide", "--r1", "0.5e-3", "--r2", "0.5e-3", "--gamma", gamma,
                                             "--gamma-b", gamma_b, "--end", end, "--json").stdout)
                    label = f"gamma {gamma}, gamma_b {gamma_b}, {end}"
                    if gamma == gamma_b == "0":
                        self.assertEqual(out["e_exact"], 1.0, label)
                        self.assertLessEqual(abs(out["e"] - 1), (math.pi / 5000) ** 2, label)
                    else:
                        self.assertLess(out["e_exact"], 1.0, label)
                        self.assertLess(out["e"], 1.0, label)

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

    def test_the_printed_stress_unit_is_the_laws(self):
        """k* is k/(2<r>) for the linear spring and E* for Hertz (docs/model.md): the summary line says which."""
        linear = self.write_scene(SMALL_SCENE.format(precision="double"), "linear.toml")
        self.assertIn("k* = k/(2<r>) = 5e+10 Pa", veridem("run", linear, "-o", self.path("linear.h5"), "-q").stdout)
        hertz_text = (SMALL_SCENE.format(precision="double")
                      .replace("linear_spring = { k = 1e8 }\nnormal_dashpot = { gamma = 1 }\n",
                               "hertz_spring = { effective_modulus = 7.5e8 }\n")
                      .replace("tc_divisor = 50", "seconds = 2e-8"))
        hertz = self.write_scene(hertz_text, "hertz.toml")
        self.assertIn("k* = E* = 7.5e+08 Pa", veridem("run", hertz, "-o", self.path("hertz.h5"), "-q").stdout)

    def test_same_scene_gives_a_byte_identical_file(self):
        scene = self.write_scene(SMALL_SCENE.format(precision="double"))
        veridem("run", scene, "-o", self.path("a.h5"), "-q")
        veridem("run", scene, "-o", self.path("b.h5"), "-q")
        with open(self.path("a.h5"), "rb") as a, open(self.path("b.h5"), "rb") as b:
            self.assertEqual(a.read(), b.read())

    def test_a_run_that_sorts_in_space_lists_its_particles_by_id(self):
        # Radii and masses never change, so a file listing particles by id has
        # the unsorted run's radii and masses in every stage.  The positions
        # are another realisation once particles touch several others (the
        # force sums round in another order; with at most one contact each
        # they would be the same, tests/unit/test_spatial_sort.cpp): the
        # jammed packing of 40 spheres, sorted every 7 steps.
        plain = self.write_scene(TWO_COMPRESSIONS_SCENE, "plain.toml")
        text = TWO_COMPRESSIONS_SCENE.replace("[[stages]]", "[pair_search]\nsort_every = 7\n[[stages]]", 1)
        sorted_scene = self.write_scene(text, "sorted.toml")
        veridem("run", plain, "-o", self.path("plain.h5"), "-q")
        veridem("run", sorted_scene, "-o", self.path("sorted.h5"), "-q")
        with h5py.File(self.path("plain.h5"), "r") as a, h5py.File(self.path("sorted.h5"), "r") as b:
            for stage in ("1_randomise", "2_compress", "3_compress", "4_relax"):
                for name in ("radius", "mass"):
                    np.testing.assert_array_equal(a[f"stages/{stage}/state/{name}"][()], b[f"stages/{stage}/state/{name}"][()])
            self.assertFalse(np.array_equal(a["stages/4_relax/state/position"][()], b["stages/4_relax/state/position"][()]),
                             "identical positions: the run never sorted, or no particle ever touched two")
        self.check_moduli_of_a_stored_state_sort_as_its_scene_says(self.path("plain.h5"))

    def check_moduli_of_a_stored_state_sort_as_its_scene_says(self, plain):
        # `veridem moduli` on a stored state probes with the stored scene's
        # [pair_search]: the same state with sort_every = 7 written into its
        # scene gives other bits (its relaxations sorted, so their sums ran in
        # another order) but the same moduli within
        # 4 tau |sigma| / e (two relaxations of one state, docs/verification.md)
        # and the same contacts opened and closed (compared by id).
        sorting = self.with_scene_table(plain, "plain-sorting.h5", "[pair_search]\nsort_every = 7\n")
        with h5py.File(plain, "r") as f:
            stress = f["stages/4_relax/series/stress"][-1]
        a = json.loads(veridem("moduli", plain, "--json").stdout)
        b = json.loads(veridem("moduli", sorting, "--json").stdout)
        self.assertTrue(a["relaxed"] and b["relaxed"])
        tolerance = 4 * a["unbalanced_force"] * np.linalg.norm(stress) / (a["amplitude"] * a["k_star"])
        self.assertNotEqual([a[m] for m in ("B", "A1", "A2", "G")], [b[m] for m in ("B", "A1", "A2", "G")],
                            "the same bits: the probes did not sort")
        for m in ("B", "A1", "A2", "G"):
            self.assertLessEqual(abs(a[m] - b[m]), tolerance, m)
        self.assertEqual(a["contacts_opened"], b["contacts_opened"])
        self.assertEqual(a["contacts_closed"], b["contacts_closed"])

    def with_scene_table(self, source, name, table):
        """A copy of the run file source whose stored scene has table before its stages."""
        copy = self.path(name)
        with h5py.File(source, "r") as f, h5py.File(copy, "w") as g:
            for item in f:
                f.copy(item, g)
            for key, value in f.attrs.items():
                g.attrs[key] = value
            scene = f["scene"][()].decode()
            del g["scene"]
            g["scene"] = scene.replace("[[stages]]", table + "[[stages]]", 1)
        return copy

    def test_moduli_on_a_stored_state_reads_its_probes_and_each_option_replaces_one(self):
        # `veridem moduli` on a stored state probes as the stored scene's
        # [probes] says, and an option given replaces that one setting
        # (scene/probe_settings.hpp, app/measure_impl.hpp).  The stored
        # max_duration, 1e-9 s, is ceil(1e-9 s / dt) = one step (dt = 4.6e-9 s):
        # too short for any relaxation, since the state is relaxed to 1e-6 only.
        veridem("run", self.write_scene(TWO_COMPRESSIONS_SCENE, "plain.toml"), "-o", self.path("plain.h5"), "-q")
        probes = '[probes]\namplitude = 3e-6\nunbalanced_force = 1e-8\nmax_duration = 1e-9\nrelaxation = "fire"\n'
        state = self.with_scene_table(self.path("plain.h5"), "probes.h5", probes)
        cut = veridem("moduli", state, "--json", check=False)
        self.assertEqual(cut.returncode, 3, cut.stderr)
        stored = json.loads(cut.stdout)
        self.assertEqual((stored["amplitude"], stored["unbalanced_force"], stored["relaxation"]), (3e-6, 1e-8, "fire"))
        self.assertFalse(stored["relaxed"])
        self.assertEqual(stored["relaxation_steps"], [1, 1, 1])
        given = json.loads(veridem("moduli", state, "--amplitude", "2e-6", "--unbalanced-force", "1e-7", "--max-duration",
                                   "0.01", "--relaxation", "damped", "--json").stdout)
        self.assertEqual((given["amplitude"], given["unbalanced_force"], given["relaxation"]), (2e-6, 1e-7, "damped"))
        self.assertTrue(given["relaxed"])
        self.assertGreater(given["relaxation_steps"][0], 1)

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

    def test_a_scene_started_from_a_saved_state_continues_it_bit_for_bit(self):
        # one run: randomise, compress, shear; a second: start from the first's
        # compressed state and shear the same way, taking probes on copies
        scene = self.write_scene(SMALL_SCENE.format(precision="float128"))
        veridem("run", scene, "-o", self.path("s.h5"), "-q")
        shear = SMALL_SCENE.format(precision="float128").split("[[stages]]")[3]
        shear = shear.replace("deviatoric_strain = 0.01", "deviatoric_strain = 0.01\nprobe_every = 0.005")
        continued = self.write_scene(
            'precision = "float128"\n[start]\nfile = "' + self.path("s.h5") + '"\nstage = "2_compress"\n'
            + SMALL_SCENE.format(precision="float128").split("[effects]")[1].split("[time_step]")[0].join(["[effects]", ""])
            + "[probes]\nmax_duration = 1e-7\n[[stages]]" + shear, "c.toml")
        veridem("run", continued, "-o", self.path("c.h5"), "-q")
        with h5py.File(self.path("s.h5"), "r") as a, h5py.File(self.path("c.h5"), "r") as b:
            self.assertEqual(a.attrs["dt"], b.attrs["dt"])
            for name in ("position", "velocity", "position_expansion", "velocity_expansion", "box_strain_expansion"):
                np.testing.assert_array_equal(a["stages/3_shear/state"][name][()], b["stages/1_shear/state"][name][()])
            probes = b["stages/1_shear/probes"]
            np.testing.assert_allclose(probes["strain_dev"][()], [0, 0.005, 0.01], atol=1e-12)
            self.assertEqual(probes["moduli"].shape, (3, 4))
            self.assertEqual(sorted(probes["base_states"]), ["0", "1", "2"])
            # a gas at volume fraction 0.5 has no static state: the probes say so
            np.testing.assert_array_equal(probes["relaxed"][()], [0, 0, 0])
            self.assertTrue(np.all(np.isnan(probes["moduli_hessian"][()])), "a gas has no rigid contact network")
            self.assertIn("no rigid contact network", probes["base_states/0"].attrs["hessian_error"])

    def test_start_file_must_exist(self):
        scene = self.write_scene('[start]\nfile = "missing.h5"\n[effects]\nlinear_spring = { k = 1e8 }\n'
                                 '[[stages]]\ntype = "run"\nduration = 1e-7\n')
        r = veridem("run", scene, "-o", self.path("x.h5"), "-q", check=False)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("missing.h5", r.stderr)
        self.assertFalse(os.path.exists(self.path("x.h5")))

    def test_default_scene_parses_and_help_has_examples(self):
        for command in ("run", "collide", "moduli"):
            self.assertIn("Example", veridem(command, "--help").stdout)


class Moduli(unittest.TestCase):
    """veridem moduli on lattices: the closed forms of reference/lattice_elastic_constants.hpp."""

    @staticmethod
    def fcc_exact(relative_overlap):
        k, radius = 1e8, 1e-3
        r = 2 * radius * (1 - relative_overlap)  # centre distance
        x = 2 * radius * relative_overlap / r
        c11 = 2 ** 0.5 * k / r * (1 - x)
        c12 = k / (2 ** 0.5 * r) * (1 + 5 * x)
        k_star = k / (2 * radius)
        return {"B": (c11 + 2 * c12) / 3 / k_star, "A1": 0.0, "A2": 0.0, "G": (c11 - c12) / k_star}

    def test_fcc_hessian_route_gives_the_closed_forms(self):
        for overlap in ("0.001", "0.01"):
            out = json.loads(veridem("moduli", "--lattice", "fcc", "--overlap", overlap, "--route", "hessian", "--json").stdout)
            exact = self.fcc_exact(float(overlap))
            for key in ("B", "A1", "A2", "G"):
                # Specification, not a fit: double round-off (u = 1.1e-16) amplified by
                # L / delta0 <= 4e3 (positions of size L, overlaps delta0; see
                # tests/moduli/test_probe_route.cpp) and summed over 648 contacts
                # gives ~5e-13 k*; 1e-10 k* leaves a factor 200 for the solve.
                self.assertAlmostEqual(out[key], exact[key], delta=1e-10, msg=key)

    def test_fcc_probe_route_agrees_to_first_order_in_the_amplitude(self):
        out = json.loads(veridem("moduli", "--lattice", "fcc", "--overlap", "0.01", "--amplitude", "1e-6", "--json").stdout)
        exact = self.fcc_exact(0.01)
        self.assertTrue(out["relaxed"])
        self.assertEqual(out["contacts_opened"] + out["contacts_closed"], [0, 0, 0, 0])
        for key in ("B", "A1", "A2", "G"):
            # Specification: a one-sided secant at e = 1e-6 differs from the tangent
            # by (e/2) |dM/d eps|; the closed forms change by <= 4.4 k* per unit
            # relative overlap and the geometry (volume, branch lengths) by O(M)
            # per unit strain, so |dM/d eps| <= 20 k* covers it: 1e-5 k*.  Measured
            # 2026-12-16: B 1.5e-6, A1 1.2e-6, A2 1e-12, G 2e-10 (k*).
            self.assertAlmostEqual(out[key], exact[key], delta=1e-5, msg=key)

    @staticmethod
    def prestrained_exact(shell, cell_volume, relative_overlap, s):
        """(P1)-(P2) of reference/prestrained_lattice_moduli.hpp, written again in numpy:
        the tangent moduli of a Bravais lattice (half shell of unit vectors, volume per
        sphere / d^3) at the compression-positive strain s (1, 0, -1)."""
        k, radius = 1e8, 1e-3
        d = 2 * radius * (1 - relative_overlap)
        stretch = np.exp(-np.array([s, 0.0, -s]))
        volume = cell_volume * d ** 3 * stretch.prod()
        bonds = [d * np.array(n) * stretch for n in shell]
        sigma = sum(k * (2 * radius - np.linalg.norm(l)) * np.outer(l, l) / np.linalg.norm(l) for l in bonds) / volume

        def response(D):
            out = sigma * D.sum()
            for l in bonds:
                length = np.linalg.norm(l)
                n, f = l / length, k * (2 * radius - length)
                nDn = (D * n * n).sum()
                out = out + length * np.outer(n, n) * ((k * length + f) * nDn - f * (D[:, None] + D[None, :])) / volume
            return out

        vol, dev = response(np.array([1.0, 1.0, 1.0])), response(np.array([1.0, 0.0, -1.0]))
        k_star = k / (2 * radius)
        return {"B": np.trace(vol) / 9 / k_star, "A1": np.trace(dev) / (3 * 3 ** 0.5) / k_star,
                "A2": 3 ** 0.5 / 2 * (vol[0, 0] - vol[2, 2]) / 3 / k_star, "G": (dev[0, 0] - dev[2, 2]) / 2 / k_star}

    FCC_HALF_SHELL = [np.array(v) / 2 ** 0.5 for v in ((0, 1, 1), (0, 1, -1), (1, 0, 1), (-1, 0, 1), (1, 1, 0), (1, -1, 0))]
    BCC_HALF_SHELL = [np.array(v) / 3 ** 0.5 for v in ((1, 1, 1), (1, 1, -1), (1, -1, 1), (1, -1, -1))]

    def test_prestrained_fcc_has_the_exact_nonzero_cross_moduli(self):
        out = json.loads(veridem("moduli", "--lattice", "fcc", "--overlap", "0.05", "--prestrain", "0.02", "--route", "hessian",
                                 "--json").stdout)
        exact = self.prestrained_exact(self.FCC_HALF_SHELL, 2 ** -0.5, 0.05, 0.02)
        self.assertEqual(out["unstable_modes"], 0)
        self.assertIn("pre-strained", out["source"])
        # A1 and A2 differ by ~0.008 k*: a swap fails by 1e7 tolerances
        self.assertGreater(abs(exact["A1"] - exact["A2"]), 1e-3)
        for key in ("B", "A1", "A2", "G"):
            # double round-off amplified by L / delta0 (test_prestrained_lattice.cpp: errors ~1e-15 k*)
            self.assertAlmostEqual(out[key], exact[key], delta=1e-10, msg=key)

    def test_bcc_is_reported_unstable_with_its_exact_moduli(self):
        out = json.loads(veridem("moduli", "--lattice", "bcc", "--overlap", "0.01", "--route", "hessian", "--json").stdout)
        exact = self.prestrained_exact(self.BCC_HALF_SHELL, 4 / (3 * 3 ** 0.5), 0.01, 0.0)
        self.assertEqual(out["unstable_modes"], 6 * (3 - 1))  # reference/lattice_modes.hpp, n = 3 cubes
        self.assertLess(out["G"], 0)  # C11 - C12 = -2 p0
        for key in ("B", "A1", "A2", "G"):
            self.assertAlmostEqual(out[key], exact[key], delta=1e-10, msg=key)

    def test_hcp_hessian_route_gives_the_bulk_modulus_of_close_packing(self):
        out = json.loads(veridem("moduli", "--lattice", "hcp", "--overlap", "0.01", "--route", "hessian", "--json").stdout)
        self.assertEqual(out["unstable_modes"], 0)
        self.assertEqual(out["contacts"], 6 * out["particles"])
        self.assertAlmostEqual(out["B"], self.fcc_exact(0.01)["B"], delta=1e-10)  # same radial sums as FCC
        self.assertAlmostEqual(out["A1"], 0.0, delta=1e-10)
        self.assertAlmostEqual(out["A2"], 0.0, delta=1e-10)

    def test_bad_requests_are_named(self):
        r = veridem("moduli", "--lattice", "fcc", "--overlap", "0.7", check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("--overlap must lie in (0, 0.5)", r.stderr)
        r = veridem("moduli", check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("give either a state file or --lattice", r.stderr)

    def test_a_run_file_is_measured_at_its_last_stage_by_default_with_the_chosen_solver(self):
        # The saved states differ (the relaxed one has more contacts); without
        # --stage the measurement is the last one's.
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "s.toml")
            with open(path, "w") as f:
                f.write(TWO_COMPRESSIONS_SCENE)
            out = os.path.join(d, "run.h5")
            veridem("run", path, "-o", out, "-q")
            measured = {stage: json.loads(veridem("moduli", out, *stage_args, "--route", "hessian", "--json").stdout)
                        for stage, stage_args in (("default", ()), ("3_compress", ("--stage", "3_compress")),
                                                  ("4_relax", ("--stage", "4_relax")), ("ldlt", ("--ldlt",)))}
        # --ldlt reaches the solve: the report names the solver that ran
        # (CHOLMOD by default, for a relaxed, positive definite network).
        self.assertEqual(measured["default"]["solver"], "cholmod")
        self.assertEqual(measured["ldlt"]["solver"], "ldlt")
        self.assertTrue(measured["default"]["source"].endswith(", stage 4_relax"), measured["default"]["source"])
        self.assertNotEqual(measured["3_compress"]["contacts"], measured["4_relax"]["contacts"])
        for key in ("B", "A1", "A2", "G", "contacts"):
            self.assertEqual(measured["default"][key], measured["4_relax"][key], key)


class CommandLine(unittest.TestCase):
    def test_a_usage_error_is_exit_2_and_help_is_exit_0(self):
        """CLI11 gives its own statuses (105 for a value out of range, 109 for an unknown option); veridem's is 2."""
        r = veridem("collide", "--r1", "0.5e-3", "--r2", "0.5e-3", "--no-such-option", check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("The following argument was not expected: --no-such-option", r.stderr)
        r = veridem("frobnicate", check=False)
        self.assertEqual(r.returncode, 2)
        r = veridem("--help")
        self.assertIn("Exit status: 0 success; 1 a failed run, check or export; 2 bad input or a usage error", r.stdout)
        veridem("check", "--help")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
