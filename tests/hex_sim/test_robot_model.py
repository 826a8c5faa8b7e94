import math
import xml.etree.ElementTree as ET

import numpy as np
import pybullet as pb
import pytest

from hex_sim.course import load_course
from hex_common.robot_model import JOINT_NAMES, LEG_NAMES, PhantomXModel, ServoSpec, foot_position
from hex_common.urdf import box_inertia, urdf
from hex_sim.pybullet_world import PyBulletWorld


@pytest.fixture(scope="module")
def robot_xml():
    return ET.fromstring(urdf())


def test_total_mass_is_the_papers_2_5_kg_with_eighteen_ax12a(robot_xml):
    masses = [float(m.get("value")) for m in robot_xml.iter("mass")]
    assert sum(masses) == pytest.approx(2.5, abs=1e-6)
    model = PhantomXModel()
    assert model.thorax_mass > 6 * ServoSpec().mass  # the thorax carries the six coxa servos


def test_total_mass_as_pybullet_loads_it():
    with PyBulletWorld() as world:
        world.reset(load_course("flat"), 0)
        c, r = world.client, world.robot
        total = sum(pb.getDynamicsInfo(r, i, physicsClientId=c)[0] for i in range(-1, pb.getNumJoints(r, physicsClientId=c)))
    assert total == pytest.approx(2.5, abs=1e-6)


def test_eighteen_revolute_joints_with_phantomx_names_and_servo_limits(robot_xml):
    joints = [j for j in robot_xml.iter("joint") if j.get("type") == "revolute"]
    assert [j.get("name") for j in joints] == list(JOINT_NAMES)
    assert len(joints) == 18
    servo = ServoSpec()
    for j in joints:
        limit = j.find("limit")
        lower, upper = float(limit.get("lower")), float(limit.get("upper"))
        assert -servo.range_half <= lower < 0 < upper <= servo.range_half
        assert float(limit.get("effort")) == pytest.approx(1.5)
        assert float(limit.get("velocity")) == pytest.approx(59 * 2 * math.pi / 60, rel=1e-4)
        kind = {"j_c1_": "coxa", "j_thigh_": "femur", "j_tibia_": "tibia"}[j.get("name").rsplit("_", 1)[0] + "_"]
        expected = {"coxa": (-81, 81), "femur": (-105, 99), "tibia": (-55, 114)}[kind]  # NUKE's servo limits
        assert (math.degrees(lower), math.degrees(upper)) == pytest.approx(expected)


def test_inertias_come_from_the_shapes_not_the_public_model(robot_xml):
    for link in robot_xml.iter("link"):
        inertial = link.find("inertial")
        mass = float(inertial.find("mass").get("value"))
        boxes = [(np.array(c.find("geometry/box").get("size").split(), float),
                  np.array(c.find("origin").get("xyz").split(), float))
                 for c in link.findall("collision") if c.find("geometry/box") is not None]
        if not boxes:
            continue
        if link.get("name") == "base_link":
            boxes = boxes[:1]  # the thorax box; the thin body plates add no mass of their own
        low = np.min([o - s / 2 for s, o in boxes], axis=0)
        high = np.max([o + s / 2 for s, o in boxes], axis=0)
        size = tuple(high - low)  # the envelope of the link's collision boxes
        i = inertial.find("inertia")
        assert (float(i.get("ixx")), float(i.get("iyy")), float(i.get("izz"))) == pytest.approx(box_inertia(mass, size), rel=1e-4)


def test_mount_layout_matches_the_public_description_model():
    model = PhantomXModel()
    lf, lm, rr = model.mount("lf"), model.mount("lm"), model.mount("rr")
    assert (lf.x, lf.y, math.degrees(lf.yaw)) == pytest.approx((0.1248, 0.0616, 45))
    assert (lm.x, lm.y, math.degrees(lm.yaw)) == pytest.approx((0.0, 0.1034, 90))
    assert (rr.x, rr.y, math.degrees(rr.yaw)) == pytest.approx((-0.1248, -0.0616, -135))


@pytest.mark.parametrize("leg", LEG_NAMES)
def test_forward_kinematics_agrees_with_pybullet_and_signs_are_the_documented_ones(leg):
    """coxa + moves the foot forward, femur + lifts it, tibia + moves it outwards, on every leg."""
    model = PhantomXModel()
    angles = {"coxa": 0.3, "femur": 0.4, "tibia": -0.2}
    with PyBulletWorld() as world:
        world.reset(load_course("flat"), 0)
        c, r = world.client, world.robot
        by_name = {pb.getJointInfo(r, i, physicsClientId=c)[1].decode(): i for i in range(pb.getNumJoints(r, physicsClientId=c))}
        pb.resetBasePositionAndOrientation(r, [0, 0, 1], [0, 0, 0, 1], physicsClientId=c)
        for kind, prefix in (("coxa", "j_c1_"), ("femur", "j_thigh_"), ("tibia", "j_tibia_")):
            pb.resetJointState(r, by_name[prefix + leg], angles[kind], physicsClientId=c)
        foot = np.array(pb.getLinkState(r, by_name[f"j_foot_{leg}"], computeForwardKinematics=True, physicsClientId=c)[4]) - [0, 0, 1]
    expected = foot_position(model, leg, angles["coxa"], angles["femur"], angles["tibia"])
    assert foot == pytest.approx(expected, abs=1e-6)
    base = np.array(foot_position(model, leg, 0, 0.4, -0.2))
    assert foot_position(model, leg, 0.1, 0.4, -0.2)[0] > base[0]  # coxa + -> forward
    assert foot_position(model, leg, 0, 0.5, -0.2)[2] > base[2]  # femur + -> up
    outward = lambda p: math.hypot(p[0] - model.mount(leg).x, p[1] - model.mount(leg).y)  # noqa: E731
    assert outward(foot_position(model, leg, 0, 0.4, -0.1)) > outward(base)  # tibia + -> out
