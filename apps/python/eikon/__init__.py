"""eikon: Eikonal solvers and Fast Marching Learning.

    >>> import numpy as np, eikon
    >>> T, report = eikon.solve(np.ones((101, 101)), (50, 50), spacing=0.01)
    >>> report["status"]
    'converged'

Modules
-------
eikon.solve, eikon.Solver, eikon.solvers
    The solver registry: fmm, fmm-binary, ufmm, pufmm, fsm, lsm, fim.
eikon.skfmm
    A drop-in for scikit-fmm's distance and travel_time.
eikon.fml
    Fast Marching Learning: motions learned from demonstrations.

Errors are eikon.Error subclasses that are also the matching built-in
exceptions: InvalidArgument (ValueError), ResourceError (MemoryError),
IoError (OSError). Every solve and learn releases the GIL; Ctrl-C stops it.
"""

from ._eikon import (  # noqa: F401
    Error,
    InvalidArgument,
    IoError,
    ResourceError,
    Solver,
    __version__,
    solve,
    solvers,
)
from . import fml, skfmm  # noqa: F401,E402

__all__ = ["Error", "InvalidArgument", "IoError", "ResourceError", "Solver", "solve", "solvers", "fml", "skfmm",
           "__version__"]
