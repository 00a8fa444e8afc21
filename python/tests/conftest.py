"""Shared fixtures: the command line to compare with, the scenario corpus (skipped with a message
when absent), the embedded default scenario."""

import json
import os
import pathlib
import subprocess

import pytest


def _source_dir() -> pathlib.Path:
    return pathlib.Path(os.environ.get("FRENETIX_SOURCE_DIR", pathlib.Path(__file__).parents[2]))


@pytest.fixture(scope="session")
def frenetix_bin() -> str:
    path = os.environ.get("FRENETIX_BIN")
    if not path or not os.path.isfile(path):
        pytest.skip("FRENETIX_BIN (the frenetix command line) not set; run these through ctest")
    return path


@pytest.fixture(scope="session")
def corpus() -> pathlib.Path:
    env = os.environ.get("FRENETIX_SCENARIOS")
    path = pathlib.Path(env) if env else _source_dir().parent / "shared" / "scenarios"
    if not (path / "MANIFEST.tsv").is_file():
        pytest.skip("scenario corpus not found: set FRENETIX_SCENARIOS or provide ../shared/scenarios")
    return path


@pytest.fixture(scope="session")
def checker_verdicts(corpus: pathlib.Path) -> pathlib.Path:
    env = os.environ.get("FRENETIX_CHECKER_VERDICTS")
    path = pathlib.Path(env) if env else corpus.parent / "checker-verdicts"
    if not (path / "verdicts.json").is_file():
        pytest.skip("checker verdicts not found: set FRENETIX_CHECKER_VERDICTS or provide ../shared/checker-verdicts")
    return path


def run_cli(binary: str, *args: str) -> dict:
    """Runs the command line and parses the JSON it prints (its last stdout line)."""
    proc = subprocess.run([binary, *args], capture_output=True, text=True, check=False)
    assert proc.returncode in (0, 1), proc.stderr
    return json.loads(proc.stdout.strip().splitlines()[-1])


def manifest_ids(corpus: pathlib.Path, kind: str) -> list:
    rows = (corpus / "MANIFEST.tsv").read_text().splitlines()[1:]
    return [r.split("\t")[1] for r in rows if r.split("\t")[3] == kind]
