"""Distances the simulator measures the truth with: point to segment, and between pairs."""

from __future__ import annotations

import numpy as np

from sim.obstacles import distance_to_segments
from sim.sensing import neighbour_pairs, pair_distances, within


def test_point_to_segment_distances_by_hand():
    segs = np.array([[0.0, 0.0, 10.0, 0.0], [5.0, 5.0, 5.0, 5.0]])  # a wall, a point
    pts = np.array([[3.0, 4.0], [-3.0, 4.0], [13.0, -4.0], [5.0, 0.0]])
    d = distance_to_segments(pts, segs)
    assert d.shape == (4, 2)
    # above the wall, beyond its start, beyond its end, on it
    assert np.allclose(d[:, 0], [4.0, 5.0, 5.0, 0.0])
    # a segment of zero length is its point
    assert np.allclose(d[:, 1], np.hypot(pts[:, 0] - 5.0, pts[:, 1] - 5.0))


def test_point_to_segment_distance_is_the_nearest_sample_along_it():
    rng = np.random.default_rng(3)
    pts = rng.uniform(-20, 120, (200, 2))
    segs = rng.uniform(0, 100, (7, 4))
    t = np.linspace(0.0, 1.0, 20001)
    d = distance_to_segments(pts, segs)
    for j, (x1, y1, x2, y2) in enumerate(segs):
        line = np.column_stack([x1 + t * (x2 - x1), y1 + t * (y2 - y1)])
        nearest = np.hypot(*(pts[:, None, :] - line[None]).transpose(2, 0, 1)).min(axis=1)
        assert np.all(d[:, j] <= nearest + 1e-12)
        assert np.all(nearest - d[:, j] < 0.02)  # samples 0.007 apart at most


def test_pair_distances_are_the_distances_of_the_pairs():
    rng = np.random.default_rng(4)
    pos = rng.uniform(0, 50, (300, 2))
    pairs = neighbour_pairs(pos, 6.0)
    d = pair_distances(pos, pairs)
    assert len(pairs) > 100
    assert np.array_equal(d, np.hypot(*(pos[pairs[:, 0]] - pos[pairs[:, 1]]).T))
    assert d.max() <= 6.0


def test_clearance_from_walls_circles_and_polygons_by_hand():
    from sim import scenario as sc
    from sim.obstacles import obstacle_clearance

    s = sc.from_dict(
        {
            "world": {"size": [100, 50]},
            "robots": {"count": 4},
            "obstacles": [
                {"circle": {"center": [20, 25], "radius": 5}},
                {"polygon": [[60, 20], [70, 20], [70, 30], [60, 30]]},
            ],
        }
    )
    pts = np.array([[2.0, 25.0], [20.0, 25.0], [28.0, 25.0], [65.0, 25.0], [65.0, 34.0]])
    # near the left wall; at the circle's centre; 3 off the circle; in the square's middle
    # (negative: inside); 4 above the square
    assert np.allclose(obstacle_clearance(pts, s), [2.0, -5.0, 3.0, -5.0, 4.0])


def test_pairs_within_comm_range_and_within_reach_of_touching():
    """``within`` picks the pairs a round uses as numpy's masks would, in pair order."""
    rng = np.random.default_rng(2)
    pos = rng.uniform(0, 60, (300, 2))
    pairs = neighbour_pairs(pos, 25.0)
    d = pair_distances(pos, pairs)
    comm, comm_pairs, close = within(pairs, d, 20.0, 5.0)
    assert 0 < len(close) < len(comm_pairs) < len(pairs)
    assert np.array_equal(comm, np.flatnonzero(d <= 20.0)) and comm.dtype == np.intp
    assert np.array_equal(comm_pairs, pairs[d <= 20.0]) and comm_pairs.dtype == pairs.dtype
    assert np.array_equal(close, pairs[d <= 5.0])
