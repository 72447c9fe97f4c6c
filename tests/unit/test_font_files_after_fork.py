"""A forked process reads its font files through an offset of its own (storesep/plots/_mpl.py):
two forked cases drawing at once otherwise move each other's offset between matplotlib's seek
and read, and FreeType gets other bytes ("too many hints", "invalid outline")."""

import os
import sys

import pytest

pytest.importorskip("matplotlib")
if not sys.platform.startswith("linux"):
    pytest.skip("fork and /proc/self/fd: Linux", allow_module_level=True)

from matplotlib import font_manager, ft2font  # noqa: E402

from storesep.plots import _mpl  # noqa: E402, F401  (registers the after-fork reopening)


def _font_fds() -> dict[int, str]:
    out = {}
    for name in os.listdir("/proc/self/fd"):
        try:
            path = os.readlink(f"/proc/self/fd/{name}")
        except OSError:
            continue
        if path.endswith(_mpl.FONT_SUFFIXES):
            out[int(name)] = path
    return out


def _child_moves_offsets(fds) -> int:
    """In a forked child: seek every font descriptor still open there far away; returns how
    many it moved. (matplotlib's own after-fork hook drops its font cache, which closes the
    fonts nothing else holds: those descriptors are gone in the child.)"""
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:
        try:
            moved = 0
            for fd in fds:
                try:
                    os.lseek(fd, 4096, os.SEEK_SET)
                    moved += 1
                except OSError:
                    pass
            os.write(w, str(moved).encode())
        finally:
            os._exit(0)
    os.close(w)
    got = os.read(r, 16)
    os.close(r)
    assert os.waitpid(pid, 0)[1] == 0 and got, "the child did not report"
    return int(got)


def test_a_forked_child_cannot_move_the_parents_font_offsets():
    # A font of this test's own (not matplotlib's cached ones, which its after-fork hook may
    # close in the child): its descriptor is inherited open, as a parsed text's fonts are.
    before = set(_font_fds())
    own = ft2font.FT2Font(font_manager.findfont("DejaVu Sans"))
    own.set_text("storesep", 0.0)  # reads glyphs from the file
    fds = {fd: path for fd, path in _font_fds().items() if fd not in before}
    assert fds, "an FT2Font keeps its font file open"
    for fd in fds:
        os.lseek(fd, 0, os.SEEK_SET)
    assert _child_moves_offsets(fds) == len(fds)
    assert all(os.lseek(fd, 0, os.SEEK_CUR) == 0 for fd in fds)
    del own


def test_the_reopened_descriptor_reads_the_same_file():
    font = font_manager.get_font(font_manager.findfont("DejaVu Sans"))
    font.set_text("x", 0.0)
    fds = _font_fds()
    before = {fd: os.pread(fd, 64, 0) for fd in fds}
    offsets = {fd: os.lseek(fd, 100 + fd, os.SEEK_SET) for fd in fds}
    assert _mpl.private_font_files() == len(fds)
    assert {fd: os.lseek(fd, 0, os.SEEK_CUR) for fd in fds} == offsets  # where they were
    assert _font_fds() == fds and {fd: os.pread(fd, 64, 0) for fd in fds} == before
    assert not any(os.get_inheritable(fd) for fd in fds)
