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


def test_hand_found_bad_input_names_the_key():
    nan, inf = float("nan"), float("inf")
    square = [[10, 10], [20, 10], [20, 20], [10, 20]]
    for doc, key, words in [
        ({"robots": {"count": 5}, "world": {"size": [nan, 100]}}, "world.size", "finite"),
        ({"robots": {"count": 5}, "world": {"size": [1e308, 100]}}, "world.size", "<="),
        ({"robots": {"count": 5}, "seed": -1}, "seed", "greater than or equal to 0"),
        ({"robots": {"count": 5, "speed": inf}}, "robots.speed", "finite"),
        ({"robots": {"list": [{"id": 0, "value": nan, "position": [5, 5]}] * 2}},
         "robots.list[0].value", "finite"),
        ({"robots": {"count": 5, "speed": 3.0}, "physics": {"substeps": 1}},
         "physics.substeps", "robots.speed"),
        ({"robots": {"count": 5}, "obstacles": [{"circle": {"center": [50, 50], "radius": 500}}]},
         "obstacles", "free area"),
        ({"robots": {"count": 5},
          "obstacles": [{"polygon": [[10, 10], [20, 20], [20, 10], [10, 20]]}]},
         "obstacles[0].polygon", "invalid polygon"),
        ({"robots": {"count": 5},
          "obstacles": [{"polygon": [[10, 10], [30, 10], [20, 12], [20, 30]]}]},
         "obstacles[0].polygon", "convex"),
        ({"robots": {"count": 5}, "obstacles": [{"polygon": [[1, 1], [2, 2], [3, 3]]}]},
         "obstacles[0].polygon", ""),
        ({"robots": {"count": 5}, "obstacles": [{"polygon": [[p[0] + 500, p[1]] for p in square]}]},
         "obstacles[0]", "outside the world"),
    ]:  # fmt: skip
        with pytest.raises(ScenarioError) as e:
            sc.from_dict(doc, source="t.yaml")
        assert e.value.key.startswith(key) and words in str(e.value), str(e.value)
        assert str(e.value).startswith("t.yaml: ") and "\n" not in str(e.value)


def test_placement_gives_up_in_bounded_time_and_names_the_constraint():
    # the obstacle leaves just enough area by the load-time check, but not enough room
    # for discs that must keep the margin and a connected graph: placement must stop
    doc = {
        "robots": {"count": 60, "fit_line": False, "comm_range": 1.5},
        "world": {"size": [30, 30]},
        "obstacles": [{"circle": {"center": [15, 15], "radius": 14}}],
    }
    e = _sim_error(doc)
    assert e.key == "robots" and "tries" in str(e)


def test_cli_bad_seed_is_exit_2(tmp_path):
    from sim.cli import main

    f = tmp_path / "s.yaml"
    f.write_text("robots: {count: 5}\n")
    assert main(["run", str(f), "--seed", "-3"]) == 2


keys = st.sampled_from(
    ["robots", "world", "bus", "count", "radius", "size", "drop", "seed", "speed", "x"]
)
numbers = st.one_of(
    st.integers(-5, 50),
    st.floats(-2, 200),
    st.sampled_from([float("nan"), float("inf"), -float("inf"), 1e308, -1e308, 1e-308, 0.0]),
    st.integers(-(2**70), 2**70),
)
leaves = st.one_of(st.none(), st.booleans(), numbers, st.text(max_size=3))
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


coords = st.one_of(
    st.floats(-20, 120), st.sampled_from([float("nan"), float("inf"), 1e308, -1e-308])
)
points = st.lists(st.tuples(coords, coords), min_size=0, max_size=6)
shapes = st.one_of(
    st.builds(lambda p: {"polygon": [list(q) for q in p]}, points),
    st.builds(
        lambda c, r: {"circle": {"center": list(c), "radius": r}},
        st.tuples(coords, coords),
        st.one_of(st.floats(-5, 300), st.sampled_from([float("nan"), 1e308, 1e-300])),
    ),
)
robot_sections = st.fixed_dictionaries(
    {"count": st.integers(2, 12)},
    optional={
        "radius": st.one_of(st.floats(1e-300, 3), st.sampled_from([1e-300, 1e308])),
        "speed": st.one_of(st.floats(-1, 5), st.sampled_from([float("nan"), 1e308])),
        "comm_range": st.floats(0, 200),
        "fit_line": st.booleans(),
    },
)


@settings(max_examples=150, deadline=None)
@given(
    robots=robot_sections,
    obstacles=st.lists(shapes, max_size=3),
    size=st.tuples(st.floats(1, 300), st.floats(1, 300)),
    seed=st.one_of(st.integers(-3, 10), st.integers(2**62, 2**64)),
)
def test_random_geometry_loads_places_or_raises_our_error(robots, obstacles, size, seed):
    doc = {"robots": robots, "obstacles": obstacles, "world": {"size": list(size)}, "seed": seed}
    try:
        sim = Simulation(sc.from_dict(doc, source="g.yaml"), source="g.yaml")
    except ScenarioError as e:
        assert str(e).startswith("g.yaml: ") and e.key
        return
    sim.step()  # a scenario that loads also runs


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
