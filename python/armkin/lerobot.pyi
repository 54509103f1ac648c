import os
from typing import Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

class RobotKinematics:
    urdf_path: Union[str, os.PathLike]
    target_frame_name: str
    joint_names: list[str]
    def __init__(self, urdf_path: Union[str, os.PathLike], target_frame_name: str = "gripper_frame_link",
                 joint_names: Optional[Sequence[str]] = None) -> None: ...
    def get_joint_v_offsets(self, joint_names: Optional[Sequence[str]] = None) -> list[int]: ...
    def forward_kinematics(self, joint_pos_deg: npt.ArrayLike) -> npt.NDArray[np.float64]: ...  # (4, 4)
    def inverse_kinematics(self, current_joint_pos: npt.ArrayLike, desired_ee_pose: npt.ArrayLike,
                           position_weight: float = 1.0,
                           orientation_weight: float = 0.01) -> npt.NDArray[np.float64]: ...  # degrees
    def compensate_sag(self, joint_pos_deg: npt.ArrayLike,
                       kp: Union[float, Sequence[float]]) -> npt.NDArray[np.float64]: ...  # degrees
    def compute_frame_jacobian(self, joint_pos_deg: npt.ArrayLike, frame_name: Optional[str] = None,
                               joint_names: Optional[Sequence[str]] = None) -> npt.NDArray[np.float64]: ...  # (6, n)
