"""The shipped E19 fixtures (tests/data/avl, made by scripts/regen_avl_fixtures.py) parse, and the runner
still reproduces them -- a regression test that needs no ../shared."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import avl_io
from avl_io import read_output, read_run

DATA = Path(__file__).resolve().parents[1] / "data" / "avl" / "e19"
POINTS = ["cl0574_m024", "cl0300_m029"]


def test_fixture_files_parse():
    cases = read_run(DATA / "cases.run")
    assert [c.name for c in cases] == POINTS
    for geo in ("e19", "e19_body"):
        avl_io.read_geometry(DATA / f"{geo}.avl")
        for p in POINTS:
            d = DATA / f"{geo}_{p}"
            stored = json.loads((d / "result.json").read_text())
            st = read_output(d / "st.txt")
            for key in ("CLa", "Cma", "Cnb", "Xnp", "CDff"):
                assert st[key] == pytest.approx(stored["values"][key], abs=5e-6 * max(1, abs(stored["values"][key])))
            fs = read_output(d / "fs.txt")
            wing = fs.surface("Wing")
            np.testing.assert_allclose(wing.strips["cl"], stored["strips"]["Wing"]["cl"], atol=5e-5)
            assert read_output(d / "ft.txt").controls.keys() == stored["controls"].keys()


def _near_field_derivative(key: str) -> bool:
    """ST rows CLd01, Cmg02 ... (near-field control/design derivatives; not the Trefftz CDffd/ed rows)."""
    return len(key) > 3 and key[-3] in "dg" and key[-2:].isdigit() and not key.startswith(("CDff", "ed"))


@pytest.mark.avl
@pytest.mark.parametrize("geo", ["e19", "e19_body"])
def test_runner_reproduces_fixtures(geo):
    """The fixtures were written before the runner took 3.40's control-derivative form (no ``WV_D`` term,
    ``AvlSettings.induced_force_derivs=False``): every other value must still match them as before, and the
    near-field control/design rows match them with ``induced_force_derivs=True`` (3.52's form).  Once the
    fixtures are regenerated (``scripts/regen_avl_fixtures.py``) the second run can go."""
    cases = read_run(DATA / "cases.run")  # AVL's long names, read back through the .run reader
    results = avl_io.run(DATA / f"{geo}.avl", cases, strips=["Wing"])
    as352 = avl_io.run(DATA / f"{geo}.avl", cases, settings=avl_io.AvlSettings(induced_force_derivs=True))
    for res, old, p in zip(results, as352, POINTS):
        stored = json.loads((DATA / f"{geo}_{p}" / "result.json").read_text())
        assert res.status == "ok"
        for key, val in stored["values"].items():
            ours = old if _near_field_derivative(key) else res
            assert ours.values[key] == pytest.approx(val, rel=1e-7, abs=1e-10), key
        np.testing.assert_allclose(res.strips.surface("Wing").strips["cl"], stored["strips"]["Wing"]["cl"], atol=1e-9)
