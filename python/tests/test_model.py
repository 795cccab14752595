"""The module against the command-line tool: the same answers, key for key, and the same
messages for bad input."""

from __future__ import annotations

import math
import pickle
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import tracksteer as ts
from conftest import (
    ROOT,
    SCENES,
    cli_error,
    cli_json,
    flatten,
    run_cli,
    same_cell,
    without_call,
)

STEADY_SCENES = sorted(
    p.name
    for p in SCENES.glob("*.toml")
    if any(
        line.split("#")[0].strip() in ('mode = "tracks"', 'mode = "radius"', 'mode = "ratio"')
        for line in p.read_text().splitlines()
    )
)


def scene(name: str) -> str:
    return f"scenes/{name}"


@pytest.fixture(autouse=True)
def in_root(monkeypatch: pytest.MonkeyPatch) -> None:
    """Scene paths as the README gives them, from the repository's top folder."""
    monkeypatch.chdir(ROOT)


def test_every_steady_scene_is_found() -> None:
    assert len(STEADY_SCENES) >= 15, STEADY_SCENES


@pytest.mark.parametrize("name", STEADY_SCENES)
def test_steady_equals_the_cli_key_for_key(name: str) -> None:
    m = ts.Model.from_scene(scene(name))
    try:
        s = m.steady()
    except ts.NotConverged as e:
        s = e.state
    assert without_call(s) == without_call(cli_json("steady", scene(name)))
    assert s["inputs"]["command_line"][:2] == ["tracksteer (Python)", "steady"]


def test_steady_by_track_speeds_radius_and_ratio() -> None:
    m = ts.Model.from_scene(scene("m113_redwood_7b.toml"))
    cases: list[tuple[dict[str, Any], list[str]]] = [
        ({"left": "5 m/s", "right": 4.0}, ["--tracks", "5 m/s,4"]),
        ({"radius": "64 ft", "speed": "12 ft/s", "turn": "left"}, ["--radius", "64 ft", "--speed", "12 ft/s", "--turn", "left"]),
        ({"ratio": 1.4, "speed": 3.0, "turn": "right"}, ["--ratio", "1.4", "--speed", "3", "--turn", "right"]),
    ]
    for kwargs, flags in cases:
        s = m.steady(**kwargs)
        assert s["converged"] is True
        assert without_call(s) == without_call(cli_json("steady", scene("m113_redwood_7b.toml"), *flags))


def test_overrides_are_the_cli_set() -> None:
    m = ts.Model.from_scene(scene("m113_redwood_7b.toml"), set={"vehicle.sprocket_power": "120 kW"})
    assert m.get("vehicle.sprocket_power") == 120e3
    s = m.steady(left=6, right=4)
    cli = cli_json(
        "steady",
        scene("m113_redwood_7b.toml"),
        "--set",
        'vehicle.sprocket_power="120 kW"',
        "--tracks",
        "6,4",
    )
    assert without_call(s) == without_call(cli)
    assert s["inputs"]["overrides"][0]["key"] == "vehicle.sprocket_power"


def test_with_values_is_a_new_model() -> None:
    m = ts.Model.from_scene(scene("m113_redwood_7b.toml"))
    n = m.with_values({"soil.a": "7 psi", "vehicle.rolling_resistance": 0.1})
    assert n.get("soil.a") == pytest.approx(7 * 6894.757293168361, rel=1e-12)
    assert n.get("vehicle.rolling_resistance") == 0.1
    assert m.get("soil.a") != n.get("soil.a")
    assert m.steady(left=6, right=4)["radius"] != n.steady(left=6, right=4)["radius"]
    assert m.get("solver.tension") == "belt"
    assert m.get("solver.shear_box_correction") is True


def test_from_toml_reads_as_the_file_does() -> None:
    path = SCENES / "m113_redwood_7b.toml"
    a = ts.Model.from_toml(path.read_text(), path=scene("m113_redwood_7b.toml"))
    b = ts.Model.from_scene(scene("m113_redwood_7b.toml"))
    assert without_call(a.steady()) == without_call(b.steady())


def test_parameters_are_the_registry() -> None:
    params = ts.parameters()
    keys = [p["key"] for p in params]
    used = ts.Model.from_scene(scene("m113_redwood_7b.toml")).steady()["inputs"]["parameters"]
    assert sorted(keys) == sorted(used)
    weight = next(p for p in params if p["key"] == "vehicle.weight")
    assert weight["unit"] == "N" and weight["symbol"] == "W" and "[" in weight["range"]


def test_limit_equals_the_cli() -> None:
    m = ts.Model.from_scene(scene("m113_redwood_7b.toml"))
    lim = m.limit(radius="64 ft")
    cli = cli_json("limit", scene("m113_redwood_7b.toml"), "--radius", "64 ft")
    assert lim == cli["limits"][0]
    several = m.limit(radius=["34 ft", "83 ft"], power="120 kW")
    cli = cli_json("limit", scene("m113_redwood_7b.toml"), "--radius", "34 ft,83 ft", "--power", "120 kW")
    assert several == cli["limits"]


def test_limit_band_equals_the_cli() -> None:
    m = ts.Model.from_scene(scene("report_doubts.toml"))
    band = m.limit(radius="64 ft", samples=24, seed=3)
    cli = cli_json("limit", scene("report_doubts.toml"), "--radius", "64ft", "--samples", "24", "--seed", "3")
    assert band == cli["limits"][0]
    assert band["uncertainty"]["samples"] == 24


def test_simulate_equals_the_cli() -> None:
    m = ts.Model.from_scene(scene("test140_fourier.toml"))
    run = m.simulate(duration="6 s", rate="5 Hz")
    cli = cli_json("simulate", scene("test140_fourier.toml"), "--duration", "6 s", "--rate", "5 Hz")
    samples = cli.pop("samples")
    head = {k: v for k, v in run.items() if not isinstance(v, np.ndarray)}
    assert without_call(head) == without_call(cli)
    rows = [flatten(s) for s in samples]
    columns = {k: v for k, v in run.items() if isinstance(v, np.ndarray)}
    assert sorted(columns) == sorted(rows[0])
    for key, column in columns.items():
        assert len(column) == len(rows)
        for i, row in enumerate(rows):
            assert same_cell(column[i], row[key]), (key, i, column[i], row[key])
    assert run["time"][-1] == 6.0 and run["summary"]["duration"] == 6.0


def test_sweep_rows_equal_single_solves() -> None:
    m = ts.Model.from_scene(scene("m113_redwood_7b.toml"))
    left = np.array([1.0, 3.5, 5.0, 8.0, 12.0])
    sw = m.steady_sweep(left=left, right=4.0)
    assert sw["converged"].dtype == np.bool_
    for i, v in enumerate(left):
        try:
            one = m.steady(left=float(v), right=4.0)
        except ts.NotConverged:
            assert not sw["converged"][i]
            assert all(
                math.isnan(c[i]) for c in sw.values() if c.dtype == np.float64
            )
            continue
        assert sw["converged"][i]
        row = flatten({k: x for k, x in one.items() if k not in ("scene", "drive", "inputs")})
        assert sorted(sw) == sorted(row)
        for key, value in row.items():
            assert same_cell(sw[key][i], value), (key, i)


def test_sweep_broadcasts_and_checks_lengths() -> None:
    m = ts.Model.from_scene(scene("m113_redwood_7b.toml"))
    sw = m.steady_sweep(radius=["40 ft", "80 ft", "120 ft"], speed="8 ft/s", turn="right")
    assert len(sw["radius"]) == 3 and sw["converged"].all()
    assert sw["radius"] == pytest.approx(np.array([40, 80, 120]) * 0.3048, rel=1e-9)
    with pytest.raises(ts.InputError, match="one length"):
        m.steady_sweep(left=[5.0, 6.0], right=[4.0, 4.0, 4.0])
    with pytest.raises(ts.InputError, match="point 1"):
        m.steady_sweep(radius=[20.0, -1.0], speed=3.0, turn="left")


def test_a_sweep_where_nothing_converges_keeps_its_columns() -> None:
    m = ts.Model.from_scene(scene("teach_slope_traverse.toml"))
    sw = m.steady_sweep(left=[39.0, 39.0], right=11.0)
    assert not sw["converged"].any()
    assert sw["radius"].dtype == np.float64 and np.isnan(sw["radius"]).all()
    assert sw["turn"].dtype == object and list(sw["turn"]) == [None, None]
    assert set(sw) == set(m.steady_sweep(left=6.0, right=4.0))


def test_sweep_inputs_at_the_edges() -> None:
    m = ts.Model.from_scene(scene("m113_redwood_7b.toml"))
    with pytest.raises(ts.InputError, match="no points"):
        m.steady_sweep(left=[], right=[])
    left = np.linspace(4.0, 7.0, 7)
    strided = m.steady_sweep(left=left[::3], right=4.0)
    assert list(strided["tracks.left.speed"]) == list(left[::3])
    assert len(m.limit(radius="10 m,20 m")) == 2
    with pytest.raises(ts.InputError, match="--samples -1"):
        m.steady(left=6, right=4, samples=-1)


def test_override_values_are_quoted_and_typed() -> None:
    m = ts.Model.from_scene(scene("m113_redwood_7b.toml"))
    assert m.with_values({"name": "a\rb \"c\" \\ d\te"}).name == "a\rb \"c\" \\ d\te"
    n = m.with_values({"solver.shear_box_correction": np.False_, "solver.nodes_per_panel": np.int64(8)})
    assert n.get("solver.shear_box_correction") is False and n.get("solver.nodes_per_panel") == 8.0
    with pytest.raises(ts.InputError, match="is not a key"):
        m.with_values({"name=x": "y"})


def test_results_pickle() -> None:
    m = ts.Model.from_scene(scene("m113_redwood_7b.toml"))
    sw = m.steady_sweep(left=np.linspace(4.5, 6, 4), right=4.0)
    back = pickle.loads(pickle.dumps(sw))
    assert all(np.array_equal(back[k], sw[k], equal_nan=sw[k].dtype == np.float64) for k in sw)
    s = m.steady(left=6, right=4)
    assert pickle.loads(pickle.dumps(s)) == s


def test_a_model_pickles_for_worker_processes() -> None:
    m = ts.Model.from_scene(scene("m113_redwood_7b.toml"), set={"soil.a": "7 psi"})
    back = pickle.loads(pickle.dumps(m))
    assert back.overrides == m.overrides and back.name == m.name
    assert without_call(back.steady(left=6, right=4)) == without_call(m.steady(left=6, right=4))


def test_results_share_nothing() -> None:
    m = ts.Model.from_scene(scene("m113_redwood_7b.toml"))
    a = m.steady(left=6, right=4)
    a["inputs"]["parameters"]["soil.a"] = -1.0
    a["inputs"]["overrides"].append("x")
    a["tracks"]["left"]["power"] = -1.0
    b = m.steady(left=6, right=4)
    assert b["inputs"]["parameters"]["soil.a"] == m.get("soil.a")
    assert b["inputs"]["overrides"] == [] and b["tracks"]["left"]["power"] > 0


def test_bad_input_carries_the_cli_message() -> None:
    m = ts.Model.from_scene(scene("m113_redwood_7b.toml"))
    with pytest.raises(ts.InputError) as e:
        m.steady(radius="-3 ft", speed=3, turn="left")
    assert str(e.value) == cli_error(
        "steady", scene("m113_redwood_7b.toml"), "--radius", "-3 ft", "--speed", "3", "--turn", "left"
    )
    assert isinstance(e.value, ValueError)
    with pytest.raises(ts.InputError) as e:
        m.steady(left="5 psi", right=4)
    assert str(e.value) == cli_error("steady", scene("m113_redwood_7b.toml"), "--tracks", "5 psi,4")
    with pytest.raises(ts.InputError, match="left= and right= go together"):
        m.steady(left=5)


def test_a_bad_scene_is_placed_by_line_and_key(tmp_path: Path) -> None:
    text = (SCENES / "m113_redwood_7b.toml").read_text().replace("[soil]", "[soil]\nwieght = 3", 1)
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    with pytest.raises(ts.InputError) as e:
        ts.Model.from_scene(str(bad))
    assert str(e.value) == cli_error("steady", str(bad))
    line = text.splitlines().index("wieght = 3") + 1
    # (The CLI shortens a long path word in the middle; the message is still its own.)
    assert f"toml:{line}:1: soil.wieght: unknown key" in str(e.value)
    with pytest.raises(ts.InputError) as e:
        ts.Model.from_scene(scene("m113_redwood_7b.toml"), set={"soil.a": "7 furlongs"})
    assert str(e.value) == cli_error("steady", scene("m113_redwood_7b.toml"), "--set", 'soil.a="7 furlongs"')
    with pytest.raises(ts.InputError, match="not a registry parameter"):
        ts.Model.from_scene(scene("m113_redwood_7b.toml")).get("vehicle.wieght")


def test_not_converged_carries_the_state() -> None:
    # Across a 10 deg slope at 39 and 11 m/s Newton finds no steady state (the CLI's exit 3).
    name = scene("teach_slope_traverse.toml")
    m = ts.Model.from_scene(name)
    with pytest.raises(ts.NotConverged) as e:
        m.steady(left=39.0, right=11.0)
    state = e.value.state
    assert state["converged"] is False
    assert "no steady state converged" in str(e.value)
    assert math.isfinite(state["residual"]) and state["residual"] > 1e-10
    assert without_call(state) == without_call(cli_json("steady", name, "--tracks", "39,11"))
    assert run_cli("steady", name, "--tracks", "39,11", "--json").returncode == 3
    sw = m.steady_sweep(left=[39.0, 6.0], right=[11.0, 4.0])
    assert list(sw["converged"]) == [False, True]
    assert math.isnan(sw["radius"][0]) and sw["turn"][0] is None
    assert sw["turn"][1] == m.steady(left=6.0, right=4.0)["turn"]


def test_to_pandas() -> None:
    pd = pytest.importorskip("pandas")
    m = ts.Model.from_scene(scene("m113_redwood_7b.toml"))
    df = ts.to_pandas(m.steady_sweep(left=[5.0, 6.0], right=4.0))
    assert isinstance(df, pd.DataFrame) and list(df["converged"]) == [True, True]
