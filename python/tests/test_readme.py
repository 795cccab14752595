"""The README's example is the example file, and it runs as written; so does the guide's Python block."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT

EXAMPLE = ROOT / "python" / "examples" / "limit_curve.py"


def test_the_readme_shows_the_example_file() -> None:
    readme = (ROOT / "python" / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", readme, flags=re.S)
    assert blocks and blocks[0] == EXAMPLE.read_text()


def test_the_example_runs_and_draws(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    (tmp_path / "scenes").symlink_to(ROOT / "scenes")
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run(
        [sys.executable, str(EXAMPLE)], cwd=tmp_path, env=env, capture_output=True, text=True, check=False
    )
    assert p.returncode == 0, p.stderr
    png = tmp_path / "limit_curve.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000


def test_the_guide_python_block_runs(monkeypatch: pytest.MonkeyPatch) -> None:
    page = (ROOT / "docs" / "guide" / "python.md").read_text()
    block = re.findall(r"```python\n(.*?)```", page, flags=re.S)[0]
    monkeypatch.chdir(ROOT)
    names: dict[str, object] = {}
    exec(compile(block, "docs/guide/python.md, Python", "exec"), names)
    assert {"s", "lim", "sw", "run"} <= set(names)
