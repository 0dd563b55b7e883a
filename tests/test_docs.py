"""The README's printed figures come from commands (docs/generate.py): the demo line is
what the demo prints today, and every marked block has a command the CLI accepts."""

import re
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "docs"))
from generate import FILES, blocks

DEMO = "swarmorder run scenarios/paper-30.yaml"


def _no_time(line: str) -> str:
    return re.sub(r"; [0-9.]+ s$", "", line.strip())


def test_the_readme_demo_line_is_what_the_demo_prints():
    readme = FILES[0].read_text()
    marked = [body for kind, cmd, body in blocks(readme) if cmd == DEMO]
    assert marked, "the README has no marked demo block"
    want = [x for x in marked[0].splitlines() if x and not x.startswith("```")]
    cmd = [sys.executable, "-m", "sim.cli", "run", "scenarios/paper-30.yaml"]
    got = subprocess.run(cmd, capture_output=True, text=True).stdout.splitlines()
    assert [_no_time(x) for x in got] == [_no_time(x) for x in want]
    make = (FILES[0].parent / "Makefile").read_text()
    assert "swarmorder run scenarios/paper-30.yaml" in make  # `make demo` runs the same


def test_every_marked_block_names_a_subcommand():
    from sim.cli import _parser

    known = set(_parser()._subparsers._group_actions[0].choices)  # type: ignore[union-attr]
    for path in FILES:
        for _kind, cmd, _body in blocks(path.read_text()):
            words = cmd.split()
            assert words[0] == "swarmorder" and words[1] in known, (path.name, cmd)
