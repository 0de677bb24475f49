#!/usr/bin/python3
"""LIGGGHTS against the golden set (docs/liggghts.md), whenever liggghts is installed.

    test_liggghts.py VERIDEM [unittest options]

* the translation of veridem's LAMMPS deck refuses what it cannot translate
  (a Hertzian spring with a dashpot, a command without a rule), naming it;
* a FIRE minimisation becomes damped dynamics to the same contact-force
  tolerance, and a relaxation short of it fails the case;
* scripts/liggghts-candidate + `veridem check`: LIGGGHTS passes every case of
  the families it can run whose conventions it shares, fails exactly the
  documented ones (the deforming-box energy cases, as LAMMPS), and its
  positions equal the golden ones bit for bit in every collision;
* a planted dashpot error survives the translation and fails `veridem check`
  with the right case and quantities.
"""
import argparse
import re
import shutil
import sys
import tempfile
import unittest
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[2]
GOLDEN = REPOSITORY / "golden" / "v1"
CANDIDATE_SCRIPT = REPOSITORY / "scripts" / "liggghts-candidate"
VERIDEM = None  # set from the command line
LIGGGHTS = shutil.which("liggghts")

sys.path.insert(0, str(REPOSITORY / "golden" / "python"))
sys.path.insert(0, str(REPOSITORY / "scripts"))
import script_modules  # noqa: E402
sys.path.insert(0, str(Path(__file__).resolve().parent))
import candidate_runs  # noqa: E402
import veridem_golden  # noqa: E402


def load_candidate_module():
    return script_modules.load("liggghts-candidate")


LINEAR_PAIR = "pair_coeff * * hooke 1e8 1 tangential linear_nohistory 0 0 damping velocity limit_damping"


class Translation(unittest.TestCase):
    def setUp(self):
        self.lg = load_candidate_module()

    def test_the_linear_law_becomes_hooke_stiffness_with_absolute_damping_and_the_clamp(self):
        deck = self.lg.translate("pair_style granular\n" + LINEAR_PAIR + "\n", atom_types=1)
        self.assertIn("fix kn all property/global kn peratomtypepair 1 1e8", deck)
        self.assertIn("fix gamman_abs all property/global gamman_abs peratomtypepair 1 1", deck)
        self.assertRegex(deck, r"pair_style gran model hooke/stiffness tangential off absolute_damping on "
                               r"tangential_damping off limitForce on")
        self.assertNotIn("granular", deck)
        unclamped = self.lg.translate(LINEAR_PAIR.replace(" limit_damping", "") + "\n", atom_types=2)
        self.assertIn("limitForce off", unclamped)
        self.assertIn("peratomtypepair 2 1e8 1e8 1e8 1e8", unclamped)

    def test_a_hertzian_spring_with_a_dashpot_is_refused_with_the_reason(self):
        with self.assertRaisesRegex(RuntimeError, "Hertzian spring with a dashpot"):
            self.lg.translate(LINEAR_PAIR.replace("hooke", "hertz") + "\n", atom_types=1)
        undamped = self.lg.translate("pair_coeff * * hertz 1e9 0 tangential linear_nohistory 0 0 damping velocity\n", 1)
        self.assertIn("hertz/stiffness", undamped)

    def test_a_command_without_a_rule_fails_naming_its_line(self):
        with self.assertRaisesRegex(RuntimeError, r"line 2 .*min_style cg"):
            self.lg.translate("units si\nmin_style cg\n", atom_types=1)
        with self.assertRaisesRegex(RuntimeError, r"line 1 .*fix m all momentum"):
            self.lg.translate("fix m all momentum 1 linear 1 1 1\n", atom_types=1)

    def test_a_fire_minimisation_becomes_damped_dynamics_to_the_same_contact_force_tolerance(self):
        deck = self.lg.translate("thermo_style custom step c_ke\nthermo_modify norm no\nmin_style fire\n"
                                 "minimize 0.0 3.5e-06 1000000 2000000\nrun 0\n"
                                 "read_dump base.dump 0 x y z box yes\n", atom_types=1, box=("0.01", "0.02", "0.03"))
        self.assertIn("variable contact_f2 atom f_contact_force[1]^2+f_contact_force[2]^2+f_contact_force[3]^2", deck)
        self.assertIn('if "${contact_norm} < 3.5e-06" then "jump SELF relax_1_done"', deck)
        self.assertIn(f"fix relax_drag all viscous {self.lg.RELAX_DRAG!r}", deck)
        # after the relaxation: no drag, at rest, the main thermo output back before the virial's run 0
        after = deck[deck.index("label relax_1_done"):]
        self.assertLess(after.index("unfix relax_drag"), after.index("run 0"))
        self.assertLess(after.index("velocity all set 0 0 0"), after.index("run 0"))
        self.assertLess(after.index("thermo_style custom step c_ke xlo xhi"), after.index("run 0"))
        self.assertIn("change_box all x final 0 0.01 y final 0 0.02 z final 0 0.03\n"
                      "read_dump base.dump 0 x y z radius box no", deck)

    def test_a_pair_law_for_one_type_pair_is_refused(self):
        with self.assertRaisesRegex(RuntimeError, "line 1 .*type pair 1 2"):
            self.lg.translate(LINEAR_PAIR.replace("* *", "1 2") + "\n", atom_types=2)

    def test_a_relaxation_short_of_its_tolerance_fails_the_case(self):
        folder = Path(tempfile.mkdtemp(prefix="test_liggghts_"))
        try:
            reports = [f"relaxation {k}: contact force norm {norm} N, tolerance 3.5e-06 N"
                       for k, norm in enumerate(["1e-06", "2e-06", "3.5e-06", "1e-06"], 1)]
            (folder / "log.lammps").write_text("\n".join(reports) + "\n")
            with self.assertRaisesRegex(RuntimeError, "did not reach the force tolerance"):
                self.lg.relaxed_moduli_quantities({}, folder)
        finally:
            shutil.rmtree(folder)


class OutputLayout(unittest.TestCase):
    """LIGGGHTS's log and dumps put in LAMMPS's layout, on a hand-made deck whose box changes every step."""
    THERMO = ["Step", "c_ke"]
    BOXES = {0: "0 0.0101 0 0.0202 0 0.0303", 1: "0 0.01011 0 0.02022 0 0.03033"}

    def setUp(self):
        self.lg = load_candidate_module()
        self.deck = Path(tempfile.mkdtemp(prefix="test_liggghts_layout_"))
        (self.deck / "in.liggghts").write_text("dump d all custom 1 a.dump id x\nrun 1\nundump d\n")
        rows = "".join(f"{step} 0.5 {box}\n" for step, box in self.BOXES.items())
        (self.deck / "log.liggghts").write_text("Step ke Xlo Xhi Ylo Yhi Zlo Zhi\n" + rows + "Loop time of 0 on 1 procs\n")

    def tearDown(self):
        shutil.rmtree(self.deck)

    def write_dump(self, steps):
        frames = [f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 0.0101\n"
                  "0 0.0202\n0 0.0303\nITEM: ATOMS id x\n1 0.005\n" for step in steps]
        (self.deck / "a.dump").write_text("".join(frames))

    def test_each_dumped_box_is_the_thermo_lines_exact_box_of_its_step(self):
        self.write_dump([0, 1])
        self.lg.to_lammps_layout(self.deck, self.THERMO)
        frames = self.lg.lc.read_dump(self.deck / "a.dump")
        for step, lo, hi, _ in frames:
            self.assertEqual([v for bounds in zip(lo, hi) for v in bounds], [float(v) for v in self.BOXES[step].split()])
        self.assertEqual(self.lg.lc.read_thermo(self.deck / "log.lammps")[0].tolist(), [[0, 0.5], [1, 0.5]])

    def test_a_dumped_step_without_a_thermo_line_fails(self):
        self.write_dump([0, 2])
        with self.assertRaisesRegex(RuntimeError, "step 2 has no thermo line"):
            self.lg.to_lammps_layout(self.deck, self.THERMO)


def deforming(scene):
    return re.search(r'^type\s*=\s*"(compress|shear)"', scene, flags=re.M) is not None


@unittest.skipUnless(LIGGGHTS, "liggghts not installed")
@unittest.skipUnless((GOLDEN / "collisions.h5").exists(), "no golden/v1/collisions.h5")
class AgainstTheGoldenSet(unittest.TestCase):
    def setUp(self):
        self.folder = Path(tempfile.mkdtemp(prefix="test_liggghts_"))

    def tearDown(self):
        shutil.rmtree(self.folder, ignore_errors=True)

    def candidate(self, name, *options):
        return candidate_runs.judged(self, CANDIDATE_SCRIPT, self.folder / f"{name}.h5", VERIDEM, GOLDEN, *options)

    def test_liggghts_passes_the_shared_conventions_and_fails_exactly_the_documented_cases(self):
        golden = veridem_golden.load(GOLDEN)
        families = ("collisions", "energy", "packings", "lattices", "moduli")
        report = self.candidate("liggghts")
        self.assertEqual(report["unknown"], [])
        runnable = {c.id for c in golden if c.family in families
                    and any(q.scheme in ("any", "velocity-verlet-halfstep") for q in c.expected.values())}
        self.assertEqual({row["case"] for row in report["rows"]}, runnable)
        documented = {c.id for c in golden if c.family == "energy" and deforming(c.inputs.scene)}
        self.assertEqual({case for case, _ in candidate_runs.failures(report)}, documented)
        # by LAMMPS's margins (docs/lammps.md: at most 2.5e-4 relative, E_kin of the shear), not more: a box
        # left at its first value in the dumps would make E_el wrong by 4e-3 relative
        for row in report["rows"]:
            if not row["passed"]:
                self.assertLess(row["error"], 1e-3 * abs(row["golden"]), row)
        self.assertGreater(report["passed"], 250)
        # the same fix nve and pair force as LAMMPS: every position of every collision exactly veridem's
        positions = [row for row in report["rows"] if row["quantity"] == "position"]
        self.assertEqual(len(positions), len({c for c in runnable if c.startswith("collision")}))
        self.assertEqual(max(row["error"] for row in positions), 0)

    def test_a_relaxation_out_of_rounds_fails_the_moduli_case(self):
        lg = load_candidate_module()
        lg.RELAX_ROUNDS = 1  # 1000 steps: short of the tolerance (the relaxations take 11 000 to 13 000)
        golden = veridem_golden.load(GOLDEN)
        case = next(c for c in golden if c.id == "moduli-128-nu0.70")
        args = argparse.Namespace(veridem=VERIDEM, binary=LIGGGHTS, np=1, plant=None)
        info, deck = lg.lc.run_case(case, "moduli", GOLDEN / "moduli.h5", args, self.folder, lg.LIGGGHTS)
        with self.assertRaisesRegex(RuntimeError, "did not reach the force tolerance"):
            lg.relaxed_moduli_quantities(info, deck)

    def test_masses_2_percent_too_heavy_and_the_hertz_constant_without_its_4_3_fail_as_for_lammps(self):
        case, packing = "collision-0.5+1.5mm-gamma1-gammab0.1-force-dt200", "packing-128-nu0.800"
        report = self.candidate("mass", "--plant", "reduced-mass", "--case", case, "--case", packing)
        self.assertEqual(candidate_runs.failures(report), {(case, "max_overlap"), (case, "position"), (case, "velocity")})
        hertz, linear = "collision-hertz-0.5+1.5mm-gamma0-gammab0-overlap-dt50", "collision-1+1mm-gamma0-gammab0-overlap-dt200"
        report = self.candidate("hertz", "--plant", "hertz-modulus", "--case", hertz, "--case", linear)
        self.assertEqual(candidate_runs.failures(report), {(hertz, q) for q in ("e", "t_c", "max_overlap", "position", "velocity")})

    def test_a_dashpot_5_percent_too_strong_fails_e_and_the_trajectory(self):
        damped, undamped = "collision-0.5+0.5mm-gamma1-gammab0-overlap-dt200", "collision-1+1mm-gamma0-gammab0-overlap-dt200"
        report = self.candidate("dashpot", "--plant", "dashpot-5pc", "--case", damped, "--case", undamped)
        self.assertEqual(candidate_runs.failures(report), {(damped, "e"), (damped, "position"), (damped, "velocity")})


if __name__ == "__main__":
    VERIDEM = sys.argv.pop(1)
    unittest.main()
