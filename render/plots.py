"""Headless matplotlib plots from result JSON files: the paper's Fig. 11-12 and contacts."""

from __future__ import annotations

import json
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

import matplotlib
import numpy as np

from sim.mode import Mode
from sim.paper import PAPER

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def mode_of(r: dict) -> str:
    return Mode.of(r).title


def load_results(paths: list[str | Path]) -> list[dict]:
    out = []
    for p in paths:
        p = Path(p)
        files = sorted(p.glob("**/*.json")) if p.is_dir() else [p]
        for f in files:
            d = json.loads(f.read_text())
            for item in d if isinstance(d, list) else [d]:
                if item.get("status") != "failed":
                    out.append(item.get("result", item))  # sweep records wrap their result
    return [r for r in out if "rounds" in r and "n" in r]


@dataclass(frozen=True)
class Series:
    ns: list[int]
    median: list[float]
    q1: list[float]  # the interquartile range: never below the data, unlike mean - sd
    q3: list[float]
    unfinished: list[tuple[int, float]]  # (n, value) of each run that did not finish


def finished(r: dict) -> bool:
    """Whether a result met its stop criterion (as ``Result.finished``)."""
    if r.get("until", "goal") == "line":
        return bool((r.get("line") or {}).get("formed"))
    return bool(r.get("converged"))


def _series(results: list[dict], field) -> dict[str, Series]:
    groups: dict[str, dict[int, list[float]]] = defaultdict(lambda: defaultdict(list))
    late: dict[str, list[tuple[int, float]]] = defaultdict(list)
    for r in results:
        groups[mode_of(r)][r["n"]].append(field(r))
        if not finished(r):
            late[mode_of(r)].append((r["n"], field(r)))
    out = {}
    for mode, by_n in groups.items():
        ns = sorted(by_n)
        q = [np.percentile(by_n[n], [25, 50, 75]) for n in ns]
        out[mode] = Series(ns, [x[1] for x in q], [x[0] for x in q], [x[2] for x in q], late[mode])
    return out


def _plot(series: dict[str, Series], ylabel: str, title: str, path: Path, paper=False) -> None:
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=110)
    marked = False
    for mode, s in sorted(series.items()):
        (line,) = ax.plot(s.ns, s.median, marker="o", label=f"{mode} (median, IQR)")
        ax.fill_between(s.ns, s.q1, s.q3, color=line.get_color(), alpha=0.2, linewidth=0)
        if s.unfinished:
            xs, ys = zip(*s.unfinished, strict=True)
            ax.scatter(
                xs, ys, marker="x", color=line.get_color(), zorder=3,
                label=None if marked else "did not finish (at its last round)",
            )  # fmt: skip
            marked = True
    if paper:
        # the paper's Table 1: without collision detection (Fig. 11) and with it (Fig. 12)
        ns = sorted(PAPER)
        for k, name, style in ((0, "without avoidance", "s--"), (1, "with avoidance", "D:")):
            ys = [PAPER[n][k] for n in ns]
            ax.plot(ns, ys, style, color="black", mfc="none", label=f"paper, {name}")
    ax.set_xlabel("number of robots")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def plot(paths: list[str | Path], out_dir: str | Path) -> list[Path]:
    results = load_results(paths)
    if not results:
        raise ValueError("no result files found")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rounds = out / "rounds_vs_n.png"
    contacts = out / "contacts_vs_n.png"
    _plot(
        _series(results, lambda r: r["rounds"]),
        "rounds",
        "Rounds to finish, beside the paper's (Figs. 11-12)",
        rounds,
        paper=True,
    )
    _plot(
        _series(results, lambda r: r["contacts"]["robot_robot"]),
        "robot-robot contacts",
        "Contacts",
        contacts,
    )
    return [rounds, contacts]
