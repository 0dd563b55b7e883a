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
    bus.send([10, 11, 12], [_msg(10), _msg(11), _msg(12)], pairs)
    assert bus.deliver() == {}
    assert bus.deliver() == {}
    got = bus.deliver()
    assert sorted(m.sn for m in got[11]) == [10, 12] and [m.sn for m in got[10]] == [11]
    assert (bus.sent, bus.delivered, bus.dropped) == (3, 4, 0)

    lossy = Bus(drop=0.5, delay=0, rng=np.random.default_rng(1))
    many = np.array([[0, i] for i in range(1, 401)])
    ids = list(range(401))
    lossy.send(ids, [_msg(i) for i in ids], many)
    assert lossy.delivered + lossy.dropped == 800
    assert 300 < lossy.dropped < 500
