"""Comments that stay true: no measurements of speed and no issue references in storesep/'s
comments and docstrings, and no issue numbers in the docs.

A timing written in a comment ("~12 ms", "1.45x", "31 releases/s") was true of one machine on
one day and goes stale without anyone noticing; the figures live where they are measured
(benchmarks/README.md, each with its command, and docs/). An issue number points into a tracker
that is not in the repository; history lives in the commit messages. Physical durations
("0.05 s", "1/600 s") are not timings and pass.
"""

import ast
import io
import re
import tokenize
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "storesep"

TIMING = re.compile(
    r"\d\s*(?:ms|us|µs|ns)\b"  # 12 ms, 8.7 us/step
    r"|\d\s*s wall\b"  # 26 s wall
    r"|\d(?:\.\d+)?\s*x\s+(?:faster|slower|quicker)\b"  # 3x faster
    r"|\d(?:\.\d+)?x\b"  # 1.45x
    r"|\breleases?/s\b"  # 31 releases/s
    r"|~\s*\d[\d.,]*\s*(?:s|sec|seconds|min|minutes)\b",  # ~0.7 s (an approximate timing)
    re.IGNORECASE)
ISSUE = re.compile(r"\bissues?\b|(?<![\w/&])#\d+\b(?![-\w])|\bGH-\d+\b", re.IGNORECASE)
# An issue number in prose; a link to another project's tracker (…/issues/508) is a reference
# that can be followed, and a page anchor (file.md#0-a-heading) is neither.
DOC_ISSUE = re.compile(r"\bissue\s*#?\d+|(?<![\w/&])#\d+\b(?![-\w])", re.IGNORECASE)


def comments_and_docstrings(path: Path):
    """(line, text) of every comment and every module, class and function docstring in ``path``."""
    src = path.read_text(encoding="utf-8")
    for tok in tokenize.generate_tokens(io.StringIO(src).readline):
        if tok.type == tokenize.COMMENT:
            yield tok.start[0], tok.string
    for node in ast.walk(ast.parse(src, filename=str(path))):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            doc = ast.get_docstring(node, clean=False)
            if doc is not None:
                first = node.body[0].lineno
                for i, line in enumerate(doc.splitlines()):
                    yield first + i, line


def offences(paths, pattern):
    return [f"{p.relative_to(ROOT)}:{line}: {text.strip()}"
            for p in paths for line, text in comments_and_docstrings(p) if pattern.search(text)]


@pytest.mark.parametrize("text", ["# ~12 ms a figure", "# 8.7 us/step", "# 1.45x the bare steps",
                                  "# 3 x faster than numpy", "# 31.1 releases/s idle", "# ~0.7 s each",
                                  "# 26 s wall", "# 4 µs a call"])
def test_timing_pattern_catches_measurements(text):
    assert TIMING.search(text)


@pytest.mark.parametrize("text", ["# at 1/600 s", "# 0.05 s after the release", "# 2 x n_theta terms",
                                  "# 0.5 ft margin", "# 5 rad/s of roll"])
def test_timing_pattern_passes_physics(text):
    assert not TIMING.search(text)


# The samples are put together from pieces so that the file itself holds no issue number.
@pytest.mark.parametrize("text", ["# see #" + "12", "# the issue's item 5", "# fixes issue " + "30", "# GH-" + "7"])
def test_issue_pattern_catches_references(text):
    assert ISSUE.search(text)


def test_no_timings_in_storesep_comments():
    found = offences(sorted(PACKAGE.rglob("*.py")), TIMING)
    assert not found, ("timings in comments or docstrings (move the figure to benchmarks/README.md "
                       "with the command that measures it, keep the why):\n" + "\n".join(found))


def test_no_issue_references_in_storesep_comments():
    found = offences(sorted(PACKAGE.rglob("*.py")), ISSUE)
    assert not found, ("issue references in comments or docstrings (history belongs in commit "
                       "messages):\n" + "\n".join(found))


def test_no_issue_numbers_in_the_docs():
    docs = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md")), ROOT / "benchmarks" / "README.md"]
    found = [f"{p.relative_to(ROOT)}:{i}: {line.strip()}" for p in docs if p.is_file()
             for i, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1) if DOC_ISSUE.search(line)]
    assert not found, "issue numbers in the docs:\n" + "\n".join(found)
