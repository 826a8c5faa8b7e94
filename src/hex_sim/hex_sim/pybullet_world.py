"""The PyBullet engine of the World seam (hex_sim.world): the PhantomX on a course, no ROS in sight.

`reset(course, seed)` rebuilds the physics from scratch (the only way PyBullet is bit-for-bit
repeatable with contacts), stands the robot in its neutral stance over the start and lets it
settle; `step(targets)` advances one control period with the 18 joint goals held, through the
AX-12A servo model.
"""
from __future__ import annotations

import hashlib
import os
import tempfile

import numpy as np
import pybullet as pb

from hex_common.contacts import LINK_KINDS, ContactLedger, ContactSample, TickReport
from hex_common.robot_model import JOINT_NAMES, LEG_NAMES, PhantomXModel, foot_position, neutral_stance
from hex_common.urdf import urdf

from .course import Course, Terrain, build_terrain
from .dynamics import Dynamics
from .materials import engine_coefficients
from .servo import ServoBank
from .world import PhysicsBlowUp, PhysicsConfig, WorldState

_COMPOUND_SHAPES = 16  # PyBullet keeps at most 16 child shapes of a compound (the rest are dropped)


class PyBulletWorld:
    """One PyBullet physics client holding one robot on one course."""

    def __init__(self, *, model: PhantomXModel | None = None, physics: PhysicsConfig | None = None):
        self.model = model or PhantomXModel()
        self.physics = physics or PhysicsConfig()
        self.stance = neutral_stance(self.model, self.physics.stance_femur, self.physics.stance_clearance)
        self._client = pb.connect(pb.DIRECT)
        self._urdf_dir = tempfile.TemporaryDirectory(prefix="hex_sim_")
        self._loaded_model = None  # the model whose URDF is in _urdf_path (nominal, or a reset's dynamics')
        limits = self.model.joint_limits()
        self.lower = np.array([limits[n][0] for n in JOINT_NAMES])
        self.upper = np.array([limits[n][1] for n in JOINT_NAMES])
        self.servos = ServoBank(self.model.servo, self.lower, self.upper, 1.0 / self.physics.physics_rate)
        self.course: Course | None = None
        self.terrain: Terrain | None = None
        self.dynamics: Dynamics | None = None
        self._latency_steps = 0
        self.time = 0.0
        self._steps = 0

    def close(self) -> None:
        if self._client is not None:
            pb.disconnect(self._client)
            self._client = None
            self._urdf_dir.cleanup()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    @property
    def clamped_goals(self) -> int:
        return self.servos.clamped_goals

    @property
    def client(self) -> int:
        return self._client

    @property
    def robot(self) -> int:
        return self._robot

    def reset(self, course: Course, seed: int, dynamics: Dynamics | None = None) -> WorldState:
        c = self._client
        pb.resetSimulation(physicsClientId=c)
        p = self.physics
        pb.setGravity(0, 0, -p.gravity, physicsClientId=c)
        pb.setPhysicsEngineParameter(fixedTimeStep=1.0 / p.physics_rate, numSolverIterations=p.solver_iterations,
                                     deterministicOverlappingPairs=1, physicsClientId=c)
        self.course, self.terrain = course, build_terrain(course, seed)
        self._apply_dynamics(dynamics)
        self._load_course(course, seed)
        self._load_robot(course)
        self.time, self._steps = 0.0, 0
        self._hold(self.stance, round(p.settle_time * p.physics_rate))
        self.time, self._steps = 0.0, 0
        self.servos.start_counting()
        settled = self.state()  # its contacts are the settling's: not part of any trial
        report = TickReport(ContactSample.zero(), settled.report.servo_temperatures, settled.report.shutdown)
        return WorldState(**{**vars(settled), "report": report})

    def step(self, targets: np.ndarray) -> WorldState:
        """Hold `targets` [rad, JOINT_NAMES order] for one control period."""
        targets = np.asarray(targets, dtype=float)
        if targets.shape != (len(JOINT_NAMES),) or not np.all(np.isfinite(targets)):
            raise ValueError(f"targets must be {len(JOINT_NAMES)} finite joint angles [rad]")
        n, late = self.physics.substeps, min(self._latency_steps, self.physics.substeps)
        if late:  # the command is still on its way: the servos hold the previous goal
            self._hold(None, late)
        self._hold(targets, n - late)
        state = self.state()
        self._check_sane(state)
        return state

    def _apply_dynamics(self, dynamics: Dynamics | None) -> None:
        """The robot of this reset: its URDF (masses) and servo bank (strength) for `dynamics`."""
        model = dynamics.model(self.model) if dynamics is not None else self.model
        if model != self._loaded_model:  # a file per model: PyBullet caches what it loaded by file name
            text = urdf(model)
            name = f"phantomx-{hashlib.sha1(text.encode()).hexdigest()[:12]}.urdf"
            self._urdf_path = os.path.join(self._urdf_dir.name, name)
            if not os.path.exists(self._urdf_path):
                with open(self._urdf_path, "w") as f:
                    f.write(text)
            self._loaded_model = model
        if model.servo != self.servos.spec:
            clamped = self.servos.clamped_goals
            self.servos = ServoBank(model.servo, self.lower, self.upper, 1.0 / self.physics.physics_rate)
            self.servos.clamped_goals = clamped
        self.dynamics = dynamics
        self._latency_steps = dynamics.latency_steps(self.physics.physics_rate) if dynamics is not None else 0

    def _hold(self, targets: np.ndarray | None, n: int) -> None:
        """`n` physics steps towards `targets` (None: the goal already set)."""
        c, robot, idx, servos = self._client, self._robot, self._joints, self.servos
        if targets is not None:
            servos.set_goal(targets)
        p = self.physics
        kp, kd = [p.servo_position_gain] * len(idx), [p.servo_velocity_gain] * len(idx)
        for _ in range(n):
            setpoint, rate, torque = servos.step(self._position, self._velocity)
            pb.setJointMotorControlArray(robot, idx, pb.POSITION_CONTROL, targetPositions=setpoint,
                                         targetVelocities=rate, forces=torque, positionGains=kp,
                                         velocityGains=kd, physicsClientId=c)
            pb.stepSimulation(physicsClientId=c)
            self._account_contacts()
            joints = pb.getJointStates(robot, idx, physicsClientId=c)
            self._position = np.fromiter((s[0] for s in joints), float, len(idx))
            self._velocity = np.fromiter((s[1] for s in joints), float, len(idx))
            self._effort = np.fromiter((s[3] for s in joints), float, len(idx))
            servos.account(self._effort)
        self._steps += n
        self.time = self._steps / p.physics_rate

    def _account_contacts(self) -> None:
        robot = self._robot
        points = pb.getContactPoints(bodyA=robot, physicsClientId=self._client)
        ground = [(p[3], p[9]) for p in points if p[2] != robot]
        self._ledger.add_step(ground, any(p[2] == robot for p in points))
        self._last_ground_links = {link for link, _ in ground}

    def state(self) -> WorldState:
        c, robot = self._client, self._robot
        pos, orn = pb.getBasePositionAndOrientation(robot, physicsClientId=c)
        lin, ang = pb.getBaseVelocity(robot, physicsClientId=c)
        contacts = np.array([f in self._last_ground_links for f in self._feet])
        return WorldState(
            time=self.time,
            joint_positions=self._position.copy(), joint_velocities=self._velocity.copy(),
            joint_efforts=self._effort.copy(),  # as read after the last physics step
            base_position=np.array(pos), base_orientation=np.array(orn),
            base_linear_velocity=np.array(lin), base_angular_velocity=np.array(ang),
            foot_contacts=contacts,
            report=TickReport(self._ledger.take(), self.servos.temperature.copy(), self._shutdown_text()),
        )

    def _shutdown_text(self) -> str:
        down = self.servos.shut_down
        if not down:
            return ""
        a = down[0]
        return (f"{JOINT_NAMES[a.servo]} {a.reason} at t={a.time:.3f} s "
                f"({a.temperature:.1f} C; Alarm Shutdown cut its torque)")

    @property
    def ground_bodies(self) -> list[int]:
        """The engine bodies of the course: the ground plane, the terrain's boxes and prisms."""
        return list(self._ground_bodies)

    def link_kinds(self) -> dict[int, str]:
        """Engine link index (-1 the thorax) -> its kind in contacts.LINK_KINDS."""
        return {link: LINK_KINDS[kind] for link, kind in self._ledger.kinds.items()}

    def leg_links(self, leg: str) -> list[int]:
        """The engine link indices of one leg, coxa to foot."""
        c = self._client
        return [i for i in self._ledger.kinds if i >= 0 and
                pb.getJointInfo(self._robot, i, physicsClientId=c)[12].decode().endswith(f"_{leg}")]

    def show_pose(self, position, orientation, joint_positions) -> None:
        """Put the robot in a recorded pose without stepping the physics (for rendering a recording)."""
        c, robot = self._client, self._robot
        pb.resetBasePositionAndOrientation(robot, list(position), list(orientation), physicsClientId=c)
        for i, angle in zip(self._joints, joint_positions):
            pb.resetJointState(robot, i, float(angle), 0.0, physicsClientId=c)

    def _check_sane(self, state: WorldState) -> None:
        values = np.concatenate([state.base_position, state.base_linear_velocity, state.joint_positions])
        speed = float(np.linalg.norm(state.base_linear_velocity))
        if not np.all(np.isfinite(values)) or speed > self.physics.max_base_speed:
            raise PhysicsBlowUp(
                f"physics diverged at t={state.time:.3f} s (base speed {speed:.3g} m/s, "
                f"position {state.base_position}); raise physics_rate or solver_iterations")

    def _load_course(self, course: Course, seed: int) -> None:
        c = self._client
        plane = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=c)
        ground = pb.createMultiBody(0, plane, physicsClientId=c)
        # Solids, not a triangle mesh: Bullet's concave meshes catch feet on their internal edges and
        # let them sink through step edges at a coarse time step (BENCHMARKS.md, section 2).
        self._ground_bodies = [ground]
        boxes = self.terrain.boxes
        for i in range(0, len(boxes), _COMPOUND_SHAPES):  # static compounds of neighbouring boxes
            part = boxes[i:i + _COMPOUND_SHAPES]
            shape = pb.createCollisionShapeArray(
                [pb.GEOM_BOX] * len(part), halfExtents=[list(b.half_extents) for b in part],
                collisionFramePositions=[list(b.centre) for b in part],
                collisionFrameOrientations=[pb.getQuaternionFromEuler([0, -b.pitch, 0]) for b in part],
                physicsClientId=c)
            self._ground_bodies.append(pb.createMultiBody(0, shape, physicsClientId=c))
        for prism in self.terrain.prisms:  # an incline's slab: a convex hull of its six corners
            hull = pb.createCollisionShape(pb.GEOM_MESH, vertices=prism.tolist(), physicsClientId=c)
            self._ground_bodies.append(pb.createMultiBody(0, hull, physicsClientId=c))
        _, mu = engine_coefficients("rubber", course.surface)  # 1.0: Bullet's product is then the link's pair value
        for body in self._ground_bodies:
            pb.changeDynamics(body, -1, lateralFriction=mu, physicsClientId=c)

    def _load_robot(self, course: Course) -> None:
        c = self._client
        z = self._spawn_height(course) + 0.01
        flags = pb.URDF_USE_INERTIA_FROM_FILE
        if self.physics.self_collision:
            flags |= pb.URDF_USE_SELF_COLLISION | pb.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT
        self._robot = pb.loadURDF(self._urdf_path, [course.start_x, 0.0, z], flags=flags, physicsClientId=c)
        by_name = {pb.getJointInfo(self._robot, i, physicsClientId=c)[1].decode(): i
                   for i in range(pb.getNumJoints(self._robot, physicsClientId=c))}
        self._joints = [by_name[n] for n in JOINT_NAMES]
        self._feet = [by_name[f"j_foot_{leg}"] for leg in LEG_NAMES]
        child = {i: pb.getJointInfo(self._robot, i, physicsClientId=c)[12].decode() for i in by_name.values()}
        kind = {"foot": 0, "c1": 2, "thigh": 3, "tibia": 4}
        self._ledger = ContactLedger({-1: LINK_KINDS.index("thorax"),
                                      **{i: kind[name.split("_")[0]] for i, name in child.items()}},
                                     1.0 / self.physics.physics_rate)
        self._last_ground_links: set[int] = set()
        drawn = self.dynamics.friction_of if self.dynamics is not None and course.friction is None else lambda m: None
        for link, kind in self._ledger.kinds.items():
            material = self.model.material(LINK_KINDS[kind])
            mu, _ = engine_coefficients(material, course.surface, course.friction if drawn(material) is None
                                        else drawn(material))
            pb.changeDynamics(self._robot, link, lateralFriction=mu, physicsClientId=c)
        for foot in self._feet:  # static friction holds: without anchors a standing robot creeps
            pb.changeDynamics(self._robot, foot, frictionAnchor=1, contactStiffness=self.model.foot_stiffness,
                              contactDamping=self.model.foot_damping, physicsClientId=c)
        for i, angle in zip(self._joints, self.stance):
            pb.resetJointState(self._robot, i, angle, 0.0, physicsClientId=c)
        self.servos.reset(self.stance)
        self._position, self._velocity = self.stance.copy(), np.zeros(len(self._joints))
        self._effort = np.zeros(len(self._joints))

    def _spawn_height(self, course: Course) -> float:
        """Base height that puts the lowest foot on the highest terrain under the feet."""
        feet = _stance_feet(self.model, self.stance)
        starts = [(course.start_x + x, y, 5.0) for x, y, _ in feet]
        ends = [(course.start_x + x, y, -1.0) for x, y, _ in feet]
        hits = pb.rayTestBatch(starts, ends, physicsClientId=self._client)
        ground = max(0.0, *(h[3][2] for h in hits if h[0] >= 0))
        return ground - min(z for _, _, z in feet)


def _stance_feet(model: PhantomXModel, stance: np.ndarray) -> list[tuple[float, float, float]]:
    """The lowest point of each foot in base_link [m]."""
    feet = []
    for leg, angles in zip(LEG_NAMES, stance.reshape(len(LEG_NAMES), 3)):
        x, y, z = foot_position(model, leg, *angles)
        feet.append((x, y, z - model.foot_radius))
    return feet
