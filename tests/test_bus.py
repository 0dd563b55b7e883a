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


def _records(ids, stamp):
    from controllers.arrays.records import MESSAGE

    r = np.zeros(len(ids), MESSAGE)
    r["sn"], r["seq"] = ids, stamp
    return r


def test_a_record_bus_keeps_what_robots_still_refer_to():
    """A delivered copy is the row of its message in the log. A robot that holds on to it
    (as a robot remembers a sender it no longer hears) still reads the message sent,
    rounds later, after newer rounds have been sent, newcomers have made the log wider
    and the archive has been packed; rows no robot refers to are not kept."""
    from controllers.arrays.records import MESSAGE
    from sim.bus import PACK, RecordBus

    bus = RecordBus(0.0, 1, np.random.default_rng(0), MESSAGE)
    pairs = np.array([[0, 1], [1, 2]])
    ids = [10, 11, 12]
    start, count = np.array([0]), np.array([0])
    refs = np.zeros(4, np.int64)  # one robot's memory of what it heard

    def round_(ids, stamp):
        d = bus.deliver_records(ids, pairs)
        bus.keep(refs, start, count, len(ids))
        bus.send_records(ids, _records(ids, stamp))
        return d

    assert len(round_(ids, 1).inbox) == 0
    assert len(round_(ids, 2).inbox) == 0  # delay 1: not on air yet
    d = bus.deliver_records(ids, pairs)
    assert d.log[d.inbox]["sn"].tolist() == [11, 10, 12, 11]  # receivers 10, 11, 11, 12
    assert d.ptr.tolist() == [0, 1, 3, 4] and set(d.log[d.inbox]["seq"]) == {1}
    refs[:], count[0] = d.inbox, 4
    bus.keep(refs, start, count, len(ids))
    bus.send_records(ids, _records(ids, 3))
    more = [*ids, 13, 14, 15, 16]  # newcomers: the log widens
    for stamp in range(4, 4 + 2 * PACK):
        d = round_(more, stamp)
    assert d.log[refs]["sn"].tolist() == [11, 10, 12, 11]
    assert set(d.log[refs]["seq"]) == {1}
    assert bus.archived == 3  # the three senders' messages, once each
    count[0] = 1  # the robot forgets all but one
    for stamp in range(4 + 2 * PACK, 4 + 3 * PACK):
        d = round_(more, stamp)
    assert bus.archived == 1 and d.log[refs[:1]]["sn"].tolist() == [11]
    assert set(d.log[d.inbox]["seq"]) == {4 + 3 * PACK - 3}  # sent two rounds before


def test_a_lossless_round_is_the_lossy_path_with_nothing_lost():
    """The compiled pass for a bus that loses nothing gives the arrays of ``_on_air`` and
    ``grouped``, the path a lossy bus still takes, on random pairs and senders."""
    from sim.bus import _lossless
    from sim.sensing import grouped

    rng = np.random.default_rng(5)
    bus = Bus(drop=0.0, delay=0, rng=rng)
    copies = 0
    for n in (2, 7, 40):
        pairs = np.array([(i, j) for i in range(n) for j in range(i + 1, n) if rng.random() < 0.4])
        pairs = pairs.reshape(-1, 2).astype(np.intp)
        has = rng.random(n) < 0.7
        row = np.where(has, rng.permutation(n), -1).astype(np.int64)
        src, dst, edges = bus._on_air(has, pairs)
        by, ptr = grouped(dst, n)
        inbox = 100 + row[src[by]].astype(np.int64)
        got = _lossless(pairs, has, row, n, 100)
        for a, b in zip(got, (src, dst, edges, inbox, ptr), strict=True):
            assert a.dtype == b.dtype and np.array_equal(a, b)
        copies += len(edges)
    assert copies > 100
