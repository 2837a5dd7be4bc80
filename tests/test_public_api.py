"""Every name exported in a package's __all__ resolves."""

import importlib

import pytest


@pytest.mark.parametrize("package", ["msk", "msk.model", "msk.dynamics", "msk.motions", "contact"])
def test_all_names_resolve(package):
    mod = importlib.import_module(package)
    assert mod.__all__, f"{package} exports nothing"
    for name in mod.__all__:
        assert getattr(mod, name) is not None, f"{package}.{name}"
