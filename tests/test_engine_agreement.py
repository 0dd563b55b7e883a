"""The array engine and the object controllers make the same decisions, round by round.

Both run the same scenario side by side; after every round each robot's broadcast (its
parent, its requests and acceptances, its tree flags, its seq and epoch) must be the same
message, and every robot's true position the same float, so every commanded step was
the same. 200 rounds of paper-15/30/60 over seeds 0-4, and the faults, obstacles and
options the paper's rule runs with.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from controllers.arrays.one import to_message
from sim import scenario as sc
from sim.loop import Simulation

ROUNDS = 200


def _pair(path: str, seed: int, **over) -> tuple[Simulation, Simulation]:
    s = sc.load(path).with_overrides(seed=seed, **{"sorting.rule": "paper"}, **over)
    return Simulation(s, engine="objects"), Simulation(s, engine="arrays")


def _agree(objects: Simulation, arrays: Simulation, rounds: int = ROUNDS) -> None:
    for _ in range(rounds):
        objects.step()
        arrays.step()
        r = objects.round
        assert objects.world.ids == arrays.world.ids, f"round {r}"
        a, b = objects.world.positions(), arrays.world.positions()
        if not np.array_equal(a, b):
            k = int(np.flatnonzero(np.any(a != b, axis=1))[0])
            pytest.fail(f"round {r}: robot {objects.world.ids[k]} at {a[k]} and {b[k]}")
        engine = arrays.engine
        assert engine is not None
        for i, rid in enumerate(engine.ids):
            want = objects.robots[rid].brain._message()
            got = to_message(engine.out[i])
            assert got == want, f"round {r}, robot {rid}"
    assert objects.result(0.0).parent_switches == arrays.result(0.0).parent_switches


@pytest.mark.parametrize("n", [15, 30, 60])
@pytest.mark.parametrize("seed", range(5))
def test_paper_scenarios_agree_for_200_rounds(n, seed):
    objects, arrays = _pair(f"scenarios/paper-{n}.yaml", seed)
    assert arrays.engine is not None and objects.engine is None
    _agree(objects, arrays)


@pytest.mark.parametrize(
    "path",
    [
        "scenarios/faults/remove-min.yaml",  # a new election in a new epoch
        "scenarios/faults/remove-several.yaml",
        "scenarios/faults/add-min.yaml",  # a newcomer below the root
        "scenarios/faults/add-one.yaml",
        "scenarios/faults/lossy.yaml",  # drops and delay: the bus's draws are the same
        "scenarios/faults/delay-2.yaml",
        "scenarios/faults/noise-0.02.yaml",
        "scenarios/paper-45-sight.yaml",  # the line-of-sight option
        "scenarios/obstacle-u-trap.yaml",  # walls in follow-the-gap
    ],
)
def test_faults_options_and_walls_agree(path):
    _agree(*_pair(path, 1), rounds=250)


def test_no_avoidance_and_a_wide_goal_agree():
    _agree(*_pair("scenarios/paper-30.yaml", 2, **{"avoidance.method": "none"}))
    _agree(*_pair("scenarios/paper-30.yaml", 3, **{"sorting.goal_pairs": 3}))


def test_memory_blocks_that_move_and_are_packed_keep_what_they_held():
    # one slot to start with: every robot's block fills and moves, over and over, and the
    # pool is packed again and again; decisions must not notice
    objects, arrays = _pair("scenarios/faults/remove-several.yaml", 0)
    assert arrays.engine is not None
    arrays.engine.first = 1
    _agree(objects, arrays, rounds=150)
    assert arrays.engine.moves > 100 and arrays.engine.packs > 0


def test_whole_runs_write_the_same_result_file(tmp_path, capsys):
    from sim.cli import main

    files = {}
    for engine in ("objects", "arrays"):
        out = tmp_path / f"{engine}.json"
        args = ["run", "scenarios/paper-15.yaml", "--rule", "paper", "--seed", "4"]
        assert main([*args, "--engine", engine, "--out", str(out)]) in (0, 1)
        files[engine] = json.loads(out.read_text())
        files[engine].pop("wall_time_s")
    assert files["objects"] == files["arrays"]
    assert files["arrays"]["converged"]


def test_asking_the_arrays_for_a_rule_they_do_not_run_is_bad_input(capsys):
    from sim.cli import main

    assert main(["run", "scenarios/paper-15.yaml", "--engine", "arrays", "--rule", "slots"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--engine" in err and "paper-15.yaml" in err
