"""The two drives (``physics.drive``): the joint to a control body of SPEC §3, and the force
servo. They move a free disc the same, bit for bit, so a run without contacts is the same
run under both; in contact, both push with no more than the motors' force."""

from __future__ import annotations

import json

import numpy as np
import pytest

from sim.cli import main
from sim.world import World, servo


def _world(drive: str) -> World:
    return World((40.0, 40.0), 0.5, True, 0.1, 4, 0.2, drive=drive)


def test_free_discs_move_the_same_under_both_drives():
    rng = np.random.default_rng(3)
    ends = {}
    for drive in ("joint", "servo"):
        w = _world(drive)
        for rid in range(5):
            w.add_robot(rid, (4.0 + 7 * rid, 20.0), 0.0)
        w.remove_robot(2)
        path = []
        for v in rng.uniform(-2, 2, (6, 4, 2)):  # up to the 0.2 a round of ``speed``
            path.append(w.step_round(v))
        ends[drive] = np.array(path)
        rng = np.random.default_rng(3)
        assert all(tuple(b.velocity) == (0.0, 0.0) for b in w.bodies)  # none coasts on
    assert np.array_equal(ends["joint"], ends["servo"])
    assert len(_world("servo").controls) == 0


def test_the_servo_caps_its_force_and_gives_none_at_the_command():
    now = np.array([[1.0, 2.0], [0.0, 0.0], [0.3, -0.1]])
    cmd = np.array([[1.0, 2.0], [100.0, 0.0], [0.4, -0.1]])
    f = servo(cmd, now, gain=10.0, limit=50.0)
    assert f[0].tolist() == [0.0, 0.0]
    assert np.allclose(f[1], (50.0, 0.0))  # capped, along the way to the command
    assert np.allclose(f[2], (1.0, 0.0))  # under the cap: the whole correction


@pytest.mark.parametrize("drive", ["joint", "servo"])
def test_a_pusher_is_slowed_and_neither_disc_nor_wall_is_driven_through(drive):
    w = _world(drive)
    w.add_robot(0, (20.0, 20.0), 0.0)
    w.add_robot(1, (21.05, 20.0), 0.0)  # just clear of robot 0, in its way, holding still
    w.add_robot(2, (39.45, 10.0), 0.0)  # just clear of the right wall, driven into it
    start = w.positions()
    slop = w.space.collision_slop  # how far pymunk lets a contact sink
    for _ in range(10):
        end = w.step_round(np.array([[2.0, 0.0], [0.0, 0.0], [2.0, 0.0]]))
        assert end[1, 0] - end[0, 0] >= 1.0 - slop
    moved = w.positions() - start
    assert w.robot_robot == 1 and moved[0, 0] < 0.5 * 10 * 0.2  # slowed to under half
    assert 39.45 < w.positions()[2, 0] <= 40.0 - 0.5 + slop


def test_the_joint_holds_a_still_robot_that_the_servo_lets_give_way():
    # The joint's force and the contact are solved together, so a robot holding still
    # resists a pusher with its motors' whole force: equal motors, a stalemate. The servo
    # acts before the solver, so the pusher shoves it along (SPEC §3: a pushed robot
    # moves): the drives differ only in contact.
    moved = {}
    for drive in ("joint", "servo"):
        w = _world(drive)
        w.add_robot(0, (20.0, 20.0), 0.0)
        w.add_robot(1, (21.05, 20.0), 0.0)
        start = w.positions()
        for _ in range(10):
            w.step_round(np.array([[2.0, 0.0], [0.0, 0.0]]))
        moved[drive] = (w.positions() - start)[1, 0]
    assert moved["joint"] <= w.space.collision_slop < 0.3 < moved["servo"]


def test_a_run_without_contacts_writes_the_same_file_under_both_drives(tmp_path):
    files = {}
    for drive in ("joint", "servo"):
        scen = tmp_path / f"{drive}.yaml"
        scen.write_text(
            "name: drives\nrobots: {count: 15}\nworld: {size: [50, 50]}\n"
            f"physics: {{drive: {drive}}}\nstop: {{max_rounds: 300}}\n"
        )
        out = tmp_path / f"{drive}.json"
        main(["run", str(scen), "--out", str(out)])
        r = json.loads(out.read_text())
        assert r["contacts"] == {"robot_robot": 0, "robot_obstacle": 0}
        r.pop("wall_time_s")
        files[drive] = r
    assert files["joint"] == files["servo"]


def test_an_unknown_drive_is_bad_input(tmp_path, capsys):
    scen = tmp_path / "bad.yaml"
    scen.write_text("robots: {count: 5}\nphysics: {drive: wheels}\n")
    assert main(["validate", str(scen)]) == 2
    err = capsys.readouterr().err
    assert "physics.drive" in err and err.count("\n") == 1
