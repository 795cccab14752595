"""Type stubs of the compiled module (python/src/lib.rs)."""

from os import PathLike
from typing import Any, Mapping, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

#: A value as a scene file takes it: an SI number, or a text with a unit ("64 ft").
Quantity = Union[float, int, str]
#: A sweep's argument: one value for every point, or one per point.
Quantities = Union[Quantity, Sequence[Quantity], npt.NDArray[np.float64]]
#: A value of an override (``set=``, ``with_values``): a text with a unit, a number, a
#: bool, or a list of them.
Setting = Union[
    str,
    float,
    int,
    bool,
    np.bool_,
    np.integer[Any],
    np.floating[Any],
    list[Union[str, float, int, bool]],
    tuple[Union[str, float, int, bool], ...],
]

class InputError(ValueError):
    """Bad input; the message is the command line's (file, line, key, valid range)."""

class NotConverged(RuntimeError):
    """No converged answer; ``state`` holds the last iterate (as ``--json`` prints it)."""

    state: Any

class Model:
    """A scene loaded and compiled once; each method is a command of the CLI on it."""

    @staticmethod
    def from_scene(
        path: Union[str, "PathLike[str]"], set: Mapping[str, Setting] | None = None
    ) -> Model:
        """Reads a scene file (TOML) with overrides ``{"section.key": value}``."""

    @staticmethod
    def from_toml(
        text: str,
        set: Mapping[str, Setting] | None = None,
        path: Union[str, "PathLike[str]", None] = None,
    ) -> Model:
        """A scene from TOML text, read as if from ``path``."""

    def with_values(self, values: Mapping[str, Setting]) -> Model:
        """A new model with ``values`` overriding this one's."""

    def get(self, key: str) -> Union[float, str, bool]:
        """A registry parameter as the model uses it (SI float, choice text or flag)."""

    @property
    def name(self) -> str:
        """The scene's name."""

    @property
    def overrides(self) -> list[str]:
        """The overrides applied, as ``--set`` arguments."""

    @staticmethod
    def _restore(text: str, path: Union[str, "PathLike[str]"], overrides: list[str]) -> Model:
        """A model made again from its scene's text, path and overrides (pickling)."""

    def __reduce__(self) -> tuple[Any, tuple[str, "PathLike[str]", list[str]]]: ...
    def _time_solve(self, left: float, right: float, n: int) -> float:
        """For benchmarks: the median seconds of ``n`` bare Rust solves at these track speeds."""

    def steady(
        self,
        *,
        left: Quantity | None = None,
        right: Quantity | None = None,
        radius: Quantity | None = None,
        speed: Quantity | None = None,
        turn: str | None = None,
        ratio: Quantity | None = None,
        samples: int | None = None,
        seed: int = 1,
    ) -> dict[str, Any]:
        """One steady state, as ``steady --json`` prints it (SI)."""

    def steady_sweep(
        self,
        *,
        left: Quantities | None = None,
        right: Quantities | None = None,
        radius: Quantities | None = None,
        speed: Quantities | None = None,
        turn: Union[str, Sequence[str], None] = None,
        ratio: Quantities | None = None,
    ) -> dict[str, npt.NDArray[Any]]:
        """Steady states over arrays: columns as ``steady --csv`` names them."""

    @overload
    def limit(
        self,
        *,
        radius: Quantity,
        ratio: None = None,
        turn: str | None = None,
        power: Quantity | None = None,
        start_speed: Quantity | None = None,
        step: Quantity | None = None,
        max_speed: Quantity | None = None,
        elasticity_limit: float | None = None,
        samples: int | None = None,
        seed: int = 1,
    ) -> dict[str, Any]: ...
    @overload
    def limit(
        self,
        *,
        radius: None = None,
        ratio: Quantity,
        turn: str | None = None,
        power: Quantity | None = None,
        start_speed: Quantity | None = None,
        step: Quantity | None = None,
        max_speed: Quantity | None = None,
        elasticity_limit: float | None = None,
        samples: int | None = None,
        seed: int = 1,
    ) -> dict[str, Any]: ...
    @overload
    def limit(
        self,
        *,
        radius: Union[list[Quantity], tuple[Quantity, ...], npt.NDArray[np.float64]],
        ratio: None = None,
        turn: str | None = None,
        power: Quantity | None = None,
        start_speed: Quantity | None = None,
        step: Quantity | None = None,
        max_speed: Quantity | None = None,
        elasticity_limit: float | None = None,
        samples: int | None = None,
        seed: int = 1,
    ) -> list[dict[str, Any]]: ...
    @overload
    def limit(
        self,
        *,
        radius: None = None,
        ratio: Union[list[Quantity], tuple[Quantity, ...], npt.NDArray[np.float64]],
        turn: str | None = None,
        power: Quantity | None = None,
        start_speed: Quantity | None = None,
        step: Quantity | None = None,
        max_speed: Quantity | None = None,
        elasticity_limit: float | None = None,
        samples: int | None = None,
        seed: int = 1,
    ) -> list[dict[str, Any]]: ...
    @overload
    def limit(
        self,
        *,
        radius: None = None,
        ratio: None = None,
        turn: str | None = None,
        power: Quantity | None = None,
        start_speed: Quantity | None = None,
        step: Quantity | None = None,
        max_speed: Quantity | None = None,
        elasticity_limit: float | None = None,
        samples: int | None = None,
        seed: int = 1,
    ) -> list[dict[str, Any]]: ...
    def simulate(
        self,
        *,
        duration: Quantity | None = None,
        rate: Quantity | None = None,
        rtol: float | None = None,
        samples: int | None = None,
        seed: int = 1,
    ) -> dict[str, Any]:
        """A transient run: sample columns as numpy arrays beside ``summary``."""

def parameters() -> list[dict[str, str]]:
    """The registry: key, symbol, label, SI unit, valid range, basis, equation, meaning."""
