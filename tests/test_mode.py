"""Run labels: one Mode type formats and parses them everywhere (sim/mode.py)."""

from typing import get_args

import pytest
from hypothesis import given
from hypothesis import strategies as st

from controllers.avoidance import FILTERS
from sim.mode import RULES, UNTIL, Mode
from sim.scenario import Avoidance

modes = st.builds(
    Mode,
    avoidance=st.sampled_from(sorted(FILTERS)),
    solid=st.booleans(),
    goal_pairs=st.integers(1, 9),
    rule=st.sampled_from(RULES),
    until=st.sampled_from(UNTIL),
).filter(lambda m: m.solid or m.avoidance == "none")  # only "none" may be point robots


@given(modes)
def test_a_label_reads_back_as_its_mode(m):
    assert Mode.parse(m.label) == m


@pytest.mark.parametrize(
    "row, label",
    [
        ({"avoidance": "fgm", "rule": "slots"}, "fgm"),
        ({"avoidance": "none", "solid": "False", "rule": "paper"}, "point/paper"),
        ({"avoidance": "fgm", "goal_pairs": "4", "rule": "paper"}, "fgm+k4/paper"),
        ({"avoidance": "fgm", "rule": "slots", "until": "line"}, "fgm@line"),
        ({"avoidance": "none"}, "none/paper"),  # a result from before rules were recorded
    ],
)
def test_rows_of_results_and_csv_files_get_their_label(row, label):
    assert Mode.of(row).label == label


@pytest.mark.parametrize("bad", ["rvo", "fgm+k0", "fgm+kx", "fgm/bogus", "fgm@never", "fgm/slots"])
def test_a_label_that_names_no_mode_is_refused(bad):
    with pytest.raises(ValueError, match="mode"):
        Mode.parse(bad)


def test_every_method_a_scenario_may_name_is_in_the_filter_registry():
    assert set(FILTERS) == set(get_args(Avoidance.model_fields["method"].annotation))
