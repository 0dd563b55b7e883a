"""Fault recovery on hand-driven controllers: who an orphan picks, and re-election."""

import pytest
from harness import HandSwarm

from sim.metrics import has_cycle, is_one_tree

pytestmark = pytest.mark.usefixtures("either_engine")

# root 0 - 1 - 2 - 3 along the x axis, 4 off to the side, hanging from the root
ROBOTS = {
    0: (0.0, (0.0, 0.0)),
    1: (1.0, (10.0, 0.0)),
    2: (2.0, (20.0, 0.0)),
    3: (3.0, (30.0, 0.0)),
    4: (4.0, (20.0, 10.0)),
}
PARENTS = {0: -1, 1: 0, 2: 1, 3: 2, 4: 0}


def _remove(swarm: HandSwarm, sn: int) -> None:
    for table in (swarm.pos, swarm.ctrl, swarm.outbox):
        del table[sn]


def test_orphan_adopts_a_live_robot_never_its_own_child():
    swarm = HandSwarm(ROBOTS, PARENTS)
    for _ in range(5):
        swarm.step()
    _remove(swarm, 1)  # 2 is now an orphan; its child 3 is its nearest neighbour
    for _ in range(80):
        swarm.step()
        assert not has_cycle(swarm.parents())
    assert swarm.parents()[2] in (0, 4)
    assert swarm.parents()[3] == 2
    assert is_one_tree(swarm.parents())
    assert all(c.epoch == 0 for c in swarm.ctrl.values())  # no re-election was needed


def test_lost_root_leads_to_a_new_election_of_the_smallest_live_robot():
    swarm = HandSwarm(ROBOTS, PARENTS)
    for _ in range(5):
        swarm.step()
    _remove(swarm, 0)
    for _ in range(150):
        swarm.step()
        assert not has_cycle(swarm.parents())
    ctrl = swarm.ctrl
    assert all(c.epoch == 1 and c.go for c in ctrl.values())
    assert all(c.root == ctrl[1].key for c in ctrl.values())
    assert swarm.parents()[1] == -1 and is_one_tree(swarm.parents())


def test_a_root_lost_before_its_go_is_missed_and_the_smallest_live_robot_elected():
    # the min's key had reached everyone, and no go yet: it went on being offered a hop
    # farther every round (count to infinity), and nobody ever went
    swarm = HandSwarm(ROBOTS)  # no tree given: the election runs
    for _ in range(3):
        swarm.step()
    ctrl = swarm.ctrl
    assert all(c.root == ctrl[0].key and not c.go for c in ctrl.values())
    _remove(swarm, 0)
    for _ in range(150):  # before the go, the dead key's offers may loop: no check there
        swarm.step()
    assert all(c.epoch == 1 and c.go for c in ctrl.values())
    assert all(c.root == ctrl[1].key for c in ctrl.values())
    assert swarm.parents()[1] == -1 and is_one_tree(swarm.parents())


def test_newcomer_joins_the_nearest_robot_that_goes():
    swarm = HandSwarm(ROBOTS, PARENTS)
    for _ in range(5):
        swarm.step()
    late = HandSwarm({9: (2.5, (28.0, 3.0))})
    swarm.pos[9] = late.pos[9]
    swarm.ctrl[9] = late.ctrl[9]
    swarm.outbox[9] = late.outbox[9]
    for _ in range(5):
        swarm.step()
    assert swarm.parents()[9] == 3 and swarm.ctrl[9].go
    assert all(c.epoch == 0 for c in swarm.ctrl.values())


def test_an_orphan_is_not_kept_on_by_the_last_word_of_its_gone_parent():
    # 2 hears the root directly; 1's last message names the root as its parent, and the
    # root's seq runs on. Read through that message, 2 believed itself on the tree until
    # it forgot 1 (neighbour_timeout), and meanwhile nothing kept it in range of the rest
    swarm = HandSwarm(ROBOTS, PARENTS)
    for _ in range(5):
        swarm.step()
    _remove(swarm, 1)
    opts = swarm.params.sorting
    soon = opts.stale_rounds + opts.fresh_rounds + 5
    assert soon < opts.neighbour_timeout
    for _ in range(soon):
        swarm.step()
    assert swarm.parents()[2] in (0, 4)
    assert is_one_tree(swarm.parents())
