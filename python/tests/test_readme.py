"""The README's Python example runs as written."""

import os
import pathlib
import re


def test_readme_example(tmp_path, monkeypatch):
    src = pathlib.Path(os.environ.get("FRENETIX_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
    readme = (src / "README.md").read_text()
    section = readme[readme.index("\n## Python\n"):]
    block = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    assert "crfrenet.plan" in block and len(block.splitlines()) <= 10
    monkeypatch.chdir(tmp_path)
    exec(compile(block, "README.md", "exec"), {})
    assert len(list(tmp_path.glob("solution_*.xml"))) == 1
