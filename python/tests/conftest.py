"""Shared helpers: the repository's scenes and the command-line tool to compare with."""

from __future__ import annotations

import json
import math
import os
import subprocess
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCENES = ROOT / "scenes"


def cli_path() -> Path:
    """The `tracksteer` binary: $TRACKSTEER_BIN, else the workspace's debug build."""
    given = os.environ.get("TRACKSTEER_BIN")
    path = Path(given) if given else ROOT / "target" / "debug" / "tracksteer"
    if not path.is_file():
        pytest.fail(
            f"the command-line tool is needed to compare with: {path} is missing; "
            "run `cargo build` first or set TRACKSTEER_BIN"
        )
    return path


def run_cli(*args: str) -> subprocess.CompletedProcess[str]:
    """Runs the CLI from the repository's top folder (scene paths as the tests give them)."""
    return subprocess.run(
        [str(cli_path()), *args], capture_output=True, text=True, cwd=ROOT, check=False
    )


def cli_json(*args: str) -> Any:
    """The CLI's `--json` output, parsed (exit 0 or 3: a result was printed)."""
    p = run_cli(*args, "--json")
    assert p.returncode in (0, 3), p.stderr
    return json.loads(p.stdout)


def cli_error(*args: str) -> str:
    """The CLI's message for bad input (exit 2), without the `error: ` prefix."""
    p = run_cli(*args)
    assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
    text = p.stderr.strip()
    assert text.startswith("error: "), text
    return text[len("error: ") :]


def without_call(result: dict[str, Any]) -> dict[str, Any]:
    """`result` without `inputs.command_line` (the process's argv; Python writes the call)."""
    out = dict(result)
    inputs = dict(out["inputs"])
    inputs.pop("command_line")
    out["inputs"] = inputs
    return out


def flatten(row: Any, prefix: str = "") -> dict[str, Any]:
    """A JSON row flattened as `--csv` flattens it (lists as their codes joined by spaces)."""
    out: dict[str, Any] = {}
    if isinstance(row, dict):
        for k, v in row.items():
            out.update(flatten(v, f"{prefix}.{k}" if prefix else k))
    elif isinstance(row, list):
        words = [i["code"] if isinstance(i, dict) and "code" in i else str(i) for i in row]
        out[prefix] = " ".join(words)
    else:
        out[prefix] = row
    return out


def same_cell(array_value: Any, json_value: Any) -> bool:
    """Whether a column's cell is the JSON value (`null` is NaN in a float column)."""
    if json_value is None:
        return array_value is None or (isinstance(array_value, float) and math.isnan(array_value))
    if isinstance(json_value, bool):
        return bool(array_value) == json_value
    if isinstance(json_value, (int, float)):
        return float(array_value) == float(json_value)
    return bool(array_value == json_value)
