"""The LASA handwriting protocol of ``eikon lasa``, from Python.

For each shape: learn from its demonstrations (by default as ``eikon lasa``:
250 x 185 cells, direction-aware, aoi 3, sat 0.005, fmm; ``paper=True`` for
the paper's aoi 25, sat 0.1, isotropic), reproduce from every
demonstration's start and from a lattice of starts over the grid, and score
the reproductions against the demonstrations (discrete Frechet distance, DTW,
swept error area, all on paths resampled to the same number of points). The
protocol and the metrics are the fml library's (``fml::evaluateShape``); the
figures are those ``eikon lasa`` writes to ``NAME.json`` and ``summary.json``.

    >>> from eikon.fml import lasa
    >>> angle = lasa.evaluate("lasa/Angle.mat")
    >>> angle["reached"], angle["lattice_reached"], round(angle["frechet_mean"], 3)
    (7, 49, 8.824)
"""

from __future__ import annotations

import os
from typing import Any, Dict, List, Optional, Sequence, Union

from .._eikon import fml as _fml

PathLike = Union[str, "os.PathLike[str]"]

__all__ = ["evaluate", "shapes"]


def shapes(data: PathLike) -> List[str]:
    """The shape names of a LASA folder: its ``.mat`` files' names, sorted.

    Parameters
    ----------
    data : str or os.PathLike
        A folder of LASA-format ``.mat`` files.

    Returns
    -------
    list of str
        As ``eikon lasa`` orders them.

    Raises
    ------
    eikon.IoError
        The folder does not exist or holds no ``.mat`` file.
    """
    from .. import IoError

    folder = os.fspath(data)
    if not os.path.isdir(folder):
        raise IoError(f"LASA data folder {folder} not found")
    names = sorted(f[:-4] for f in os.listdir(folder)
                   if f.endswith(".mat") and os.path.isfile(os.path.join(folder, f)))
    if not names:
        raise IoError(f"no LASA .mat file found in {folder}")
    return names


def evaluate(data: PathLike, *, shapes: Optional[Sequence[str]] = None,
             grid: Union[int, Sequence[int]] = (250, 185), aoi: Optional[float] = None,
             sat: Optional[float] = None, metric: Optional[str] = None, anisotropy: Optional[float] = None,
             paper: bool = False, auto: bool = False,
             solver: str = "auto", first_wave: str = "solver", reps: int = 1, lattice: int = 11,
             resampled: int = 1000) -> Dict[str, Any]:
    """Run the LASA protocol on one shape file or a folder of them.

    Parameters
    ----------
    data : str or os.PathLike
        A LASA-format ``.mat`` file (one shape), or a folder of them (every
        shape, or those named by ``shapes``), as ``eikon lasa --data``.
    shapes : sequence of str, optional
        With a folder: only these shapes (file names without ``.mat``).
    grid : int or (int, int)
        Cells per axis (default 250 x 185, the paper's and ``eikon lasa``'s).
    aoi, sat, metric, anisotropy, paper, auto, solver, first_wave
        The learn options (see ``eikon.fml.learn``): by default direction-aware
        (anisotropic, R 10), aoi 3, sat 0.005; ``paper=True`` for the paper's.
    reps : int
        Learns and reproductions per start for the timings (medians), 1 to 1000.
    lattice : int
        lattice x lattice starts over the grid for global stability, 2 to 1000.
    resampled : int
        Points per path before paths are compared, at least 2.

    Returns
    -------
    dict
        For a file: the shape's figures, as ``eikon lasa`` writes them to
        NAME.json: shape, demos, reached, lattice, lattice_reached,
        frechet_mean, dtw_sum_mean, dtw_per_point_mean, sea_mean,
        final_distance_max, learn_seconds, reproduce_seconds, grid and
        demonstrations (one dict per demonstration: demo, reached, frechet,
        dtw_sum, dtw_per_point, sea, final_distance, length, steps,
        reproduce_seconds). Beyond the command line's figures, ``model`` (the
        learned Model) and ``paths`` (each demonstration's reproduction, an
        (n, 2) array). For a folder: ``{"overall": ..., "shapes": [...]}`` as
        summary.json, each shape a dict as above.

    Raises
    ------
    eikon.InvalidArgument
        Options out of range, a shape name without a file, a file that is not
        2-D demonstrations.
    eikon.IoError
        A missing folder or file, or one that cannot be read.
    KeyboardInterrupt
        Ctrl-C, which stops the run.
    """
    from .. import InvalidArgument

    path = os.fspath(data)
    options = dict(grid=grid, aoi=aoi, sat=sat, metric=metric, anisotropy=anisotropy, paper=paper, auto=auto,
                   solver=solver, first_wave=first_wave, reps=reps,
                   lattice=lattice, resampled=resampled)
    if not os.path.isdir(path):
        if shapes is not None:
            raise InvalidArgument("shapes selects shapes of a folder; data is the file " + path)
        found, _ = _fml._evaluate_shapes([path], **options)
        return found[0]
    names = _shape_names(path, shapes)
    found, overall = _fml._evaluate_shapes([os.path.join(path, n + ".mat") for n in names], **options)
    return {"overall": overall, "shapes": found}


def _shape_names(folder: str, wanted: Optional[Sequence[str]]) -> List[str]:
    from .. import InvalidArgument

    if wanted is None:
        return shapes(folder)
    if isinstance(wanted, (str, bytes)):
        raise InvalidArgument(f"shapes must be a list of shape names, got {wanted!r}")
    names = []
    for s in wanted:
        if not s:
            raise InvalidArgument(f"shapes {list(wanted)!r} has an empty name")
        if not os.path.isfile(os.path.join(folder, s + ".mat")):
            raise InvalidArgument(f"shapes names '{s}', but {os.path.join(folder, s + '.mat')} is not a file")
        names.append(s)
    return sorted(set(names))
