"""What the MuJoCo engine compiles: the URDF's robot, the materials' friction, the AX-12A's limits
(the engine-neutral behaviour is in test_world_contract.py, test_stance.py, test_dynamics.py)."""
import math

import mujoco
import numpy as np
import pytest

from hex_common.contacts import LINK_KINDS
from hex_common.robot_model import JOINT_NAMES, PhantomXModel
from hex_sim.course import load_course
from hex_sim.materials import PAIRS
from hex_sim.mujoco_world import MuJoCoWorld

KIND = {"base": "thorax", "c1": "coxa", "thigh": "femur", "tibia": "tibia", "foot": "foot"}


@pytest.fixture(scope="module")
def world():
    with MuJoCoWorld() as w:
        w.reset(load_course("paper"), 0)
        yield w


def _body(m, geom: int) -> str:
    return mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, m.geom_bodyid[geom])


def test_the_compiled_robot_has_the_urdfs_mass_joints_ranges_and_a_servo_per_joint(world):
    m, model = world.mj_model, PhantomXModel()
    robot = [b for b in range(1, m.nbody) if mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b).split("_")[0] in KIND]
    assert sum(m.body_mass[b] for b in robot) == pytest.approx(model.total_mass, abs=1e-9)
    limits = model.joint_limits()
    for name in JOINT_NAMES:
        j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
        assert m.jnt_limited[j] and tuple(m.jnt_range[j]) == pytest.approx(limits[name], abs=1e-8)  # the URDF: 9 digits
    assert m.nu == 18 and [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a) for a in range(m.nu)] == list(JOINT_NAMES)
    servo = model.servo  # the DC motor: duty over the Compliance Slope, back-EMF, stall torque
    assert m.actuator_gainprm[:, 0] == pytest.approx(servo.stall_torque / servo.compliance_slope)
    assert m.actuator_biasprm[:, 2] == pytest.approx(-servo.stall_torque / servo.no_load_speed)
    assert np.all(np.abs(m.actuator_forcerange) <= servo.stall_torque + 1e-12)


def test_every_robot_geom_takes_its_materials_pair_coefficient_over_the_ground(world):
    m = world.mj_model
    for g in range(m.ngeom):
        if m.geom_bodyid[g] == 0:  # the course: friction 1, outranked
            assert m.geom_friction[g][0] == 1.0 and m.geom_priority[g] == 0
            continue
        kind = KIND[_body(m, g).split("_")[0]]
        assert m.geom_priority[g] == 1 and m.geom_condim[g] == 3
        assert m.geom_friction[g][0] == pytest.approx(PAIRS[(world.model.material(kind), "wood")].mu)
    assert {KIND[_body(m, g).split("_")[0]] for g in range(m.ngeom) if m.geom_bodyid[g]} == set(LINK_KINDS)


def test_a_course_friction_overrides_every_pair_in_mujoco_too(tmp_path):
    course = tmp_path / "icy.yaml"
    course.write_text(open(load_course("flat").source).read().replace("surface: wood", "friction: 0.1"))
    with MuJoCoWorld() as w:
        w.reset(load_course(course), 0)
        m = w.mj_model
        assert {float(m.geom_friction[g][0]) for g in range(m.ngeom) if m.geom_bodyid[g]} == {0.1}


@pytest.mark.parametrize("material", ["rubber", "plastic", "aluminium"])
def test_a_block_slips_at_the_angle_its_pair_coefficient_says_with_the_worlds_contact_settings(material):
    """The World's convention: the robot geom outranks the course by priority, so the contact takes
    its coefficient (MuJoCo would otherwise take the larger of the two); elliptic cones, implicitfast."""
    mu = PAIRS[(material, "wood")].mu

    def slides(angle: float) -> bool:
        xml = f"""<mujoco><compiler angle="radian"/><option timestep="{1 / 240}" integrator="implicitfast" cone="elliptic"/>
          <worldbody><geom type="box" size="2 2 0.05" euler="0 {angle} 0" friction="1 0 0" priority="0"/>
          <body pos="{0.07 * math.sin(angle)} 0 {0.07 * math.cos(angle)}" euler="0 {angle} 0"><freejoint/>
          <geom type="box" size="0.03 0.03 0.02" mass="0.2" friction="{mu} 0 0" priority="1" condim="3"
                solref="{2 / 240} 1"/></body></worldbody></mujoco>"""
        m = mujoco.MjModel.from_xml_string(xml)
        d = mujoco.MjData(m)
        mujoco.mj_forward(m, d)
        start = d.qpos[:3].copy()
        for _ in range(480):
            mujoco.mj_step(m, d)
        return float(np.linalg.norm(d.qpos[:3] - start)) > 0.05

    slip = math.atan(mu)
    assert not slides(slip - math.radians(3)) and slides(slip + math.radians(3))
