"""tracksteer: how a tracked vehicle turns on soft soil.

The terrain-vehicle interaction model of the US Army Waterways Experiment Station
(Rohani & Baladi, report GL-82-4, 1982, Appendix A), from Python. A scene file (the
same TOML the command-line tool and the sandbox read) becomes a :class:`Model`; its
methods are the command line's commands and return what their ``--json`` prints, as
plain dicts, lists and numpy arrays, in SI units::

    import tracksteer as ts
    m = ts.Model.from_scene("scenes/m113_redwood_7b.toml")
    s = m.steady(left="5 m/s", right=4.0)
    s["radius"], s["tracks"]["left"]["power"]        # m, W

Values are SI numbers or texts with units (``"64 ft"``, ``"120 kW"``). Bad input raises
:class:`InputError` (a ``ValueError``) with the command line's message; a solve that
does not converge raises :class:`NotConverged`, whose ``state`` holds the last iterate.
"""

from __future__ import annotations

from typing import Any, Mapping

from ._tracksteer import InputError, Model, NotConverged, __version__, parameters

__all__ = ["InputError", "Model", "NotConverged", "__version__", "parameters", "to_pandas"]


def to_pandas(result: Mapping[str, Any]) -> Any:
    """The array columns of a sweep or a run as a ``pandas.DataFrame``.

    ``result`` is what :meth:`Model.steady_sweep` or :meth:`Model.simulate` returns; its
    numpy arrays become the columns (SI units, named as ``--csv`` names them), its other
    keys (``summary``, ``inputs``, ...) are left out. Needs pandas installed.
    """
    import importlib

    import numpy as np

    try:
        pd = importlib.import_module("pandas")
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("to_pandas needs pandas: pip install pandas") from e

    columns = {k: v for k, v in result.items() if isinstance(v, np.ndarray)}
    return pd.DataFrame(columns)
