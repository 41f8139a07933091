"""Property tests of ``pipeweld urdf`` (issue 23): any input renders a valid URDF or is refused.

The cheapest command, so the one that takes the most draws: ``--set`` values of every
section the URDF reads (in range, out of range, wrong types, arbitrary text), its
options (``--pipe-diameter``, ``--placement``, ``--scale-links``, ``--workcell``), and
configuration files written from drawn sections, some with a key or a section given
twice or cut short. A valid URDF parses, holds finite numbers only and builds a
Pinocchio model of the six joints; a refusal is one line naming what is at fault.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, event, example, given, settings
from hypothesis import strategies as st

from pipeweld.config.loading import load_config
from pipeweld.parts.actuators import all_actuators
from pipeweld.parts.materials import load_materials
from tests.properties.cli_support import (
    NON_FINITE,
    check_ends_well,
    overrides,
    run_cli,
    set_args,
    workspace,
    yaml_value,
)

PAPER = load_config()
L = PAPER.robot.link_lengths
ACTUATORS = sorted(a.name for a in all_actuators())
#: URDF attributes that hold numbers.
NUMERIC = {"xyz", "rpy", "value", "lower", "upper", "effort", "velocity", "mass", "ixx", "iyy",
           "izz", "ixy", "ixz", "iyz", "size", "length", "radius", "armature", "damping",
           "friction", "scale"}

#: Meaningful ranges of the fields the URDF reads.
INSIDE = {
    "robot.link_lengths": st.tuples(*(st.floats(0.3, 4.0) for _ in L)).map(list),
    "robot.width": st.floats(0.005, 0.1),
    "robot.thickness": st.floats(0.001, 0.02),
    "robot.density": st.floats(100.0, 10000.0),
    "robot.torch_mass": st.floats(0.0, 100.0),
    "robot.joint_limit": st.floats(0.1, 20.0),
    "robot.velocity_limit": st.floats(0.01, 10.0),
    "robot.effort_limit": st.floats(1.0, 1e5),
    "robot.plinth_travel": st.tuples(st.floats(0.0, 3.0), st.floats(4.0, 20.0)).map(list),
    "robot.actuators": st.lists(st.sampled_from(["", *ACTUATORS]), min_size=6, max_size=6),
    "pipe.diameter": st.floats(0.1, 3.0),
    "pipe.distance": st.floats(0.5, 10.0),
    "pipe.centre_height": st.floats(1.6, 9.9),
    "pipe.length": st.floats(0.1, 10.0),
    "torch.length": st.floats(0.01, 0.5),
    "torch.radius": st.floats(0.001, 0.05),
    "torch.stickout": st.floats(0.0, 0.05),
    "construction.kind": st.sampled_from(["stacked", "coplanar"]),
    "construction.side": st.sampled_from(["+y", "-y"]),
    "construction.column": st.sampled_from(["auto", "behind", "in_plane"]),
    "construction.gap": st.floats(0.001, 0.05),
    "structure.material": st.sampled_from(sorted(load_materials())),
    "motors.gear_ratios": st.lists(st.floats(1.0, 200.0), min_size=6, max_size=6),
}

#: Values out of range, per field.
OUTSIDE = {
    "robot.link_lengths": [[1.0, 2.0], [1e300, *L[1:]], [math.nan, *L[1:]], [-1.0, *L[1:]],
                           [1e-300, *L[1:]], "abc", [*L, 1.0], [], [[1.0], *L[1:]]],
    "robot.width": [*NON_FINITE, 0.0, 1e-300, 1e300, -0.03, "wide"],
    "robot.thickness": [*NON_FINITE, 0.0, 1e300, [0.004]],
    "robot.density": [*NON_FINITE, 0.0, -1.0, 1e-300, 1e300, True, "''"],
    "robot.torch_mass": [*NON_FINITE, -1.0, 1e300],
    "robot.joint_limit": [*NON_FINITE, 0.0, -1.0, 1e300],
    "robot.velocity_limit": [*NON_FINITE, 0.0, 1e-300],
    "robot.effort_limit": [*NON_FINITE, -5.0, 1e300],
    "robot.plinth_travel": [[10.0, 0.0], [0.0], [0.0, math.inf], [-1.0, 5.0], "up"],
    "robot.actuators": [["nope"] * 6, ["NEMA17-0.59Nm"] * 5, [1, 2, 3, 4, 5, 6],
                        ["NEMA17-0.59Nm+nogear", "", "", "", "", ""]],
    "robot.profiles": [["nope"] * 5, ["pmma_bar_20x3"] * 4, ["pmma_bar_120x3"] * 5],
    "pipe.diameter": [*NON_FINITE, 0.0, -1.0, 1e-300, 1e300, "abc"],
    "pipe.distance": [*NON_FINITE, -3.0, 0.0, 1e300],
    "pipe.centre_height": [*NON_FINITE, -1.0, 0.0, 1e300, 11.0],
    "pipe.length": [*NON_FINITE, 1e-300, 0.0],
    "torch.length": [*NON_FINITE, 0.0, 5.0, 1e300],
    "torch.radius": [*NON_FINITE, 0.0, 1e300],
    "torch.stickout": [*NON_FINITE, -0.01, 1e300],
    "construction.kind": ["layered", 3, None],
    "construction.side": ["+x", "y"],
    "construction.column": ["beside", False],
    "construction.gap": [*NON_FINITE, 0.0, 1e300],
    "structure.material": ["unobtainium", 5, None],
    "structure.stations": [1.5, -3, "'41'", 1e300, 10**30],
    "motors.gear_ratios": [[1.0, 2.0], [0.0] * 6, [math.inf] * 6],
    "motors.efficiencies": [[2.0] * 6, [0.0] * 6],
    "robot.colour": ["red"],
    "robots.density": [1190.0],
}

#: Options: (option, value text) and whether it is out of range.
OPTIONS = {
    "--pipe-diameter": [("0.5", False), ("1.5", False), ("nan", True), ("inf", True),
                        ("-1", True), ("1e-300", True), ("1e300", True)],
    "--scale-links": [("0.5", False), ("1.2", False), ("nan", True), ("0", True),
                      ("-1", True), ("1e300", True)],
    "--placement": [("keep-surface", False), ("keep-centre", False), ("sideways", True)],
}
#: What a refusal of an option may name (the option, or the field it sets).
OPTION_NAMES = {"--pipe-diameter": ["--pipe-diameter", "pipe."],
                "--scale-links": ["--scale-links", "robot.link_lengths"],
                "--placement": ["--placement", "placement"]}


def _finite_numbers(root: ET.Element) -> None:
    for el in root.iter():
        for key, value in el.attrib.items():
            if key in NUMERIC:
                numbers = [float(x) for x in value.split()]
                assert all(math.isfinite(x) for x in numbers), (el.tag, key, value)


def _complete_urdf(path: Path, status: int) -> None:
    """A robot URDF: parses, finite numbers, a Pinocchio model of q1..q6."""
    import pinocchio as pin

    assert status == 0
    text = path.read_text(encoding="utf-8")
    root = ET.fromstring(text)
    assert root.tag == "robot"
    _finite_numbers(root)
    model = pin.buildModelFromXML(text)
    assert model.nq == 6, model.nq


def _check_workcell(path: Path) -> None:
    root = ET.parse(path).getroot()
    assert root.tag == "robot"
    _finite_numbers(root)


@st.composite
def urdf_arguments(draw: st.DrawFn) -> tuple[list[str], list[str], bool]:
    """Arguments of ``pipeweld urdf`` (less -o), what a refusal must name, --workcell."""
    fields, bad = draw(overrides(INSIDE, OUTSIDE, p_inside=0.25, p_outside=0.5))
    args = set_args(fields)
    names = [] if bad is None else [bad.split(".")[0] if bad.startswith("robots") else bad]
    if draw(st.integers(0, 9)) == 0:  # a --set of arbitrary text
        key = draw(st.sampled_from(sorted(INSIDE)))
        text = draw(st.text(max_size=12))
        args += ["--set", f"{key}={text}"]
        names = [*names, key]
    for option, values in OPTIONS.items():
        if draw(st.integers(0, 3)) == 0:
            value, out = draw(st.sampled_from(values))
            args += [option, value]
            if out:
                names += OPTION_NAMES[option]
    if draw(st.integers(0, 19)) == 0:
        args += ["--set", draw(st.sampled_from(["density=1", "robot.density", "a.b.c=1"]))]
        names += ["--set", "a.b"]
    return args, names, draw(st.booleans())


def _urdf_ends_well(args: list[str], names: list[str], workcell: bool) -> str:
    with workspace() as ws:
        robot = ws.parent / "out.urdf"
        cell = ws.parent / "cell.urdf"
        argv = ["urdf", *args, "-o", str(robot), "--quiet"]
        if workcell:
            argv += ["--workcell", str(cell)]
        run = run_cli(argv)
        if workcell and run.status == 0:  # the workcell is the second output
            _check_workcell(cell)
            cell.unlink()
        return check_ends_well(run, "urdf", ws, robot, _complete_urdf, names)


@settings(max_examples=40, deadline=None, phases=[Phase.explicit, Phase.generate],
          suppress_health_check=[HealthCheck.too_slow])
@example(args=(set_args({"robot.density": math.nan}), ["robot.density"], False))
@example(args=(["--scale-links", "0.5", "--pipe-diameter", "1.5"], [], True))
@given(args=urdf_arguments())
def test_every_urdf_input_renders_a_valid_urdf_or_is_refused_in_one_line(args):
    event(_urdf_ends_well(*args))


# --------------------------------------------------------------------------- config files
@st.composite
def config_files(draw: st.DrawFn) -> tuple[str, str | None]:
    """A config file's text from drawn sections, and the duplicate message it must give.

    With probability ~1/2 a key of a section (or a whole section) is given again further
    down; the expected message names the dotted key and both lines.
    """
    fields = draw(st.dictionaries(st.sampled_from(sorted(INSIDE)), st.none(), min_size=1,
                                  max_size=6))
    sections: dict[str, dict[str, str]] = {}
    for key in fields:
        section, _, name = key.partition(".")
        sections.setdefault(section, {})[name] = yaml_value(draw(INSIDE[key]))
    lines: list[str] = [draw(st.sampled_from(["", "# a configuration", "---"]))]
    where: dict[str, int] = {}  # dotted key (or section) -> its line (1-based)
    for section, keys in sections.items():
        lines.append(f"{section}:")
        where[section] = len(lines)
        for name, text in keys.items():
            lines.append(f"  {name}: {text}")
            where[f"{section}.{name}"] = len(lines)
    expected = None
    kind = draw(st.sampled_from(["none", "key", "section"]))
    if kind == "key":
        dotted = draw(st.sampled_from(sorted(k for k in where if "." in k)))
        section, _, name = dotted.partition(".")
        last = max(line for k, line in where.items() if k.startswith(section + ".")
                   or k == section)
        lines.insert(last, f"  {name}: {sections[section][name]}")
        # a key of a later section moved down by one: only the duplicate's lines matter
        expected = f"key {dotted!r} given twice (lines {where[dotted]} and {last + 1})"
    elif kind == "section":
        section = draw(st.sampled_from(sorted(sections)))
        lines += [f"{section}:", "  {}".format(next(iter(sections[section].items()))[0]
                                               + ": " + next(iter(sections[section].values())))]
        expected = f"key {section!r} given twice (lines {where[section]} and {len(lines) - 1})"
    text = "\n".join(lines) + "\n"
    if expected is None and draw(st.integers(0, 3)) == 0:  # cut short anywhere
        text = text[: draw(st.integers(0, len(text)))]
    return text, expected


def _config_file_ends_well(text: str, expected: str | None) -> str:
    with workspace() as ws:
        path = ws.parent.parent / "config.yaml"  # beside the workspace: not an output
        path.write_text(text, encoding="utf-8")
        robot = ws.parent / "out.urdf"
        run = run_cli(["urdf", "--config", str(path), "-o", str(robot), "--quiet"])
        names = [] if expected is None else [f"config.yaml: {expected}"]
        return check_ends_well(run, "urdf", ws, robot, _complete_urdf, names)


@settings(max_examples=30, deadline=None, phases=[Phase.explicit, Phase.generate],
          suppress_health_check=[HealthCheck.too_slow])
@example(case=("robot:\n  density: 1000\n  width: 0.03\n  density: 2000\n",
               "key 'robot.density' given twice (lines 2 and 4)"))
@example(case=("robot:\n  density: 1000\npipe:\n  diameter: 1.0\nrobot:\n  width: 0.03\n",
               "key 'robot' given twice (lines 1 and 5)"))
@given(case=config_files())
def test_every_config_file_renders_a_valid_urdf_or_is_refused_naming_the_key(case):
    event(_config_file_ends_well(*case))


@pytest.mark.parametrize(("text", "message"), [
    ("robot:\n  density: 1000\n  density: 2000\n",
     "key 'robot.density' given twice (lines 2 and 3)"),
    ("pipe: {diameter: 1.0}\nrobot: {}\npipe: {distance: 3.0}\n",
     "key 'pipe' given twice (lines 1 and 3)"),
    ("cycle:\n  park: []\n  park: {a: 1, a: 2}\n", "key 'cycle.park' given twice (lines 2 and 3)"),
])
def test_a_key_given_twice_is_exit_2_naming_it_and_both_lines(tmp_path, capsys, text, message):
    from pipeweld.cli import main

    path = tmp_path / "config.yaml"
    path.write_text(text)
    assert main(["urdf", "--config", str(path), "-o", str(tmp_path / "r.urdf")]) == 2
    err = capsys.readouterr().err.splitlines()
    assert err == [f"pipeweld urdf: error: config.yaml: {message}"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["config.yaml"]
