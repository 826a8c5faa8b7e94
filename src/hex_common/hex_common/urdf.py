"""The PhantomX as a URDF document, generated from the named dimensions of robot_model (no meshes).

Inertias are computed from the collision shapes (boxes and the foot spheres), never copied.
The sim loads this document and publishes it on `robot_description`; `hex-sim --export-urdf`
writes it out.
"""
from __future__ import annotations

from xml.sax.saxutils import quoteattr

from .robot_model import LegMount, PhantomXModel, joint_name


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
    leg = model.mount(mount.name).name
    lc, lf, lt, r = model.coxa_length, model.femur_length, model.tibia_length, model.foot_radius
    coxa_size, femur_size = model.femur_servo_box, model.femur_box
    coxa_at = (lc + model.servo_horn_offset - coxa_size[0] / 2, 0, 0)
    femur_at = (lf + model.servo_horn_offset - femur_size[0] / 2, 0, 0)
    shank = lt - r  # knee axis to the foot sphere's centre
    upper = (model.tibia_upper[0], model.tibia_upper[1], model.tibia_upper[2] * shank)
    tip = (model.tibia_tip[0], model.tibia_tip[1], shank - r - upper[2])  # the rubber cap covers the last r
    servo, limits = model.servo, model.limits
    femur_axis = (0, -1, 0)  # positive lifts: +x rotates towards +z
    return [
        _joint(joint_name("coxa", leg), "revolute", "base_link", f"c1_{leg}",
               (mount.x, mount.y, 0), (0, 0, mount.yaw), (0, 0, -mount.side), limits.coxa, servo),
        _link(f"c1_{leg}", _inertial(model.coxa_link_mass, box_inertia(model.coxa_link_mass, coxa_size), coxa_at)
              + _box(coxa_size, coxa_at, "servo")),
        _joint(joint_name("femur", leg), "revolute", f"c1_{leg}", f"thigh_{leg}",
               (lc, 0, 0), axis=femur_axis, limits=limits.femur, servo=servo),
        _link(f"thigh_{leg}", _inertial(model.femur_link_mass, box_inertia(model.femur_link_mass, femur_size),
                                        femur_at) + _box(femur_size, femur_at, "servo")),
        _joint(joint_name("tibia", leg), "revolute", f"thigh_{leg}", f"tibia_{leg}",
               (lf, 0, 0), axis=femur_axis, limits=limits.tibia, servo=servo),
        _link(f"tibia_{leg}", _inertial(model.tibia_mass,  # the inertia of the envelope of its two boxes
                                        box_inertia(model.tibia_mass, (upper[0], upper[1], upper[2] + tip[2])),
                                        (0, 0, -(upper[2] + tip[2]) / 2))
              + _box(upper, (0, 0, -upper[2] / 2), "tibia") + _box(tip, (0, 0, -upper[2] - tip[2] / 2), "tibia")),
        _joint(f"j_foot_{leg}", "fixed", f"tibia_{leg}", f"foot_{leg}", (0, 0, -shank)),
        _link(f"foot_{leg}", _inertial(model.foot_mass, sphere_inertia(model.foot_mass, r))
              + f'<visual><geometry><sphere radius="{r:.9g}"/></geometry><material name="foot"/></visual>'
              + f'<collision><geometry><sphere radius="{r:.9g}"/></geometry></collision>'),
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
