"""crfrenet.check against `frenetix check` and the public checker's verdicts."""

import json
import pathlib

import crfrenet
from conftest import run_cli


def _sample(checker_verdicts: pathlib.Path, count: int) -> list:
    """Every count-th crafted solution (valid and invalid ones, each manoeuvre) and planner one."""
    verdicts = json.loads((checker_verdicts / "verdicts.json").read_text())
    keys = sorted(k for k, v in verdicts.items() if v.get("valid") is not None)
    return [(k, verdicts[k]) for k in keys[:: max(1, len(keys) // count)]]


def test_same_verdict_as_the_command_line_and_the_public_checker(frenetix_bin, corpus, checker_verdicts):
    sample = _sample(checker_verdicts, 24)
    assert len(sample) >= 20
    seen = set()
    for key, ref in sample:
        scenario = corpus / ref["scenario"]
        solution = checker_verdicts / key
        ours = crfrenet.check(scenario, solution)
        cli = run_cli(frenetix_bin, "check", str(scenario), str(solution))
        assert ours.report == cli, key
        assert ours.valid == ref["valid"], key
        seen.add(ours.valid)
        if ref.get("tr1_report_weights") is not None and ours.tr1 is not None:
            assert abs(ours.tr1 - ref["tr1_report_weights"]) <= 1e-6 * max(1.0, abs(ref["tr1_report_weights"])), key
    assert seen == {True, False}  # the sample holds both verdicts


def test_solution_as_xml_text(corpus, checker_verdicts):
    key, ref = _sample(checker_verdicts, 1)[0]
    by_path = crfrenet.check(corpus / ref["scenario"], checker_verdicts / key)
    by_text = crfrenet.check((corpus / ref["scenario"]).read_text(), (checker_verdicts / key).read_text())
    assert by_path.report == by_text.report
