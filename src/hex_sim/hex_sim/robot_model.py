"""The PhantomX Mark II hexapod, generated from named dimensions.

Frames follow REP-103: x forward, y left, z up, at the thorax centre.
Joint sign conventions are the same for all six legs, so a gait can be
written once per leg and mirrored:

  coxa  (j_c1_*)    + swings the foot forward (towards +x)
  femur (j_thigh_*) + lifts the knee (rotates the femur upwards)
  tibia (j_tibia_*) + swings the foot outwards (unfolds the leg)

At all-zero angles the coxa and femur point straight out from the mount and
the tibia hangs straight down, perpendicular to the femur.
Dimensions and masses come from ../shared/PAPER.md (the public PhantomX
description model, community link lengths and the AX-12A datasheet);
inertias are computed from the collision shapes, never copied.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from xml.sax.saxutils import quoteattr

LEG_NAMES = ("lf", "lm", "lr", "rf", "rm", "rr")
JOINT_KINDS = ("coxa", "femur", "tibia")
_URDF_JOINT_PREFIX = {"coxa": "j_c1_", "femur": "j_thigh_", "tibia": "j_tibia_"}


def joint_name(kind: str, leg: str) -> str:
    return _URDF_JOINT_PREFIX[kind] + leg


JOINT_NAMES: tuple[str, ...] = tuple(
    joint_name(kind, leg) for leg in LEG_NAMES for kind in JOINT_KINDS
)
"""All 18 actuated joints, leg by leg: coxa, femur, tibia of lf, lm, ... rr."""


@dataclass(frozen=True)
class ServoSpec:
    """Dynamixel AX-12A at 12 V (ROBOTIS datasheet)."""

    mass: float = 0.0546  # [kg]
    stall_torque: float = 1.5  # [N*m]
    no_load_speed: float = 59.0 * 2.0 * math.pi / 60.0  # [rad/s] 59 rpm
    range_half: float = math.radians(150.0)  # [rad] 0-300 deg about centre
    resolution: float = math.radians(0.29)  # [rad]
    size: tuple[float, float, float] = (0.032, 0.050, 0.040)  # [m] body box


@dataclass(frozen=True)
class LegMount:
    name: str
    x: float  # [m] coxa axis position in base_link
    y: float  # [m]
    yaw: float  # [rad] direction the leg points at zero coxa angle

    @property
    def side(self) -> int:
        """+1 for left legs, -1 for right legs."""
        return 1 if self.y > 0 else -1


def _default_mounts() -> tuple[LegMount, ...]:
    front_x, front_y, middle_y = 0.1248, 0.0616, 0.1034
    q = math.pi / 4
    return (
        LegMount("lf", front_x, front_y, q),
        LegMount("lm", 0.0, middle_y, 2 * q),
        LegMount("lr", -front_x, front_y, 3 * q),
        LegMount("rf", front_x, -front_y, -q),
        LegMount("rm", 0.0, -middle_y, -2 * q),
        LegMount("rr", -front_x, -front_y, -3 * q),
    )


@dataclass(frozen=True)
class JointLimits:
    """Reachable range of each joint kind.

    The coxa is limited to reaching directly forward and directly rearward
    (PAPER.md). Femur and tibia stop short of the AX-12A's +-150 deg where
    the brackets would hit the coxa bracket or fold the tibia into the femur.
    """

    coxa: tuple[float, float] = (-math.pi / 2, math.pi / 2)  # [rad]
    femur: tuple[float, float] = (-1.75, 1.75)  # [rad] ~ +-100 deg
    tibia: tuple[float, float] = (-1.92, 1.92)  # [rad] ~ +-110 deg

    def of(self, kind: str) -> tuple[float, float]:
        return getattr(self, kind)


@dataclass(frozen=True)
class PhantomXModel:
    """Every dimension and mass of the simulated robot, with units."""

    total_mass: float = 2.5  # [kg] with battery and CPU (PAPER.md)
    thorax_size: tuple[float, float, float] = (0.20, 0.09, 0.05)  # [m] x, y, z
    plate_thickness: float = 0.004  # [m] body plates that carry the coxa servos
    coxa_length: float = 0.052  # [m] coxa axis to femur axis
    femur_length: float = 0.066  # [m] femur axis to tibia axis
    tibia_length: float = 0.133  # [m] tibia axis to foot tip
    link_width: float = 0.030  # [m] bracket cross-section
    foot_radius: float = 0.010  # [m] rubber foot tip
    coxa_bracket_mass: float = 0.010  # [kg] without its servo
    femur_bracket_mass: float = 0.015  # [kg] without its servo
    tibia_mass: float = 0.030  # [kg] tibia bracket and tube
    foot_mass: float = 0.005  # [kg]
    foot_friction: float = 0.9  # [-] lateral, rubber on wood or plastic
    mounts: tuple[LegMount, ...] = field(default_factory=_default_mounts)
    limits: JointLimits = field(default_factory=JointLimits)
    servo: ServoSpec = field(default_factory=ServoSpec)

    @property
    def coxa_link_mass(self) -> float:
        """The coxa link carries the femur servo."""
        return self.coxa_bracket_mass + self.servo.mass

    @property
    def femur_link_mass(self) -> float:
        """The femur link carries the tibia servo."""
        return self.femur_bracket_mass + self.servo.mass

    @property
    def leg_mass(self) -> float:
        return self.coxa_link_mass + self.femur_link_mass + self.tibia_mass + self.foot_mass

    @property
    def thorax_mass(self) -> float:
        """Everything that is not a leg: frame, battery, CPU and the 6 coxa servos."""
        mass = self.total_mass - len(self.mounts) * self.leg_mass
        if mass <= 6 * self.servo.mass:
            raise ValueError(
                f"total_mass {self.total_mass} kg leaves {mass:.3f} kg for the thorax, "
                "less than its six coxa servos: raise total_mass or lower the leg masses"
            )
        return mass

    def mount(self, leg: str) -> LegMount:
        for m in self.mounts:
            if m.name == leg:
                return m
        raise KeyError(f"unknown leg {leg!r}; legs are {LEG_NAMES}")

    def joint_limits(self) -> dict[str, tuple[float, float]]:
        return {joint_name(k, leg): self.limits.of(k) for leg in LEG_NAMES for k in JOINT_KINDS}


def box_inertia(mass: float, size: tuple[float, float, float]) -> tuple[float, float, float]:
    x, y, z = size
    return (mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12, mass * (x * x + y * y) / 12)


def sphere_inertia(mass: float, radius: float) -> tuple[float, float, float]:
    i = 0.4 * mass * radius * radius
    return (i, i, i)


def _xyz(v) -> str:
    return " ".join(f"{c:.9g}" for c in v)


def _inertial(mass: float, inertia, xyz=(0.0, 0.0, 0.0)) -> str:
    ixx, iyy, izz = inertia
    return (
        f'<inertial><origin xyz="{_xyz(xyz)}" rpy="0 0 0"/><mass value="{mass:.9g}"/>'
        f'<inertia ixx="{ixx:.9g}" ixy="0" ixz="0" iyy="{iyy:.9g}" iyz="0" izz="{izz:.9g}"/>'
        "</inertial>"
    )


def _box(size, xyz, material: str) -> str:
    geometry = f'<geometry><box size="{_xyz(size)}"/></geometry>'
    origin = f'<origin xyz="{_xyz(xyz)}" rpy="0 0 0"/>'
    return (
        f'<visual>{origin}{geometry}<material name="{material}"/></visual>'
        f"<collision>{origin}{geometry}</collision>"
    )


def _link(name: str, body: str) -> str:
    return f"<link name={quoteattr(name)}>{body}</link>"


def _joint(name, kind, parent, child, xyz, rpy=(0, 0, 0), axis=None, limits=None, servo=None):
    text = [f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>',
            f'<origin xyz="{_xyz(xyz)}" rpy="{_xyz(rpy)}"/>']
    if axis is not None:
        text.append(f'<axis xyz="{_xyz(axis)}"/>')
    if limits is not None:
        text.append(
            f'<limit lower="{limits[0]:.9g}" upper="{limits[1]:.9g}" '
            f'effort="{servo.stall_torque:.9g}" velocity="{servo.no_load_speed:.9g}"/>'
        )
    text.append("</joint>")
    return "".join(text)


def _thorax(model: PhantomXModel) -> str:
    """Thorax box plus the two body plates spanning the six coxa mounts."""
    front = max(m.x for m in model.mounts)
    side_fr = max(abs(m.y) for m in model.mounts if m.x != 0)
    side_mid = max(abs(m.y) for m in model.mounts)
    t = model.plate_thickness
    z_plate = -model.thorax_size[2] / 2 + t / 2
    mass = model.thorax_mass
    return _link(
        "base_link",
        _inertial(mass, box_inertia(mass, model.thorax_size))
        + _box(model.thorax_size, (0, 0, 0), "thorax")
        + _box((2 * front, 2 * side_fr, t), (0, 0, z_plate), "plate")
        + _box((2 * side_fr, 2 * side_mid, t), (0, 0, z_plate), "plate"),
    )


def _leg(model: PhantomXModel, mount: LegMount) -> list[str]:
    w, leg = model.link_width, mount.name
    lc, lf, lt, r = model.coxa_length, model.femur_length, model.tibia_length, model.foot_radius
    coxa_size, femur_size = (lc, w, w), (lf, w, w)
    tibia_size = (w * 0.6, w * 0.6, lt - r)
    servo, limits = model.servo, model.limits
    femur_axis = (0, -1, 0)  # positive lifts: +x rotates towards +z
    return [
        _joint(joint_name("coxa", leg), "revolute", "base_link", f"c1_{leg}",
               (mount.x, mount.y, 0), (0, 0, mount.yaw), (0, 0, -mount.side), limits.coxa, servo),
        _link(f"c1_{leg}", _inertial(model.coxa_link_mass, box_inertia(model.coxa_link_mass, coxa_size),
                                     (lc / 2, 0, 0)) + _box(coxa_size, (lc / 2, 0, 0), "servo")),
        _joint(joint_name("femur", leg), "revolute", f"c1_{leg}", f"thigh_{leg}",
               (lc, 0, 0), axis=femur_axis, limits=limits.femur, servo=servo),
        _link(f"thigh_{leg}", _inertial(model.femur_link_mass, box_inertia(model.femur_link_mass, femur_size),
                                        (lf / 2, 0, 0)) + _box(femur_size, (lf / 2, 0, 0), "servo")),
        _joint(joint_name("tibia", leg), "revolute", f"thigh_{leg}", f"tibia_{leg}",
               (lf, 0, 0), axis=femur_axis, limits=limits.tibia, servo=servo),
        _link(f"tibia_{leg}", _inertial(model.tibia_mass, box_inertia(model.tibia_mass, tibia_size),
                                        (0, 0, -(lt - r) / 2)) + _box(tibia_size, (0, 0, -(lt - r) / 2), "tibia")),
        _joint(f"j_foot_{leg}", "fixed", f"tibia_{leg}", f"foot_{leg}", (0, 0, -(lt - r))),
        _link(f"foot_{leg}", _inertial(model.foot_mass, sphere_inertia(model.foot_mass, r))
              + f'<visual><geometry><sphere radius="{r:.9g}"/></geometry><material name="foot"/></visual>'
              + f'<collision><geometry><sphere radius="{r:.9g}"/></geometry></collision>'
              + f'<contact><lateral_friction value="{model.foot_friction:.9g}"/></contact>'),
    ]


_MATERIALS = {
    "thorax": "0.15 0.15 0.18 1",
    "plate": "0.25 0.25 0.3 1",
    "servo": "0.1 0.1 0.1 1",
    "tibia": "0.75 0.1 0.1 1",
    "foot": "0.05 0.05 0.05 1",
}


def urdf(model: PhantomXModel | None = None) -> str:
    """The robot as a URDF document (ROS names, SI units, primitive shapes)."""
    model = model or PhantomXModel()
    parts = ['<?xml version="1.0"?>', '<robot name="phantomx">']
    parts += [f'<material name="{n}"><color rgba="{c}"/></material>' for n, c in _MATERIALS.items()]
    parts.append(_thorax(model))
    for mount in model.mounts:
        parts += _leg(model, mount)
    parts.append("</robot>")
    return "\n".join(parts) + "\n"


def foot_position(model: PhantomXModel, leg: str, coxa: float, femur: float, tibia: float):
    """Forward kinematics of one foot sphere's centre (the foot_* frame) in base_link [m]."""
    m = model.mount(leg)
    yaw = m.yaw - m.side * coxa
    shank = model.tibia_length - model.foot_radius
    reach = model.coxa_length + model.femur_length * math.cos(femur) + shank * math.sin(femur + tibia)
    z = model.femur_length * math.sin(femur) - shank * math.cos(femur + tibia)
    return (m.x + reach * math.cos(yaw), m.y + reach * math.sin(yaw), z)
