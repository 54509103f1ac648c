# Type stubs for the extension armkin._armkin (see src/python/module.cpp for the docstrings).
import enum
import os
from typing import Any, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt


ArrayLike = npt.ArrayLike
F64 = npt.NDArray[np.float64]

class ModelError(ValueError): ...

class IkStatus(enum.IntEnum):
    SOLVED = 0
    NOT_CONVERGED = 1
    UNREACHABLE = 2
    INVALID_INPUT = 3

class IkSolution:
    @property
    def status(self) -> IkStatus: ...
    @property
    def q(self) -> F64: ...  # (n,) rad or m
    @property
    def residual(self) -> float: ...  # m
    @property
    def residual_rad(self) -> float: ...  # rad
    @property
    def iterations(self) -> int: ...
    @property
    def restarts(self) -> int: ...
    @property
    def ok(self) -> bool: ...

class IkBatchSolution:
    @property
    def status(self) -> npt.NDArray[np.int8]: ...  # (N,) IkStatus values
    @property
    def q(self) -> F64: ...  # (N, n)
    @property
    def residual(self) -> F64: ...  # (N,) m
    @property
    def iterations(self) -> npt.NDArray[np.int32]: ...  # (N,)
    @property
    def ok(self) -> npt.NDArray[np.bool_]: ...  # (N,)

Direction = Union[ArrayLike, Tuple[Union[str, int], ArrayLike]]

class Arm:
    def __init__(self, path: Optional[Union[str, os.PathLike]] = None, site: Optional[str] = None,
                 body: Optional[str] = None, joints: Optional[Sequence[str]] = None) -> None: ...
    @property
    def n(self) -> int: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def lower(self) -> F64: ...  # (n,)
    @property
    def upper(self) -> F64: ...  # (n,)
    @property
    def model_path(self) -> Optional[str]: ...  # None: made by armkin.from_mujoco
    @property
    def end_frame(self) -> str: ...
    # (n,) -> ((3,), (3, 3)); (N, n) -> ((N, 3), (N, 3, 3)). A batch's arrays are new; those of
    # 1 MiB or more reuse memory of freed batch outputs (_output_cache()).
    def fk(self, q: ArrayLike, threads: Optional[int] = None) -> Tuple[F64, F64]: ...
    # (n,) -> (n,); (N, n) -> (N, n): N m (N for a slide), mj_rne's terms without armature
    def gravity(self, q: ArrayLike) -> F64: ...
    def inverse_dynamics(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> F64: ...
    # (n,) -> (6, n); (N, n) -> (N, 6, n)
    def jacobian(self, q: ArrayLike, threads: Optional[int] = None) -> F64: ...
    # target (3,) -> IkSolution; (N, 3) -> IkBatchSolution
    def ik(self, target: ArrayLike, q0: Optional[ArrayLike] = None, method: str = "default",
           tol: Optional[float] = None, direction: Optional[Direction] = None, usable: bool = False,
           seed: int = 1, threads: Optional[int] = None, rotation: Optional[ArrayLike] = None,
           rotation_weight: Optional[float] = None, max_iterations: Optional[int] = None,
           max_restarts: Optional[int] = None) -> Union[IkSolution, IkBatchSolution]: ...
    def mujoco_fk(self, q: ArrayLike) -> Tuple[F64, F64]: ...
    def random_poses(self, count: int, seed: int = 1) -> F64: ...  # (count, n)
    def geometry(self) -> dict[str, Any]: ...

KINEMATIC_FIELDS: Tuple[str, ...]
# The cache of freed large batch outputs: {"blocks", "bytes"} held now, and the bounds
# {"max_blocks", "max_bytes", "min_array_bytes"}.
def _output_cache() -> dict[str, int]: ...
def _arm_from_arrays(sizes: dict[str, int], arrays: dict[str, Any], names: bytes, site: Optional[str] = None,
                     body: Optional[str] = None, joints: Optional[Sequence[str]] = None) -> Arm: ...
# The argument converters that armkin.lerobot shares with Arm (the same rules and words).
def _as_float64(x: Any, name: str) -> F64: ...
def _real_number(x: Any, name: str) -> float: ...
def _optional_text(x: Any, name: str, what: str) -> Optional[str]: ...
def _joint_names(x: Any, name: str) -> Optional[list[str]]: ...
def _check_path(x: Any, name: str) -> None: ...
