"""docs/tutorial.md's commands, run, against the outputs it copies.

Run by ctest as: /usr/bin/python3 test_tutorial.py VERIDEM_BINARY

The tutorial shows a command in one code block and its output, trimmed, in the next (nothing between
them, or one sentence that introduces the output and ends with a colon). This test runs every such command block in order, as a reader would from the
repository root (a scratch folder with `build/bin` and `scenes` linked in, so the packing the run writes is
the one the snippets after it read), and checks that every line of the copied output is a line of what the
command prints. Times (`4.21 s`, `"seconds": 0.001`) are the machine's and are not compared. It also finds
the exact values of the tutorial's table of collision pairs in `collide`'s output. About 15 s.
"""
import re
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TUTORIAL = ROOT / "docs" / "tutorial.md"
VERIDEM = Path(sys.argv[1]).resolve()
COMMANDS = ("build/bin/veridem ", "for n in ", "/usr/bin/python3 - <<'EOF'")


def code_blocks(text):
    """The fenced code blocks of a page: (contents, the text between the previous block and this one)."""
    blocks = []
    for match in re.finditer(r"(.*?)^```[a-z]*\n(.*?)^```\n", text, flags=re.S | re.M):
        blocks.append((match.group(2), match.group(1)))
    return blocks


def without_times(line):
    line = re.sub(r'"seconds": [0-9.e+-]+', '"seconds": T', line)
    return re.sub(r"\b[0-9]+(\.[0-9]+)? s\b", "T s", line).rstrip()


def pairs(blocks):
    """(command, copied output) for each command block followed directly by an output block."""
    found = []
    for (command, _), (output, between) in zip(blocks, blocks[1:]):
        lead_in = between.strip()  # nothing, or a sentence introducing the output ("stdout ends with:")
        if command.startswith(COMMANDS) and (not lead_in or lead_in.endswith(":")) and not output.startswith(COMMANDS):
            found.append((command, output))
    return found


class Tutorial(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory(prefix="test_tutorial_")
        here = Path(cls.folder.name)
        (here / "build").mkdir()
        (here / "build" / "bin").symlink_to(VERIDEM.parent)
        (here / "scenes").symlink_to(ROOT / "scenes")
        cls.page = TUTORIAL.read_text()
        cls.runs = []
        for command, output in pairs(code_blocks(cls.page)):
            done = subprocess.run(["bash", "-c", command], cwd=here, capture_output=True, text=True)
            cls.runs.append((command, output, done))

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def test_every_copied_output_is_what_its_command_prints(self):
        self.assertGreaterEqual(len(self.runs), 12, "the tutorial's command and output blocks were not found")
        for command, output, done in self.runs:
            with self.subTest(command=command.splitlines()[0]):
                self.assertEqual(done.returncode, 0, done.stderr)
                printed = {without_times(line) for line in done.stdout.splitlines()}
                missing = [line for line in output.splitlines() if line.strip() and without_times(line) not in printed]
                self.assertEqual(missing, [], done.stdout)

    def test_the_table_of_pairs_has_the_exact_values_collide_prints(self):
        table = re.search(r"^\| pair \| e \(exact\) \| t_c \(exact\) \[µs\] \|\n\|[-|]+\|\n((?:\|.*\|\n)+)", self.page, re.M)
        self.assertIsNotNone(table)
        for row in table.group(1).splitlines():
            pair, e, t_c = [cell.strip() for cell in row.strip("|").split("|")]
            r1, r2 = re.match(r"([0-9.]+) \+ ([0-9.]+) mm", pair).groups()
            out = subprocess.run([VERIDEM, "collide", "--r1", f"{r1}e-3", "--r2", f"{r2}e-3"], capture_output=True,
                                 text=True, check=True).stdout
            exact = {name: line.split()[-2] for name in ("restitution e", "contact time t_c [us]")
                     for line in out.splitlines() if line.strip().startswith(name)}
            with self.subTest(pair=pair):
                self.assertEqual((e, t_c), (exact["restitution e"], exact["contact time t_c [us]"]))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
