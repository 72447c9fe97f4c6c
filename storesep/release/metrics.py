"""What a release produced, typed: its verdict, its metrics (units in the field names, read from
them by storesep.io.column_units as every column's unit is; each field's meaning in its metadata)
and a case's outcome, the results tables' columns after the case's inputs. The results columns
(results.csv's, and the outcome columns of a Monte Carlo's runs.csv) and docs/outputs.md's tables
of them (tools/outputs_doc.py) are read from these types; the criteria
(storesep/release/criteria.py) read their fields.

Pure data: no JSBSim, FCL or matplotlib (tests/unit/test_core_imports.py)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from enum import StrEnum

from storesep.io.column_units import unit
from storesep.trimming.status import TrimStatus

__all__ = ["METRIC_COLUMNS", "OUTCOME_COLUMNS", "RUN_OUTCOME_COLUMNS", "CaseResult", "Outcome", "ReleaseMetrics",
           "TrimStatus", "Verdict", "meaning"]


class Verdict(StrEnum):
    """A case's verdict. Only SAFE is a clearance."""

    SAFE = "safe"                  # every criterion met
    UNSAFE = "unsafe"              # a criterion failed (the reason names the first, and when)
    INCONCLUSIVE = "inconclusive"  # none failed, but not separated within the run or on a far-field database
    FAILED = "failed"              # not flown: bad input, a trim that failed, a worker that died


def _column(meaning: str, results: bool = True, runs: int | None = None, default=dataclasses.MISSING):
    """A field with its meaning (its unit is its name's: storesep.io.column_units); ``results``:
    a column of results.csv (else only in summary.json's metrics); ``runs``: its place among the
    outcome columns of the Monte Carlo's runs.csv (None: not one of them)."""
    return field(default=default, metadata={"meaning": meaning, "results": results, "runs": runs})


@dataclass(frozen=True)
class ReleaseMetrics:
    """A flown release's figures of merit, in results.csv's order (the fields that are not its
    columns last). None where a value does not apply (no contact, never separated, the stroke not
    over, no release compensation). Built once, after the flight (storesep.release.coupler)."""

    # the flight: closest approach, contact, stroke, separation, the store's rates, the grid's zones
    min_miss_distance_ft: float = _column("smallest signed distance store to aircraft over the run "
                                          "(negative: overlap)", runs=4)
    min_miss_part: str = _column("the aircraft part nearest then", runs=5)
    min_miss_time_s: float | None = _column("when", runs=6)
    first_contact_time_s: float | None = _column("first contact (distance <= 0), blank if none", runs=7)
    first_contact_part: str = _column("the part touched", runs=8)
    separation_time_s: float | None = _column("when the store CG reached the separation distance from "
                                              "carriage, blank if never", runs=9)
    end_of_stroke_time_s: float | None = _column("when the ejectors' stroke ended", runs=10)
    eos_cg_velocity_fps: float | None = _column("store CG speed relative to the carriage point at the end "
                                                "of stroke", runs=11)
    eos_pitch_rate_rad_s: float | None = _column("store pitch rate relative to the aircraft at the end of "
                                                 "stroke", runs=12)
    max_abs_p_store_rad_s: float = _column("largest store roll rate", runs=13)
    max_abs_q_store_rad_s: float = _column("largest store pitch rate", runs=14)
    max_abs_r_store_rad_s: float = _column("largest store yaw rate", runs=15)
    time_outside_grid_s: float = _column("time outside the grid database's box", runs=17)
    time_in_grid_s: float = _column("time the store CG spent inside the grid database's x, y, z box (full "
                                    "interference increment)", runs=18)
    time_in_fade_s: float = _column("time outside the box while the increment fades out (grid.toml [fade]: "
                                    "its law, until the fade is 0)", runs=19)
    time_free_s: float = _column("time beyond the fade: the isolated store alone", runs=20)
    max_distance_from_carriage_ft: float = _column("largest store CG distance from carriage", runs=16)
    # the aircraft's trim
    trim_alpha_deg: float | None = _column("trimmed angle of attack")
    trim_theta_deg: float | None = _column("trimmed pitch angle")
    trim_phi_deg: float | None = _column("trimmed bank angle")
    trim_elevator_deg: float | None = _column("trimmed elevator")
    trim_aileron_deg: float | None = _column("trimmed aileron")
    trim_rudder_deg: float | None = _column("trimmed rudder")
    trim_throttle: float | None = _column("trimmed throttle (0-1)")
    trim_nz: float | None = _column("trimmed load factor")
    # the aircraft's response to the release (two-way coupling), first second
    ac_max_abs_delta_nz_1s_g: float = _column("largest abs(Nz - Nz_trim) of the aircraft in the first second, "
                                              "stroke included (Nz_trim: body-axis Nz at the trim, the FCS's "
                                              "command; trim_nz is normal to the flight path)")
    ac_nz_jump_release_g: float = _column("Nz - Nz_trim at the release instant, before any surface moves: "
                                          "store's mass gone at the same lift plus the ejectors' reaction "
                                          "(physics, not the FCS)")
    ac_nz_jump_mass_loss_g: float = _column("the mass-loss part of that jump, Nz_trim W_store / W_after: what "
                                            "stays once the ejectors stop, until the FCS takes it out (0 if "
                                            "the aircraft keeps the store's mass)")
    ac_max_abs_delta_nz_after_stroke_1s_g: float | None = _column("largest abs(Nz - Nz_trim) in the second "
                                                                  "from two steps after the stroke's end (the "
                                                                  "FCS's regulation of the mass-loss jump)")
    ac_max_abs_roll_rate_1s_rad_s: float = _column("largest aircraft roll rate in the first second")
    ac_max_abs_bank_change_1s_deg: float = _column("largest abs(phi - phi_release) of the aircraft in the "
                                                   "first second (the excursion)")
    ac_max_abs_bank_change_time_s: float = _column("time of that largest bank change, from the release")
    ac_bank_change_at_1s_deg: float = _column("aircraft bank at the end of the first second minus at "
                                              "release (signed; small after a roll and back)")
    # before the release, while the release compensation runs (release/compensation.py)
    ac_lead_max_abs_roll_rate_rad_s: float | None = _column("with release compensation: largest aircraft "
                                                            "roll rate before the release, from the "
                                                            "compensation's start (empty without it)")
    ac_lead_max_abs_bank_change_deg: float | None = _column("with release compensation: largest abs(phi - "
                                                            "phi_trim) before the release (empty without "
                                                            "it)")
    ac_lead_max_abs_delta_nz_g: float | None = _column("with release compensation: largest abs(Nz - Nz_trim) "
                                                       "before the release (empty without it)")
    # what tells cases apart (release/criteria.py): the miss distances without the stroke's
    # own-pylon gap, the attitude and rates within the criteria window, the margins. A Monte
    # Carlo's runs.csv keeps the nearest approach once the stroke is over to any part but the own
    # pylon, which its sensitivity ranks (the overall minimum is the stroke's own-pylon gap, set by
    # its length), and the least miss margin.
    min_miss_excl_own_pylon_ft: float = _column("least distance to any part but the own pylon")
    min_miss_excl_own_pylon_part: str = _column("that part")
    min_miss_excl_own_pylon_time_s: float | None = _column("when")
    min_miss_excl_own_pylon_after_stroke_ft: float | None = _column("least distance to any part but the own "
                                                                    "pylon once the stroke is over (blank: "
                                                                    "the stroke did not end)", runs=22)
    min_miss_own_pylon_after_stroke_ft: float | None = _column("least distance to the own pylon once the "
                                                               "stroke is over")
    max_abs_theta_rel_deg: float = _column("largest |theta_rel| within the window")
    max_abs_psi_rel_deg: float = _column("largest |psi_rel| within the window")
    max_abs_phi_rel_deg: float = _column("largest |phi_rel| within the window")
    max_abs_p_rel_rad_s: float = _column("largest |p_rel| within the window")
    max_abs_q_rel_rad_s: float = _column("largest |q_rel| within the window")
    max_abs_r_rel_rad_s: float = _column("largest |r_rel| within the window")
    attitude_failure_time_s: float | None = _column("first time an attitude or rate limit was exceeded within "
                                                    "the window (blank: never)")
    margin_contact_ft: float = _column("contact margin: the minimum miss distance with the factors applied "
                                       "(> 0: met)")
    margin_theta_rel_deg: float = _column("limit less max |theta_rel|")
    margin_psi_rel_deg: float = _column("limit less max |psi_rel|")
    margin_p_rel_rad_s: float = _column("limit less max |p_rel|")
    margin_q_rel_rad_s: float = _column("limit less max |q_rel|")
    margin_r_rel_rad_s: float = _column("limit less max |r_rel|")
    margin_separation_ft: float = _column("largest distance from carriage reached less the separation "
                                          "distance (> 0: separated)")
    margin_miss_ft: float | None = _column("least distance less min_miss_margin_ft over the parts held to "
                                           "it, from the stroke's end (> 0: met; blank: none)", runs=23)
    margin_miss_part: str = _column("the part of that least margin")
    margin_miss_time_s: float | None = _column("when the store was closest to it")
    miss_return_ft: float = _column("the most the store came back toward a part it was within the margin of "
                                    "at the stroke's end (0: never; < 0: failed)")
    miss_return_part: str = _column("that part")
    # summary.json's alone (storesep.studies.montecarlo's runs.csv takes some)
    launcher_clearance_ft: float | None = _column("a rail launch's least distance from the store to its launcher "
                                                  "(the station's pylon part) from the forward shoe's release on, "
                                                  "tip-off and free flight (blank: an ejector release)",
                                                  results=False)
    launcher_clearance_time_s: float | None = _column("when (since the launch)", results=False)
    margin_launcher_ft: float | None = _column("launcher clearance: that distance less min_launcher_clearance_ft "
                                               "(release/criteria.py; > 0: met, blank: an ejector release)",
                                               results=False)
    min_miss_wing_after_stroke_ft: float | None = _column("a rail launch's least distance to the wing's parts after "
                                                          "its last shoe's release (blank: an ejector release)",
                                                          results=False)
    min_miss_horizontal_tail_after_stroke_ft: float | None = _column("the same to the horizontal tail's parts",
                                                                     results=False)
    tipoff_min_miss_ft: float | None = _column("a rail launch's least distance to any part but its launcher "
                                               "over tip-off (<= 0: contact, unsafe; blank: an ejector release)",
                                               results=False)
    tipoff_min_miss_part: str = _column("that part (blank: an ejector release)", results=False)
    tipoff_min_miss_time_s: float | None = _column("when (since the launch)", results=False)
    final_theta_rel_deg: float = _column("the store's pitch relative to the aircraft at the "
                                         "run's end", results=False)
    final_psi_rel_deg: float = _column("the store's yaw relative to the aircraft at the "
                                       "run's end", results=False)
    attitude_failure: str = _column("the attitude or rate limit exceeded first within the "
                                    "window, with its value (blank: none)", results=False)
    clearance_queries: int = _column("FCL distance queries the clearance monitor made", results=False)
    contact: int = _column("1 if the store touched the aircraft, else 0", results=False, runs=3)
    store_mass_slug: float = _column("the store's mass as flown", results=False, runs=21)
    far_field_grid: int = _column("1 if the store flew a far-field database (the isolated store's loads, "
                                  "no aircraft flow field: the verdict is then at best inconclusive), else 0",
                                  results=False, default=0)

    def as_dict(self) -> dict:
        """Field name -> value, every field (summary.json's ``metrics``)."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}


@dataclass(frozen=True)
class Outcome:
    """What a case produced, flown or not: results.csv's columns after the case's inputs.
    ``metrics`` None: not flown (bad input, a failed trim, a lost worker), its columns blank."""

    trim_status: TrimStatus | None = _column("trimmed, instantaneous (steady except u-dot) or failed (why: reason)",
                                             runs=2)
    verdict: Verdict = _column("safe, unsafe, inconclusive (no criterion failed, but not separated within the run, "
                               "or flown on a far-field database) or failed", runs=0)
    reason: str = _column("why unsafe, inconclusive or failed (the criterion that failed first), blank if safe",
                          runs=1)
    metrics: ReleaseMetrics | None = None

    @classmethod
    def failed(cls, reason: str, trim_status: TrimStatus | None = None) -> "Outcome":
        """A case that was not flown, and why."""
        return cls(trim_status, Verdict.FAILED, reason)

    def value(self, column: str):
        """The value of ``column`` (an Outcome field or any ReleaseMetrics field), None where the
        case has none."""
        if column in _OWN:
            return getattr(self, column)
        if column not in _METRIC_FIELDS:
            raise KeyError(column)
        return None if self.metrics is None else getattr(self.metrics, column)

    def row(self, columns=None) -> dict:
        """Column -> value, unformatted, of ``columns`` (default OUTCOME_COLUMNS)."""
        return {c: self.value(c) for c in (OUTCOME_COLUMNS if columns is None else columns)}


@dataclass(frozen=True)
class CaseResult:
    """One case of a study as its worker returns it: its ``inputs`` (column -> value), its
    ``outcome``, and ``fingerprint``, what its row was computed from (the resume key; "": fly it
    again; None: the study's own, set by the study)."""

    inputs: dict
    outcome: Outcome
    fingerprint: str | None = None

    def row(self, fingerprint_column: str, columns=None) -> dict:
        """The row, unformatted: the inputs, the outcome's ``columns`` (default OUTCOME_COLUMNS)
        and the fingerprint under ``fingerprint_column``."""
        return {**self.inputs, **self.outcome.row(columns), fingerprint_column: self.fingerprint}


_OWN = tuple(f.name for f in dataclasses.fields(Outcome) if f.name != "metrics")
_METRIC_FIELDS = {f.name: f for f in dataclasses.fields(ReleaseMetrics)}
# The results.csv columns a release's metrics fill, and all that follow a case's inputs there.
METRIC_COLUMNS = tuple(n for n, f in _METRIC_FIELDS.items() if f.metadata["results"])
OUTCOME_COLUMNS = _OWN + METRIC_COLUMNS


_DESCRIBED = {f.name: f for f in dataclasses.fields(Outcome) if f.name != "metrics"} | _METRIC_FIELDS


# The Monte Carlo's runs.csv columns of a run's outcome (storesep.studies.montecarlo), in their
# order there: the fields with a place in it.
RUN_OUTCOME_COLUMNS = tuple(sorted((n for n, f in _DESCRIBED.items() if f.metadata["runs"] is not None),
                                   key=lambda n: _DESCRIBED[n].metadata["runs"]))


def meaning(column: str) -> tuple[str, str]:
    """(unit, meaning) of an Outcome or ReleaseMetrics field, the unit its name's
    (storesep.io.column_units.unit, the one rule of every column's); KeyError for any other name."""
    return unit(column), _DESCRIBED[column].metadata["meaning"]
