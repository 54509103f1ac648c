"""Every `armkin` CLI experiment as a function that returns the dict its --json prints.

    >>> import armkin.experiments as ex
    >>> ex.fk_diff(poses=200)["worst_position_m"]
    >>> ex.settle(targets=20, kp=4000)["free"]["median_gap_m"]

The JSON is made by the CLI's own code, so the keys, units (SI) and figures are the CLI's; a
non-finite figure is None, as in the printed JSON. `break` is a Python keyword: its function is
`break_`. Bad input raises ValueError with the CLI's one-line message.
"""
from ._armkin._experiments import (bench, break_, eps_sweep, fk_diff, ik, jacobian_diff,  # noqa: F401
                                   kp_sweep, ladder, rank, settle)

__all__ = ["bench", "break_", "eps_sweep", "fk_diff", "ik", "jacobian_diff", "kp_sweep", "ladder",
           "rank", "settle"]
