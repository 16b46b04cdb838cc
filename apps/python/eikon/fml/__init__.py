"""Fast Marching Learning (Gomez et al. 2017): motions learned from demonstrations.

    >>> import eikon
    >>> model = eikon.fml.learn("lasa/Angle.mat", grid=(250, 185))   # direction-aware, aoi 3, sat 0.005
    >>> r = model.reproduce(model.goal + [-20.0, 5.0])
    >>> r.reached, r.points.shape
    (True, (204, 2))
    >>> eikon.fml.learn("lasa/Angle.mat", grid=(250, 185), paper=True).options["metric"]
    'isotropic'

The defaults are direction-aware (an anisotropic metric along the
demonstrations, R 10); ``paper=True`` gives the paper's isotropic aoi 25,
sat 0.1, and ``auto=True`` chooses aoi, sat and R by leave-one-out.

A model is the velocity map F learned from the demonstrations (1 on them,
falling to ``sat`` at ``aoi`` cells away), obstacles merged in, and the
arrival field T of one wave from the goal; every reproduction descends T and
reaches the goal from every reachable start (global stability).

Functions
---------
learn(demos, *, grid, cell_size, aoi, sat, solver, obstacles, ...) -> Model
    Learn as ``eikon learn`` does.
load(path) -> Model
    Read a model directory (``eikon learn``'s, or ``Model.save``'s).
read_demonstrations(path) -> Demonstrations
    Read a ``.csv`` or LASA-format ``.mat`` file of demonstrations.
workspace(demos, *, grid, cell_size, margin) -> Geometry
    The grid ``learn`` would use, to build an obstacle mask first.
lasa.evaluate(path, ...) -> dict
    The LASA protocol of ``eikon lasa``: scores of the reproductions.

Classes
-------
Model, Reproduction, Geometry, Demonstrations; Box and Ball obstacles.

The GIL is released during every learn, reproduction batch, load and save;
Ctrl-C stops a learn. Bad input raises eikon.InvalidArgument (a ValueError)
naming the value, eikon.IoError (an OSError) for files.
"""

from .._eikon.fml import (  # noqa: F401
    Ball,
    Box,
    Demonstrations,
    Geometry,
    Model,
    Reproduction,
    learn,
    load,
    read_demonstrations,
    workspace,
)
from . import lasa  # noqa: F401,E402

__all__ = ["Ball", "Box", "Demonstrations", "Geometry", "Model", "Reproduction", "learn", "load",
           "read_demonstrations", "workspace", "lasa"]
