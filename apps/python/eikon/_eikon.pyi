"""Type stubs of eikon's compiled core (the solver registry and solves)."""

from types import ModuleType
from typing import Any, Literal, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

Index = Sequence[int]
Sources = Union[None, Index, Sequence[Index], npt.NDArray[np.integer], Mapping[Tuple[int, ...], float]]
PerAxis = Union[float, Sequence[float]]
Report = dict[str, Any]

class Error(RuntimeError): ...
class InvalidArgument(Error, ValueError): ...
class ResourceError(Error, MemoryError): ...
class IoError(Error, OSError): ...

def solvers() -> list[dict[str, Any]]: ...
def solve(
    speed: npt.ArrayLike,
    sources: Sources,
    *,
    source_values: Optional[npt.ArrayLike] = None,
    spacing: PerAxis = 1.0,
    origin: Optional[Sequence[float]] = None,
    periodic: Union[bool, Sequence[bool]] = False,
    solver: str = "fmm",
    order: int = 1,
    threads: Optional[int] = None,
    stop_at: Union[None, Index, Sequence[Index]] = None,
    time_budget: Optional[float] = None,
    arrival_limit: Optional[float] = None,
    params: Optional[Mapping[str, Union[int, float, str]]] = None,
    tiled: bool = False,
    exact_error: bool = False,
    extend: Optional[npt.ArrayLike] = None,
    extend_order: Optional[int] = None,
    precision: Optional[Literal["float", "double"]] = None,
) -> Union[Tuple[npt.NDArray[np.floating[Any]], Report], Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], Report]]: ...

class Solver:
    def __init__(self, name: str = "fmm", params: Optional[Mapping[str, Union[int, float, str]]] = None, *,
                 order: int = 1) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def order(self) -> int: ...
    @property
    def info(self) -> dict[str, Any]: ...
    @property
    def params(self) -> dict[str, str]: ...
    def solve(
        self,
        speed: npt.ArrayLike,
        sources: Sources,
        *,
        source_values: Optional[npt.ArrayLike] = None,
        spacing: PerAxis = 1.0,
        origin: Optional[Sequence[float]] = None,
        periodic: Union[bool, Sequence[bool]] = False,
        threads: Optional[int] = None,
        stop_at: Union[None, Index, Sequence[Index]] = None,
        time_budget: Optional[float] = None,
        arrival_limit: Optional[float] = None,
        tiled: bool = False,
        exact_error: bool = False,
        extend: Optional[npt.ArrayLike] = None,
        extend_order: Optional[int] = None,
        precision: Optional[Literal["float", "double"]] = None,
    ) -> Union[Tuple[npt.NDArray[np.floating[Any]], Report], Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], Report]]: ...

fml: ModuleType
