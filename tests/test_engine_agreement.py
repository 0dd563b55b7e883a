"""The array engine and the object controllers make the same decisions, round by round.

Both run the same scenario side by side; after every round each robot's broadcast (its
parent, its requests and acceptances, its tree flags, its seq and epoch) must be the same
message, and every robot's true position the same float, so every commanded step was
the same. 200 rounds of paper-15/30/60 over seeds 0-4, and the faults, obstacles and
options each rule runs with: the paper's, and the default ``slots`` rule on the line
(its lanes, tugs, jumps, boundary following and the detour off the path).
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from controllers.arrays.one import to_message
from sim import scenario as sc
from sim.loop import Simulation

ROUNDS = 200


def _pair(path: str, seed: int, rule: str = "paper", **over) -> tuple[Simulation, Simulation]:
    s = sc.load(path).with_overrides(seed=seed, **{"sorting.rule": rule}, **over)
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


@pytest.mark.parametrize("n", [15, 30, 60])
@pytest.mark.parametrize("seed", range(5))
def test_slots_rule_agrees_for_200_rounds(n, seed):
    objects, arrays = _pair(f"scenarios/paper-{n}.yaml", seed, "slots")
    assert arrays.engine is not None and objects.engine is None
    _agree(objects, arrays)


@pytest.mark.parametrize(
    "path, rounds",
    [
        ("scenarios/faults/remove-min.yaml", 250),
        ("scenarios/faults/add-min.yaml", 250),
        ("scenarios/faults/lossy.yaml", 250),
        ("scenarios/faults/noise-0.02.yaml", 250),
        ("scenarios/paper-45-sight.yaml", 250),
        # walls: the boundary follower, tugs round a wall, and the min's neighbour that
        # leaves the path to get round the U (detour.py)
        ("scenarios/obstacle-u-trap-next-to-min.yaml", 600),
        # robots shut in behind a wall that leave the path (the first at round 124), the
        # rope anchored farther along (round 300), and a detour ended at a slot the path
        # has left (round 282; detour.py)
        ("scenarios/obstacle-u-trap-five.yaml", 1000),
        # a branch robot shut in a U that goes out as a leaf (round 275), and takes another
        # parent on its way (round 320; detour.py)
        ("scenarios/obstacle-u-away.yaml", 500),
        ("scenarios/corridor-50-narrow.yaml", 400),  # lanes beside a crowded line
        # lanes beside a line along a wall: the second lane out (from round 79)
        ("scenarios/checks-4/corridor-60-long.yaml", 300),
        # the min lost at round 40 leaves the line too short: the max makes room
        ("scenarios/checks-4/lostmin-25-early.yaml", 240),
    ],
)
def test_slots_rule_with_faults_options_and_walls_agrees(path, rounds):
    _agree(*_pair(path, 1, "slots"), rounds=rounds)


@pytest.mark.parametrize(
    "path, seed, rounds",
    [
        # escapes pressed between two line discs, a wall beyond (rounds 122 and 236)
        ("scenarios/corridors/cor-25-w8.yaml", 15, 300),
        # a corridor 5 wide: robots off the line on a walled side keep to it (from round 30)
        ("scenarios/narrow/narrow-20-w5.yaml", 1, 250),
        # branch robots kept in a band beside the line (from round 17), and a
        # failed head-on lane sent round the end of the line (rounds 95 and 259)
        ("scenarios/narrow/narrow-20-w5.yaml", 3, 300),
        # two robots held short of the end at full link length leave the path for the way
        # round (from about round 250) and are back on it at their slots by round 336
        ("scenarios/narrow/narrow-30-w6.yaml", 0, 340),
        # branch robots on the other way's side go round the end (rounds 149 and 199)
        ("scenarios/narrow-2/nc-25-l120-w5.yaml", 3, 300),
        # the robot ranked 1, held back by its parent's edge on its way round the max's
        # end, takes a path robot nearer that end (from round 186 on)
        ("scenarios/narrow/narrow-30-w6.yaml", 3, 300),
    ],
)
def test_narrow_corridors_agree(path, seed, rounds):
    _agree(*_pair(path, seed, "slots"), rounds=rounds)


def test_slots_rule_writes_the_same_result_file(tmp_path, capsys):
    from sim.cli import main

    files = {}
    for engine in ("objects", "arrays"):
        out = tmp_path / f"{engine}.json"
        args = ["run", "scenarios/paper-30.yaml", "--seed", "2"]
        assert main([*args, "--engine", engine, "--out", str(out)]) in (0, 1)
        files[engine] = json.loads(out.read_text())
        files[engine].pop("wall_time_s")
    assert files["objects"] == files["arrays"]
    assert files["arrays"]["line"]["formed"]


def _shape(shape: str, n: int, seed: int, **faults) -> sc.Scenario:
    side = 100 * (n / 60) ** 0.5  # the paper's density
    return sc.from_dict(
        {
            "robots": {"count": n},
            "world": {"size": [side, side]},
            "seed": seed,
            "formation": {"shape": shape},
            "stop": {"until": "line", "max_rounds": 3000},
            **faults,
        }
    )


@pytest.mark.parametrize(
    "shape, n, seed, rounds",
    [
        ("ring", 30, 0, 300),
        ("square", 30, 0, 400),
        ("spiral", 30, 0, 600),  # the spiral closes: count, strays and the closing word
        ("ring", 60, 3, 900),  # the path hung across the ring: the fold leaves it
    ],
)
def test_shapes_agree(shape, n, seed, rounds):
    s = _shape(shape, n, seed)
    objects, arrays = Simulation(s, engine="objects"), Simulation(s, engine="arrays")
    _agree(objects, arrays, rounds=rounds)
    assert objects.result(0.0).line["formed"]


def test_a_noisy_square_agrees():
    # a noisy sensor: a slot is the mean of its readings near it (motion._noisy_goal)
    s = _shape("square", 30, 1, sensing={"noise": 0.03})
    objects, arrays = Simulation(s, engine="objects"), Simulation(s, engine="arrays")
    _agree(objects, arrays, rounds=400)
    assert objects.result(0.0).line["formed"]


def test_a_ring_whose_robots_jump_back_agrees():
    # robots far ahead of their places jump back (operations._back): 15 times in these
    # 200 rounds, none in the runs above
    s = _shape("ring", 150, 0)
    _agree(Simulation(s, engine="objects"), Simulation(s, engine="arrays"), rounds=200)


@pytest.mark.parametrize(
    "shape, seed, lost, rounds",
    [
        ("square", 2, 150, 500),
        ("ring", 0, 60, 400),  # the new root walks 4.4 to where the min was, over 9 rounds
    ],
)
def test_a_shape_that_loses_its_min_agrees(shape, seed, lost, rounds):
    # a new root keeps the heading of the shape the swarm has been building, and walks to
    # where the lost min was
    s = _shape(shape, 30, seed, events=[{"round": lost, "remove_rank": [0]}])
    _agree(Simulation(s, engine="objects"), Simulation(s, engine="arrays"), rounds=rounds)


def test_asking_the_arrays_for_orca_is_bad_input(capsys):
    from sim.cli import main

    args = ["run", "scenarios/paper-15.yaml", "--engine", "arrays", "--avoidance", "orca"]
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--engine" in err and "paper-15.yaml" in err


def test_a_round_on_every_core_is_the_round_on_one():
    # in a process of its own with two threads (test workers run kernels on one core)
    import os
    import subprocess
    import sys

    code = """
import numpy as np
from sim import scenario as sc
from sim.loop import Simulation
s = sc.load("scenarios/paper-60.yaml").with_overrides(seed=1)
out = []
for wide in (True, False):
    sim = Simulation(s, engine="arrays")
    sim.engine.wide = wide
    for _ in range(120):
        sim.step()
    out.append(sim.world.positions())
assert np.array_equal(out[0], out[1]), "wide and narrow rounds differ"
"""
    env = {**os.environ, "NUMBA_NUM_THREADS": "2"}
    subprocess.run([sys.executable, "-c", code], check=True, env=env, timeout=300)
