"""Pins: `storesep grid build` is deterministic (no timestamp; the database named by its path
inside the project however it was given), and the tables a case flies, built into the cache on
first use, are exactly what `storesep grid build` writes for the same database and store."""

import os

import pytest

from storesep.grid.build import build
from storesep.grid.format import load_database
from storesep.grid.configuration import choose_grid, grid_tables, store_xml
from storesep.paths import DATA_DIR, PROJECT_ROOT

SHIPPED = DATA_DIR / "grids" / "f16_sta7_generic"


@pytest.mark.slow
def test_build_is_the_same_bytes_from_an_absolute_or_a_relative_path(tmp_path, monkeypatch):
    a = build(load_database(SHIPPED), tmp_path / "a" / "grid_aero.xml", store_xml("eglin_store"))
    monkeypatch.chdir(PROJECT_ROOT)
    b = build(load_database(os.path.relpath(SHIPPED)), tmp_path / "b" / "grid_aero.xml", store_xml("eglin_store"))
    assert a.read_bytes() == b.read_bytes()


@pytest.mark.slow
def test_cached_tables_are_what_grid_build_writes(tmp_path):
    choice = choose_grid("f16", "7", "eglin_store")
    cached = grid_tables(choice, "eglin_store") / "grid_aero.xml"
    built = build(load_database(SHIPPED), tmp_path / "grid_aero.xml", store_xml("eglin_store"))
    assert cached.read_bytes() == built.read_bytes()
