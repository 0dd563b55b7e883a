"""Follow-the-gap end to end: zero contacts, sorted lines, obstacles cleared."""

import numpy as np
import pytest
from physical import ends_moved, sorted_on_line, straight_sorted_line

from sim import obstacles
from sim import scenario as sc
from sim.loop import Simulation, run


def _run(name: str, seed: int = 0, max_rounds: int | None = None) -> dict:
    s = sc.load(f"scenarios/{name}.yaml").with_overrides(seed=seed)
    if max_rounds is not None:
        s = s.with_overrides(**{"stop.max_rounds": max_rounds})
    return run(s).to_dict()


def _no_contact(r: dict) -> None:
    assert r["avoidance"] == "fgm"
    assert r["contacts"] == {"robot_robot": 0, "robot_obstacle": 0}
    assert r["min_clearance"] > 0
    assert r["tree_breaks"] == 0 and r["disconnections"] == 0 and r["tree_violations"] == 0


def _straight_without_contact(r: dict) -> None:
    """The run touched nothing and ended on a straight sorted line, from true positions."""
    _no_contact(r)
    why = straight_sorted_line(r)
    assert not why, why


RUNS = [(n, seed) for n in (15, 30, 45, 60) for seed in range(10)]


@pytest.mark.parametrize("n, seed", RUNS)
def test_the_default_rule_ends_on_a_straight_sorted_line(n, seed):
    # checked from the final positions alone (tests/physical.py), not from any belief of
    # the controllers, nor from the simulator's own line measures
    r = _run(f"paper-{n}", seed)
    _straight_without_contact(r)
    assert r["converged"] and r["line"]["formed"]
    # and the line is where the min and the max started: they never move (SPEC §4.3)
    start = Simulation(sc.load(f"scenarios/paper-{n}.yaml").with_overrides(seed=seed))
    assert ends_moved(r, start.positions_by_id()) < 1e-6


@pytest.mark.parametrize("name, seed", [("paper-30", 0), ("paper-45", 1), ("paper-60", 2)])
def test_the_paper_rule_never_touches(name, seed):
    # The paper's rule (kept for Table 1) can jam in dense folds at 30+ robots with FGM
    # (measured by `swarmorder rules`, not asserted here); contacts must be zero on every
    # run, converged or not
    s = sc.load(f"scenarios/{name}.yaml").with_overrides(
        seed=seed, **{"sorting.rule": "paper", "stop.max_rounds": 1500}
    )
    r = run(s).to_dict()
    _no_contact(r)
    if r["converged"]:
        assert sorted_on_line(r)


@pytest.mark.parametrize(
    "name, seed",
    [
        ("obstacle-disc", 0),
        ("obstacle-concave", 0),
        ("obstacle-peg", 0),
        ("corridor-40", 0),
        ("corridor-40", 2),  # jammed beside its slot until robots crept in
    ],
)
def test_obstacle_scenarios_converge_clear_of_obstacles(name, seed):
    r = _run(name, seed)
    _no_contact(r)
    assert r["converged"] and not straight_sorted_line(r)
    s = sc.load(f"scenarios/{name}.yaml")
    final = np.array([[x["x"], x["y"]] for x in r["robots"]])
    assert obstacles.clearance_ok(final, s, 0.0).all()


def test_robots_passing_both_ways_beside_a_line_along_a_wall_take_two_lanes():
    """In an 18-wide corridor the line ran along one wall, so the lanes of both ways were
    on its free side: four robots each way met head on and stood 2 to 4 off the line for
    good. Now the way whose side is walled takes a second lane out."""
    r = _run("checks-4/corridor-60-long", 1)
    _straight_without_contact(r)


def test_a_robot_back_from_its_way_round_the_u_finds_its_place_on_the_path_moved_on():
    """u-trap-32-48x30 seed 3: every robot was out of the U by round 2,100, but one stood
    at its slot as it had known it on leaving the path until its detour ran out, and the
    line formed at round 3,607. It goes on as a branch robot after as long as a jump
    back takes, and the line forms at round 2,218."""
    r = _run("checks-4/u-trap-32-48x30", 3, max_rounds=2600)
    _straight_without_contact(r)


@pytest.mark.parametrize(
    "name, seed",
    [("checks-5/between-36-two-walls", 2), ("checks-5/lostmin-60-lossy-delay", 1)],
)
def test_held_out_mixed_faults_end_on_a_straight_sorted_line(name, seed):
    """Two of the fifth set, made before any change to the rules and run once on them:
    the swarm above two staggered walls with its ends below them, and 60 robots whose
    min is lost at round 150 on a bus that drops and delays. The parent pointers are not
    one tree while a new min is elected (44 rounds of this run), so of the run's own
    counts only the contacts are held to zero here."""
    r = _run(name, seed)
    assert r["contacts"] == {"robot_robot": 0, "robot_obstacle": 0}
    why = straight_sorted_line(r)
    assert not why, why


def test_a_min_lost_before_the_election_ends_still_ends_on_a_straight_sorted_line():
    """From the sixth set: the min removed at round 20, before its go. Before the root's
    heartbeat in the election (``election._root_gone``) no seed of the file got past the
    election in 4,000 rounds; checked here from true positions, with no contact."""
    r = _run("checks-6/lostmin-40-early", 1)
    assert r["election_round"] is not None and r["election_round"] > 20
    assert r["contacts"] == {"robot_robot": 0, "robot_obstacle": 0}
    why = straight_sorted_line(r)
    assert not why, why


def test_a_narrow_corridor_at_twice_its_size_ends_on_a_straight_sorted_line():
    """narrow-2's corridor 5 wide with 30 robots, everything doubled (radius 1, a corridor
    10 wide): with lanes 1.6 off the line, less than the 2.15 a disc of radius 1 needs
    to pass its line's discs, no seed of 0-3 formed. From true positions, no disc overlapping."""
    r = _run("bodies/nc-30-l120-w5-x2", 0)
    _no_contact(r)
    why = straight_sorted_line(r, tolerance=1.0, radius=1.0)
    assert not why, why


def test_random_placement_keeps_clear_of_obstacles():
    s = sc.from_dict(
        {
            "robots": {"count": 40, "fit_line": False},
            "obstacles": [{"circle": {"center": [50, 50], "radius": 20}}],
        }
    )
    from sim.loop import Simulation

    sim = Simulation(s)
    assert obstacles.clearance_ok(sim.world.positions(), s, s.avoidance.margin).all()


@pytest.mark.parametrize("n", [30, 45])
@pytest.mark.parametrize("seed", range(100, 104))
def test_the_default_rule_on_seeds_no_rule_was_tuned_on(n, seed):
    # seeds far from the 0-39 that the rules were developed and measured on
    r = _run(f"paper-{n}", seed)
    _straight_without_contact(r)


def _centre_disc(seed: int, n: int = 30, radius: float = 8, y: float = 50) -> sc.Scenario:
    obstacle = {"circle": {"center": [50, y], "radius": radius}}
    doc = {"robots": {"count": n}, "obstacles": [obstacle]}
    return sc.from_dict(doc, source="centre-disc.yaml").with_overrides(seed=seed)


def test_random_placement_keeps_the_line_clear_of_obstacles():
    # fit_line: no random layout is drawn whose min-max segment runs through an obstacle
    # (no rule could put robots on that part of it; seed 1 drew one before), nor so near
    # one that a disc cannot pass between the line's discs and the obstacle
    from sim.loop import Simulation

    radius, margin = 0.5, 0.1
    passage = radius + margin + 2 * (2 * radius + margin)
    for seed in range(8):
        sim = Simulation(_centre_disc(seed))
        keys = sim.keys()
        order = sorted(keys, key=keys.__getitem__)
        pos = sim.positions_by_id()
        a, b = pos[order[0]], pos[order[-1]]
        t = np.linspace(0, 1, 400)[:, None]
        line = a + (b - a) * t
        assert np.hypot(*(line - [50, 50]).T).min() > 8 + passage - 0.05, seed
        assert sim.feasible and not sim.warnings


def test_a_line_that_grazes_an_obstacle_is_drawn_again():
    # a random triangle layout whose line ran 1.5 from a corner: a robot between the line
    # and the corner could get past neither, and the line never formed (seed 1)
    from sim import obstacles
    from sim.loop import Simulation

    doc = {
        "robots": {"count": 30},
        "obstacles": [{"polygon": [[40, 42], [60, 42], [50, 60]]}],
    }
    for seed in range(6):
        s = sc.from_dict(doc, source="triangle.yaml").with_overrides(seed=seed)
        sim = Simulation(s)
        keys = sim.keys()
        order = sorted(keys, key=keys.__getitem__)
        pos = sim.positions_by_id()
        a, b = pos[order[0]], pos[order[-1]]
        line = a + (b - a) * np.linspace(0, 1, 400)[:, None]
        segs = obstacles.segments(s)[4:]
        assert obstacles.distance_to_segments(line, segs).min() > 2.8 - 0.05, seed


def _ends(sim: Simulation) -> np.ndarray:
    keys = sim.keys()
    order = sorted(keys, key=keys.__getitem__)
    pos = sim.positions_by_id()
    return np.array([pos[order[0]], pos[order[-1]]])


def test_random_placement_keeps_the_line_s_ends_off_the_world_s_walls():
    # the walls are obstacles too: cor-30-w10 seed 3 drew its max 1.1 from a wall, the line
    # ran off diagonally, and a robot between the line and the wall could not get past to
    # its slot toward that end (a wedge narrower than a disc); it never formed
    room = 0.5 + 0.1 + 2 * (2 * 0.5 + 0.1)
    for seed in range(12):
        s = sc.load("scenarios/corridors/cor-30-w10.yaml").with_overrides(seed=seed)
        ends = _ends(Simulation(s))
        assert (ends >= room - 1e-9).all() and (ends <= np.array([120, 10]) - room).all(), seed


def test_a_world_too_narrow_for_that_room_still_places_its_line_near_the_middle():
    # 5 wide: the full room (2.8) off both walls cannot be had, so the ends keep 40 % of
    # the width off each wall (2.0), and a disc passes either side of the line
    doc = {"world": {"size": [80, 5]}, "robots": {"count": 20}, "avoidance": {"method": "fgm"}}
    for seed in range(4):
        ends = _ends(Simulation(sc.from_dict(doc, source="narrow.yaml").with_overrides(seed=seed)))
        assert (np.abs(ends[:, 1] - 2.5) <= 0.5 + 1e-9).all(), seed


def test_a_corridor_whose_line_ran_into_a_notch_forms():
    # cor-25-w8 seed 15, once its ends kept off the walls: a robot 0.93 off the line, in
    # the notch between two line discs, stood still from round 1,000 to 4,000 (see
    # test_fgm); read from the true positions: straight, sorted, no contact
    r = _run("corridors/cor-25-w8", seed=15)
    _straight_without_contact(r)


def test_a_robot_off_the_line_on_its_walled_side_keeps_to_that_side():
    # a corridor 5 wide: a robot between the line and the near wall, whose own side is
    # too narrow for a lane's room, took the lane on the free side, across the line it
    # cannot cross, and stood for good (narrow-20-w5 seed 6, from round 1,500 on); it now
    # takes the lane on its own side. Seed 1 formed only with that (round 572)
    r = _run("narrow/narrow-20-w5", seed=1)
    _straight_without_contact(r)


@pytest.mark.parametrize(
    "seed",
    [
        # a robot on the wrong side of the line for its way met one coming the other way
        # head on in the one lane there is; it now goes round the end of the line behind
        # it and comes back along its own side (rounds 95 and 259)
        pytest.param(3, id="round the end"),
        # a branch robot beyond the max, its place 27 along, went slantwise between the
        # line's discs and the wall, where follow-the-gap found no gap, and stood for good;
        # it now comes straight out to its side's lane first and then goes along it
        pytest.param(6, id="banded"),
    ],
)
def test_a_corridor_with_one_lane_a_side_forms(seed):
    # narrow-20-w5: a corridor 5 wide, room for one lane either side of the line and no
    # more; neither seed formed in 4,000 rounds before these rules. From true positions
    r = _run("narrow/narrow-20-w5", seed=seed)
    _straight_without_contact(r)


@pytest.mark.parametrize("name, seed", [("narrow/narrow-30-w6", 0), ("corridors/cor-25-w8", 3)])
def test_a_robot_whose_way_round_the_end_is_longer_than_a_link_leaves_the_path_for_it(name, seed):
    # with the way round the end alone (ef8baf2), its path neighbours' edges held it short
    # of the end for good (the robot ranked 22 in cor-25-w8 seed 3 from round 200 to 4,000)
    # and neither run formed; now it leaves the path, hangs from whoever is near on its way,
    # and jumps back on at its slot. From true positions
    r = _run(name, seed=seed)
    _straight_without_contact(r)


def test_branch_robots_meeting_head_on_in_the_one_lane_a_side_form():
    # nc-25-l120-w5 seed 4, a corridor 5 wide: two branch robots going toward the min met
    # one going toward the max, head on in the lane on one side, and stood there for good
    # with each branch robot keeping to its own side (ec9c18a). Now a branch robot on the
    # other way's side, no nearer for a while, goes round the end behind it. Seed 4 itself
    # ends in a knot of four robots in the lanes since a branch robot held back on that way
    # round takes a parent nearer the end (README, "Narrow corridors"); seed 3 goes round
    # the end behind it twice (rounds 149 and 199, see the engine agreement). True positions
    r = _run("narrow-2/nc-25-l120-w5", seed=3)
    _straight_without_contact(r)


def test_a_branch_robot_held_back_on_its_way_round_the_end_takes_a_parent_nearer_it():
    # narrow-30-w6 seed 3, a corridor 6 wide: the robot ranked 1, going round the max's
    # end to the lane on its way's side, was held 2 short of the end by its parent's edge,
    # 24 places back along the line, held every other round or two (a step out, a step
    # back) from round 500 to 4,000, and the run did not form. True positions
    r = _run("narrow/narrow-30-w6", seed=3)
    _straight_without_contact(r)


def test_a_line_through_an_obstacle_is_reported_infeasible():
    from sim.loop import Simulation

    robots = [
        {"id": 0, "value": 0, "position": [30, 50]},
        {"id": 1, "value": 2, "position": [70, 50]},
        {"id": 2, "value": 1, "position": [50, 35]},
    ]
    doc = {"robots": {"list": robots}, "obstacles": [{"circle": {"center": [50, 50], "radius": 5}}]}
    sim = Simulation(sc.from_dict(doc))
    assert not sim.feasible and "crosses an obstacle" in sim.warnings[0]


@pytest.mark.parametrize(
    "seed, n, radius, y",
    [
        (1, 30, 8, 50),  # its line ran through the disc before placement kept it clear
        (4, 40, 12, 45),  # the path wrapped round the disc: boundary following out and the
        # link guard's pull-back in, every other round, until a cut step also tugged
    ],
)
def test_a_random_swarm_around_a_central_disc_forms_its_line(seed, n, radius, y):
    r = run(_centre_disc(seed, n, radius, y).with_overrides(**{"stop.until": "line"})).to_dict()
    _straight_without_contact(r)


def test_a_robot_behind_an_obstacle_is_not_pinned_by_the_max():
    # a vertical bar between the line and the max's key neighbour, which must go round
    # its top: its edge to the max, which never moves, held it there for 5,000 rounds
    # until the max took another parent (seed 5)
    doc = {
        "robots": {"count": 30},
        "obstacles": [{"polygon": [[48, 30], [52, 30], [52, 70], [48, 70]]}],
    }
    _forms_with_the_ends_still(sc.from_dict(doc, source="bar.yaml").with_overrides(seed=5))


def _forms_with_the_ends_still(s: sc.Scenario) -> dict:
    """Run ``s``; from true positions, a straight sorted line between ends that never
    moved, with no contact."""
    start = Simulation(s).positions_by_id()
    r = run(s).to_dict()
    _straight_without_contact(r)
    assert r["line"]["formed"] and ends_moved(r, start) < 1e-6
    return r


def _forms_clear_of_the_walls(s: sc.Scenario) -> None:
    """``_forms_with_the_ends_still``, and every robot ends clear of the obstacles."""
    r = _forms_with_the_ends_still(s)
    final = np.array([[x["x"], x["y"]] for x in r["robots"]])
    assert obstacles.clearance_ok(final, s, 0.0).all()


def test_the_robot_in_the_papers_u_trap_climbs_out_and_takes_its_place():
    # the paper's Fig. 14: one robot inside a U that opens away from the line. Its two
    # path neighbours below the U must go round the U's floor and up an arm for it to
    # climb out: they followed its tug straight at it, into the floor, and it stayed
    # inside for good
    s = sc.load("scenarios/obstacle-u-trap-one.yaml")
    _forms_clear_of_the_walls(s)


def test_the_robot_next_to_the_min_leaves_the_u_trap_off_the_path():
    # Fig. 14 with the robot inside next to the min in key order: the min never moves,
    # and the way out over an arm is farther from it than one link, so no rope of path
    # robots can lead it out (it stayed inside for good). It leaves the path, goes round
    # hanging from another robot, and rejoins beside the min
    s = sc.load("scenarios/obstacle-u-trap-next-to-min.yaml")
    _forms_clear_of_the_walls(s)


def test_the_robot_on_the_u_floor_behind_a_taut_neighbour_leaves_the_path_too():
    # obstacle-u-trap seed 10: the robot ranked 2 inside on the U's floor, its path parent
    # (ranked 1) outside, held at full length by the min. Neither could follow the other
    # round the arm, and the run stayed so for 5,000 rounds; now the robot ranked 2 leaves
    # the path as the one next to the min does
    s = sc.load("scenarios/obstacle-u-trap.yaml").with_overrides(seed=10)
    _forms_clear_of_the_walls(s)


def test_a_rope_too_short_to_lead_the_robot_next_to_the_min_out_is_anchored_farther_on():
    # five robots inside a U, the robot ranked 1 among them: on its detour it hangs from
    # the robot ranked 2, which hangs from the min, and two links from the min do not
    # reach over an arm. Without a parent farther along the line for the robot ranked 2,
    # neither ever moved again (seeds 0-3: none formed in 5,000 rounds)
    s = sc.load("scenarios/obstacle-u-trap-five.yaml")
    _forms_clear_of_the_walls(s)


def test_a_path_robot_shut_in_a_u_by_a_random_layout_leaves_the_path():
    # seed 5: the robot ranked 24 ends up on the path inside the U, its two path
    # neighbours outside below the floor, each held on the line by its other neighbour,
    # so neither could follow it round an arm (5,000 rounds). Beside the wall, held back
    # and no nearer its slot for FOLD_AFTER rounds, it now leaves the path
    s = sc.load("scenarios/obstacle-u-random.yaml").with_overrides(seed=5)
    _forms_clear_of_the_walls(s)


def test_a_branch_robot_shut_in_a_u_goes_out_as_a_leaf():
    # seed 4: robots placed inside a U that opens down hang from parents outside, through
    # the wall; following the wall toward the opening, the parent's edge held one back at
    # full length, a step out and a step back, and the run had not formed in 3,000 rounds.
    # Now it goes as a leaf to where its parent is, hanging from whoever is nearest there
    s = sc.load("scenarios/obstacle-u-away.yaml").with_overrides(seed=4)
    _forms_clear_of_the_walls(s)


def test_a_leaf_out_from_behind_a_wall_hangs_from_the_robot_nearest_where_it_goes():
    # seed 3: a robot held on the triangle's tip went out toward its parent, but took as
    # its new parent the robot nearest itself, below the triangle, went round the back
    # with it and stood there for good, its parent its only link. It now takes the robot
    # nearest where it is going
    s = sc.load("scenarios/checks-3/line-45-triangle.yaml").with_overrides(seed=3)
    _forms_clear_of_the_walls(s)


def test_a_robot_that_approaches_a_partner_behind_a_wall_goes_round_the_wall():
    # a U that opens to the left, 45 random robots (seed 5): the robot ranked 38, inside,
    # walked toward a path robot beyond the U's back wall. Its aim was one step, a
    # disc's length, at which the boundary follower counts it as there: it stood at the
    # wall from round 300 or before to 5,000. Now it aims the whole way past a wall
    doc = {
        "robots": {"count": 45},
        "obstacles": [
            {"polygon": [[55.65, 38.81], [55.65, 62.94], [51.65, 62.94], [51.65, 38.81]]},
            {"polygon": [[51.65, 38.81], [51.65, 42.81], [33.91, 42.81], [33.91, 38.81]]},
            {"polygon": [[51.65, 58.94], [51.65, 62.94], [33.91, 62.94], [33.91, 58.94]]},
        ],
    }
    _forms_clear_of_the_walls(sc.from_dict(doc, source="u-left.yaml").with_overrides(seed=5))
