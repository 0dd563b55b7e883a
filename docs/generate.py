"""Rewrite the printed figures in README.md and docs/RESULTS.md from the commands that print
them (``make docs``).

A block is marked in the Markdown source as

    <!-- run: swarmorder run scenarios/paper-30.yaml -->
    ```
    ...what the command printed...
    ```
    <!-- end -->

(the output goes in a fenced block), or with ``<!-- table: ... -->`` for a command that
prints Markdown (the output goes in as it is). ``swarmorder`` means this checkout's own
``.venv/bin/swarmorder``. ``python docs/generate.py [WORDS...]`` rewrites only the blocks
whose command contains every one of WORDS; the long sweeps take minutes to hours.
"""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FILES = [ROOT / "README.md", ROOT / "docs" / "RESULTS.md"]
BLOCK = re.compile(
    r"(?P<head><!-- (?P<kind>run|table): (?P<cmd>.+?) -->\n)(?P<body>.*?)(?P<tail><!-- end -->)",
    re.S,
)


def blocks(text: str) -> list[tuple[str, str, str]]:
    """(kind, command, body) of every marked block, in order."""
    return [(m["kind"], m["cmd"], m["body"]) for m in BLOCK.finditer(text)]


def output_of(cmd: str) -> str:
    args = shlex.split(cmd)
    if args[0] == "swarmorder":
        args[0] = str(ROOT / ".venv" / "bin" / "swarmorder")
    done = subprocess.run(args, cwd=ROOT, capture_output=True, text=True)
    if done.returncode not in (0, 1):  # 1: ran, but a run did not converge
        raise SystemExit(f"{cmd}: exit {done.returncode}\n{done.stderr}")
    return done.stdout.rstrip("\n")


def rewrite(text: str, words: list[str]) -> str:
    def one(m: re.Match) -> str:
        cmd = m["cmd"]
        if not all(w in cmd for w in words):
            return m.group(0)
        print(f"running: {cmd}", file=sys.stderr, flush=True)
        out = output_of(cmd)
        body = f"```\n{out}\n```\n" if m["kind"] == "run" else f"{out}\n"
        return m["head"] + body + m["tail"]

    return BLOCK.sub(one, text)


def main(words: list[str]) -> int:
    for path in FILES:
        text = path.read_text()
        new = rewrite(text, words)
        if new != text:
            path.write_text(new)
            print(f"rewrote {path.relative_to(ROOT)}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
