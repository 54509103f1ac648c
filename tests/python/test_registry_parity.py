"""Every field of every experiment in the registry (armkin._armkin._experiments.params()), tried
through both faces: its default (the CLI's --help shows the Python signature's), one value out of
its bounds (the CLI exits 2 with one line, Python raises ValueError with the same words, each face
naming the parameter in its own spelling) and a value of the wrong type (Python's TypeError and the
CLI's exit 2 both name it). Generated from the declarations: a new field is tried without a line here.
And from the CLI's side: every option `armkin CMD --help` lists is a parameter of the Python function,
with the default the CLI shows."""
import inspect
import keyword
import math
import os
import re
import tempfile

import pytest

import armkin.experiments as ex
from armkin import _armkin
from conftest import run_cli

DECLARED = _armkin._experiments.params()
# What an experiment needs besides the value tried (Python keywords, CLI words).
PICTURE = os.path.join(tempfile.mkdtemp(prefix="armkin-parity-"), "parity.png")
NEEDS = {"model-diff": (dict(a="a.xml", b="b.xml"), ["a.xml", "b.xml"]), "calibrate": (dict(simulate=True), ["--simulate"]),
         "render": (dict(pose=[0, 0, 0, 0, 0], out=PICTURE), ["--pose", "0,0,0,0,0", "--out", PICTURE])}
FIELDS = [(d, p) for d in DECLARED for p in d["params"] if not p["required"]]
IDS = [f"{d['command']} {p['name']}" for d, p in FIELDS]
# What one field needs besides (Python keywords, CLI words): a value checked only in its mode.
FIELD_NEEDS = {("ik", "direction"): (dict(target=(0.2, 0.0, 0.1)), ["--target", "0.2,0,0.1"]),
               ("ik", "from_"): (dict(target=(0.2, 0.0, 0.1)), ["--target", "0.2,0,0.1"])}


def needs(decl, p):
    """The keywords and CLI words a try of p runs with: the experiment's, the field's, never p itself."""
    kwargs, words = NEEDS.get(decl["command"], ({}, []))
    more_kwargs, more_words = FIELD_NEEDS.get((decl["command"], p["name"]), ({}, []))
    kwargs = {k: v for k, v in {**kwargs, **more_kwargs}.items() if k != p["name"]}
    words = words + more_words
    if flag(p["name"]) in words:  # p's own flag and, unless p is a flag, its value
        i = words.index(flag(p["name"]))
        words = words[:i] + words[i + (1 if p["kind"] == "flag" else 2):]
    return kwargs, words


def flag(name, p=None):
    """The CLI's spelling; given its declaration, a default-true flag's is --no-NAME (--no-render)."""
    negated = p is not None and p["kind"] == "flag" and p["default"] == "true"
    return ("--no-" if negated else "--") + name.rstrip("_").replace("_", "-")


def python_words(decl, cli_message):
    """The CLI's message in Python's spelling: each declared flag as its parameter's name."""
    names = {flag(p["name"]): p["name"] for p in decl["params"]}
    names.update({flag(n): n for n in ("model", "site", "body", "joints")})
    return re.sub(r"--[a-z][a-z0-9-]*", lambda m: names.get(m.group(0), m.group(0)), cli_message)


# One value out of bounds per kind, as (Python value, CLI text); None: the kind has no bounds.
def out_of_bounds(p):
    kind = p["kind"]
    if kind == "int" and (p["min"] or p["max"]):
        return int(p["max"]) + 1, str(int(p["max"]) + 1)
    if kind == "seed":
        return -1, "-1"
    if kind == "choice":
        return "no-such-choice", "no-such-choice"
    if kind == "real":
        return math.nan, "nan"
    if kind == "numbers":
        return [math.nan], "nan"
    if kind == "vec3":
        return [1.0, 2.0], "1,2"
    if kind == "direction":
        return ("w", (0.0, 0.0, 1.0)), "w:0,0,1"
    return None


WRONG_TYPE = {"flag": 1, "int": 1.5, "seed": 1.5, "real": "x", "text": 5, "choice": 5, "numbers": "1,2",
              "vec3": "1,2,3", "names": 5, "direction": 5}
WRONG_TEXT = {"int": "1.5", "seed": "x", "real": "x", "numbers": "x", "vec3": "x", "direction": "x"}


def test_every_field_is_tried():
    assert {d["command"] for d, _ in FIELDS} >= {"fk-diff", "break", "settle", "ik", "workspace", "calibrate"}
    assert len(FIELDS) > 60


@pytest.mark.parametrize("decl, p", FIELDS, ids=IDS)
def test_default_is_the_same_in_both_faces(decl, p):
    f = getattr(ex, decl["python_name"])
    default = inspect.signature(f).parameters[p["name"]].default
    assert default == ex.python_default(p)
    code, out, err = run_cli(decl["command"], "--help")
    assert code == 0, err
    line = next(l for l in out.splitlines() if l.strip().startswith(flag(p["name"], p) + " ") or
                l.strip() == flag(p["name"], p))
    if p["kind"] == "flag" or p["optional"]:
        assert "=" not in line.split()[0] + (line.split()[1] if len(line.split()) > 1 else ""), line
    else:
        assert "=" + p["default"] in line, line


BOUNDED = [(d, p) for d, p in FIELDS if out_of_bounds(p) is not None]


@pytest.mark.parametrize("decl, p", BOUNDED, ids=[f"{d['command']} {p['name']}" for d, p in BOUNDED])
def test_out_of_bounds_gives_one_line_in_both_faces(decl, p):
    value, text = out_of_bounds(p)
    kwargs, words = needs(decl, p)
    code, out, err = run_cli(decl["command"], *words, flag(p["name"]), text)
    assert code == 2 and out == "" and err.count("\n") == 1 and err.startswith("armkin: error: "), err
    assert flag(p["name"]) in err, err
    with pytest.raises(ValueError) as e:
        getattr(ex, decl["python_name"])(**kwargs, **{p["name"]: value})
    py = str(e.value)
    assert "\n" not in py and flag(p["name"]) not in py, py
    assert python_words(decl, err.strip()[len("armkin: error: "):]) == py


@pytest.mark.parametrize("decl, p", FIELDS, ids=IDS)
def test_wrong_type_is_refused_by_both_faces(decl, p):
    kwargs, words = needs(decl, p)
    with pytest.raises(TypeError) as e:
        getattr(ex, decl["python_name"])(**kwargs, **{p["name"]: WRONG_TYPE[p["kind"]]})
    assert "\n" not in str(e.value) and str(e.value).startswith(p["name"] + " must be "), str(e.value)
    if p["kind"] in WRONG_TEXT:  # the CLI's text is never the wrong type, only not a number
        code, out, err = run_cli(decl["command"], *words, flag(p["name"]), WRONG_TEXT[p["kind"]])
        assert code == 2 and out == "" and err.count("\n") == 1 and flag(p["name"]) in err, err


# Parameters another would silently override, refused by the spec's check in both faces: one line
# naming both, each in the face's spelling. (command, (name, Python value, CLI text) twice.)
EXCLUSIVE = [
    ("ik", ("target", (0.2, 0.0, 0.1), "0.2,0,0.1"), ("targets", 5, "5")),
    ("ik", ("target", (0.2, 0.0, 0.1), "0.2,0,0.1"), ("compare_kdl", True, None)),
    ("ik", ("target", (0.2, 0.0, 0.1), "0.2,0,0.1"), ("timing", True, None)),
    ("ik", ("compare_kdl", True, None), ("method", "dls", "dls")),
    ("ik", ("compare_kdl", True, None), ("usable", True, None)),
]


@pytest.mark.parametrize("command, a, b", EXCLUSIVE, ids=[f"{c} {a[0]} {b[0]}" for c, a, b in EXCLUSIVE])
def test_exclusive_parameters_are_refused_by_both_faces(command, a, b):
    decl = next(d for d in DECLARED if d["command"] == command)
    words = [w for name, _, text in (a, b) for w in ([flag(name)] + ([text] if text is not None else []))]
    code, out, err = run_cli(command, *words)
    assert code == 2 and out == "" and err.count("\n") == 1, err
    assert f"give {flag(a[0])} or {flag(b[0])}, not both" in err, err
    with pytest.raises(ValueError) as e:
        getattr(ex, decl["python_name"])(**{a[0]: a[1], b[0]: b[1]})
    assert str(e.value) == f"give {a[0]} or {b[0]}, not both"
    assert python_words(decl, err.strip()[len("armkin: error: "):]) == str(e.value)


# The faces' options: every option of every subcommand the CLI lists (`armkin --help`, then
# `armkin CMD --help`; --help and --json, the CLI's output switch, aside) is a parameter of
# armkin.experiments.<cmd> (a Python keyword with a trailing underscore), with the same default.
def _help(*args):
    code, out, err = run_cli(*args, "--help")
    assert code == 0, err
    return out


def _section(text, title):
    """The lines of one section of CLI11's help ("Subcommands:", "Options:") up to the next."""
    lines, inside = [], False
    for line in text.splitlines():
        if not line.startswith(" "):
            inside = line.strip() == title
        elif inside:
            lines.append(line)
    return lines


def _python_name(word):
    name = word.replace("-", "_")
    return name + "_" if keyword.iskeyword(name) else name


def _cli_options():
    """(command, option, type word or None, shown default or None) for every option of every command."""
    out = []
    for line in _section(_help(), "Subcommands:"):
        command = line.split()[0]
        for opt in _section(_help(command), "Options:"):
            m = re.match(r"\s+(?:-\w,)?(--[a-z][a-z0-9-]*)(?: ([A-Z]+)(?:=(\S+))?(?=\s|$))?", opt)
            if m and m.group(1) not in ("--help", "--json"):
                out.append((command, m.group(1), m.group(2), m.group(3)))
    return out


CLI_OPTIONS = _cli_options()


def test_every_command_and_option_is_listed():
    commands = {c for c, *_ in CLI_OPTIONS}
    assert commands >= {"fk-diff", "model-diff", "calibrate", "render", "lesson", "workspace"}, commands
    assert ("model-diff", "--render", "TEXT", None) in CLI_OPTIONS
    assert ("calibrate", "--write-model", "TEXT", None) in CLI_OPTIONS
    assert ("lesson", "--out", "TEXT", "lesson-report") in CLI_OPTIONS
    assert ("lesson", "--no-render", None, None) in CLI_OPTIONS
    assert ("calibrate", "--noise", "FLOAT", "2e-04") in CLI_OPTIONS


@pytest.mark.parametrize("command, option, kind, shown", CLI_OPTIONS, ids=[f"{c} {o}" for c, o, *_ in CLI_OPTIONS])
def test_every_cli_option_is_a_python_parameter_with_its_default(command, option, kind, shown):
    f = getattr(ex, _python_name(command))
    params = inspect.signature(f).parameters
    # A flag whose default is true is --no-NAME on the command line and NAME=True in Python.
    negated = kind is None and option.startswith("--no-") and _python_name(option[5:]) in params
    name = _python_name(option[5:] if negated else option[2:])
    assert name in params, f"armkin {command} {option} is no parameter of armkin.experiments.{f.__name__}"
    default = params[name].default
    if negated:
        assert default is True, (option, default)
    elif kind is None:  # a flag: off unless given
        assert default is False, (option, default)
    elif shown is None:  # no default shown: Python's None, the same "not given"
        assert default is None, (option, default)
    elif name == "site":  # the chain's rule (chain_spec): no site and no body is gripperframe
        assert default is None and shown == "gripperframe", (option, default, shown)
    elif kind == "INT":
        assert isinstance(default, int) and default == int(shown), (option, default, shown)
    elif kind == "FLOAT":
        assert isinstance(default, float) and default == float(shown), (option, default, shown)
    else:
        text = ",".join(str(v) for v in default) if isinstance(default, (list, tuple)) else default
        assert text == shown, (option, default, shown)


def test_no_site_is_the_site_the_cli_shows():
    assert ex.fk_diff(poses=5) == ex.fk_diff(poses=5, site="gripperframe")
