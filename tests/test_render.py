"""Offscreen GIFs and PNGs: size, frame count, content, and no effect on the run."""

import itertools
import json

import imageio.v3 as iio
import numpy as np

from render.frame import CAPTION_H, value_colour
from render.gif import HOLD_MS
from sim.cli import main

SCEN = "scenarios/obstacle-disc.yaml"


def _run(tmp_path, *extra):
    out = tmp_path / "r.json"
    code = main(["run", SCEN, "--out", str(out), *extra])
    return code, json.loads(out.read_text())


def test_gif_size_frames_and_content(tmp_path):
    gif = tmp_path / "a.gif"
    _, r = _run(tmp_path, "--gif", str(gif), "--gif-every", "7", "--gif-size", "300")
    frames = iio.imread(gif, index=None)[..., :3]
    assert frames.shape[1:3] == (300 + CAPTION_H, 300)  # square world: width = asked size
    rounds = r["rounds"]
    taken = 1 + rounds // 7 + (1 if rounds % 7 else 0)  # start, every 7th, the final state
    assert len(frames) == taken
    assert all(f.std() > 5 for f in frames)  # not blank
    assert np.abs(frames[1].astype(int) - frames[-1].astype(int)).sum() > 0  # the swarm moved
    assert iio.immeta(gif, index=len(frames) - 1)["duration"] == HOLD_MS  # last frame held


def test_final_frame_shows_the_robots_where_they_ended(tmp_path):
    png = tmp_path / "end.png"
    _, r = _run(tmp_path, "--png", str(png), "--gif-size", "500", "--camera", "world")
    img = iio.imread(png)[..., :3].astype(int)
    scale = 500 / 100
    values = [x["value"] for x in r["robots"]]
    lo, hi = min(values), max(values)
    for robot in r["robots"]:
        px = round(robot["x"] * scale)
        py = round((100 - robot["y"]) * scale)
        want = np.array(value_colour(robot["value"], lo, hi))
        assert np.abs(img[py, px] - want).max() <= 10, robot


def test_result_is_identical_with_and_without_pictures(tmp_path):
    _, plain = _run(tmp_path)
    _, drawn = _run(tmp_path, "--gif", str(tmp_path / "x.gif"), "--png", str(tmp_path / "x.png"))
    plain.pop("wall_time_s")
    drawn.pop("wall_time_s")
    assert plain == drawn


def test_value_colours_are_ordered_and_distinct():
    cs = [value_colour(v, 0, 10) for v in range(11)]
    assert len(set(cs)) == 11
    lum = [0.2126 * r + 0.7152 * g + 0.0722 * b for r, g, b in cs]
    assert all(a < b for a, b in itertools.pairwise(lum))  # viridis: brighter up


def test_plot_from_result_files(tmp_path):
    for avoidance in ("none", "fgm"):
        for seed in (0, 1):
            out = tmp_path / f"r-{avoidance}-{seed}.json"
            args = ["run", "scenarios/paper-15.yaml", "--seed", str(seed), "--out", str(out)]
            main([*args, "--avoidance", avoidance])
    assert main(["plot", str(tmp_path), "--out", str(tmp_path / "plots")]) == 0
    for name in ("rounds_vs_n.png", "contacts_vs_n.png"):
        img = iio.imread(tmp_path / "plots" / name)
        assert img.shape[0] > 100 and img[..., :3].std() > 5
    assert main(["plot", str(tmp_path / "nothing-here"), "--out", str(tmp_path / "p2")]) == 2


def test_the_swarm_camera_frames_every_robot_and_zooms_in():
    from render.frame import Painter
    from sim import scenario as sc
    from sim.loop import Simulation

    sim = Simulation(sc.load("scenarios/paper-15.yaml").with_overrides(seed=4))
    painter = Painter(sim, 400, camera="swarm", trails=5)
    world_scale = 400 / sim.scenario.world.size[0]
    scales = []
    for r in range(200):
        sim.step()
        if r % 8:
            continue
        img = painter.draw().astype(int)
        scales.append(painter.scale)
        rad = sim.params.hardware.radius * painter.scale
        values = list(sim.values.values())
        for rid, p in sim.positions_by_id().items():
            x, y = painter.to_px(*p)
            # the whole disc is inside the picture, above the caption
            assert rad - 1 <= x <= 400 - rad + 1 and rad - 1 <= y <= 400 - rad + 1, (r, rid)
            want = np.array(value_colour(sim.values[rid], min(values), max(values)))
            if rid in set(metrics_path(sim)):  # path robots are filled discs
                assert np.abs(img[y, x] - want).max() <= 10, (r, rid)
    assert max(scales) > 1.3 * world_scale  # it zoomed in on the swarm as it gathered


def metrics_path(sim):
    from sim import metrics

    return metrics.main_path(sim.parents(), sim.keys())


def test_plot_series_are_medians_and_quartiles_with_unfinished_runs_marked():
    from render.plots import _series

    def res(n, rounds, converged=True):
        return {"n": n, "rounds": rounds, "converged": converged, "avoidance": "fgm"}

    runs = [res(15, 10), res(15, 12), res(15, 14), res(15, 5000, converged=False), res(30, 40)]
    (s,) = _series(runs, lambda r: r["rounds"]).values()
    assert s.ns == [15, 30]
    assert s.median == [13, 40]
    assert 10 <= s.q1[0] <= s.median[0] <= s.q3[0] <= 5000  # within the data, never below 0
    assert s.unfinished == [(15, 5000)]
