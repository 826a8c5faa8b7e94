"""Contact accounting: which parts of the robot carry it on the ground (pure numpy, no engine).

An engine reports its contacts each physics step as (robot link, other body, normal force).
`ContactLedger` sums, per control period, the normal impulse [N*s] that the ground (every
body that is not the robot) puts through each kind of link, and how long the thorax was
touching. A trial's `non_foot_load_share`, `body_contact_time` and `peak_drag_share` (the
DRAG_KINDS links' share over a trailing window, hex_listener.fitness) are built from these
per-period figures, the same way in process and through the graph.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

LINK_KINDS = ("foot", "thorax", "coxa", "femur", "tibia")
"""Kinds of robot link, in the order of every contact array here. Index 0 is the foot."""
DRAG_KINDS = tuple(LINK_KINDS.index(k) for k in ("thorax", "coxa", "femur"))
"""The LINK_KINDS a real PhantomX would drag its servo cases or body plate over the ground on: thorax, coxa
(which carries the femur's servo) and femur (the knee's). Not the tibia: its tip is the foot, and on a step
field its shin honestly strikes the steps' faces."""


@dataclass(frozen=True)
class ContactSample:
    """What the ground did to the robot over one control period."""

    impulse: np.ndarray  # [N*s] normal impulse from the ground, one per LINK_KINDS entry
    thorax_time: float  # [s] of the period with the thorax touching the ground
    self_contact_time: float = 0.0  # [s] of the period with one link of the robot touching another

    @staticmethod
    def zero() -> "ContactSample":
        return ContactSample(np.zeros(len(LINK_KINDS)), 0.0, 0.0)

    @property
    def non_foot_impulse(self) -> float:
        return float(self.impulse[1:].sum())

    @property
    def drag_impulse(self) -> float:
        """[N*s] of the period through the DRAG_KINDS links."""
        return float(sum(self.impulse[k] for k in DRAG_KINDS))


@dataclass(frozen=True)
class TickReport:
    """What the sim knows about a control tick beyond the pose: ground contacts and servo heat.

    The World puts one in every state; the sim node publishes it per tick (`sim/tick_report`);
    the fitness monitor takes it beside the pose. A real robot has none (no contact sensing).
    """

    contacts: ContactSample
    servo_temperatures: np.ndarray  # [deg C] in JOINT_NAMES order
    shutdown: str = ""  # the first servo Alarm Shutdown of the trial, described; "" while none


class ContactLedger:
    """Accumulates one control period of per-step contacts; `take()` returns and restarts it."""

    def __init__(self, link_kind: dict[int, int], dt: float):
        """`link_kind`: engine link index -> index into LINK_KINDS; `dt`: physics step [s]."""
        self._kind = dict(link_kind)
        self.kinds = self._kind  # engine link index -> LINK_KINDS index, read-only use
        self._dt = dt
        self._impulse = [0.0] * len(LINK_KINDS)  # Python floats: the same sums as float64, without numpy per contact
        self._thorax_steps = 0
        self._self_steps = 0

    def add_step(self, ground_contacts, self_contacts: bool = False) -> None:
        """`ground_contacts`: iterable of (robot link index, normal force [N], a Python float) against the ground."""
        thorax, impulse, kinds, dt = False, self._impulse, self._kind, self._dt
        for link, force in ground_contacts:
            kind = kinds[link]
            impulse[kind] += force * dt
            thorax = thorax or kind == 1
        self._thorax_steps += thorax
        self._self_steps += bool(self_contacts)

    def take(self) -> ContactSample:
        sample = ContactSample(np.array(self._impulse, dtype=float), self._thorax_steps * self._dt, self._self_steps * self._dt)
        self._impulse = [0.0] * len(LINK_KINDS)
        self._thorax_steps = self._self_steps = 0
        return sample


@dataclass
class ContactTotals:
    """A trial's contact figures, fed one ContactSample per control tick."""

    impulse: np.ndarray | None = None
    body_contact_time: float = 0.0  # [s] with the thorax touching
    body_contact_run: float = 0.0  # [s] of the current unbroken thorax contact

    def add(self, sample: ContactSample) -> None:
        self.impulse = sample.impulse.copy() if self.impulse is None else self.impulse + sample.impulse
        self.body_contact_time += sample.thorax_time
        self.body_contact_run = self.body_contact_run + sample.thorax_time if sample.thorax_time > 0 else 0.0

    @property
    def non_foot_load_share(self) -> float:
        """Share (0..1) of the trial's ground normal impulse that went through links other than feet."""
        if self.impulse is None:
            return 0.0
        total = float(self.impulse.sum())
        return float(self.impulse[1:].sum()) / total if total > 0 else 0.0

    def by_kind(self) -> dict[str, float]:
        """Share of the normal impulse per link kind (all zero before any contact)."""
        total = 0.0 if self.impulse is None else float(self.impulse.sum())
        return {k: (float(self.impulse[i]) / total if total > 0 else 0.0) for i, k in enumerate(LINK_KINDS)}
