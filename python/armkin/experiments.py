"""Every `armkin` CLI experiment as a function that returns the dict its --json prints.

    >>> import armkin.experiments as ex
    >>> ex.fk_diff(poses=200)["worst_position_m"]
    >>> ex.settle(targets=20, kp=4000)["free"]["median_gap_m"]

The JSON is made by the experiments layer that the CLI also prints, so the keys, units (SI) and
figures are the CLI's; a non-finite figure is None, as in the printed JSON. `break` is a Python
keyword: its function is `break_`. Bad input raises ValueError with the CLI's one-line message,
naming the parameter where the CLI names its flag ("poses must be ..." for "--poses must be ...").

The declared experiments (armkin._armkin._experiments.params(): one parameter list per
experiment, the CLI's options come from the same list) get their signature and docstring from the
declaration; the values are handed over as the text the CLI would take, so that a bad value
gives the CLI's words.
"""
import inspect
import keyword
import numbers
import os
from collections.abc import Mapping, Set as AbstractSet

from ._armkin import _experiments as _ex

# The Python type of each parameter kind (the stubs, scripts/gen-stubs.py, use the same table).
KIND_TYPES = {
    "flag": "bool", "int": "int", "seed": "int", "real": "float", "text": "str", "choice": "str",
    "numbers": "Sequence[float]", "vec3": "Sequence[float]", "names": "Sequence[str]",
    "direction": "Tuple[str, Sequence[float]]",
}

CHAIN_DOC = ("model (MJCF or URDF path, None: the embedded SO-101), site, body and joints choose the chain "
             "as in armkin.load.")
MODEL_DOC = "model (MJCF path, None: the embedded SO-101): the model; its chain is the experiment's own."


def python_default(p):
    """A parameter's default as a Python value (None for an optional one)."""
    if p["optional"]:
        return None
    kind, text = p["kind"], p["default"]
    if kind == "flag":
        return text == "true"  # a default-true flag: the CLI's --no-NAME
    if kind in ("int", "seed"):
        return int(text)
    if kind == "real":
        return float(text)
    if kind in ("numbers", "vec3"):
        return [float(v) for v in text.split(",")] if text else None
    if kind == "names":
        return [v.strip() for v in text.split(",")] if text else None
    return text


def _type_error(name, want, value):
    return TypeError(f"{name} must be {want}, got {type(value).__name__}")


def _real_text(name, v):
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        raise _type_error(name, "a real number", v)
    return repr(float(v))


def _is_sequence(v):
    """A list, tuple or array: iterable, ordered, and not text or a mapping (a dict's keys are no list)."""
    return hasattr(v, "__iter__") and not isinstance(v, (str, bytes, Mapping, AbstractSet))


def _numbers_text(name, v):
    if not _is_sequence(v):
        raise _type_error(name, "a sequence of real numbers", v)
    # An int as typed (a whole-number message quotes it back as the CLI's would).
    return ",".join(str(int(x)) if isinstance(x, numbers.Integral) and not isinstance(x, bool)
                    else _real_text(name, x) for x in v)


def value_text(p, v):
    """A keyword argument as the text the CLI takes for the parameter (TypeError for a wrong type;
    the value itself is checked by the experiments layer, with the CLI's words)."""
    kind, name = p["kind"], p["name"]
    if kind == "flag":
        if not isinstance(v, bool):
            raise _type_error(name, "True or False", v)
        return "true" if v else "false"
    if kind in ("int", "seed"):
        if isinstance(v, bool) or not isinstance(v, numbers.Integral):
            raise _type_error(name, "an int", v)
        return str(int(v))
    if kind == "real":
        return _real_text(name, v)
    if kind == "text" and isinstance(v, os.PathLike):
        v = os.fspath(v)
    if kind in ("text", "choice"):
        if not isinstance(v, str):
            raise _type_error(name, "a str", v)
        return v
    if kind in ("numbers", "vec3"):
        return _numbers_text(name, v)
    if kind == "names":
        if not _is_sequence(v) or not all(isinstance(x, str) for x in v):
            raise _type_error(name, "a sequence of str", v)
        return ",".join(v)
    if kind == "direction":
        if not isinstance(v, (tuple, list)) or len(v) != 2 or not isinstance(v[0], str):
            raise _type_error(name, "(axis, (dx, dy, dz))", v)
        return v[0] + ":" + _numbers_text(name, v[1])
    raise AssertionError(f"unknown parameter kind {kind}")


def docstring(decl):
    lines = [f"`armkin {decl['command']}`: {decl['help']}.", ""] + ([CHAIN_DOC, ""] if decl["chain"] else
                                                                  [MODEL_DOC, ""] if decl["model"] else [])
    for p in decl["params"]:
        unit = f", {p['unit']}" if p["unit"] else ""
        choices = f"; one of {', '.join(p['choices'])}" if p["choices"] else ""
        default = "required" if p["required"] else "default " + ("None" if p["optional"] else repr(python_default(p)))
        lines.append(f"{p['name']} ({KIND_TYPES[p['kind']]}{unit}, {default}): {p['help']}{choices}")
    lines += ["", "Returns the dict that the CLI's --json prints (SI units; non-finite figures are None). "
              "Raises ValueError with the CLI's one-line message for bad input (naming the parameter)."]
    return "\n".join(lines)


def signature(decl):
    P = inspect.Parameter
    ps = []
    if decl["chain"]:
        ps = [P("model", P.POSITIONAL_OR_KEYWORD, default=None), P("site", P.POSITIONAL_OR_KEYWORD, default=None),
              P("body", P.POSITIONAL_OR_KEYWORD, default=None), P("joints", P.POSITIONAL_OR_KEYWORD, default=None)]
    elif decl["model"]:
        ps = [P("model", P.POSITIONAL_OR_KEYWORD, default=None)]
    ps += [P(p["name"], P.POSITIONAL_OR_KEYWORD) if p["required"]
           else P(p["name"], P.POSITIONAL_OR_KEYWORD, default=python_default(p)) for p in decl["params"]]
    return inspect.Signature(ps)


def _make(decl):
    sig = signature(decl)
    by_name = {p["name"]: p for p in decl["params"]}

    def experiment(*args, **kwargs):
        given = sig.bind(*args, **kwargs).arguments
        values = {n: value_text(by_name[n], v) for n, v in given.items() if n in by_name and v is not None}
        return _ex.run(decl["command"], given.get("model"), given.get("site"), given.get("body"),
                       given.get("joints"), values)

    experiment.__name__ = experiment.__qualname__ = decl["python_name"]
    experiment.__signature__ = sig
    experiment.__doc__ = docstring(decl)
    experiment.__module__ = __name__
    return experiment


DECLARED = _ex.params()
for _decl in DECLARED:
    assert not keyword.iskeyword(_decl["python_name"])
    globals()[_decl["python_name"]] = _make(_decl)

__all__ = sorted(d["python_name"] for d in DECLARED)
