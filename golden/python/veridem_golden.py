"""Read veridem's golden datasets and judge a candidate file against them.

The formats and the rule are docs/golden-format.md (schema `veridem-golden`
1.0, candidate format `veridem-candidate` 1.0). In short:

* ``load(DIR)`` reads every ``*.h5`` in DIR into plain objects (``Golden``,
  ``Case``, ``Inputs``, ``Particles``, ``Parameter``, ``Expected``) and
  validates what it reads; a malformed file raises ``GoldenFormatError``
  naming the file and the object.
* ``check(CANDIDATE, golden)`` judges a candidate: a candidate value c passes
  against a golden value g when the shapes are equal (a golden scalar also
  accepts shape (1,)) and every element satisfies

      |c - g| <= tolerance_abs + tolerance_rel * |g|

  NaN never passes; for ``rows-unordered`` both arrays are sorted by rows
  first; a quantity whose golden scheme is neither "any" nor the candidate's
  is skipped; a case or quantity no golden file has is unknown and fails.
* ``write_candidate(path, code, scheme, {case_id: {quantity: array}})``
  writes a candidate file.

Command line (Debian's /usr/bin/python3, which has h5py and numpy):

    veridem_golden.py check CANDIDATE.h5 [--golden DIR] [--json]
    veridem_golden.py list [--golden DIR]

``check`` exits 0 when everything compared passes and at least one value was
compared, 1 when a value fails (or nothing was compared), 2 when a file is
malformed, as `veridem check` does.
"""
import argparse
import json
import math
import os
import sys
from contextlib import contextmanager
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

import h5py
import numpy as np

GOLDEN_SCHEMA = "veridem-golden"
CANDIDATE_FORMAT = "veridem-candidate"
SUPPORTED_MAJOR_VERSION = 1
DEFAULT_GOLDEN_DIR = "golden/v1"

# docs/golden-format.md, "Families, cases and quantities": each family's file holds one kind of case.
KIND_OF_FAMILY = {
    "collisions": "collision",
    "energy": "energy",
    "packings": "packing",
    "lattices": "lattice_moduli",
    "moduli": "packing_moduli",
    "protocol": "protocol",
}
COMPARISONS = ("elementwise", "rows-unordered")
HORIZONS = ("stepwise", "statistic")
ANY_SCHEME = "any"
EXPECTED_STRING_ATTRIBUTES = ("units", "convention", "oracle", "scheme", "comparison", "horizon",
                              "tolerance_reason", "precision")


class GoldenFormatError(Exception):
    """A golden or candidate file that does not follow docs/golden-format.md."""

    def __init__(self, file, obj, problem):
        self.file = str(file)
        self.object = obj
        self.problem = problem
        super().__init__(f"{self.file}: {obj}: {problem}")


# ---------------------------------------------------------------- golden objects

@dataclass(eq=False)
class Parameter:
    """One input parameter: a float64 with its units and the exact decimal text veridem read, or a string."""
    name: str
    value: object
    units: str = None
    decimal: str = None

    def exact(self):
        """The decimal text as an exact Fraction (string parameters have none)."""
        return None if self.decimal is None else Fraction(self.decimal)


@dataclass(eq=False)
class Particles:
    """The H5MD-like initial state of input/particles/all; the box is [0, edges) in each direction."""
    box_edges: np.ndarray
    boundary: str
    id: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    radius: np.ndarray
    mass: np.ndarray

    @property
    def count(self):
        return len(self.id)


@dataclass(eq=False)
class Inputs:
    scene: str
    parameters: dict
    particles: Particles


@dataclass(eq=False)
class Expected:
    """One expected quantity: its value, the optional exact expansion, its attributes by name,
    and all of them (any extra ones too) in `attributes`."""
    name: str
    value: np.ndarray
    expansion: np.ndarray
    units: str
    convention: str
    oracle: str
    scheme: str
    comparison: str
    horizon: str
    tolerance_abs: float
    tolerance_rel: float
    tolerance_reason: str
    precision: str
    attributes: dict

    def exact(self):
        """The value as a Fraction (an object array of them when not a scalar).

        With value_expansion the exact sum of its terms (docs/output-format.md, "Exact values"),
        otherwise the float64 value itself, exactly."""
        terms = self.expansion if self.expansion is not None else self.value[..., np.newaxis]
        exact = np.empty(self.value.shape, dtype=object)
        for index in np.ndindex(self.value.shape):
            exact[index] = sum((Fraction(float(t)) for t in terms[index]), Fraction(0))
        return exact[()] if exact.shape == () else exact

    def allowed(self):
        """tolerance_abs + tolerance_rel * |g|, elementwise."""
        return self.tolerance_abs + self.tolerance_rel * np.abs(self.value)


@dataclass(eq=False)
class Case:
    id: str
    family: str
    kind: str
    comment: str
    flags: tuple
    file: Path
    inputs: Inputs
    expected: dict

    def has_flag(self, flag):
        return flag in self.flags


@dataclass(eq=False)
class GoldenFile:
    path: Path
    family: str
    schema_version: tuple
    header: str
    generator: str
    conventions: dict
    flags: dict
    case_ids: list


@dataclass(eq=False)
class Golden:
    """Every case of a golden directory; iterating yields the cases in file order, then id order."""
    directory: str
    files: list
    cases: dict
    flags: dict
    conventions: dict

    def __iter__(self):
        return iter(self.cases.values())

    def __len__(self):
        return len(self.cases)

    def __getitem__(self, case_id):
        return self.cases[case_id]

    def __contains__(self, case_id):
        return case_id in self.cases

    def with_flag(self, flag):
        return [case for case in self if case.has_flag(flag)]

    def of_kind(self, kind):
        return [case for case in self if case.kind == kind]

    def of_family(self, family):
        return [case for case in self if case.family == family]


# ---------------------------------------------------------------- reading HDF5 with named errors

# Limits against hostile files, the same as golden/cpp's reader.
MAX_RANK = 8
MAX_ELEMENTS = 1 << 24       # per dataset (128 MiB of float64)
MAX_FILE_ELEMENTS = 1 << 26  # per file
MAX_NAME_BYTES = 4096

# Files that failed to read, kept open (see _Reader.open).
_UNREADABLE_FILES = []


class _Reader:
    """Reads one HDF5 file, only through these methods, so that every failure is a GoldenFormatError
    naming the file and the object: a missing or mistyped object, a hostile name or shape, data kept
    outside the file, and a damaged file that makes h5py raise (named by the object last touched)."""

    def __init__(self, path, h5file):
        self.path = path
        self.file = h5file
        self.at = "/"
        self.elements_read = 0

    @classmethod
    @contextmanager
    def open(cls, path):
        """The file, read-only. A file that h5py failed to read is never closed: closing one whose
        metadata is damaged can crash the HDF5 library (the command line exits without closing it)."""
        try:
            h5file = h5py.File(path, "r")
        except (OSError, ValueError) as cause:
            raise GoldenFormatError(path, "/", f"is not a readable HDF5 file: {cause}") from None
        reader = cls(path, h5file)
        try:
            yield reader
        except GoldenFormatError:
            h5file.close()
            raise
        except (OSError, RuntimeError, ValueError, TypeError, KeyError) as cause:
            _UNREADABLE_FILES.append(h5file)
            raise reader.error(reader.at, f"cannot be read (a damaged file?): {cause}") from None
        h5file.close()

    def error(self, obj, problem):
        return GoldenFormatError(self.path, obj if isinstance(obj, str) else obj.name, problem)

    def names(self, group):
        """A group's member names, sorted: UTF-8 without control characters, each a hard link."""
        self.at = group.name
        names = []
        for raw in group.id:  # undecoded bytes
            if len(raw) > MAX_NAME_BYTES:
                raise self.error(group, f"holds a name of {len(raw)} bytes, more than {MAX_NAME_BYTES}")
            try:
                name = raw.decode("utf-8")
            except UnicodeDecodeError:
                raise self.error(group, f"holds a name that is not UTF-8: {raw!r}") from None
            if _has_control_characters(name):
                raise self.error(group, f"holds a name with control characters: {name!r}")
            self._require_hard_link(group, raw)
            names.append(name)
        return sorted(names)

    def member(self, parent, name):
        """The member `name` of a group, or None when there is none."""
        self.at = _join(parent.name, name)
        raw = name.encode("utf-8")
        if not parent.id.links.exists(raw):
            return None
        self._require_hard_link(parent, raw)
        return parent[name]

    def _require_hard_link(self, group, raw):
        if group.id.links.get_info(raw).type != h5py.h5l.TYPE_HARD:
            raise self.error(_join(group.name, raw.decode("utf-8", "replace")),
                             "is a soft or external link (only hard links are followed)")

    def group(self, parent, name):
        member = self.member(parent, name)
        if member is None:
            raise self.error(self.at, "missing group")
        if not isinstance(member, h5py.Group):
            raise self.error(self.at, "is not a group")
        return member

    def dataset(self, parent, name):
        member = self.member(parent, name)
        if member is None:
            raise self.error(self.at, "missing dataset")
        if not isinstance(member, h5py.Dataset):
            raise self.error(self.at, "is not a dataset")
        return member

    def attribute_names(self, obj):
        self.at = obj.name
        return sorted(obj.attrs)

    def attribute(self, obj, name):
        self.at = obj.name
        if name not in obj.attrs:
            raise self.error(obj, f"missing attribute {name!r}")
        return obj.attrs[name]

    def string_attribute(self, obj, name):
        text = _as_text(self.attribute(obj, name))
        if text is None:
            raise self.error(obj, f"attribute {name!r} is not a UTF-8 string")
        return text

    def one_line_attribute(self, obj, name):
        """A string attribute the report prints within one of its lines: a control character (a line
        break) could forge a line, so it is refused."""
        text = self.string_attribute(obj, name)
        if _has_control_characters(text):
            raise self.error(obj, f"attribute {name!r} holds control characters (it is printed as one line)")
        return text

    def float_attribute(self, obj, name):
        value = np.asarray(self.attribute(obj, name))
        if value.shape not in ((), (1,)) or value.dtype != np.float64:
            raise self.error(obj, f"attribute {name!r} is not a float64 scalar")
        return float(value.reshape(()))

    def version_attribute(self, obj, name):
        value = np.asarray(self.attribute(obj, name))
        if value.shape != (2,) or value.dtype.kind not in "iu":
            raise self.error(obj, f"attribute {name!r} is not int64[2]")
        return (int(value[0]), int(value[1]))

    def string_attributes(self, group):
        return {name: self.string_attribute(group, name) for name in self.attribute_names(group)}

    def string_dataset(self, dataset):
        if h5py.check_string_dtype(dataset.dtype) is None or dataset.shape != ():
            raise self.error(dataset, "is not a scalar string dataset")
        text = _as_text(self.read(dataset))
        if text is None:
            raise self.error(dataset, "is not a UTF-8 string")
        return text

    def float_dataset(self, dataset, shape=None):
        """A float64 dataset, optionally of a given shape (None in `shape` matches any length)."""
        if dataset.dtype != np.float64:
            raise self.error(dataset, f"is {dataset.dtype}, not float64")
        if shape is not None and not _shape_matches(dataset.shape, shape):
            raise self.error(dataset, f"has shape {dataset.shape}, expected {_shape_text(shape)}")
        return self.read(dataset)

    def read(self, dataset):
        """A dataset's values, unless its shape passes the limits, it keeps its data outside the
        file or its elements were never written."""
        self.at = dataset.name
        shape = dataset.shape
        if shape is None:
            raise self.error(dataset, "has a null dataspace")
        if len(shape) > MAX_RANK:
            raise self.error(dataset, f"has rank {len(shape)}, more than {MAX_RANK}")
        elements = math.prod(shape)
        if elements > MAX_ELEMENTS:
            raise self.error(dataset, f"has shape {shape}, more than {MAX_ELEMENTS} elements")
        self.elements_read += elements
        if self.elements_read > MAX_FILE_ELEMENTS:
            raise self.error(dataset, f"the file holds more than {MAX_FILE_ELEMENTS} elements in all")
        if dataset.is_virtual or dataset.external:
            raise self.error(dataset, "keeps its data outside the file (virtual or external storage)")
        if elements and dataset.id.get_storage_size() == 0:
            raise self.error(dataset, "holds no data (its elements were never written)")
        try:
            return dataset[()]
        except OSError:  # HDF5's message names only the plugin folder it searched: name the filter
            missing = _undecodable_filter(dataset)
            if not missing:
                raise
            raise self.error(dataset, f"cannot read: it is stored through {missing}, which this HDF5 library "
                                      "cannot decode; write it uncompressed or with gzip (deflate)") from None


def _undecodable_filter(dataset):
    """The first of a dataset's filters this library cannot decode, as 'HDF5 filter 32000 ("lzf")';
    "" when there is none."""
    properties = dataset.id.get_create_plist()
    for i in range(properties.get_nfilters()):
        code, _flags, _values, raw_name = properties.get_filter(i)
        if h5py.h5z.filter_avail(code):
            continue
        name = _as_text(raw_name)  # the file's text: shown only if printable
        return f"HDF5 filter {code}" + (f' ("{name}")' if name and not _has_control_characters(name) else "")
    return ""


def _join(parent, name):
    return parent.rstrip("/") + "/" + name


def _has_control_characters(text):
    """C0 controls and DEL: such a name or one-line text could break or forge the lines it is printed in."""
    return any(ord(c) < 0x20 or ord(c) == 0x7F for c in text)


def _as_text(value):
    """A str, or UTF-8 bytes decoded; None for anything else (h5py passes bytes that are not UTF-8
    into a str as surrogates)."""
    if isinstance(value, str):
        try:
            value.encode("utf-8")
        except UnicodeEncodeError:
            return None
        return value
    if isinstance(value, (bytes, np.bytes_)):
        try:
            return value.decode("utf-8")
        except UnicodeDecodeError:
            return None
    return None


def _shape_matches(actual, wanted):
    return len(actual) == len(wanted) and all(w is None or a == w for a, w in zip(actual, wanted))


def _shape_text(shape):
    return "[" + ", ".join("N" if n is None else str(n) for n in shape) + "]"


# ---------------------------------------------------------------- golden files

def load(directory=DEFAULT_GOLDEN_DIR):
    """Load every *.h5 in `directory` (in name order) into a Golden; raises GoldenFormatError."""
    directory = Path(directory)
    paths = sorted(directory.glob("*.h5"))
    if not paths:
        raise GoldenFormatError(directory, "/", "no golden files (*.h5) in the directory")
    files, cases, flags, conventions = [], {}, {}, {}
    for path in paths:
        golden_file, file_cases = read_golden_file(path)
        for case in file_cases:
            if case.id in cases:
                raise GoldenFormatError(path, f"/cases/{case.id}", f"case id also in {cases[case.id].file}")
            cases[case.id] = case
        _merge(flags, golden_file.flags, path, "/flags")
        _merge(conventions, golden_file.conventions, path, "/conventions")
        files.append(golden_file)
    return Golden(str(directory), files, cases, flags, conventions)


def _merge(merged, new, path, group):
    """Flags and conventions must mean the same in every file."""
    for name, text in new.items():
        if merged.setdefault(name, text) != text:
            raise GoldenFormatError(path, group, f"attribute {name!r} differs from an earlier file's")


def read_golden_file(path):
    """One golden file: its GoldenFile description and its cases."""
    path = Path(path)
    with _Reader.open(path) as reader:
        root = reader.file["/"]
        schema = reader.string_attribute(root, "schema")
        if schema != GOLDEN_SCHEMA:
            raise reader.error(root, f"schema is {schema!r}, not {GOLDEN_SCHEMA!r}")
        version = reader.version_attribute(root, "schema_version")
        if version[0] != SUPPORTED_MAJOR_VERSION:
            raise reader.error(root, f"schema_version {version[0]}.{version[1]} is not {SUPPORTED_MAJOR_VERSION}.x")
        family = reader.string_attribute(root, "family")
        if family not in KIND_OF_FAMILY:
            raise reader.error(root, f"family {family!r} is not one of {', '.join(KIND_OF_FAMILY)}")
        flags = reader.string_attributes(reader.group(root, "flags"))
        case_groups = reader.group(root, "cases")
        case_ids = reader.names(case_groups)
        if not case_ids:
            raise reader.error(case_groups, "holds no case")
        cases = [_read_case(reader, reader.member(case_groups, case_id), family, flags) for case_id in case_ids]
        golden_file = GoldenFile(
            path=path, family=family, schema_version=version,
            header=reader.string_attribute(root, "header"),
            generator=reader.string_attribute(root, "generator"),
            conventions=reader.string_attributes(reader.group(root, "conventions")),
            flags=flags, case_ids=[case.id for case in cases])
        return golden_file, cases


def _read_case(reader, group, family, known_flags):
    if not isinstance(group, h5py.Group):
        raise reader.error(group, "is not a group")
    kind = reader.string_attribute(group, "kind")
    if kind != KIND_OF_FAMILY[family]:
        raise reader.error(group, f"kind {kind!r} in a {family!r} file (expected {KIND_OF_FAMILY[family]!r})")
    flags = tuple(reader.string_attribute(group, "flags").split())
    for flag in flags:
        if flag not in known_flags:
            raise reader.error(group, f"flag {flag!r} is not listed in /flags")
    expected = reader.group(group, "expected")
    quantities = reader.names(expected)
    if not quantities:
        raise reader.error(expected, "holds no expected quantity")
    return Case(
        id=group.name.rsplit("/", 1)[-1], family=family, kind=kind,
        comment=reader.string_attribute(group, "comment"), flags=flags, file=reader.path,
        inputs=_read_inputs(reader, reader.group(group, "input")),
        expected={name: _read_expected(reader, reader.group(expected, name)) for name in quantities})


def _read_inputs(reader, group):
    parameters = reader.group(group, "parameters")
    return Inputs(
        scene=reader.string_dataset(reader.dataset(group, "scene")),
        parameters={name: _read_parameter(reader, reader.dataset(parameters, name))
                    for name in reader.names(parameters)},
        particles=_read_particles(reader, reader.group(reader.group(group, "particles"), "all")))


def _read_parameter(reader, dataset):
    name = dataset.name.rsplit("/", 1)[-1]
    if h5py.check_string_dtype(dataset.dtype) is not None:
        return Parameter(name, reader.string_dataset(dataset))
    value = reader.float_dataset(dataset, shape=())
    return Parameter(name, float(value), units=reader.string_attribute(dataset, "units"),
                     decimal=_decimal_attribute(reader, dataset))


def _decimal_attribute(reader, dataset):
    text = reader.string_attribute(dataset, "decimal")
    try:
        Fraction(text)
    except ValueError:
        raise reader.error(dataset, f"attribute 'decimal' {text!r} is not a decimal number") from None
    return text


def _read_particles(reader, group):
    box = reader.group(group, "box")
    dimension = np.asarray(reader.attribute(box, "dimension"))
    if dimension.shape not in ((), (1,)) or dimension.dtype.kind not in "iu" or int(dimension.reshape(())) != 3:
        raise reader.error(box, "attribute 'dimension' is not the integer 3")
    ids = reader.dataset(group, "id")
    if ids.dtype.kind not in "iu" or ids.ndim != 1:
        raise reader.error(ids, "is not an int64[N] dataset")
    id_values = reader.read(ids)
    if not np.array_equal(id_values, np.arange(len(id_values))):
        raise reader.error(ids, "is not 0 ... N-1")
    count = len(id_values)
    return Particles(
        box_edges=reader.float_dataset(reader.dataset(box, "edges"), shape=(3,)),
        boundary=_boundary(reader, box),
        id=id_values,
        position=reader.float_dataset(reader.dataset(group, "position"), shape=(count, 3)),
        velocity=reader.float_dataset(reader.dataset(group, "velocity"), shape=(count, 3)),
        radius=reader.float_dataset(reader.dataset(group, "radius"), shape=(count,)),
        mass=reader.float_dataset(reader.dataset(group, "mass"), shape=(count,)))


def _boundary(reader, box):
    """One boundary word per axis: "periodic periodic periodic" (or an array of three strings)."""
    value = reader.attribute(box, "boundary")
    words = [_as_text(word) for word in np.atleast_1d(value)]
    if None in words or len(" ".join(words).split()) != 3:
        raise reader.error(box, "attribute 'boundary' does not name one boundary per axis")
    return " ".join(words)


def _read_expected(reader, group):
    value_dataset = reader.dataset(group, "value")
    value = np.asarray(reader.float_dataset(value_dataset))
    if not np.all(np.isfinite(value)):
        raise reader.error(value_dataset, "has a NaN or infinite element")
    attributes = {name: _read_any_attribute(reader, group, name) for name in reader.attribute_names(group)}
    for name in EXPECTED_STRING_ATTRIBUTES:  # the scheme is printed in a skip line of the report
        read = reader.one_line_attribute if name == "scheme" else reader.string_attribute
        attributes[name] = read(group, name)
    for name in ("tolerance_abs", "tolerance_rel"):
        tolerance = reader.float_attribute(group, name)
        if not (math.isfinite(tolerance) and tolerance >= 0):
            raise reader.error(group, f"attribute {name!r} = {tolerance} is not a finite number >= 0")
        attributes[name] = tolerance
    _check_choice(reader, group, "comparison", attributes["comparison"], COMPARISONS)
    _check_choice(reader, group, "horizon", attributes["horizon"], HORIZONS)
    if attributes["comparison"] == "rows-unordered" and value.ndim == 0:
        raise reader.error(group, "compares rows-unordered but its value is a scalar")
    has_expansion = reader.member(group, "value_expansion") is not None
    expansion = _read_expansion(reader, group, value) if has_expansion else None
    named = {name: attributes[name] for name in EXPECTED_STRING_ATTRIBUTES + ("tolerance_abs", "tolerance_rel")}
    return Expected(name=group.name.rsplit("/", 1)[-1], value=value, expansion=expansion,
                    attributes=attributes, **named)


def _read_any_attribute(reader, group, name):
    value = reader.attribute(group, name)
    text = _as_text(value)
    return text if text is not None else value


def _check_choice(reader, group, name, value, choices):
    if value not in choices:
        raise reader.error(group, f"attribute {name!r} is {value!r}, not one of {', '.join(choices)}")


def _read_expansion(reader, group, value):
    """value_expansion: value's shape plus a trailing axis of terms, the first term the value itself."""
    dataset = reader.dataset(group, "value_expansion")
    expansion = np.asarray(reader.float_dataset(dataset, shape=value.shape + (None,)))
    if expansion.shape[-1] < 1 or not np.all(np.isfinite(expansion)):
        raise reader.error(dataset, "needs at least one term, all finite")
    if not np.array_equal(expansion[..., 0], value):
        raise reader.error(dataset, "its first term differs from value (docs/output-format.md, \"Exact values\")")
    return expansion


# ---------------------------------------------------------------- candidate files

@dataclass(eq=False)
class Candidate:
    path: str
    code: str
    scheme: str
    values: dict  # case id -> quantity -> float64 array


def write_candidate(path, code, scheme, values):
    """Write a candidate file: values is {case_id: {quantity: array-like}}, stored as float64."""
    with h5py.File(path, "w") as h5file:
        h5file.attrs["format"] = CANDIDATE_FORMAT
        h5file.attrs["format_version"] = np.array([1, 0], dtype=np.int64)
        h5file.attrs["code"] = code
        h5file.attrs["scheme"] = scheme
        cases = h5file.create_group("cases")
        for case_id, quantities in values.items():
            group = cases.create_group(case_id)
            for quantity, value in quantities.items():
                group.create_dataset(quantity, data=np.asarray(value, dtype=np.float64))


def read_candidate(path):
    """Read a candidate file; integer datasets are accepted and read as float64."""
    with _Reader.open(path) as reader:
        root = reader.file["/"]
        file_format = reader.string_attribute(root, "format")
        if file_format != CANDIDATE_FORMAT:
            raise reader.error(root, f"format is {file_format!r}, not {CANDIDATE_FORMAT!r}")
        version = reader.version_attribute(root, "format_version")
        if version[0] != SUPPORTED_MAJOR_VERSION:
            raise reader.error(root, f"format_version {version[0]}.{version[1]} is not {SUPPORTED_MAJOR_VERSION}.x")
        values = {}
        cases = reader.group(root, "cases")
        for case_id in reader.names(cases):
            group = reader.group(cases, case_id)
            values[case_id] = {name: _read_candidate_value(reader, reader.dataset(group, name))
                               for name in reader.names(group)}
        # both printed in the report's first line
        code, scheme = reader.one_line_attribute(root, "code"), reader.one_line_attribute(root, "scheme")
        return Candidate(str(path), code, scheme, values)


def _read_candidate_value(reader, dataset):
    if dataset.dtype.kind not in "fiu":
        raise reader.error(dataset, f"is {dataset.dtype}, not a real number dataset")
    return np.asarray(reader.read(dataset))  # its own type: judge() names a float narrower than float64


# ---------------------------------------------------------------- judging

@dataclass
class Row:
    """One compared quantity: the worst element's index and values, or a message (shape, NaN)."""
    case: str
    quantity: str
    passed: bool
    index: list = None
    candidate: float = None
    golden: float = None
    error: float = None
    allowed: float = None
    message: str = ""


@dataclass
class Skip:
    case: str
    quantity: str  # None: the whole case
    reason: str


@dataclass
class Report:
    golden: str
    candidate: str
    code: str
    scheme: str
    rows: list = field(default_factory=list)
    skipped: list = field(default_factory=list)
    unknown: list = field(default_factory=list)

    @property
    def passed(self):
        return sum(row.passed for row in self.rows)

    @property
    def failed(self):
        """Failed rows plus unknown entries (docs/golden-format.md: unknown entries count as failed)."""
        return sum(not row.passed for row in self.rows) + len(self.unknown)

    @property
    def skipped_count(self):
        return len(self.skipped)

    @property
    def ok(self):
        return self.failed == 0 and self.passed > 0

    @property
    def exit_status(self):
        return 0 if self.ok else 1

    def failures(self):
        return [row for row in self.rows if not row.passed]

    def as_json(self):
        return {
            "golden": self.golden, "candidate": self.candidate, "code": self.code, "scheme": self.scheme,
            "rows": [vars(row) for row in self.rows],
            "skipped": [vars(skip) for skip in self.skipped],
            "unknown": [vars(unknown) for unknown in self.unknown],
            "passed": self.passed, "failed": self.failed, "skipped_count": self.skipped_count,
        }

    def summary(self):
        return f"{self.passed} passed, {self.failed} failed, {self.skipped_count} skipped"

    def format_table(self):
        return "\n".join(_table_lines(self))


def judge(case_id, expected, candidate_value):
    """Judge one candidate array against one Expected by the rule of docs/golden-format.md.

    The shapes must be equal (a golden scalar also accepts shape (1,)); NaN (or infinity) fails;
    rows-unordered sorts both arrays by rows first; then every element needs
    |c - g| <= tolerance_abs + tolerance_rel * |g|. The row reports the worst element, the first
    with the largest error / allowed (0 for error 0, infinite for error > 0 with allowed 0): a
    failing element's ratio exceeds 1 even after rounding, so it is also the worst failing one.
    For rows-unordered its index is in the sorted arrays."""
    golden = expected.value
    given = np.asarray(candidate_value)
    narrow_type = f"float ({8 * given.dtype.itemsize}-bit)" if given.dtype.kind == "f" and given.dtype.itemsize < 8 else ""
    candidate = given.astype(np.float64)
    if golden.shape == () and candidate.shape == (1,):
        candidate = candidate.reshape(())
    if candidate.shape != golden.shape:
        return Row(case_id, expected.name, False,
                   message=f"shape {candidate.shape} differs from the golden shape {golden.shape}")
    not_finite = ~np.isfinite(candidate)
    if np.any(not_finite):
        index = np.unravel_index(np.argmax(not_finite), candidate.shape)
        return Row(case_id, expected.name, False, _index_list(index),
                   message=f"candidate is {candidate[index]} at index {_index_list(index)}")
    if expected.comparison == "rows-unordered":
        candidate, golden = _sorted_rows(candidate), _sorted_rows(golden)
    if golden.size == 0:
        return Row(case_id, expected.name, True, message="no elements")
    error = np.abs(candidate - golden)
    allowed = expected.tolerance_abs + expected.tolerance_rel * np.abs(golden)
    failing = np.count_nonzero(~(error <= allowed))
    index = np.unravel_index(np.argmax(_ratio(error, allowed)), golden.shape)
    message = f"{failing} of {golden.size} elements outside the tolerance" if failing else ""
    if failing and narrow_type:  # its rounding alone may exceed a double-precision tolerance: say so
        message += f" (the candidate stores it as {narrow_type}; the format asks for float64)"
    return Row(case_id, expected.name, failing == 0, _index_list(index), float(candidate[index]),
               float(golden[index]), float(error[index]), float(allowed[index]), message)


def _ratio(error, allowed):
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = error / allowed
    return np.where(error == 0, 0.0, ratio)  # error > 0 over allowed 0 is already infinite


def _sorted_rows(array):
    """The array with its rows (first axis) in lexicographic order."""
    if array.ndim == 0 or len(array) == 0:
        return array
    rows = array.reshape(len(array), -1)
    order = np.lexsort(rows.T[::-1])
    return array[order]


def _index_list(index):
    return [int(i) for i in index]


def check(candidate, golden=DEFAULT_GOLDEN_DIR):
    """Judge a candidate (a path or a Candidate) against golden cases (a directory or a Golden).

    Every golden quantity is compared, or skipped (not in the candidate; scheme neither "any" nor
    the candidate's); a golden case absent from the candidate is one skipped entry with quantity
    None. A candidate quantity its case leaves out but other cases of its kind judge is skipped;
    every other candidate case or quantity no golden file has is unknown. Raises GoldenFormatError."""
    if not isinstance(golden, Golden):
        golden = load(golden)
    if not isinstance(candidate, Candidate):
        candidate = read_candidate(candidate)
    report = Report(golden.directory, candidate.path, candidate.code, candidate.scheme)
    for case in golden:
        provided = candidate.values.get(case.id)
        if provided is None:
            report.skipped.append(Skip(case.id, None, "not in the candidate"))
            continue
        for name, expected in case.expected.items():
            if expected.scheme not in (ANY_SCHEME, candidate.scheme):
                given = " (its value is not judged)" if name in provided else ""
                report.skipped.append(
                    Skip(case.id, name, f"scheme {expected.scheme}; the candidate's is {candidate.scheme}{given}"))
            elif name not in provided:
                report.skipped.append(Skip(case.id, name, "not in the candidate"))
            else:
                report.rows.append(judge(case.id, expected, provided[name]))
    judged_by_kind = {}
    for case in golden:
        judged_by_kind.setdefault(case.kind, set()).update(case.expected)
    for case_id, quantities in candidate.values.items():
        if case_id not in golden:
            report.unknown += [Skip(case_id, name, "no such case in the golden files") for name in quantities]
            if not quantities:
                report.unknown.append(Skip(case_id, None, "no such case in the golden files"))
            continue
        kind = golden[case_id].kind
        for name in quantities:
            if name in golden[case_id].expected:
                continue
            if name in judged_by_kind[kind]:
                # A quantity its kind judges but this case leaves out (a collision's e where its bound exceeds 0.5).
                report.skipped.append(Skip(case_id, name, f"not judged in this case (other {kind} cases judge it)"))
            else:
                report.unknown.append(Skip(case_id, name, f"no such quantity in the {kind} cases"))
    return report


# ---------------------------------------------------------------- printing

def _table_lines(report):
    header = ("case", "quantity", "index", "candidate", "golden", "error", "allowed", "result")
    table = [header] + [_row_cells(row) for row in report.rows]
    widths = [max(len(cells[i]) for cells in table) for i in range(len(header))]
    lines = ["  ".join(cell.ljust(width) for cell, width in zip(cells, widths)).rstrip() for cells in table]
    lines += [f"  {row.case} {row.quantity}: {row.message}" for row in report.rows if row.message]
    if report.skipped:
        lines.append("skipped:")
        lines += [f"  {skip.case} {skip.quantity or '(all)'}: {skip.reason}" for skip in report.skipped]
    if report.unknown:
        lines.append("unknown (failed):")
        lines += [f"  {entry.case} {entry.quantity or '(all)'}: {entry.reason}" for entry in report.unknown]
    lines.append(report.summary())
    return lines


def _row_cells(row):
    def exact(value):  # the shortest text that reads back as the same double
        return "-" if value is None else repr(value)

    def short(value):
        return "-" if value is None else f"{value:.3g}"
    index = "-" if row.index is None else "[" + ",".join(map(str, row.index)) + "]"
    return (row.case, row.quantity, index, exact(row.candidate), exact(row.golden),
            short(row.error), short(row.allowed), "PASS" if row.passed else "FAIL")


def _list_lines(golden):
    lines = []
    for golden_file in golden.files:
        lines.append(f"{golden_file.path.name} ({golden_file.family}, {len(golden_file.case_ids)} cases)")
        for case_id in golden_file.case_ids:
            case = golden[case_id]
            lines.append(f"  {case.id}  [{' '.join(case.flags)}]  {case.comment}")
    lines.append("flags:")
    lines += [f"  {name}: {text}" for name, text in sorted(golden.flags.items())]
    return lines


# ---------------------------------------------------------------- command line

def main(argv=None):
    parser = argparse.ArgumentParser(prog="veridem_golden.py", description=__doc__.split("\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    check_parser = commands.add_parser("check", help="judge a candidate file against the golden files")
    check_parser.add_argument("candidate")
    check_parser.add_argument("--golden", default=DEFAULT_GOLDEN_DIR)
    check_parser.add_argument("--json", action="store_true")
    list_parser = commands.add_parser("list", help="list the golden cases with their flags and comments")
    list_parser.add_argument("--golden", default=DEFAULT_GOLDEN_DIR)
    arguments = parser.parse_args(argv)
    try:
        if arguments.command == "list":
            print("\n".join(_list_lines(load(arguments.golden))))
            return 0
        report = check(arguments.candidate, arguments.golden)
    except GoldenFormatError as error:
        print(f"veridem_golden.py: error: {error}", file=sys.stderr)
        return 2
    print(json.dumps(report.as_json(), indent=1) if arguments.json else report.format_table())
    return report.exit_status


def main_isolated(argv=None):
    """main() in a child process: damaged bytes can crash the HDF5 library itself (in reading or in
    closing a file it failed to read), and such a crash is a malformed file, exit status 2."""
    child = os.fork()
    if child == 0:
        status = main(argv)
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(status)  # without closing files h5py failed to read (see _Reader.open)
    _, wait_status = os.waitpid(child, 0)
    if os.WIFSIGNALED(wait_status):
        print(f"veridem_golden.py: error: the HDF5 library crashed (signal {os.WTERMSIG(wait_status)}) "
              "reading the files: one of them is damaged", file=sys.stderr)
        return 2
    return os.WEXITSTATUS(wait_status)


if __name__ == "__main__":
    sys.exit(main_isolated())
