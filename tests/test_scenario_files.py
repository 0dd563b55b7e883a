"""Scenario loading and validation (SPEC §6): errors name the file and the key."""

from pathlib import Path

import pytest

from sim import scenario as sc
from sim.errors import ScenarioError

SHIPPED = sorted(Path("scenarios").glob("**/*.yaml"))


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_shipped_scenarios_load(path):
    from sim.loop import Simulation

    s = sc.load(path)
    sim = Simulation(s, source=str(path))  # placement succeeds too
    assert len(sim.robots) == s.n and sim.feasible
    assert s.name == path.stem or s.name == f"faults-{path.stem}"


def test_paper_scenarios_match_the_paper():
    for n in (15, 30, 45, 60):
        s = sc.load(f"scenarios/paper-{n}.yaml")
        assert s.n == n and s.world.size == (100, 100)
        assert (s.robots.radius, s.robots.comm_range, s.robots.speed) == (0.5, 25.0, 1.0)


def _err(tmp_path, text: str) -> ScenarioError:
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    with pytest.raises(ScenarioError) as e:
        sc.load(f)
    return e.value


def test_unknown_key_is_named_with_a_suggestion(tmp_path):
    e = _err(tmp_path, "robots:\n  count: 5\n  radious: 0.5\n")
    assert (
        str(e) == f"{tmp_path / 'bad.yaml'}: robots.radious: unknown key (did you mean 'radius'?)"
    )


def test_wrong_type(tmp_path):
    e = _err(tmp_path, "robots:\n  count: many\n")
    assert e.key == "robots.count"


def test_out_of_range(tmp_path):
    assert _err(tmp_path, "robots: {count: 5, radius: 0}\n").key == "robots.radius"
    assert _err(tmp_path, "robots: {count: 5}\nbus: {drop: 1.5}\n").key == "bus.drop"


def test_yaml_syntax_error_has_line(tmp_path):
    e = _err(tmp_path, "robots:\n  count: 5\n   radius: [\n")
    assert "line" in str(e)


def test_missing_file():
    with pytest.raises(ScenarioError, match="no such file"):
        sc.load("does/not/exist.yaml")


def test_duplicate_ids(tmp_path):
    e = _err(
        tmp_path,
        "robots:\n  list:\n    - {id: 1, value: 0, position: [10, 10]}\n"
        "    - {id: 1, value: 1, position: [20, 10]}\n",
    )
    assert e.key == "robots.list[1].id"


def test_overrides_validate():
    s = sc.load("scenarios/paper-15.yaml")
    assert s.with_overrides(seed=4).seed == 4
    with pytest.raises(ScenarioError):
        s.with_overrides(**{"robots.speed": -1})
