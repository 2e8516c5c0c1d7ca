"""ludingcal: the Luding (2008) adhesive, elasto-plastic, hysteretic normal contact law.

The functions take the same documents as the command-line tool (a CASE or TARGET document as a
dict, or the name of its JSON file) and return the same result documents as dicts; the dense
parts are also given as NumPy arrays under the result's "arrays" key. See docs/python.md.

    curve(case, points=0)                      ludingcal curve
    collide(case, *, trajectory=False, ...)    ludingcal collide
    sweep(case, threads=None, *, events=False) ludingcal sweep     (releases the GIL, Ctrl-C stops it)
    fit(target, *, algorithm=None, ...)        ludingcal fit       (releases the GIL, Ctrl-C stops it)
    synth(spec, *, noise=None, seed=None)      ludingcal synth
    export(result_or_case, code)               ludingcal export
    params()                                   ludingcal params
    restitution(case, velocities)              e(v) as a NumPy array, no JSON (fast path)

Solver keywords (collide, sweep, fit, restitution): method=, rel_tol=, abs_tol= as --method,
--rel-tol, --abs-tol. Invalid input raises InputError (a ValueError) with the CLI's message.
"""
import warnings as _warnings

from ._core import (  # noqa: F401  (the public API)
    InputError,
    __version__,
    collide,
    curve,
    export,
    params,
    restitution,
    sweep,
    synth,
)
from . import _core


class FitWarning(UserWarning):
    """A warning of the fit (the strings of result["warnings"], which the CLI prints on stderr)."""


def fit(target, **keywords):
    """Calibrate the free parameters of a TARGET document (ludingcal fit).

    Keywords: method, rel_tol, abs_tol (solver), algorithm, max_evaluations, seed (optimizer), as
    the CLI's options. Returns the fit result document; each of its "warnings" is also issued as a
    FitWarning. Releases the GIL; Ctrl-C (KeyboardInterrupt) stops it.
    """
    result = _core.fit(target, **keywords)
    for w in result.get("warnings", []):
        _warnings.warn(w, FitWarning, stacklevel=2)
    return result


__all__ = ["InputError", "FitWarning", "__version__", "collide", "curve", "export", "fit", "params",
           "restitution", "sweep", "synth"]
