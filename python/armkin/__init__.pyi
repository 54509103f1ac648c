import os
from typing import Any, Optional, Sequence, Union

from . import experiments as experiments
from . import lerobot as lerobot
from ._armkin import Arm as Arm, IkBatchSolution as IkBatchSolution, IkSolution as IkSolution
from ._armkin import IkStatus as IkStatus, ModelError as ModelError

def default_model_path() -> Optional[str]: ...
def from_mujoco(model: Any, site: Optional[str] = None, body: Optional[str] = None,
                joints: Optional[Sequence[str]] = None) -> Arm: ...
def load(path: Optional[Union[str, os.PathLike]] = None, site: Optional[str] = None,
         body: Optional[str] = None, joints: Optional[Sequence[str]] = None) -> Arm: ...
