"""Formations beyond the line (SPEC §10): the shapes' geometry, the truth measured against
them, small runs checked from true final positions alone, and bad shape parameters."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

from controllers.shapes import centre, outside, slot_points
from sim import scenario as sc
from sim.errors import ScenarioError
from sim.formation import ShapeTruth
from sim.loop import Simulation

SHAPES = ("ring", "square", "spiral")


@pytest.mark.parametrize("shape", SHAPES)
@pytest.mark.parametrize("n", [7, 30, 121])
def test_slots_are_one_spacing_apart_and_never_closer(shape, n):
    p = slot_points(shape, n, 1.2)
    assert np.allclose(p[0], 0.0)
    steps = np.hypot(*np.diff(p, axis=0).T)
    assert np.allclose(steps, 1.2, atol=0.05), steps.min()
    d = np.hypot(*(p[:, None] - p[None]).transpose(2, 0, 1))
    d[np.diag_indices(n)] = np.inf
    assert d.min() >= 1.2 * 0.95  # discs that fit at the spacing on a line fit here
    if shape == "square" or (shape == "ring" and n >= 10):
        # a robot inside can pass between the two neighbours of any slot (a ring of
        # fewer than 10 bends too tightly for that)
        assert np.hypot(*(p[2:] - p[:-2]).T).min() >= 2 * 0.5 + 2 * 0.1 + 1.0


def test_shapes_reach_out_along_the_heading():
    for shape in SHAPES:
        p = slot_points(shape, 60, 1.2)
        assert p[:, 0].mean() > 0 and abs(p[:, 1].mean()) < 0.25 * np.abs(p).max()
    ring = slot_points("ring", 60, 1.2)
    assert np.hypot(*(ring - [60 * 1.2 / (2 * math.pi), 0]).T) == pytest.approx(
        np.full(60, 60 * 1.2 / (2 * math.pi))
    )
    spiral = slot_points("spiral", 400, 1.2)
    r = np.hypot(*spiral.T)
    assert np.all(np.diff(r[1:]) > 0)  # key order runs outward from the min at the centre


@pytest.mark.parametrize("shape", SHAPES)
def test_truth_of_a_perfect_shape_turned_and_moved(shape):
    t = ShapeTruth(shape, 1.2)
    p = np.array([3.0, -7.0]) + t.slots(np.zeros(2), 0.8, 40)
    m = t.measures(p)
    assert m["error_max"] < 1e-9 and m["inversions"] == 0
    assert m["spacing_min"] == pytest.approx(1.2, abs=0.05)
    assert t.fit(p) == pytest.approx(0.8)
    assert t.slot_errors(p).max() < 1e-9


@pytest.mark.parametrize("shape", SHAPES)
def test_truth_sees_a_robot_off_the_shape_and_two_out_of_order(shape):
    t = ShapeTruth(shape, 1.2)
    p = t.slots(np.zeros(2), 0.0, 40)
    off = p.copy()
    k = 20
    normal = np.array([-(p[k + 1] - p[k - 1])[1], (p[k + 1] - p[k - 1])[0]])
    off[k] += 0.4 * normal / np.hypot(*normal)
    assert t.measures(off)["error_max"] == pytest.approx(0.4, abs=0.05)
    swapped = p.copy()
    swapped[[10, 11]] = swapped[[11, 10]]
    m = t.measures(swapped)
    assert m["inversions"] >= 1 and m["error_max"] < 1e-6


def _by_key(sim: Simulation) -> np.ndarray:
    pos = sim.positions_by_id()
    return np.array([pos[i] for i in sorted(sim.robots, key=lambda i: (sim.values[i], i))])


def _best_fit_error(shape: str, p: np.ndarray) -> float:
    """Largest distance of a robot from the slot of its rank, the shape anchored at the min
    and turned every tenth of a degree: the test's own fit, not the simulator's."""
    ideal = slot_points(shape, len(p), 1.2)
    q = p - p[0]
    best = math.inf
    for a in np.radians(np.arange(0, 360, 0.1)):
        c, s = math.cos(a), math.sin(a)
        rot = ideal @ np.array([[c, s], [-s, c]])
        best = min(best, float(np.hypot(*(rot - q).T).max()))
    return best


def _run(
    shape: str, n: int, seed: int, max_rounds: int, **extra: object
) -> tuple[Simulation, object]:
    """A random swarm of ``n`` at the paper's density run until its shape forms; ``extra``:
    more scenario keys (a bus, obstacles, events)."""
    side = round(100 * math.sqrt(n / 60), 1)
    s = sc.from_dict(
        {
            "seed": seed,
            "world": {"size": [side, side]},
            "robots": {"count": n},
            "formation": {"shape": shape},
            "stop": {"until": "line", "max_rounds": max_rounds},
            **extra,
        }
    )
    sim = Simulation(s)
    return sim, sim.run()


# seeds no rule was developed on (development watched seeds 0-3 at this size)
@pytest.mark.parametrize(("shape", "seed"), [("ring", 7), ("square", 8), ("spiral", 9)])
def test_thirty_robots_form_the_shape_collision_free(shape, seed):
    sim, res = _run(shape, 30, seed, 1500)
    p = _by_key(sim)
    assert _best_fit_error(shape, p) <= 0.5  # every robot within a radius of its slot
    assert res.contacts == {"robot_robot": 0, "robot_obstacle": 0}
    assert res.line["formed"] and res.line["round"] is not None
    # the min stayed where it was placed: it anchors the shape
    assert res.rounds >= res.lower_bound_rounds


@pytest.mark.parametrize(
    ("formation", "key", "words"),
    [
        ({"shape": "hexagon"}, "formation.shape", "ring"),
        ({"shape": "ring", "spacing": 0.9}, "formation.spacing", "2 * robots.radius"),
        ({"shape": "spiral", "spacing": 30}, "formation.spacing", "comm_range"),
        ({"shape": "line", "spacing": 2}, "formation.spacing", "two ends"),
        ({"shape": "ring", "spacing": 6}, "formation", "does not fit in the world"),
    ],
)
def test_bad_shape_parameters_name_the_key(formation, key, words):
    doc = {"robots": {"count": 60}, "formation": formation}
    with pytest.raises(ScenarioError) as e:
        sc.from_dict(doc, source="t.yaml")
    assert e.value.key == key and words in str(e.value)


def test_a_shape_needs_the_slots_rule(tmp_path):
    f = tmp_path / "paper-ring.yaml"
    f.write_text("robots: {count: 20}\nformation: {shape: ring}\nsorting: {rule: paper}\n")
    p = subprocess.run(
        [sys.executable, "-m", "sim.cli", "validate", str(f)], capture_output=True, text=True
    )
    assert p.returncode == 2 and p.stderr.count("\n") == 1
    assert "formation.shape" in p.stderr and "slots" in p.stderr and str(f) in p.stderr


def test_the_shapes_table_counts_what_the_run_files_say(tmp_path, capsys):
    import json

    from sim.cli import main

    f = tmp_path / "ring-20.yaml"
    f.write_text(
        "world: {size: [57.7, 57.7]}\nrobots: {count: 20}\nformation: {shape: ring}\n"
        "stop: {until: line, max_rounds: 600}\n"
    )
    out = tmp_path / "out"
    assert main(["shapes", str(f), "--seeds", "0:2", "--out", str(out), "--workers", "1"]) == 0
    row = next(x for x in capsys.readouterr().out.splitlines() if x.startswith("| ring-20 "))
    cells = [c.strip() for c in row.strip("|").split("|")]
    runs = [json.loads(p.read_text())["result"] for p in (out / "runs").glob("*.json")]
    formed = sum(r["line"]["formed"] for r in runs)
    assert cells[1:4] == ["ring", "20", f"{formed} / 2"]
    assert cells[6] == str(sum(r["contacts"]["robot_robot"] for r in runs))


def test_a_ring_that_loses_its_min_forms_again_round_the_next():
    """The new root keeps the shape's heading (in its own frame) instead of turning the
    ring toward the max, which sits next to the old min."""
    s = sc.from_dict(
        {
            "robots": {"count": 60},
            "formation": {"shape": "ring"},
            "events": [{"round": 150, "remove_rank": [0]}],
            "stop": {"until": "line", "max_rounds": 1500},
        }
    )
    sim = Simulation(s)
    res = sim.run()
    assert len(sim.removed) == 1 and len(sim.robots) == 59
    assert _best_fit_error("ring", _by_key(sim)) <= 0.5
    assert res.contacts["robot_robot"] == 0


@pytest.mark.parametrize("shape", ("ring", "square"))
def test_outside_is_measured_from_the_curve(shape):
    n, sp = 60, 1.2
    on = [outside(shape, n, sp, tuple(q)) for q in slot_points(shape, n, sp)]
    assert max(abs(d) for d in on) < 1e-9
    c = centre(shape, n, sp)
    assert outside(shape, n, sp, c) < -5  # the middle is well inside
    assert outside(shape, n, sp, (-2.0, 0.0)) > 1  # behind the min, away from the centre
    assert outside(shape, n, sp, (c[0] * 2.5, c[1])) > 3


def test_random_placement_leaves_a_lane_between_a_ring_and_the_walls():
    """Once closed, a ring is a wall to a robot outside it: its way to its slot is round the
    outside, so the ring is placed with room for a disc to pass it (seed 9 once put it 1.5
    from the world's edge, and a robot outside waited there for good)."""
    from sim.placement import make_layout

    for seed in range(12):
        s = sc.from_dict({"seed": seed, "robots": {"count": 60}, "formation": {"shape": "ring"}})
        rng = np.random.default_rng(np.random.SeedSequence(seed).spawn(3)[0])
        lay = make_layout(s, rng, "test")
        p = lay.positions[np.lexsort((lay.ids, lay.values))]
        to_max = p[-1] - p[0]
        a = math.atan2(to_max[1], to_max[0])
        rot = np.array([[math.cos(a), math.sin(a)], [-math.sin(a), math.cos(a)]])
        ring = p[0] + slot_points("ring", 60, 1.2) @ rot
        w, h = s.world.size
        edge = np.minimum.reduce([ring[:, 0], ring[:, 1], w - ring[:, 0], h - ring[:, 1]])
        # the slot's disc and margin, and beyond them a disc and its margin, twice over
        assert edge.min() >= 0.5 + 0.1 + 2 * (2 * 0.5 + 0.1) - 1e-9, seed


def test_a_ring_whose_path_hangs_across_it_still_forms():
    """Seed 3: robots inside and outside the ring became path neighbours before it closed
    between them. Without the fold leaving the path and the branch robot tied across the
    ring taking a parent on its own side, it is not formed after 1,500 rounds."""
    sim, res = _run("ring", 60, 3, 1000)
    assert _best_fit_error("ring", _by_key(sim)) <= 0.5
    assert res.contacts == {"robot_robot": 0, "robot_obstacle": 0}


@pytest.mark.parametrize("seed", [4, 8])
def test_a_ring_whose_upper_ranks_hang_round_it_on_a_taut_rope_still_forms(seed):
    """Ring of 150, seeds 4 and 8: the path's last robots hung round the ring, inside and
    outside it in turn, every edge at full length, so that no robot could fold; at round
    1,500 they were still 39-53 from their slots. A robot stuck on such a rope now goes to
    the midpoint of its path neighbours (``detour._taut``) until it can fold."""
    sim, res = _run("ring", 150, seed, 1500)
    assert _best_fit_error("ring", _by_key(sim)) <= 0.5
    assert res.contacts == {"robot_robot": 0, "robot_obstacle": 0}


@pytest.mark.parametrize("n,seed", [(100, 2), (150, 8)])
def test_a_square_whose_branch_robot_is_stuck_at_a_corner_still_forms(n, seed):
    """Square of 100 seed 2 and of 150 seed 8: a branch robot outside a corner, a long way
    from its place, to round 4,000 (in the first, it took the robots round the corner as
    parents and the re-attachment took it back, every four rounds). Its waiting point is
    now on its own side of the square (``motion._beside``), and a path that wraps round
    the square leaves it at once (``operations._shortcut``)."""
    sim, res = _run("square", n, seed, 1500)
    assert _best_fit_error("square", _by_key(sim)) <= 0.5
    assert res.contacts == {"robot_robot": 0, "robot_obstacle": 0}


def test_a_robot_pressed_into_the_corner_of_a_square_gets_out():
    """Square of 140 round a disc, seed 0: a robot on its way round the outside of a
    corner squeezed in between the two robots at the corner, at the margin from both,
    and stood there from round 230 to 4,000, its place on the next side empty: every
    bearing was blocked (``fgm``). Jammed, it now takes the longest safe step there is,
    sideways out of the pinch (``FollowTheGap.escape_free``)."""
    disc = [{"circle": {"center": [120, 30], "radius": 7}}]
    sim, res = _run("square", 140, 0, 800, obstacles=disc)
    assert _best_fit_error("square", _by_key(sim)) <= 0.5
    assert res.contacts == {"robot_robot": 0, "robot_obstacle": 0}


def test_a_ring_on_a_bus_that_drops_and_delays_keeps_its_count():
    """Ring of 130 on a bus that drops a quarter of its messages and delays the rest a
    round, seed 0: as the path became whole, its root counted 192 robots for 150 rounds
    (a robot that moves up its chain is counted by its new ancestors before its old ones
    drop it, a hop at a time), and took it: every robot went for a ring of 192, and the
    ring formed at round 3,148. A larger count now waits in proportion to its size
    (``trees._settle``); the ring forms by round 900."""
    sim, res = _run("ring", 130, 0, 900, bus={"drop": 0.25, "delay": 1})
    assert _best_fit_error("ring", _by_key(sim)) <= 0.5
    assert res.contacts == {"robot_robot": 0, "robot_obstacle": 0}


def test_a_ring_that_loses_its_min_next_to_a_wall_forms_inside_the_world():
    """Ring of 100, seed 7, its min removed at round 150 while the robot ranked 1 stood 15
    from it: the new root anchored the ring where it stood, and part of that ring lay
    beyond the world's wall (10 inversions at round 4,000). A new root now walks to where
    the lost min was first (``motion._to_old_anchor``), where the ring was placed to fit."""
    lose = [{"round": 150, "remove_rank": [0]}]
    sim, res = _run("ring", 100, 7, 1200, events=lose)
    p = _by_key(sim)
    assert len(p) == 99 and _best_fit_error("ring", p) <= 0.5
    assert res.contacts == {"robot_robot": 0, "robot_obstacle": 0}


def test_a_ring_sensed_with_noise_forms_and_holds_still():
    """Ring of 100, seed 2, sensing noise 0.04: every robot stood within 0.1 of its slot
    by round 2,000 but some robot stepped 0.05 or more in every round, since a slot chained
    over a hundred hops scatters by several times the noise and a fixed gain and dead band
    walked the robot after it (the run never formed). A robot with a noisy sensor now
    takes its slot as the mean of its readings near it (``motion._noisy_goal``)."""
    sim, res = _run("ring", 100, 2, 800, sensing={"noise": 0.04})
    assert _best_fit_error("ring", _by_key(sim)) <= 0.5
    assert res.contacts == {"robot_robot": 0, "robot_obstacle": 0}
    before = _by_key(sim)
    for _ in range(30):  # and from the truth: nobody steps as much as the tolerance
        sim.step()
        after = _by_key(sim)
        assert float(np.hypot(*(after - before).T).max()) < 0.05
        before = after


def test_a_spiral_does_not_close_before_its_robots_are_near_their_slots():
    """Seed 3 of 120: closing 20 rounds after the path held everyone, with robots still far
    from their loose slots, packed them into the wrong arms (26 inversions after 3,000
    rounds). The root now waits for the convergecast of strays to reach zero first."""
    sim, res = _run("spiral", 120, 3, 1000)
    assert _best_fit_error("spiral", _by_key(sim)) <= 0.5
    assert res.contacts == {"robot_robot": 0, "robot_obstacle": 0}
