"""Every reported quantity of `veridem run` and `veridem collide`, recomputed here.

The run file's time-series columns (docs/output-format.md) are recomputed from
the stored state of the same instant (the last sample of a stage is its final
state, protocol/stages.hpp) by brute force over all pairs, written from the
definitions in docs/model.md; the time step from the scene's parameters;
collide's JSON from the closed forms of docs/model.md, "Binary collision",
with masses from the radii and the density.

Tolerances are round-off bounds of double (u = 2^-53), derived next to each:
a sum of n terms computed in any order is within (n + c) u of sum |terms|
(c covers the few roundings inside each term), and an overlap
delta = r_i + r_j - |l| computed from exact positions is within 4 u R_ij
(|l| is a square root of a sum of three squares: about 4 roundings of
size u |l|), which enters every force-weighted sum.

Run by ctest as: /usr/bin/python3 test_reported_quantities.py VERIDEM_BINARY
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
U = 2.0 ** -53
K, GAMMA, GAMMA_B, RHO = 1e8, 1.0, 0.1, 2000.0
MEAN_RADIUS, WIDTH_RATIO = 1e-3, 3.0

SCENE = """seed = 5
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
volume_fraction = 0.66
strain_rate = 40000
[[stages]]
type = "shear"
strain_rate = 20000
deviatoric_strain = 0.05
[output]
sample_every = 100
"""


def veridem(*args):
    result = subprocess.run([VERIDEM, *args], capture_output=True, text=True)
    if result.returncode != 0:
        raise AssertionError(f"veridem {' '.join(args)} failed ({result.returncode}): {result.stderr}")
    return result


def contact_time_overlap(m_red, k, gamma):
    """t_c = pi / sqrt(k/m_red - eta^2), docs/model.md "Binary collision"."""
    eta = gamma / (2 * m_red)
    return math.pi / math.sqrt(k / m_red - eta * eta)


def sphere_mass(r, rho):
    return 4.0 / 3.0 * math.pi * r ** 3 * rho


def deviatoric(q):
    """Eq. (1) on the eigenvalues of a symmetric tensor (not the s:s form the code uses)."""
    a = np.linalg.eigvalsh(q)
    return math.sqrt(((a[0] - a[1]) ** 2 + (a[1] - a[2]) ** 2 + (a[2] - a[0]) ** 2) / 2)


class BruteForce:
    """Contact sums of one stored state, every pair tried (docs/model.md, "Contacts", "Observables")."""

    def __init__(self, state, strain_rate):
        self.x = np.array(state["position"])
        self.v = np.array(state["velocity"])
        self.r = np.array(state["radius"])
        self.m = np.array(state["mass"])
        self.strain = np.array(state["box_strain"])
        self.edges = np.array(state["box_reference_edges"]) * np.exp(self.strain)
        self.volume = float(np.prod(self.edges))
        self.rate = strain_rate
        n = len(self.r)
        self.n = n
        stress = np.zeros((3, 3))
        fabric = np.zeros((3, 3))
        # *_abs: sums of |terms| (summation error); *_err: absolute errors
        # carried in from each term's overlap and overlap rate.
        stress_abs = stress_err = fabric_bound = energy_bound = dissipation_abs = dissipation_err = 0.0
        elastic = dissipation = 0.0
        pairs = []
        self.ambiguous = 0
        particle_volume = 4.0 / 3.0 * math.pi * self.r ** 3
        for i in range(n):
            for j in range(i + 1, n):
                l = self.x[j] - self.x[i]
                l -= self.edges * np.round(l / self.edges)  # minimum image
                d = math.sqrt(float(l @ l))
                radius_sum = self.r[i] + self.r[j]
                overlap = radius_sum - d
                if abs(overlap) <= 4 * U * radius_sum:
                    self.ambiguous += 1
                if overlap <= 0:
                    continue
                pairs.append((i, j))
                nrm = l / d
                dl_dt = self.v[j] - self.v[i] + self.rate * l  # affine flow of the box (pair_geometry.hpp)
                rate = -float(nrm @ dl_dt)
                f = K * overlap + GAMMA * rate
                nn = np.outer(nrm, nrm)
                stress += f * d * nn
                fabric += (particle_volume[i] + particle_volume[j]) * nn
                elastic += K * overlap * overlap / 2
                dissipation += GAMMA * rate * rate
                delta_error = 4 * U * radius_sum
                speed = float(np.linalg.norm(dl_dt))
                stress_abs += abs(f) * d
                stress_err += (K * delta_error + GAMMA * 8 * U * speed) * d  # delta within 4 u R, delta' within 8 u |dl/dt|
                fabric_bound += particle_volume[i] + particle_volume[j]
                energy_bound += K * overlap * delta_error
                dissipation_abs += GAMMA * rate * rate
                # the code forms the dashpot's power as (f_n - f_elastic) delta': a
                # difference of two rounded forces of size k delta
                dissipation_err += GAMMA * 2 * abs(rate) * 8 * U * speed + 2 * U * (abs(f) + K * overlap) * abs(rate)
        nc = len(pairs)
        background = float(np.sum(GAMMA_B * np.sum(self.v * self.v, axis=1)))
        self.contacts = nc
        self.stress = stress / self.volume
        self.fabric = fabric / self.volume
        self.elastic = elastic
        self.dissipation = dissipation + background
        # Sums of nc terms, each term within ~10 u of itself (products and the
        # tensor n n): (nc + 10) u of the sum of |terms|, plus the overlap's
        # own error carried through.
        self.stress_bound = ((nc + 10) * U * stress_abs + stress_err) / self.volume
        self.fabric_bound = (nc + 10) * U * fabric_bound / self.volume
        self.elastic_bound = (nc + 10) * U * elastic + energy_bound
        self.dissipation_bound = (nc + n + 10) * U * (dissipation_abs + background) + dissipation_err
        self.kinetic = float(np.sum(self.m * np.sum(self.v * self.v, axis=1)) / 2)
        self.kinetic_bound = (n + 10) * U * self.kinetic
        self.volume_fraction = float(np.sum(particle_volume)) / self.volume
        self.volume_fraction_bound = (n + 10) * U * self.volume_fraction
        # Rattlers: fewer than 4 contacts, removed repeatedly (docs/model.md).
        alive = np.ones(n, dtype=bool)
        while True:
            count = np.zeros(n, dtype=int)
            for i, j in pairs:
                if alive[i] and alive[j]:
                    count[i] += 1
                    count[j] += 1
            drop = alive & (count < 4)
            if not drop.any():
                break
            alive &= ~drop
        self.nonrattlers = int(alive.sum())
        self.nonrattler_contacts = sum(1 for i, j in pairs if alive[i] and alive[j])


class RunColumns(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        scene = os.path.join(cls.tmp.name, "scene.toml")
        with open(scene, "w") as f:
            f.write(SCENE)
        cls.path = os.path.join(cls.tmp.name, "run.h5")
        veridem("run", scene, "-o", cls.path, "-q")
        cls.file = h5py.File(cls.path, "r")

    @classmethod
    def tearDownClass(cls):
        cls.file.close()
        cls.tmp.cleanup()

    def test_time_step_is_the_contact_time_of_the_smallest_pair_over_the_divisor(self):
        # r_min = 2 <r> / (1 + w) (docs/scenes.md), m from rho, t_c of two of
        # them; the file stores dt as exact decimal text.  Rounding: t_c is
        # about 12 roundings in the run, 12 here.
        r_min = 2 * MEAN_RADIUS / (1 + WIDTH_RATIO)
        m = sphere_mass(r_min, RHO)
        dt = contact_time_overlap(m / 2, K, GAMMA) / 50
        stored = float(self.file.attrs["dt"])
        self.assertLessEqual(abs(stored / dt - 1), 24 * U, f"dt {stored} vs {dt}")
        # ... and the run used it: each stage's clock advanced by steps * dt
        # (the time is a running sum, one rounding per step).
        for name, g in self.file["stages"].items():
            steps = int(g.attrs["steps"][0])
            t = np.array(g["series/time"])
            self.assertLessEqual(abs((t[-1] - t[0]) - steps * dt), (steps + 24) * U * t[-1] + 24 * U * steps * dt, name)
        # A stage given a duration takes the fewest whole steps that cover it
        # (the randomise stage: 1e-7 s is 21.94 steps of dt, so 22).
        self.assertEqual(int(self.file["stages/1_randomise"].attrs["steps"][0]), math.ceil(1e-7 / dt))

    def test_k_star_is_k_over_the_nominal_mean_diameter(self):
        # k* = k / (2 <r>) with the distribution's mean (docs/model.md), one rounding.
        self.assertLessEqual(abs(float(self.file.attrs["k_star"]) / (K / (2 * MEAN_RADIUS)) - 1), 2 * U)

    def stage(self, name):
        g = self.file["stages"][name]
        series = g["series"]
        strain = np.array(series["strain"])
        time = np.array(series["time"])
        # The stage's strain rate, uniform over the stage (stage_schedule.hpp),
        # from the stored strains: relative error ~ steps u |eps| / |d eps|.
        strain_rate = (strain[-1] - strain[0]) / (time[-1] - time[0])
        last = {key: np.array(series[key])[-1] for key in series}
        return g, last, BruteForce(g["state"], strain_rate)

    def check_stage(self, name):
        g, last, b = self.stage(name)
        self.assertEqual(b.ambiguous, 0, "a pair within round-off of touching: the contact count is not decidable")
        self.assertGreater(b.contacts, b.n, "the check needs a packing with many contacts")
        self.assertEqual(last["time"], float(np.array(g["state/time"])))
        np.testing.assert_array_equal(last["strain"], b.strain)
        np.testing.assert_allclose(last["edges"], b.edges, rtol=4 * U, atol=0)  # one product, exp correctly rounded to 1 ulp
        self.assertLessEqual(abs(last["volume_fraction"] - b.volume_fraction), b.volume_fraction_bound)
        self.assertEqual(int(last["contacts"]), b.contacts)
        self.assertEqual(last["coordination"], 2 * b.contacts / b.n)
        # C* over the non-rattlers; 0 when every particle is a rattler (docs/output-format.md)
        c_star = 2 * b.nonrattler_contacts / b.nonrattlers if b.nonrattlers else 0.0
        self.assertEqual(last["coordination_nonrattler"], c_star)
        self.assertEqual(last["rattler_fraction"], (b.n - b.nonrattlers) / b.n)
        # Tensors against the brute-force sums, entry by entry.
        self.assertLessEqual(np.max(np.abs(last["stress"] - b.stress)), b.stress_bound)
        self.assertLessEqual(np.max(np.abs(last["fabric"] - b.fabric)), b.fabric_bound)
        # Invariants: from the brute-force tensors, by eq. (1) on eigenvalues.
        # |Q_dev(A) - Q_dev(B)| <= sqrt(3/2) |A - B|_F, so the tensor bound
        # (times 3 for the Frobenius norm) plus the eigen-solver's 16 u |Q|_F.
        for prefix, tensor, bound in (("stress", b.stress, b.stress_bound), ("fabric", b.fabric, b.fabric_bound)):
            scale = 3 * bound + 16 * U * np.linalg.norm(tensor)
            iso = "pressure" if prefix == "stress" else "fabric_v"
            expected_iso = np.trace(tensor) / 3 if prefix == "stress" else np.trace(tensor)
            self.assertLessEqual(abs(last[iso] - expected_iso), scale, iso)
            self.assertLessEqual(abs(last[prefix + "_dev"] - deviatoric(tensor)), 1.3 * scale, prefix + "_dev")
            signed = math.sqrt(3) / 2 * (tensor[0, 0] - tensor[2, 2])
            self.assertLessEqual(abs(last[prefix + "_dev_signed"] - signed), scale, prefix + "_dev_signed")
        # Strain invariants of E = diag(strain): eps_v = tr E / 3, eps_dev by eq. (1).
        e = np.diag(b.strain)
        self.assertLessEqual(abs(last["strain_v"] - np.trace(e) / 3), 8 * U * np.abs(b.strain).sum())
        self.assertLessEqual(abs(last["strain_dev"] - deviatoric(e)), 16 * U * np.abs(b.strain).sum())
        # Energies and the dissipation rate.
        self.assertLessEqual(abs(last["kinetic_energy"] - b.kinetic), b.kinetic_bound)
        self.assertLessEqual(abs(last["elastic_energy"] - b.elastic), b.elastic_bound)
        self.assertLessEqual(abs(last["dissipation_rate"] - b.dissipation), b.dissipation_bound)
        # Inertial number I = max|rate| <d> sqrt(rho / P) with the scene's rho
        # (docs/model.md); relative error: the rate from stored strains
        # (1e-9 covers steps u |eps| / |d eps| for these stages), half of P's.
        pressure = np.trace(b.stress) / 3
        self.assertGreater(pressure, 0)
        inertial = np.max(np.abs(b.rate)) * np.mean(2 * b.r) * math.sqrt(RHO / pressure)
        rel = 1e-9 + 0.5 * 3 * b.stress_bound / pressure + 16 * U
        self.assertLessEqual(abs(last["inertial_number"] / inertial - 1), rel)
        return b

    def test_compress_stage_columns_equal_the_stored_state_recomputed(self):
        b = self.check_stage("2_compress")
        self.assertGreater(b.nonrattlers, 4, "C* must be computed over a non-empty core here")
        self.assertTrue(np.all(b.rate < 0) and np.ptp(b.rate) <= 1e-9 * abs(b.rate[0]), "isotropic compression")

    def test_shear_stage_columns_equal_the_stored_state_recomputed(self):
        b = self.check_stage("3_shear")
        # Pure shear (1, 0, -1): the volume is kept, so eps_v stays that of the compression.
        self.assertLessEqual(abs(b.rate[1]), 1e-9 * abs(b.rate[0]))
        self.assertLessEqual(abs(b.rate[0] + b.rate[2]), 1e-9 * abs(b.rate[0]))

    def test_stage_outcomes_are_what_the_scene_asked(self):
        # compress: the volume fraction reached exactly (to round-off of the
        # strain sum, steps u); shear: eps_dev grew by 0.05.
        g, last, b = self.stage("2_compress")
        self.assertLessEqual(abs(b.volume_fraction - 0.66), 1e-9)
        g2, last2, b2 = self.stage("3_shear")
        first = np.array(g2["series/strain"])[0]
        grown = deviatoric(np.diag(b2.strain)) - deviatoric(np.diag(first))
        self.assertLessEqual(abs(grown - 0.05), 1e-9)


PROBE_SCENE = SCENE.replace("[[stages]]", """[probes]
amplitude = {amplitude}
unbalanced_force = 1e-10
relaxation = "fire"
[[stages]]""", 1).replace("volume_fraction = 0.66", "volume_fraction = 0.72").replace(
    "deviatoric_strain = 0.05", "deviatoric_strain = 0.02\nprobe_every = 0.01")


class ProbeColumns(unittest.TestCase):
    """The probes' base-state columns against their stored relaxed base states (box at rest)."""

    AMPLITUDE, TAU = 1e-6, 1e-10

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.files = {}
        for sign, amplitude in (("+", "1e-6"), ("-", "-1e-6")):  # the same path, probed in compression and extension
            scene = os.path.join(cls.tmp.name, f"probes{sign}.toml")
            with open(scene, "w") as f:
                f.write(PROBE_SCENE.replace("{amplitude}", amplitude))
            path = os.path.join(cls.tmp.name, f"probes{sign}.h5")
            veridem("run", scene, "-o", path, "-q")
            cls.files[sign] = h5py.File(path, "r")
        cls.file = cls.files["+"]

    @classmethod
    def tearDownClass(cls):
        for f in cls.files.values():
            f.close()
        cls.tmp.cleanup()

    def test_probe_and_hessian_columns_agree_within_the_relaxation_bound(self):
        # The probe route's secant moduli M(+e), M(-e) and the Hessian route's
        # tangent M_H, column by column (B, A1, A2, G): the mean of +-e is the
        # tangent to O(e^2) (the first-order terms cancel; the second-order
        # one is (e / eps_c) times the first-order one |M+ - M-|/2, eps_c ~
        # delta / r >= 1e-3 here, so 1e-3 of it), and each relaxed stress is
        # off by at most tau |sigma| (docs/verification.md, moduli), so each
        # secant by r = 2 tau |sigma| / e.  No contact may change in a probe.
        plus = self.files["+"]["stages/3_shear/probes"]
        minus = self.files["-"]["stages/3_shear/probes"]
        k_star = float(self.file.attrs["k_star"])
        for k in range(len(plus["pressure"])):
            self.assertEqual(list(plus["contacts_opened"][k]) + list(plus["contacts_closed"][k]), [0, 0, 0, 0])
            self.assertEqual(list(minus["contacts_opened"][k]) + list(minus["contacts_closed"][k]), [0, 0, 0, 0])
            self.assertTrue(plus["relaxed"][k] and minus["relaxed"][k])
            b = BruteForce(plus["base_states"][str(k)], np.zeros(3))
            r = 2 * self.TAU * np.linalg.norm(b.stress) / self.AMPLITUDE
            m_plus, m_minus, hessian = plus["moduli"][k], minus["moduli"][k], plus["moduli_hessian"][k]
            np.testing.assert_array_equal(hessian, minus["moduli_hessian"][k])  # the same base state
            for i, name in enumerate(("B", "A1", "A2", "G")):
                mean, first_order = (m_plus[i] + m_minus[i]) / 2, abs(m_plus[i] - m_minus[i]) / 2
                bound = r + 1e-3 * first_order
                self.assertLessEqual(abs(mean - hessian[i]), bound,
                                     f"probe {k} {name}: (+e) {m_plus[i] / k_star:.7f} (-e) {m_minus[i] / k_star:.7f} "
                                     f"Hessian {hessian[i] / k_star:.7f} k*, bound {bound / k_star:.2e} k*")

    def test_base_state_columns_equal_the_stored_base_states_recomputed(self):
        probes = self.file["stages/3_shear/probes"]
        count = len(probes["pressure"])
        self.assertEqual(count, 3, "probes at eps_dev = 0, 0.01, 0.02")
        for k in range(count):
            b = BruteForce(probes["base_states"][str(k)], np.zeros(3))
            col = {key: np.array(probes[key])[k] for key in probes if key != "base_states"}
            self.assertEqual(b.ambiguous, 0)
            self.assertGreater(b.contacts, b.n)
            self.assertEqual(col["coordination"], 2 * b.contacts / b.n)
            c_star = 2 * b.nonrattler_contacts / b.nonrattlers if b.nonrattlers else 0.0
            self.assertEqual(col["coordination_nonrattler"], c_star)
            self.assertLessEqual(abs(col["volume_fraction"] - b.volume_fraction), b.volume_fraction_bound)
            for prefix, tensor, bound in (("stress", b.stress, b.stress_bound), ("fabric", b.fabric, b.fabric_bound)):
                scale = 3 * bound + 16 * U * np.linalg.norm(tensor)  # as in RunColumns.check_stage
                iso = "pressure" if prefix == "stress" else "fabric_v"
                expected_iso = np.trace(tensor) / 3 if prefix == "stress" else np.trace(tensor)
                self.assertLessEqual(abs(col[iso] - expected_iso), scale, f"probe {k} {iso}")
                self.assertLessEqual(abs(col[prefix + "_dev"] - deviatoric(tensor)), 1.3 * scale, f"probe {k} {prefix}_dev")
                signed = math.sqrt(3) / 2 * (tensor[0, 0] - tensor[2, 2])
                self.assertLessEqual(abs(col[prefix + "_dev_signed"] - signed), scale, f"probe {k} {prefix}_dev_signed")
            # The probe's position on the path: eps_dev of the base state's box.
            self.assertLessEqual(abs(col["strain_dev"] - deviatoric(np.diag(b.strain))), 16 * U * np.abs(b.strain).sum())
            # Probes are taken at whole steps: within one step's growth of
            # eps_dev (0.02 over the stage's steps) of each multiple of 0.01.
            per_step = 0.02 / int(self.file["stages/3_shear"].attrs["steps"][0])
            self.assertLessEqual(abs(col["strain_dev"] - 0.01 * k), per_step, "probes every 0.01 of eps_dev")


class CollideJson(unittest.TestCase):
    """collide's JSON against the closed forms, masses from rho and the radii (no simulator state)."""

    def closed_forms(self, r1, r2, end):
        m1, m2 = sphere_mass(r1, RHO), sphere_mass(r2, RHO)
        m_red = m1 * m2 / (m1 + m2)
        eta = GAMMA / (2 * m_red)
        w0 = math.sqrt(K / m_red)
        w = math.sqrt(w0 * w0 - eta * eta)
        if end == "overlap":
            t_c = math.pi / w
        else:  # Schwager & Poschel 2007, eta < w0 / sqrt 2
            t_c = (math.pi - math.atan(2 * eta * w / (w * w - eta * eta))) / w
        t_max = math.atan2(w, eta) / w
        return {"e": math.exp(-eta * t_c), "t_c": t_c, "max_overlap_per_v0": math.exp(-eta * t_max) / w0,
                "dt": math.pi / w / 5000, "m_red": m_red, "w0": w0}

    def test_unequal_pairs_give_the_closed_forms(self):
        cases = [(r1, r2, end, v0, "double") for r1, r2 in (("0.5e-3", "1.5e-3"), ("2e-3", "0.2e-3"))
                 for end in ("overlap", "force") for v0 in ("1", "3")]
        # The wide precisions through the same command (the closed forms here are
        # double, so the double tolerances apply; the set-up in each precision
        # is checked exactly by Collide/<precision>.SetsUpTheDocumentedProblem).
        cases += [("0.5e-3", "1.5e-3", "force", "3", p) for p in ("long_double", "float128", "bin50")]
        for r1, r2, end, v0, precision in cases:
            out = json.loads(veridem("collide", "--r1", r1, "--r2", r2, "--end", end, "--v0", v0,
                                     "--precision", precision, "--json").stdout)
            x = self.closed_forms(float(r1), float(r2), end)
            label = f"{r1} + {r2} {end} v0 = {v0} {precision}"
            # The exact column and dt: closed forms evaluated in double here,
            # in 50 digits (e, t_c) or in double (dt) there: ~20 roundings,
            # condition <= 10 (atan, exp of eta t_c ~ 0.2).
            self.assertLessEqual(abs(out["e_exact"] / x["e"] - 1), 400 * U, label)
            self.assertLessEqual(abs(out["t_c_exact"] / x["t_c"] - 1), 400 * U, label)
            self.assertLessEqual(abs(out["max_overlap_exact"] / (float(v0) * x["max_overlap_per_v0"]) - 1), 400 * U, label)
            self.assertLessEqual(abs(out["dt"] / x["dt"] - 1), 32 * U, label)
            # The measured values within the first-order bound of
            # docs/verification.md (N = 5000, no background):
            # gamma dt/m_red (1 + 1/e) + (omega0 dt)^2, and 2 dt/t_c + gamma dt/m_red.
            jump = GAMMA * x["dt"] / x["m_red"]
            spring = (x["w0"] * x["dt"]) ** 2
            self.assertLessEqual(abs(out["e"] / x["e"] - 1), jump * (1 + 1 / x["e"]) + spring, label)
            self.assertLessEqual(abs(out["t_c"] / x["t_c"] - 1), 2 * x["dt"] / x["t_c"] + jump, label)
            # steps: the step at which the end was detected, the first after
            # t_start + t_c, t_start = gap / v0 = 0.3 pi / omega0 (the
            # documented frame, no background); within the t_c bound.
            t_end = 0.3 * math.pi / x["w0"] + x["t_c"]
            slack = (2 * x["dt"] / x["t_c"] + jump) * x["t_c"]
            self.assertGreaterEqual(out["steps"] * x["dt"], t_end - slack, label)
            self.assertLessEqual(out["steps"] * x["dt"], t_end + x["dt"] + slack, label)

    def test_separation_follows_the_free_flight_in_background_drag(self):
        """e_separation after a force end, with background drag: a closed form.

        At the force end k delta + gamma u = 0, so the spheres are still
        delta_e = gamma |u_e| / k apart in overlap, and fly apart with no
        contact force. For equal masses in the zero-momentum frame each sphere
        decays as exp(-a t), a = gamma_b / m, so u does too, and delta reaches
        0 when |u_e| (1 - exp(-a tau)) / a = delta_e: the velocity left is
        u_e (1 - a gamma / k), whatever u_e, so
            e_separation / e = 1 - gamma_b gamma / (m k)   (= 1 - 9.5e-4 here).
        Without drag the two are equal and a swap of e and e_separation in the
        JSON could not show; here it moves the ratio by 1.9e-3.
        Tolerance: the force's zero is located by linear interpolation of u
        over a step where the force's slope is continuous, error at most
        (omega0 dt)^2 / 8 of |u_e|, and in that step the clamped kick drops at
        most a half-step of the force's growth, (omega0 dt)^2 / 2; both below
        (omega0 dt)^2 (4e-7 at N = 5000; measured 2.9e-8). The free flight's
        own integration error, O((a dt)^2), is 1e-11.
        """
        for r, v0 in (("0.5e-3", "1"), ("0.5e-3", "3"), ("1.5e-3", "1")):
            out = json.loads(veridem("collide", "--r1", r, "--r2", r, "--gamma-b", str(GAMMA_B), "--end", "force",
                                     "--v0", v0, "--json").stdout)
            m = sphere_mass(float(r), RHO)
            w0 = math.sqrt(K / (m / 2))
            expected = 1 - GAMMA_B * GAMMA / (m * K)
            self.assertLessEqual(abs(out["e_separation"] / out["e"] - expected), (w0 * out["dt"]) ** 2,
                                 f"r = {r}, v0 = {v0}: e = {out['e']}, e_separation = {out['e_separation']}")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
