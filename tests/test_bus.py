"""The message bus: range, loss and latency are honoured and counted."""

import numpy as np

from controllers.messages import Message
from sim.bus import Bus


def _msg(sn):
    k = (float(sn), sn)
    return Message(sn, k, k, 0, -1, False, False, k, k, False, -1, False)


def test_delivery_drop_and_delay():
    pairs = np.array([[0, 1], [1, 2]])
    bus = Bus(drop=0.0, delay=2, rng=np.random.default_rng(0))
    ids = [10, 11, 12]
    bus.send(ids, [_msg(10), _msg(11), _msg(12)])
    assert bus.deliver(ids, pairs) == {}
    assert bus.deliver(ids, pairs) == {}
    got = bus.deliver(ids, pairs)
    assert sorted(m.sn for m in got[11]) == [10, 12] and [m.sn for m in got[10]] == [11]
    assert 12 in got and [m.sn for m in got[12]] == [11]
    assert (bus.sent, bus.delivered, bus.dropped) == (3, 4, 0)


def test_a_message_reaches_who_is_in_range_when_it_goes_on_air():
    bus = Bus(drop=0.0, delay=1, rng=np.random.default_rng(0))
    ids = [0, 1, 2]
    bus.send(ids, [_msg(0), _msg(1), _msg(2)])
    assert bus.deliver(ids, np.array([[0, 1], [1, 2]])) == {}
    got = bus.deliver(ids, np.array([[0, 2]]))  # robot 1 has moved away meanwhile
    assert sorted(got) == [0, 2] and [m.sn for m in got[0]] == [2]


def test_a_removed_robot_sends_nothing_more():
    bus = Bus(drop=0.0, delay=1, rng=np.random.default_rng(0))
    bus.send([0, 1], [_msg(0), _msg(1)])
    bus.forget(1)
    bus.deliver([0, 1], np.array([[0, 1]]))
    got = bus.deliver([0, 1], np.array([[0, 1]]))
    assert list(got) == [1] and [m.sn for m in got[1]] == [0]

    lossy = Bus(drop=0.5, delay=0, rng=np.random.default_rng(1))
    many = np.array([[0, i] for i in range(1, 401)])
    ids = list(range(401))
    lossy.send(ids, [_msg(i) for i in ids])
    lossy.deliver(ids, many)
    assert lossy.delivered + lossy.dropped == 800
    assert 300 < lossy.dropped < 500
