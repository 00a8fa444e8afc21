"""crfrenet.simulate against `frenetix simulate`, and SUMO failing."""

import os
import pathlib

import numpy as np
import pytest

import crfrenet
from conftest import manifest_ids, run_cli

pytestmark = pytest.mark.skipif(not crfrenet._core.with_sumo, reason="built without SUMO")


@pytest.fixture(scope="module")
def folder(corpus: pathlib.Path) -> pathlib.Path:
    folders = manifest_ids(corpus, "interactive")
    if not folders:
        pytest.skip("the corpus has no interactive scenario")
    return corpus / sorted(folders)[0]


def test_same_as_the_command_line(frenetix_bin, folder, tmp_path):
    result = crfrenet.simulate(folder, out=tmp_path / "py")
    line = run_cli(frenetix_bin, "simulate", str(folder), "--out", str(tmp_path / "cli"))
    assert result.status == line["status"]
    assert result.tr1 == line["cost"]["TR1"]
    assert result.steps == line["steps"]
    assert result.simulated == tmp_path / "py" / pathlib.Path(line["simulated"]).name
    assert result.simulated.is_file()
    verdict = crfrenet.check(result.simulated, result)
    assert verdict.valid == result.valid and verdict.tr1 == result.tr1
    cli_states = crfrenet.check(pathlib.Path(line["simulated"]), next((tmp_path / "cli").glob("solution_*.xml")))
    assert cli_states.tr1 == result.tr1


def test_sumo_missing_raises_with_the_run_so_far(folder, tmp_path, monkeypatch):
    monkeypatch.setenv("FRENETIX_SUMO_BINARY", str(tmp_path / "no-sumo"))
    with pytest.raises(crfrenet.SimulationError) as info:
        crfrenet.simulate(folder, out=tmp_path)
    assert "no-sumo" in str(info.value)
    r = info.value.result
    assert r.status == "simulation_error" and not r.valid
    assert len(r.trajectory) == 1  # the initial state alone, written
    assert (tmp_path / r.report["simulated"]).exists() or pathlib.Path(r.report["simulated"]).exists()


def test_not_a_folder(tmp_path):
    with pytest.raises(ValueError) as info:
        crfrenet.simulate(tmp_path / "missing")
    assert isinstance(info.value, crfrenet.Error) and "missing" in str(info.value)
