"""Headless matplotlib plots from result JSON files: the paper's Fig. 11-12 and contacts."""

from __future__ import annotations

import json
import statistics
from collections import defaultdict
from pathlib import Path

import matplotlib

from sim.mode import Mode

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


def _series(results: list[dict], field) -> dict[str, tuple[list[int], list[float], list[float]]]:
    groups: dict[str, dict[int, list[float]]] = defaultdict(lambda: defaultdict(list))
    for r in results:
        groups[mode_of(r)][r["n"]].append(field(r))
    series = {}
    for mode, by_n in groups.items():
        ns = sorted(by_n)
        means = [statistics.mean(by_n[n]) for n in ns]
        sds = [statistics.stdev(by_n[n]) if len(by_n[n]) > 1 else 0.0 for n in ns]
        series[mode] = (ns, means, sds)
    return series


def _plot(series, ylabel: str, title: str, path: Path) -> None:
    fig, ax = plt.subplots(figsize=(6, 4), dpi=110)
    for mode, (ns, means, sds) in sorted(series.items()):
        ax.errorbar(ns, means, yerr=sds, marker="o", capsize=3, label=mode)
    ax.set_xlabel("number of robots")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend()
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
        _series(results, lambda r: r["rounds"]), "rounds", "Rounds to converge (Fig. 11-12)", rounds
    )
    _plot(
        _series(results, lambda r: r["contacts"]["robot_robot"]),
        "robot-robot contacts",
        "Contacts",
        contacts,
    )
    return [rounds, contacts]
