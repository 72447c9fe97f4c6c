"""The clearance monitor: contact and minimum distance at every step of a release, by
conservative advancement over the exact distances of ``Clearance``.

Between exact queries a part's distance can shrink at most by how far the store's points have
moved relative to the aircraft: the sum over steps of MARGIN (|v_rel| + |w_rel| R) dt, R the
largest radius of the store's boxes from its CG. The monitor adds that travel up step by step
(``moved``) and looks (``check``) only when a part could be a new minimum or a contact; a look
queries only those parts, each exactly with FCL, or, for a part far from the store's CG, by the
cheap bound of ``Clearance.sphere_bounds``, which can only settle that the part is not near.
The result equals querying every part every step (tests/integration/test_clearance_monitor.py),
at a fraction of the cost once the store is clear.

The fast path is the monitor's too: where a call per step costs too much (the compiled
free-flight steps, storesep/release/_kernel.c), ``skip_rule`` gives its rule as numbers and
``skipped`` takes back the travel those steps added up.
"""

from __future__ import annotations

import math

from storesep.clearance.boxes import Clearance


# Parts whose least distances are this close (ft) are equally near: the minimum's part is then
# the first of them in the parts' order. Adjacent boxes sharing an edge give distances equal to
# ~9 digits (FCL's rounding, 1e-12 ft apart), and which is smaller flipped with trims 1e-12
# apart; 1e-9 ft is far below the boxes' resolution and far above that rounding.
TIE_FT = 1e-9


def first_nearest(part_min_ft: dict[int, float], min_distance_ft: float) -> int:
    """The first part (lowest index) whose least distance is within TIE_FT of the minimum."""
    return min(i for i, d in part_min_ft.items() if d <= min_distance_ft + TIE_FT)


class ClearanceMonitor:
    """Minimum distance and contact over the counted parts, step by step.

    The bounds are kept as expiry values on the cumulative travel T: part i's lower bound is
    ``expiry[i] - T``, so a look touches only the parts whose bound has run out (plain floats:
    for ~30 parts numpy's per-call cost exceeds the arithmetic).
    """

    MARGIN = 1.25  # on the per-step travel bound, for the speed change within a step

    def __init__(self, clearance: Clearance):
        self._c = clearance
        self._radius_ft = clearance.store_radius_ft
        n = len(clearance.parts)
        self._expiry = [-math.inf] * n  # unknown: query
        self._travel_ft = 0.0  # cumulative travel at the last look
        self._unchecked_ft = 0.0  # travel since the last look
        self._skipped = [False] * n  # parts not counted (skip_part)
        self._min_distance_ft = math.inf
        self._min_part = -1
        self._part_min_ft: dict[int, float] = {}  # each queried part's least distance (ft)
        self._queries = 0
        # How much travel since the last look the bounds allow before any part could need a query.
        self._slack = -math.inf

    @property
    def min_distance_ft(self) -> float:
        """The minimum signed distance so far over the counted parts (ft; inf before any)."""
        return self._min_distance_ft

    @property
    def min_part(self) -> int:
        """The part of that minimum (index into the clearance's parts; -1 before any): of the
        parts within TIE_FT of it, the first."""
        return self._min_part

    @property
    def queries(self) -> int:
        """Exact queries the looks have made (``measure``'s are not counted)."""
        return self._queries

    def moved(self, v_rel_fps: float, w_rel_rad_s: float, dt_s: float) -> bool:
        """The store flew one step of dt_s at relative speed |v_rel| (ft/s) and rate |w_rel|
        (rad/s). True when the travel since the last look could make a part a new minimum or a
        contact: then ``check`` must look at this step's pose."""
        self._unchecked_ft += self.MARGIN * dt_s * (v_rel_fps + w_rel_rad_s * self._radius_ft)
        return not self._unchecked_ft < self._slack

    def check(self, r_cg_a_ft, a_to_s):
        """Look at the store's pose (CG in aircraft body axes, ft; aircraft-to-store matrix):
        query what must be queried. Returns (contact part indices, whether the minimum fell)."""
        travel_ft = self._unchecked_ft
        self._unchecked_ft = 0.0
        self._travel_ft = travel = self._travel_ft + travel_ft
        skipped, expiry = self._skipped, self._expiry
        threshold = max(self._min_distance_ft, 0.0)
        limit = travel + threshold
        # Parts that would run out within as much travel again are refreshed now by the sphere
        # bound where it is better: their next refresh then falls in the same look as others'.
        ahead = limit + travel_ft
        exact, bounds = [], None
        for i, e in enumerate(expiry):
            if e <= ahead and not skipped[i]:
                # A part far from the store's CG is settled by the cheap sphere bound; only the
                # others go to FCL, and only those whose bound has run out.
                if bounds is None:
                    bounds = self._c.sphere_bound_list(r_cg_a_ft)
                b = bounds[i]
                if b > threshold:
                    expiry[i] = max(e, b + travel)
                elif e <= limit:
                    exact.append(i)
        contacts, fell = [], False
        if exact:
            self._c.place_store(r_cg_a_ft, a_to_s)
            for i in exact:
                d = self._c.part_distance(i)
                self._queries += 1
                expiry[i] = d + travel
                if d <= 0.0:
                    contacts.append(i)
                fell = self._counts(i, d) or fell
        threshold = max(self._min_distance_ft, 0.0)
        counted = [e for e, s in zip(expiry, skipped) if not s]
        self._slack = min(counted) - travel - threshold if counted else math.inf
        return contacts, fell

    def measure(self, i: int, r_cg_a_ft, a_to_s) -> tuple[float, bool]:
        """The exact signed distance to part i at a pose between the steps (the own pylon at the
        cut-off instant); it counts toward the minimum like a look's. Returns (distance in ft,
        whether it is the new minimum)."""
        self._c.place_store(r_cg_a_ft, a_to_s)
        d = self._c.part_distance(i)
        return d, self._counts(i, d)

    def _counts(self, i: int, d: float) -> bool:
        if not d >= self._part_min_ft.get(i, math.inf):
            self._part_min_ft[i] = d
        if d < self._min_distance_ft:
            self._min_distance_ft = d
            self._min_part = first_nearest(self._part_min_ft, d)
            return True
        if i < self._min_part and d <= self._min_distance_ft + TIE_FT:
            self._min_part = i
        return False

    def skip_part(self, i: int) -> None:
        """Part i does not count (not queried, not in the minimum) until ``count_part``."""
        self._skipped[i] = True

    def count_part(self, i: int) -> None:
        """Part i counts from now on: it is queried at the next look, and that is the next step."""
        self._skipped[i] = False
        self._expiry[i] = -math.inf
        self._slack = -math.inf

    def skip_rule(self) -> tuple[float, float, float, float]:
        """``moved``'s rule as numbers: (MARGIN, R in ft, travel since the last look in ft,
        slack in ft). A step needs no look while travel + MARGIN dt (|v_rel| + |w_rel| R) stays
        below the slack; that sum is the travel the next step starts from. Steps flown by this
        rule report the travel they leave with ``skipped``."""
        return self.MARGIN, self._radius_ft, self._unchecked_ft, self._slack

    def far_look_state(self) -> tuple:
        """What the compiled steps need to look where the sphere bounds settle every part whose
        bound has run out (``check`` with no exact query due, storesep/release/_kernel.c
        far_look): (the expiry list, changed in place; the skipped flags; the packed part boxes,
        their number and the store's radius, ``Clearance.packed_bounds``; the threshold
        max(minimum, 0) in ft; the cumulative travel at the last look in ft). Steps flown so
        report back with ``far_looked``."""
        return (self._expiry, self._skipped, *self._c.packed_bounds, max(self._min_distance_ft, 0.0),
                self._travel_ft)

    def far_looked(self, travel_ft: float, travel_total_ft: float, slack_ft: float) -> None:
        """Steps flown with ``far_look_state`` (some of which may have looked, none of which
        queried FCL) left the travel since the last look at ``travel_ft``, the cumulative travel
        at the last look at ``travel_total_ft`` and the slack at ``slack_ft`` (ft)."""
        if not travel_total_ft >= self._travel_ft:
            raise ValueError(f"cumulative travel cannot shrink: {travel_total_ft} < {self._travel_ft}")
        self._travel_ft, self._unchecked_ft, self._slack = travel_total_ft, travel_ft, slack_ft

    def skipped(self, travel_ft: float) -> None:
        """Steps flown by ``skip_rule``, none of which needed a look, left the travel since the
        last look at ``travel_ft`` (ft)."""
        if not travel_ft >= self._unchecked_ft:
            raise ValueError(f"travel since the last look cannot shrink: {travel_ft} < {self._unchecked_ft}")
        self._unchecked_ft = travel_ft
