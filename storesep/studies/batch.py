"""The studies' one resumable batch runner: the sweep's cases, the Monte Carlo's runs and the
envelope search's releases are each a batch of jobs written into one table.

- Every job has a key (a case name, a run number, an evaluation's fingerprint) and a
  fingerprint over everything its row depends on (storesep.studies.fingerprint). A table row
  already on disk is reused when its fingerprint is the job's (``resume``); one without a
  fingerprint (its worker died, its files could not be written) is flown again.
- Jobs run in parallel (storesep.parallel.runner.stream); a job whose process dies is a failed
  row of the study's making (``lost``), and the batch goes on.
- Each finished row is formatted (storesep.io.tables.cell) and appended to the table at once
  (storesep.io.tables.RowAppender): a killed study loses no finished row.
- At the end the table is rewritten in the study's order (``rewrite``), so any worker count gives
  the same file.
- A progress bar counts the batch's jobs, reused ones included.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path

from storesep.errors import InputError
from storesep.io.tables import RowAppender, cell, read_rows, write_csv_atomic


@dataclass(frozen=True)
class Table:
    """A study's resumable table: its file, its columns, the column holding a row's fingerprint,
    what a row is called in messages, and how it is written (``exact``: floats round-trip exact,
    else to 9 significant digits; ``fsync_every_s``: RowAppender's)."""

    path: Path
    columns: tuple[str, ...]
    fingerprint: str
    what: str
    exact: bool = False
    fsync_every_s: float = 0.0

    def recorded(self, kind: str) -> list[dict]:
        """The rows on disk (storesep.io.tables.read_rows; ``kind`` names the file in its error)."""
        return read_rows(self.path, self.columns, kind)


@dataclass
class Resume:
    """What a table on disk gives a batch: the reused rows (key -> text row), the keys whose row
    is stale (the job's fingerprint is another: its inputs or files changed) and those flown
    again for the machine's sake (no fingerprint: a worker that died; or ``usable`` said no)."""

    done: dict = field(default_factory=dict)
    stale: list = field(default_factory=list)
    again: list = field(default_factory=list)


def resume(recorded: dict, fingerprints: dict, column: str, usable=None) -> Resume:
    """Split the recorded rows (key -> text row) against the jobs' fingerprints (key -> str);
    rows of keys that are no job of this batch are left out. ``usable(row)``: whether a row whose
    fingerprint matches can still be reused (e.g. its case's files are still there)."""
    out = Resume()
    for key, row in recorded.items():
        if key not in fingerprints:
            continue
        if not row[column] or (usable is not None and not usable(row)):
            out.again.append(key)
        elif row[column] == fingerprints[key]:
            out.done[key] = row
        else:
            out.stale.append(key)
    return out


def listed(keys) -> str:
    """A few keys for a message: the first five, then "..."."""
    keys = [str(k) for k in keys]
    return ", ".join(keys[:5]) + (" ..." if len(keys) > 5 else "")


class Batch:
    """A batch's table open for appending, its rows by key and its progress bar; a context
    manager (the table and the bar are closed at the end however it ends).

    ``key(row)``: the job key of a row a job returned. ``total``/``done``: the bar's length and
    the rows reused (they count as finished). ``label(row)``: the bar's note after a row (None:
    none). ``raw``: a dict that gets each flown row unformatted, by key."""

    def __init__(self, table: Table, key, done: dict | None = None, total: int = 0, progress: bool = True,
                 desc: str = "", unit: str = "job", label=None, raw: dict | None = None):
        self.table, self.key, self.label, self.raw = table, key, label, raw
        self.done = dict(done or {})
        self.appender = RowAppender(table.path, table.columns, fsync_every_s=table.fsync_every_s, what=table.what)
        self.bar = None
        if progress:
            from tqdm import tqdm

            self.bar = tqdm(total=total, initial=len(self.done), unit=unit, file=sys.stderr, desc=desc,
                            dynamic_ncols=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        self.appender.close()
        if self.bar is not None:
            self.bar.close()
            self.bar = None

    def set_total(self, n: int) -> None:
        """The bar's length, once it is known (the envelope's, after the first round)."""
        if self.bar is not None:
            self.bar.total = n
            self.bar.refresh()

    def tick(self, n: int = 1) -> None:
        """Jobs finished without a row of their own (reused): the bar moves on."""
        if self.bar is not None:
            self.bar.update(n)

    def add(self, row: dict) -> dict:
        """One finished row: formatted, appended to the table, kept under its key; its text."""
        text = {c: cell(row.get(c), self.table.exact) for c in self.table.columns}
        self.appender.add(text)
        k = self.key(row)
        self.done[k] = text
        if self.raw is not None:
            self.raw[k] = row
        if self.bar is not None:
            self.bar.update(1)
            if self.label is not None:
                self.bar.set_postfix_str(self.label(row), refresh=False)
        return text

    def fly(self, func, jobs, workers: int = 1, executor=None, models=None, lost=None, row_of=None, reuse_key=None):
        """``func(job)`` over ``jobs`` (storesep.parallel.runner.stream; ``reuse_key``: its
        long-lived workers); yields each result as it finishes, after its row is added: the
        result itself, or ``row_of(result)`` (e.g. a storesep.release.metrics.CaseResult's row)."""
        if not jobs:
            return
        from storesep.parallel.runner import stream

        with stream(func, jobs, workers, executor, models=models, lost=lost, reuse_key=reuse_key) as rows:
            for result in rows:
                self.add(result if row_of is None else row_of(result))
                yield result

    def rewrite(self, keys, order: str) -> list[dict]:
        """The table rewritten with the rows of ``keys`` (those there are) in that order; the rows.
        ``order`` names it in the refusal ("matrix order")."""
        rows = [self.done[k] for k in keys if k in self.done]
        t = self.table
        try:
            write_csv_atomic(t.path, t.columns, [[r[c] for c in t.columns] for r in rows])
        except OSError as exc:
            raise InputError(t.path, f"cannot be rewritten in {order} ({exc.strerror}): it holds every finished "
                                     f"{t.what}, in the order they finished") from None
        return rows
