"""The notebook entry point, ``import swarmorder as so``: the same runs as the CLI's."""

import pytest

import swarmorder as so
from sim import scenario as sc
from sim.loop import run as loop_run

FAST = "scenarios/paper-15.yaml"


def _strip(r):
    d = r.to_dict()
    d.pop("wall_time_s")
    return d


def test_load_and_run_are_the_loop_run_of_the_same_scenario():
    s = so.load(FAST)
    got = so.run(s, seed=3, **{"stop.max_rounds": 150})
    want = loop_run(sc.load(FAST).with_overrides(seed=3, **{"stop.max_rounds": 150}))
    assert _strip(got) == _strip(want)
    assert got.seed == 3 and got.rounds <= 150


def test_a_dict_scenario_and_dotted_overrides():
    s = so.load({"robots": {"count": 8}, "world": {"size": [40, 40]}}, **{"stop.until": "line"})
    assert s.n == 8 and s.stop.until == "line"
    r = so.run(s, seed=1, **{"avoidance.method": "orca"})
    assert r.avoidance == "orca" and r.until == "line"


def test_a_bad_override_names_its_key():
    with pytest.raises(so.ScenarioError) as e:
        so.run(FAST, seed=0, **{"avoidance.method": "rvo"})
    assert e.value.key == "avoidance.method"


def test_gif_sweep_and_compare(tmp_path):
    path = tmp_path / "a.gif"
    r = so.gif(FAST, path, seed=2, every=20, size=160, **{"stop.max_rounds": 60})
    assert path.stat().st_size > 0 and r.rounds <= 60
    rows = so.sweep([FAST], seeds=range(2), out=tmp_path / "sw", workers=2)
    assert sorted(int(x["seed"]) for x in rows) == [0, 1]
    text = so.compare([FAST], ["fgm"], seeds=range(1), out=tmp_path / "cmp", workers=1)
    assert text.splitlines()[0] == "paper-15" and text.splitlines()[2].startswith("fgm ")
