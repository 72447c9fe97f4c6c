"""A Clearance's queries pass python-fcl one result object that never takes a new minimum
(storesep/clearance/boxes.py): the distances are fcl.distance's return values, the same as with
a new DistanceResult per query, clear and penetrating poses alike, query after query."""

import fcl
import numpy as np
from scipy.spatial.transform import Rotation

from storesep.clearance.box import Box
from storesep.clearance.boxes import Clearance


def _fresh_part_distance(c: Clearance, i: int) -> float:
    """Part i's distance as one new DistanceResult per box pair gives it."""
    return min(float(fcl.distance(so, c._part_objs[i], c._dreq, fcl.DistanceResult())) for so in c._store_objs)


def test_distances_are_those_of_a_new_result_per_query():
    rng = np.random.default_rng(11)
    parts = [Box(f"p{i}", rng.normal(size=3) * 2, rng.uniform(0.2, 2, 3),
                 Rotation.random(random_state=i).as_matrix()) for i in range(8)]
    store = [Box("body", np.zeros(3), np.array([3.0, 0.5, 0.5])),
             Box("fin", np.array([2.5, 0.6, 0.0]), np.array([0.5, 0.3, 0.05]))]
    c = Clearance(parts, store)
    signs = set()
    for k in range(30):
        c.place_store(rng.normal(size=3) * 2, Rotation.random(random_state=100 + k).as_matrix())
        got = [c.part_distance(i) for i in range(len(parts))]
        assert got == [_fresh_part_distance(c, i) for i in range(len(parts))]
        nearest = c.nearest()
        assert nearest.distance_ft == min(got)
        assert nearest.part == parts[got.index(min(got))].name
        signs |= {d > 0 for d in got}
    assert signs == {True, False}  # both clear and penetrating poses were queried


def test_a_placement_after_others_is_a_first_placement():
    """place_store sets each store box's transform in place, pose after pose: a pose placed after
    many others gives every box the rotation and translation, and every part the distance, that
    placing it first in a new Clearance gives, to the last bit."""
    rng = np.random.default_rng(5)
    store = [Box("body", np.zeros(3), np.array([3.0, 0.5, 0.5])),
             Box("fin", np.array([2.5, 0.6, 0.1]), np.array([0.5, 0.3, 0.05]), Rotation.random(random_state=3).as_matrix())]
    parts = [Box(f"p{i}", rng.normal(size=3) * 2, rng.uniform(0.2, 2, 3)) for i in range(4)]
    poses = [(rng.normal(size=3), Rotation.random(random_state=20 + k).as_matrix()) for k in range(6)]
    moved = Clearance(parts, store)

    def placed(c):
        return ([(o.getRotation().tolist(), o.getTranslation().tolist()) for o in c._store_objs],
                [c.part_distance(i) for i in range(len(parts))])

    box_to_s = np.array([b.parent_to_box.T for b in store])
    centres = np.array([b.center_ft for b in store])
    for r, a_to_s in poses:
        moved.place_store(r, a_to_s)
        first = Clearance(parts, store)
        first.place_store(r, a_to_s)
        assert placed(moved) == placed(first)
        # and that is the pose: box axes to aircraft axes, the centres in aircraft axes
        want = zip(np.matmul(a_to_s.T, box_to_s).tolist(), (r + centres @ a_to_s).tolist())
        assert placed(moved)[0] == list(want)
