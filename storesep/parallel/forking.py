"""Running one task in a child forked from this process (which holds pristine models,
storesep/parallel/pristine.py), its result sent back through a pipe.

multiprocessing's Pool with ``maxtasksperchild=1`` does the same but replaces an exited worker
only when its maintenance thread wakes (every 0.1 s): idle time per release of the order of a
release itself. Forking directly costs a small fraction of that (benchmarks/README.md).

A child also names the modules it had to import; this process imports them after it, so the
children forked later inherit them: a module needed only by some tasks (scipy.optimize for a trim
Newton cannot finish) stays out of this process, whose size every fork and exit pays for, until
a task needs it.
"""

from __future__ import annotations

import importlib
import os
import pickle
import selectors
import signal
import struct
import sys
import traceback


class TaskLost(RuntimeError):
    """A forked task gave no result: its child died (a signal, out of memory) or raised what the
    task itself does not catch. ``reason`` is one line for a results row."""

    def __init__(self, reason: str, detail: str = ""):
        self.reason = reason
        super().__init__(f"{reason}\n{detail}" if detail else reason)


def death_reason(status: int) -> str:
    """One line for a child's wait status that came with no result."""
    if os.WIFSIGNALED(status):
        n = os.WTERMSIG(status)
        try:
            name = f" ({signal.Signals(n).name})"
        except ValueError:
            name = ""
        return f"worker died: signal {n}{name}"
    if os.WIFEXITED(status):
        return f"worker died: exit status {os.WEXITSTATUS(status)} before sending a result"
    return f"worker died: wait status {status}"


def start(func, job) -> tuple[int, int]:
    """Fork a child that runs ``func(job)``; returns (pid, read end of its result pipe). The child
    sends (kind, result or error text, the modules it imported that its parent had not)."""
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: compute, send, leave without running the parent's exit handlers
        code = 0
        try:
            os.close(r)
            had = set(sys.modules)
            try:
                out = ("ok", func(job))
            except BaseException as exc:  # noqa: BLE001 - carried to the parent
                out = ("error", f"{type(exc).__name__}: {exc}\n{traceback.format_exc()}")
            with os.fdopen(w, "wb") as fh:
                fh.write(pickle.dumps(out + ([m for m in sys.modules if m not in had],)))
        except BaseException:  # noqa: BLE001
            code = 1
        finally:
            os._exit(code)
    os.close(w)
    return pid, r


def _unpack(data: bytes) -> tuple:
    """(kind, value, modules imported) from a child's message; kind None if there is none."""
    try:
        return pickle.loads(data) if data else (None, None, [])
    except Exception:  # noqa: BLE001 - a torn pickle: the child died while writing it
        return None, None, []


def import_what_children_imported(names) -> None:
    """Import here the modules a child had to import for its task, so that the children forked
    from now on have them (a module imported lazily, e.g. for a rare case, costs each child that
    needs it its import otherwise). A module that does not import here is left to the children."""
    for name in names:
        if name not in sys.modules:
            try:
                importlib.import_module(name)
            except Exception:  # noqa: BLE001 - the child imported it in its own way
                pass


def finish(pid: int, data: bytes):
    """Reap the child and unpack its result; TaskLost when it died or its task raised."""
    _, status = os.waitpid(pid, 0)
    kind, value, _ = _unpack(data)
    if kind is None:
        raise TaskLost(death_reason(status))
    if kind == "error":
        first = value.splitlines()[0] if value else "unknown error"
        raise TaskLost(f"worker error: {first}", value)
    return value


def run(func, job):
    """``func(job)`` in one forked child, waited for (what it imported, imported here too)."""
    pid, fd = start(func, job)
    chunks = []
    with os.fdopen(fd, "rb") as fh:
        while b := fh.read(1 << 20):
            chunks.append(b)
    data = b"".join(chunks)
    import_what_children_imported(_unpack(data)[2])
    return finish(pid, data)


def stream(func, jobs, workers: int, lost=None):
    """``func(job)`` for every job, at most ``workers`` children at a time, in completion order.
    ``lost(job, reason)``, when given, is the result of a job whose child died or raised (the
    stream goes on); without it such a job raises TaskLost."""
    sel = selectors.DefaultSelector()
    todo = iter(jobs)
    running: dict[int, tuple[int, bytearray]] = {}
    job_of: dict[int, object] = {}

    def launch() -> bool:
        job = next(todo, _END)
        if job is _END:
            return False
        pid, fd = start(func, job)
        running[fd] = (pid, bytearray())
        job_of[fd] = job
        sel.register(fd, selectors.EVENT_READ)
        return True

    try:
        for _ in range(max(1, workers)):
            if not launch():
                break
        while running:
            for key, _ in sel.select():
                fd = key.fd
                chunk = os.read(fd, 1 << 20)
                if chunk:
                    running[fd][1].extend(chunk)
                    continue
                sel.unregister(fd)
                os.close(fd)
                pid, buf = running.pop(fd)
                job = job_of.pop(fd)
                # What it imported first, for the next child to inherit; then the next job:
                # reaping waits for the child's exit (unmapping a forked process's memory),
                # time its core can give the next job.
                import_what_children_imported(_unpack(bytes(buf))[2])
                launch()
                try:
                    result = finish(pid, bytes(buf))
                except TaskLost as exc:
                    if lost is None:
                        raise
                    result = lost(job, exc.reason)
                yield result
    finally:
        for fd, (pid, _) in running.items():  # stopped early: end our own children
            try:
                os.kill(pid, signal.SIGTERM)
                os.waitpid(pid, 0)
            except (ProcessLookupError, ChildProcessError):
                pass
            os.close(fd)
        sel.close()


_END = object()


# -- long-lived workers ---------------------------------------------------------------------
# A message on a worker's pipes: its length (8 bytes, little-endian) and the pickle.
_LENGTH = struct.Struct("<Q")


def _send(fd: int, obj) -> None:
    data = pickle.dumps(obj)
    view = memoryview(_LENGTH.pack(len(data)) + data)
    while view:
        view = view[os.write(fd, view):]


def _read_exactly(fd: int, n: int) -> bytes | None:
    chunks, got = [], 0
    while got < n:
        b = os.read(fd, min(n - got, 1 << 20))
        if not b:
            return None
        chunks.append(b)
        got += len(b)
    return b"".join(chunks)


def _receive(fd: int):
    """The next message on ``fd``, or _END when the other end closed it."""
    head = _read_exactly(fd, _LENGTH.size)
    if head is None:
        return _END
    data = _read_exactly(fd, _LENGTH.unpack(head)[0])
    return _END if data is None else pickle.loads(data)


# How a worker flies a job: "reuse" and stay; "probe": fly it, give the models back, fly it again,
# and stay only when both results are the same bytes; "once": fly it and end.
REUSE, PROBE, ONCE = "reuse", "probe", "once"


def _attempt(func, job) -> tuple:
    try:
        return ("ok", func(job))
    except BaseException as exc:  # noqa: BLE001 - carried to the parent
        return ("error", f"{type(exc).__name__}: {exc}\n{traceback.format_exc()}")


def _given_back(between) -> bool:
    try:
        return bool(between())
    except BaseException:  # noqa: BLE001 - not reusable; the parent forks another
        return False


def _serve(func, between, jobs_fd: int, results_fd: int) -> None:
    """A worker's life: each (job, how) read, flown as ``how`` says (REUSE, PROBE, ONCE) and its
    result sent back as (kind, value, reusable); it ends when its jobs pipe closes or it is not
    reusable."""
    while (message := _receive(jobs_fd)) is not _END:
        job, how = message
        out = _attempt(func, job)
        reusable = how != ONCE and _given_back(between)
        if reusable and how == PROBE:
            again = _attempt(func, job)
            reusable = _given_back(between) and pickle.dumps(again) == pickle.dumps(out)
        _send(results_fd, out + (reusable,))
        if not reusable:
            return


def _start_worker(func, between, others=()) -> tuple[int, int, int]:
    """Fork a long-lived worker; returns (pid, write end of its jobs, read end of its results).
    ``others``: the pipe ends this process holds for its other workers, closed in the new one
    (a worker holding another's jobs pipe open would keep it from ever seeing its end)."""
    jobs_r, jobs_w = os.pipe()
    res_r, res_w = os.pipe()
    pid = os.fork()
    if pid == 0:
        code = 0
        try:
            for fd in (jobs_w, res_r, *others):
                os.close(fd)
            _serve(func, between, jobs_r, res_w)
        except BaseException:  # noqa: BLE001
            code = 1
        finally:
            os._exit(code)
    os.close(jobs_r)
    os.close(res_w)
    return pid, jobs_w, res_r


def stream_reusing(func, jobs, workers: int, between, lost=None, key=None, refused=None):
    """``func(job)`` for every job, in completion order, as ``stream`` gives them, but run by at
    most ``workers`` long-lived children forked from this process, each flying job after job:
    no fork and exit per job. ``between()`` runs in a worker after each job and returns whether
    the worker is as it was forked (storesep.parallel.pristine.give_back); a worker that is not,
    or that died, is replaced by a new fork.

    Whether a kind of job leaves its worker as it was is measured, not assumed: the first job of
    each ``key(job)`` (default: one kind for all) is flown twice by its worker, given back in
    between, and that kind is reused only when the two results are the same bytes; otherwise its
    jobs run one per fresh fork, as ``stream`` runs them, and the key is added to ``refused`` (a
    set) when given. ``lost(job, reason)``: as for ``stream``."""
    sel = selectors.DefaultSelector()
    todo = iter(jobs)
    kind_of = key or (lambda job: None)
    verdict: dict = {}  # key -> True (reused), False (one fork a job); absent: not probed yet
    idle: list[tuple[int, int, int]] = []
    busy: dict[int, tuple[tuple[int, int, int], object, str]] = {}  # results fd -> (worker, job, how)

    def end(worker, kill=False) -> int:
        pid, jobs_w, res_r = worker
        os.close(jobs_w)
        if kill:
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
        if res_r in busy:
            sel.unregister(res_r)
            del busy[res_r]
        os.close(res_r)
        try:
            return os.waitpid(pid, 0)[1]
        except ChildProcessError:
            return 0

    def dispatch() -> bool:
        job = next(todo, _END)
        if job is _END:
            return False
        k = kind_of(job)
        how = PROBE if k not in verdict else REUSE if verdict[k] else ONCE
        if idle:
            worker = idle.pop()
        else:
            held = [fd for _, w, r in idle + [b[0] for b in busy.values()] for fd in (w, r)]
            worker = _start_worker(func, between, held)
        _send(worker[1], (job, how))
        busy[worker[2]] = (worker, job, how)
        sel.register(worker[2], selectors.EVENT_READ)
        return True

    try:
        for _ in range(max(1, workers)):
            if not dispatch():
                break
        while busy:
            for fd, _ in sel.select():
                worker, job, how = busy[fd.fd]
                message = _receive(fd.fd)
                if message is _END:  # the worker died during its job
                    reason = death_reason(end(worker))
                    if lost is None:
                        raise TaskLost(reason)
                    dispatch()
                    yield lost(job, reason)
                    continue
                kind, value, reusable = message
                sel.unregister(fd.fd)
                del busy[fd.fd]
                if how == PROBE:  # one probe that fails refuses the kind
                    verdict[kind_of(job)] = verdict.get(kind_of(job), True) and reusable
                    if not reusable and refused is not None:
                        refused.add(kind_of(job))
                if reusable:
                    idle.append(worker)
                else:
                    end(worker)
                dispatch()
                if kind == "ok":
                    yield value
                    continue
                first = value.splitlines()[0] if value else "unknown error"
                if lost is None:
                    raise TaskLost(f"worker error: {first}", value)
                yield lost(job, f"worker error: {first}")
    finally:
        for worker, _, _ in list(busy.values()):  # stopped early: end our own children
            end(worker, kill=True)
        for worker in idle:
            end(worker)
        sel.close()
