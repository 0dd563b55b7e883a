"""Bad input: one clear error naming the file and the key, never anything else."""

import contextlib

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sim import scenario as sc
from sim.errors import ScenarioError
from sim.loop import Simulation


def _sim_error(doc: dict) -> ScenarioError:
    with pytest.raises(ScenarioError) as e:
        Simulation(sc.from_dict(doc, source="t.yaml"), source="t.yaml")
    return e.value


def _robots(*pos):
    return [{"id": i, "value": float(i), "position": list(p)} for i, p in enumerate(pos)]


def test_out_of_range_values_name_their_key():
    for doc, key in [
        ({"robots": {"count": 5, "speed": 0}}, "robots.speed"),
        ({"robots": {"count": 5, "radius": -1}}, "robots.radius"),
        ({"robots": {"count": 5}, "bus": {"drop": -0.1}}, "bus.drop"),
        ({"robots": {"count": 5, "comm_range": 1.0}}, "robots"),
        ({"robots": {"count": 5000}, "world": {"size": [20, 20]}}, "world.size"),
    ]:
        with pytest.raises(ScenarioError) as e:
            sc.from_dict(doc, source="t.yaml")
        assert e.value.key == key and str(e.value).startswith("t.yaml: ")


def test_explicit_robots_overlapping_a_wall_a_robot_or_an_obstacle():
    assert _sim_error({"robots": {"list": _robots((0.2, 5), (5, 5))}}).key.endswith("position")
    assert "overlaps robot" in str(_sim_error({"robots": {"list": _robots((5, 5), (5.5, 5))}}))
    e = _sim_error(
        {
            "robots": {"list": _robots((5, 5), (20, 20))},
            "obstacles": [{"circle": {"center": [20, 20], "radius": 2}}],
        }
    )
    assert "obstacle" in str(e) and e.key == "robots.list[1].position"


def test_disconnected_graph_names_group_sizes():
    e = _sim_error({"robots": {"list": _robots((5, 5), (10, 5), (90, 90))}})
    assert "groups of [2, 1]" in str(e)


def test_unsatisfiable_placement_names_the_constraint():
    e = _sim_error({"robots": {"count": 20}, "world": {"size": [10, 10]}})
    assert e.key == "robots.fit_line"
    e = _sim_error({"robots": {"count": 30, "comm_range": 1.2, "fit_line": False}})
    assert "connected" in str(e)


def test_line_that_cannot_fit_loads_with_a_warning_and_feasible_false():
    # min (id 0) and max (id 4) are 2 apart: five discs need 4 x 1.1 = 4.4
    doc = {"robots": {"list": _robots((10, 10), (20, 10), (15, 14), (18, 16), (12, 10))}}
    sim = Simulation(sc.from_dict(doc))
    assert not sim.feasible and sim.warnings
    assert sim.run(max_rounds=5).feasible is False


keys = st.sampled_from(["robots", "world", "bus", "count", "radius", "size", "drop", "seed", "x"])
leaves = st.one_of(
    st.none(), st.booleans(), st.integers(-5, 50), st.floats(-2, 200), st.text(max_size=3)
)
docs = st.recursive(
    leaves,
    lambda kids: st.dictionaries(keys, kids, max_size=4) | st.lists(kids, max_size=3),
    max_leaves=12,
)


@settings(max_examples=300, deadline=None)
@given(doc=docs)
def test_random_documents_load_or_raise_our_error(doc):
    try:
        sc.from_dict(doc, source="fuzz.yaml")
    except ScenarioError as e:
        assert str(e).startswith("fuzz.yaml: ")


@settings(max_examples=100, deadline=None)
@given(text=st.text(max_size=60))
def test_random_yaml_text_loads_or_raises_our_error(tmp_path_factory, text):
    f = tmp_path_factory.mktemp("y") / "f.yaml"
    f.write_text(text)
    with contextlib.suppress(ScenarioError):  # anything else propagates and fails
        sc.load(f)


def test_events_name_the_bad_key():
    base = {"robots": {"count": 10}}
    for events, key, words in [
        ([{"round": 50, "remove": [10]}], "events[0].remove", "no robot 10"),
        (
            [{"round": 5, "remove": [3]}, {"round": 9, "remove": [3]}],
            "events[1].remove",
            "no robot 3",
        ),
        ([{"round": 50, "remove_rank": [10]}], "events[0].remove_rank", "out of range"),
        (
            [{"round": 50, "add": [{"id": 4, "value": 1, "position": [5, 5]}]}],
            "events[0].add[0].id",
            "already taken",
        ),
        (
            [{"round": 50, "add": [{"id": 40, "value": 1, "position": [100, 5]}]}],
            "events[0].add[0].position",
            "wall",
        ),
    ]:
        with pytest.raises(ScenarioError) as e:
            sc.from_dict({**base, "events": events}, source="t.yaml")
        assert e.value.key == key and words in str(e.value)
    # events are checked in round order, whatever order the file lists them in
    ok = [
        {"round": 9, "remove": [40]},
        {"round": 5, "add": [{"id": 40, "value": 1, "position": [5, 5]}]},
    ]
    sc.from_dict({**base, "events": ok})
