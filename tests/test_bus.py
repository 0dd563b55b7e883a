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


def test_a_record_bus_delivers_rows_of_its_log_that_stay_put_while_it_widens():
    """A delivered copy is the row of its message in the log: it reads the message sent,
    after ``delay`` rounds, and still does ``keep`` rounds on, when more robots have made
    the log wider (``moved``) and newer rounds have been sent."""
    from controllers.arrays.records import MESSAGE
    from sim.bus import RecordBus

    bus = RecordBus(0.0, 1, np.random.default_rng(0), MESSAGE, keep=3)
    pairs = np.array([[0, 1], [1, 2]])
    ids = [10, 11, 12]
    assert len(bus.deliver_records(ids, pairs).inbox) == 0
    bus.send_records(ids, _records(ids, 1))
    assert len(bus.deliver_records(ids, pairs).inbox) == 0  # delay 1: not on air yet
    bus.send_records(ids, _records(ids, 2))
    d = bus.deliver_records(ids, pairs)
    rows, width = d.inbox, d.width
    assert d.log[rows]["sn"].tolist() == [11, 10, 12, 11]  # receivers 10, 11, 11, 12
    assert d.ptr.tolist() == [0, 1, 3, 4] and set(d.log[rows]["seq"]) == {1}
    more = [*ids, 13, 14, 15, 16]  # newcomers: the log widens
    for stamp in (3, 4, 5):
        bus.send_records(more, _records(more, stamp))
        d = bus.deliver_records(more, pairs)
    assert d.width > width
    old = d.log[RecordBus.moved(rows, width, d.width)]
    assert old["sn"].tolist() == [11, 10, 12, 11] and set(old["seq"]) == {1}
    assert set(d.log[d.inbox]["seq"]) == {4}
