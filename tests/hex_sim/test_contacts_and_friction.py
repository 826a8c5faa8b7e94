"""Only the feet carry the robot, legs collide with each other, and friction is the materials' pair value."""
import math

import numpy as np
import pybullet as pb
import pytest

from hex_controller.gait import joint_angles
from hex_controller.genome_io import load_gait
from hex_common.contacts import LINK_KINDS, ContactLedger, ContactTotals
from hex_sim.course import load_course
from hex_sim.materials import PAIRS, engine_coefficients
from hex_common.robot_model import JOINT_NAMES, PhantomXModel
from hex_sim.pybullet_world import PyBulletWorld


def _walk(world, gait: str | None, seconds: float) -> ContactTotals:
    totals = ContactTotals()
    world.reset(load_course("flat"), 0)
    genome, config = load_gait(gait) if gait else (None, None)
    for k in range(round(seconds * world.physics.control_rate)):
        t = k / world.physics.control_rate
        state = world.step(world.stance if gait is None else joint_angles(genome, t, config))
        totals.add(state.report.contacts)
    return totals


@pytest.mark.parametrize("gait", [None, "all_terrain", "flat_tripod"])
def test_the_stance_and_the_shipped_gaits_stand_on_their_feet_alone(gait):
    """The issue's bar: <= 2 % of the normal force on flat ground through links other than the feet."""
    with PyBulletWorld() as world:
        totals = _walk(world, gait, 20.0)
    assert totals.non_foot_load_share <= 0.02, totals.by_kind()
    assert totals.body_contact_time < 0.25  # [s] of 20: at most a brush of the thorax
    weight = PhantomXModel().total_mass * world.physics.gravity
    assert float(totals.impulse.sum()) == pytest.approx(weight * 20.0, rel=0.05)  # the ground carries the weight


def test_the_ledger_sums_impulse_per_link_kind_and_thorax_time():
    ledger = ContactLedger({-1: 1, 0: 2, 5: 0}, dt=0.01)
    ledger.add_step([(5, 10.0), (5, 2.0), (-1, 3.0)])
    ledger.add_step([(0, 4.0)], self_contacts=True)
    sample = ledger.take()
    assert sample.impulse == pytest.approx([0.12, 0.03, 0.04, 0.0, 0.0])
    assert sample.thorax_time == pytest.approx(0.01) and sample.self_contact_time == pytest.approx(0.01)
    assert ledger.take().impulse.sum() == 0.0  # take() starts the next period
    totals = ContactTotals()
    totals.add(sample)
    assert totals.non_foot_load_share == pytest.approx(0.07 / 0.19)
    assert list(totals.by_kind()) == list(LINK_KINDS)


def test_a_leg_told_to_press_into_its_neighbour_stops_at_it_and_its_servo_cuts_out():
    """lf's coxa swung fully rearward would pass through lm: self-collision stops it; held there,
    its servo works at the torque limit and Overload's Alarm Shutdown cuts it (the factory setting)."""
    model = PhantomXModel()
    lf_coxa, lm_coxa = JOINT_NAMES.index("j_c1_lf"), JOINT_NAMES.index("j_c1_lm")
    with PyBulletWorld() as world:
        world.reset(load_course("flat"), 0)
        targets = world.stance.copy()
        targets[lm_coxa] = 0.6  # lm swung forward, into lf's way
        targets[lf_coxa] = model.limits.coxa[0]  # lf fully rearward
        touching, states = False, []
        for _ in range(round(3.0 * world.physics.control_rate)):
            states.append(world.step(targets))
            touching = touching or any(
                p[2] == world.robot and {p[3], p[4]} & set(world.leg_links("lf")) and {p[3], p[4]} & set(world.leg_links("lm"))
                for p in pb.getContactPoints(bodyA=world.robot, bodyB=world.robot, physicsClientId=world.client))
    stopped = min(s.joint_positions[lf_coxa] for s in states)
    assert touching and stopped > model.limits.coxa[0] + 0.2  # held off well short of its goal
    assert any(s.report.contacts.self_contact_time > 0 for s in states)
    assert states[-1].report.shutdown.startswith("j_c1_lf overload")


@pytest.mark.parametrize("material", ["rubber", "plastic", "aluminium"])
def test_a_block_slips_at_the_angle_its_pair_coefficient_says(material):
    """Bullet multiplies the two bodies' coefficients: the block and plane get engine_coefficients'
    values, and the block starts to slide where tan(angle) = mu of the pair."""
    mu = PAIRS[(material, "wood")].mu
    block_mu, plane_mu = engine_coefficients(material, "wood")

    def slides(angle: float) -> bool:
        c = pb.connect(pb.DIRECT)
        try:
            pb.setGravity(0, 0, -9.81, physicsClientId=c)
            tilt = pb.getQuaternionFromEuler([0, angle, 0])
            plane = pb.createMultiBody(0, pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[2, 2, 0.05],
                                                                  physicsClientId=c), baseOrientation=tilt, physicsClientId=c)
            normal = np.array(pb.getMatrixFromQuaternion(tilt)).reshape(3, 3)[:, 2]
            start = normal * (0.05 + 0.02)
            block = pb.createMultiBody(0.2, pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[0.03, 0.03, 0.02],
                                                                    physicsClientId=c),
                                       basePosition=start.tolist(), baseOrientation=tilt, physicsClientId=c)
            pb.changeDynamics(plane, -1, lateralFriction=plane_mu, physicsClientId=c)
            pb.changeDynamics(block, -1, lateralFriction=block_mu, physicsClientId=c)
            for _ in range(480):
                pb.stepSimulation(physicsClientId=c)
            moved = np.linalg.norm(np.array(pb.getBasePositionAndOrientation(block, physicsClientId=c)[0]) - start)
            return moved > 0.05
        finally:
            pb.disconnect(c)

    slip = math.atan(mu)
    assert not slides(slip - math.radians(3)) and slides(slip + math.radians(3))


def test_the_robot_links_get_their_materials_coefficients_in_the_engine():
    with PyBulletWorld() as world:
        world.reset(load_course("flat"), 0)
        c, r = world.client, world.robot
        (ground,) = {pb.getDynamicsInfo(body, -1, physicsClientId=c)[1] for body in world.ground_bodies}
        for link, kind in world.link_kinds().items():
            mu = pb.getDynamicsInfo(r, link, physicsClientId=c)[1]
            assert mu * ground == pytest.approx(PAIRS[(world.model.material(kind), "wood")].mu)


def test_a_course_friction_overrides_every_pair(tmp_path):
    text = load_course("flat").source
    course = tmp_path / "icy.yaml"
    course.write_text(open(text).read().replace("surface: wood", "friction: 0.1"))
    with PyBulletWorld() as world:
        world.reset(load_course(course), 0)
        assert {pb.getDynamicsInfo(world.robot, link, physicsClientId=world.client)[1]
                for link in world.link_kinds()} == {0.1}
