# Type stubs for armkin.experiments: each returns the dict its CLI command's --json prints.
import os
from typing import Any, Optional, Sequence, Tuple, Union

Model = Optional[Union[str, os.PathLike]]
Joints = Optional[Sequence[str]]

def fk_diff(model: Model = None, site: str = "gripperframe", body: Optional[str] = None,
            joints: Joints = None, poses: int = 2000, seed: int = 1,
            offsets_from: str = "compiled") -> dict[str, Any]: ...
def break_(model: Model = None, site: str = "gripperframe", body: Optional[str] = None,
           joints: Joints = None, swap: Optional[Tuple[int, int]] = None, all_pairs: bool = False,
           poses: int = 2000, seed: int = 1) -> dict[str, Any]: ...
def jacobian_diff(model: Model = None, site: str = "gripperframe", body: Optional[str] = None,
                  joints: Joints = None, poses: int = 2000, seed: int = 1) -> dict[str, Any]: ...
def eps_sweep(model: Model = None, site: str = "gripperframe", body: Optional[str] = None,
              joints: Joints = None, eps: Optional[Sequence[float]] = None, fine: bool = False,
              poses: int = 200, seed: int = 1) -> dict[str, Any]: ...
def rank(model: Model = None, site: str = "gripperframe", body: Optional[str] = None,
         joints: Joints = None, poses: int = 2000, seed: int = 1) -> dict[str, Any]: ...
def ik(model: Model = None, site: str = "gripperframe", body: Optional[str] = None,
       joints: Joints = None, target: Optional[Sequence[float]] = None,
       direction: Optional[Tuple[str, Sequence[float]]] = None,
       from_: Optional[Sequence[float]] = None, method: str = "default", usable: bool = False,
       targets: int = 200, seed: int = 1, compare_kdl: bool = False) -> dict[str, Any]: ...
def settle(model: Model = None, site: str = "gripperframe", body: Optional[str] = None,
           joints: Joints = None, targets: int = 200, seed: int = 1, seconds: float = 2.0,
           kp: Optional[float] = None, gravity_comp: bool = False, unsettled_speed: float = 0.01,
           per_pose: bool = False, start: str = "home",
           method: str = "default") -> dict[str, Any]: ...
def kp_sweep(model: Model = None, site: str = "gripperframe", body: Optional[str] = None,
             joints: Joints = None, targets: int = 200, seed: int = 1, seconds: float = 2.0,
             gravity_comp: bool = False, kp_list: Optional[Sequence[float]] = None,
             unsettled_speed: float = 0.01, start: str = "home",
             method: str = "default") -> dict[str, Any]: ...
def ladder(model: Model = None, site: str = "gripperframe", body: Optional[str] = None,
           joints: Joints = None, targets: int = 200, seed: int = 1,
           seconds: float = 2.0, start: str = "home", method: str = "default") -> dict[str, Any]: ...
def bench(model: Model = None, site: str = "gripperframe", body: Optional[str] = None,
          joints: Joints = None, quick: bool = False, seed: int = 1, poses: Optional[int] = None,
          targets: Optional[int] = None) -> dict[str, Any]: ...
