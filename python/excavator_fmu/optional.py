"""Modules of the optional extras, imported when a command needs them.

Running a scenario needs fmpy and numpy only; the plots need matplotlib (``[plots]``). A
command that needs a missing extra reports it in one line instead of an ImportError traceback.
"""

from __future__ import annotations

import importlib
from types import ModuleType


class MissingExtra(RuntimeError):
    """An optional dependency is not installed; the message names the extra to install."""

    def __init__(self, extra: str, module: str, what: str) -> None:
        super().__init__(f"{what} needs {module}: pip install 'excavator-fmu[{extra}]'")
        self.extra = extra


def plots() -> ModuleType:
    """The ``plots`` module (matplotlib, extra ``[plots]``)."""
    try:
        # By its name in sys.modules, not as an attribute of the package: the package keeps
        # the attribute of a module imported once, even after it left sys.modules.
        module = importlib.import_module(f"{__package__}.plots")
    except ModuleNotFoundError as e:
        if (e.name or "").split(".")[0] == "matplotlib":
            raise MissingExtra("plots", "matplotlib", "plotting") from None
        raise
    return module
