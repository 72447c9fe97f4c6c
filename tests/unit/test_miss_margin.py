"""The miss-margin criterion (release/criteria.miss_margin_metrics) on a synthetic flight whose
distances are known by construction: a cube store under two thin plates, moved straight down
and up. Each assertion fails if the window, the requirement or the part is taken wrongly."""

import numpy as np
import pytest

from storesep.clearance.box import Box
from storesep.clearance.boxes import Clearance
from storesep.release.criteria import miss_margin_metrics

STORE = Box("store", np.zeros(3), np.array([0.5, 0.5, 0.5]))
# bottom faces 0.2 ft (pylon) and 1.0 ft (wing, 3 ft aside) above the store's top at z = 0
PYLON = Box("pylon", np.array([0.0, 0.0, -0.8]), np.array([0.5, 0.5, 0.1]))
WING = Box("wing", np.array([0.0, 3.0, -1.6]), np.array([0.5, 0.5, 0.1]))
DT = 0.01


def _t(z_ft):
    return np.arange(len(z_ft)) * DT


def _flight(z_ft):
    n = len(z_ft)
    r = np.zeros((n, 3))
    r[:, 2] = z_ft
    speed = np.abs(np.gradient(z_ft, DT)) + 1.0
    return r, np.repeat(np.eye(3)[None], n, 0), speed, np.zeros(n)


def test_held_part_margin_is_its_closest_approach_less_the_margin():
    # down 0.3 ft by step 10 (the stroke's end: pylon 0.5 ft away), on to 1 ft, back up to 0.25 ft
    z = np.concatenate([np.linspace(0, 0.3, 11), np.linspace(0.3, 1.0, 30)[1:], np.linspace(1.0, 0.25, 20)[1:]])
    m = miss_margin_metrics(Clearance([PYLON, WING], STORE), *_flight(z), _t(z), _t(z)[10], DT, 0.3)
    # the pylon, held to the 0.3 ft margin, is passed at 0.45 ft on the way back (the last step);
    # the wing, 2 ft aside and 1.25 ft above then, is farther
    assert m["margin_miss_part"] == "pylon"
    assert m["margin_miss_ft"] == pytest.approx(0.45 - 0.3, abs=1e-6)
    assert m["margin_miss_time_s"] == pytest.approx(_t(z)[-1])
    assert m["miss_return_ft"] == 0.0


def test_a_part_within_the_margin_at_the_stroke_end_must_not_be_approached_again():
    z = np.concatenate([np.linspace(0, 0.3, 11), np.linspace(0.3, 0.6, 10)[1:], np.linspace(0.6, 0.1, 20)[1:]])
    m = miss_margin_metrics(Clearance([PYLON, WING], STORE), *_flight(z), _t(z), _t(z)[10], DT, 1.0)
    # pylon 0.5 ft away at the stroke's end (< 1.0): back to 0.3 ft, 0.2 ft nearer
    assert m["miss_return_part"] == "pylon"
    assert m["miss_return_ft"] == pytest.approx(-0.2, abs=1e-6)
    assert m["margin_miss_part"] == "wing"


def test_the_stroke_itself_is_outside_the_window():
    # the store starts 0.2 ft from the pylon; the stroke takes it to 0.5 ft, then it leaves
    z = np.linspace(0, 2.0, 60)
    m = miss_margin_metrics(Clearance([PYLON], STORE), *_flight(z), _t(z), _t(z)[10], DT, 0.25)
    d_start = 0.2 + z[10]
    assert m["margin_miss_ft"] == pytest.approx(d_start - 0.25, abs=1e-6)
    assert m["miss_return_ft"] == 0.0


def test_the_distance_at_the_stroke_end_is_taken_between_steps():
    # the stroke ends a third of the way from step 10 to 11: the pylon is then 0.5 + 0.01 ft away,
    # the least over the window, whatever the steps after
    z = np.linspace(0, 2.0, 60)
    t = _t(z)
    eos = t[10] + DT / 3.0
    m = miss_margin_metrics(Clearance([PYLON], STORE), *_flight(z), t, eos, DT, 0.25)
    assert m["margin_miss_ft"] == pytest.approx(0.2 + z[10] + (z[11] - z[10]) / 3.0 - 0.25, abs=1e-6)
    assert m["margin_miss_time_s"] == pytest.approx(eos)


def _reference(clearance, poses, t, eos, margin_ft):
    """The criterion as its definition reads, every part's distance at the stroke's end taken."""
    from storesep.clearance.minima import minimum_over

    r, a, v, w = poses
    first = int(np.searchsorted(t, eos, side="right"))
    every = []
    for k in (first - 1, first):
        clearance.place_store(r[k], a[k])
        every.append(np.array([clearance.part_distance(i) for i in range(len(clearance.parts))]))
    then = every[0] + (eos - t[first - 1]) / (t[first] - t[first - 1]) * (every[1] - every[0])
    kept = [i for i in range(len(then)) if then[i] >= margin_ft]
    held = (None, "", None)
    if kept:
        k = min(kept, key=lambda i: then[i])
        held = (then[k] - margin_ft, clearance.parts[k].name, eos)
        got = minimum_over(clearance, r, a, v, w, DT, set(kept), first)
        if got.distance_ft - margin_ft < held[0]:
            held = (got.distance_ft - margin_ft, got.part, t[got.step])
    back = [minimum_over(clearance, r, a, v, w, DT, {i}, first).distance_ft - then[i]
            for i in range(len(then)) if i not in kept]
    return held, min(back + [0.0])


@pytest.mark.parametrize("seed", range(6))
def test_parts_left_unqueried_at_the_stroke_end_change_nothing(seed):
    # plates of every size and attitude above and beside a long store that leaves them (the
    # nearest held part at the stroke's end decides then) or comes back up (a replay does);
    # margins that hold every plate, some or none
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(seed)
    store = Box("store", np.zeros(3), np.array([2.0, 0.4, 0.4]))
    plates = [Box(f"plate_{i}", np.array([rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-5, -1.2)]),
                  rng.uniform(0.1, 1.5, 3), Rotation.random(random_state=seed * 50 + i).as_matrix())
              for i in range(12)]
    down = np.linspace(0, 0.3, 11)
    for z in (np.concatenate([down, np.linspace(0.3, 3.0, 60)[1:]]),
              np.concatenate([down, np.linspace(0.3, 1.5, 30)[1:], np.linspace(1.5, 0.1, 30)[1:]])):
        t = _t(z)
        eos = t[10] + DT * 0.3
        for margin_ft in (0.2, 0.8, 1.6, 3.0, 9.0):
            held, back = _reference(Clearance(plates, store), _flight(z), t, eos, margin_ft)
            m = miss_margin_metrics(Clearance(plates, store), *_flight(z), t, eos, DT, margin_ft)
            assert (m["margin_miss_ft"], m["margin_miss_part"], m["margin_miss_time_s"]) == held
            assert m["miss_return_ft"] == back
