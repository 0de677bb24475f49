"""The accuracy-cost frontier's committed measurements (docs/figures/frontier*.csv) against their bounds and
against docs/accuracy-cost.md.

Run by ctest as: /usr/bin/python3 test_frontier_record.py

`scripts/frontier` takes about 3.5 minutes of benchmarks (bench_frontier, bench_probe_frontier) and writes
the CSVs that the page's tables and figures show. This test reads the committed CSVs:
* every probe row obeys the bound it is reported against: the round-off of the strain step's stress change
  within its a-priori bound (tests/moduli/test_prestrained_lattice.cpp), with no relaxation step and no
  contact changed on the Bravais lattice; the relaxed HCP G within the criterion's bound plus the bound on
  the O(e^2) term the mean of +-e keeps;
* the page's excerpt of the collision and packing runs, its velocity-Verlet row of the contact-phase table,
  its table of amplitudes and the range of the round-off's share of its bound are those CSVs' numbers at the
  digits it prints, so a page left behind after `scripts/frontier` is run again fails (the relaxation table,
  whose cells are ranges over N, is held only by the bounds above).
"""
import csv
import math
import re
import sys
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "support"))
from docs_pages import power_of_ten, scientific  # noqa: E402

FIGURES = ROOT / "docs" / "figures"
PAGE = (ROOT / "docs" / "accuracy-cost.md").read_text()
PRECISION_NAMES = {"float": "float", "double": "double", "long_double": "long double", "float128": "float128",
                   "bin50": "bin50"}


def rows(name):
    with open(FIGURES / name, newline="") as f:
        return list(csv.DictReader(f))


def table_after(header):
    """The rows of the page's table whose header line starts with `header`, as lists of cells."""
    lines = PAGE.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(header))
    table = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        table.append([cell.strip() for cell in line.strip("|").split("|")])
    return table


def short(value):
    """A CSV number as the excerpt prints it: two figures, e.g. 4.1e-02; empty when not measured."""
    return f"{float(value):.1e}" if value else ""


class FrontierRecord(unittest.TestCase):
    def test_every_probe_on_the_lattice_is_within_its_round_off_bound(self):
        amplitudes = rows("frontier-amplitudes.csv")
        self.assertGreater(len(amplitudes), 100)
        for row in amplitudes:
            with self.subTest(precision=row["precision"], amplitude=row["amplitude"]):
                self.assertLessEqual(float(row["dsigma_error"]), float(row["dsigma_bound"]))
                self.assertEqual((row["relaxation_steps"], row["contacts_changed"], row["relaxed"]), ("0", "0", "1"))

    def test_every_relaxed_hcp_probe_is_within_its_bounds(self):
        relaxation = rows("frontier-relaxation.csv")
        self.assertGreater(len(relaxation), 20)
        for row in relaxation:
            with self.subTest(precision=row["precision"], relaxation=row["relaxation"], N=row["tc_divisor"]):
                self.assertEqual(row["relaxed"], "1")
                self.assertLessEqual(float(row["G_error"]), float(row["criterion_bound"]) + float(row["series_bound"]))

    def test_the_excerpt_is_the_collision_and_packing_csv(self):
        measured = {(r["precision"], r["scheme"], r["tc_divisor"]): r for r in rows("frontier.csv")}
        excerpt = table_after("| precision | scheme | N | e error |")
        self.assertGreater(len(excerpt), 15)
        for cells in excerpt:
            with self.subTest(row=cells[:3]):
                r = measured[tuple(cells[:3])]
                substeps = float(r["substeps_per_step"]) if r["substeps_per_step"] else None
                expected = [short(r["e_error"]), short(r["t_c_error"]), short(r["energy_error"]), short(r["energy_drift"]),
                            f"{float(r['ns_per_particle_step']):.0f}" if r["ns_per_particle_step"] else "",
                            "" if substeps is None else "1" if substeps == 1 else f"{substeps:.3f}"]
                self.assertEqual(cells[3:], expected)

    def test_the_velocity_verlet_row_of_the_phase_table_is_the_csv(self):
        r = next(r for r in rows("frontier.csv")
                 if (r["precision"], r["scheme"], r["tc_divisor"]) == ("double", "velocity_verlet", "50"))
        cells = next(c for c in table_after("| scheme | precision | contact end | phases |") if c[0] == "`velocity_verlet`")
        self.assertEqual(cells[1:], ["double", "overlap", f"{r['phases']} (`bench_frontier`)", scientific(float(r["e_error"])),
                                     scientific(float(r["t_c_error"]))])

    def test_the_amplitude_table_and_the_round_off_range_are_the_csv(self):
        amplitudes = rows("frontier-amplitudes.csv")
        table = {cells[0]: cells[1:] for cells in table_after("| precision | best amplitude |")}
        for precision, name in PRECISION_NAMES.items():
            with self.subTest(precision=precision):
                own = [r for r in amplitudes if r["precision"] == precision]
                best = min(own, key=lambda r: float(r["moduli_error"]))
                at_default = next(r for r in own if math.isclose(float(r["amplitude"]), 1e-6))
                self.assertEqual(table[name], [power_of_ten(float(best["amplitude"])), scientific(float(best["moduli_error"])),
                                               scientific(float(at_default["moduli_error"])),
                                               scientific(float(at_default["dsigma_error"]))])
        share = [100 * float(r["dsigma_error"]) / float(r["dsigma_bound"]) for r in amplitudes]
        quoted = re.search(r"at ([0-9.]+)–([0-9.]+) % of the a-priori bound", PAGE)
        self.assertIsNotNone(quoted, "the page quotes the round-off's share of its bound")
        self.assertEqual(quoted.groups(), (f"{min(share):.1f}", f"{max(share):.1f}"))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
