"""Defer ConfigSpace (and the scipy.stats it imports, a slow import) until something uses it.

unified-planning's `engines/engine.py` imports `ConfigSpace.ConfigurationSpace` at module
level, so creating any unified-planning environment — which the PDDL reader does — pays for
ConfigSpace and scipy.stats, although only engine tuning (`Engine.get_configuration_space`)
uses them; reading PDDL and running pyperplan or Fast Downward never do. `install()` puts a
stand-in module under the name ConfigSpace whose `ConfigurationSpace` imports the real package
on first use (construction, isinstance, any other attribute), so nothing changes for a user
of configuration spaces except when the cost is paid.

Standalone (the standard library only): the planner worker loads this file by path.
"""

from __future__ import annotations

import importlib
import sys
import types
from typing import Any

_NAME = "ConfigSpace"


def _real() -> types.ModuleType:
    """The real ConfigSpace, imported now (the stand-in leaves sys.modules first)."""
    module = sys.modules.get(_NAME)
    if module is not None and not getattr(module, "_a2ml_stand_in", False):
        return module
    sys.modules.pop(_NAME, None)
    return importlib.import_module(_NAME)


class _DeferredMeta(type):
    def __instancecheck__(cls, instance: object) -> bool:
        return isinstance(instance, _real().ConfigurationSpace)

    def __getattr__(cls, name: str) -> Any:
        if name.startswith("__"):
            raise AttributeError(name)
        return getattr(_real().ConfigurationSpace, name)


class ConfigurationSpace(metaclass=_DeferredMeta):
    """Stands in for ConfigSpace.ConfigurationSpace: building one builds the real one."""

    def __new__(cls, *args: Any, **kwargs: Any) -> Any:
        return _real().ConfigurationSpace(*args, **kwargs)


class _StandIn(types.ModuleType):
    _a2ml_stand_in = True
    ConfigurationSpace = ConfigurationSpace

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__"):  # the import system's probes
            raise AttributeError(name)
        return getattr(_real(), name)


def install() -> None:
    """Put the stand-in in place unless ConfigSpace is imported already or is not installed."""
    if _NAME in sys.modules:
        return
    from importlib.util import find_spec

    spec = find_spec(_NAME)
    if spec is None:
        return
    stand_in = _StandIn(_NAME, __doc__)
    stand_in.__spec__ = spec  # find_spec("ConfigSpace") keeps answering
    stand_in.__path__ = list(spec.submodule_search_locations or [])  # submodule imports work
    sys.modules[_NAME] = stand_in
