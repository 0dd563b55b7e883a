"""No cycle ever: parent pointers form one tree in every round of many random runs."""

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sim import metrics
from sim import scenario as sc
from sim.loop import Simulation


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    seed=st.integers(0, 10_000),
    n=st.integers(4, 20),
    side=st.sampled_from([30.0, 50.0, 70.0]),
    solid=st.booleans(),
)
def test_parent_pointers_form_one_tree_every_round(seed, n, side, solid):
    s = sc.from_dict(
        {
            "seed": seed,
            "world": {"size": [side, side]},
            "robots": {"count": n, "fit_line": False},
            "avoidance": {"method": "none"},
            "physics": {"solid": solid},
            "stop": {"max_rounds": 400},
        }
    )
    sim = Simulation(s)
    for _ in range(400):
        info = sim.step()
        if any(rb.brain.go for rb in sim.robots.values()):
            assert metrics.is_one_tree(sim.parents()), f"round {sim.round}"
        if info.converged:
            break
    assert sim.tree_breaks == 0
