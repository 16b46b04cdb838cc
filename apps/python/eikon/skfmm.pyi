"""Type stubs of eikon.skfmm: scikit-fmm's distance, travel_time and extension_velocities on eikon's solvers."""

from typing import Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__all__ = ["distance", "travel_time", "extension_velocities"]

PerAxis = Union[float, Sequence[float], npt.NDArray[np.floating]]
Periodic = Union[bool, Sequence[bool]]
# A plain array when every cell has a value, else a masked array (0 under the mask).
Result = Union[npt.NDArray[np.float64], np.ma.MaskedArray]

def distance(
    phi: npt.ArrayLike,
    dx: PerAxis = 1.0,
    self_test: bool = False,
    order: int = 2,
    narrow: float = 0.0,
    periodic: Periodic = False,
    *,
    solver: Optional[str] = None,
    threads: Optional[int] = None,
) -> Result: ...
def travel_time(
    phi: npt.ArrayLike,
    speed: npt.ArrayLike,
    dx: PerAxis = 1.0,
    self_test: bool = False,
    order: int = 2,
    narrow: float = 0.0,
    periodic: Periodic = False,
    *,
    solver: Optional[str] = None,
    threads: Optional[int] = None,
) -> Result: ...
def extension_velocities(
    phi: npt.ArrayLike,
    speed: npt.ArrayLike,
    dx: PerAxis = 1.0,
    self_test: bool = False,
    order: int = 2,
    ext_mask: Optional[npt.ArrayLike] = None,
    narrow: float = 0.0,
    periodic: Periodic = False,
    *,
    solver: Optional[str] = None,
    threads: Optional[int] = None,
) -> Tuple[Result, Result]: ...
