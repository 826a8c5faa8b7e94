"""Sim speed against a bare PyBullet loop, and what the physics settings do to a walking gait.

    python bench/bench_sim.py [--quick] [--json OUT.json]

Part 1: 90 s of the all-terrain seed gait on `flat` and `paper`, through World (servo
model, state read-back, sanity checks) and through a bare loop that replays the very same
motor commands into the same PyBullet world with only setJointMotorControlArray +
stepSimulation, so both compute the same physics and the ratio is the project's own
overhead. Measured in this run, interleaved, best of N, on one core.
Part 2: the distance of real 90 s trials (ended early by the listener's rules) of both
shipped gaits at the default physics settings and at coarser and finer ones (up to a
4x finer time step with 5x the solver iterations), over several course seeds.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import time

import numpy as np
import pybullet as pb

from hex_controller.gait import joint_angles
from hex_controller.genome_io import load_gait
from hex_evolver.trials.inproc import run_inproc
from hex_evolver.spec import TrialSpec
from hex_sim.course import load_course
from hex_sim.world import PhysicsConfig
from hex_sim.pybullet_world import PyBulletWorld

TRIAL = 90.0  # [s] sim time, the paper's trial length


def gait_targets(physics: PhysicsConfig, duration: float, gait: str = "all_terrain") -> np.ndarray:
    genome, config = load_gait(gait)
    ticks = round(duration * physics.control_rate)
    return np.array([joint_angles(genome, k / physics.control_rate, config) for k in range(ticks)])


class RecordingServos:
    """Wraps World's ServoBank and logs every motor command it issues, for the bare replay."""

    def __init__(self, bank):
        self.bank, self.log = bank, []

    def __getattr__(self, name):
        return getattr(self.bank, name)

    def step(self, position, velocity):
        out = self.bank.step(position, velocity)
        self.log.append(tuple(np.array(a, copy=True) for a in out))
        return out


def project_trial(course: str, seed: int, physics: PhysicsConfig, targets: np.ndarray, log_commands=False):
    """(wall seconds of the stepping, distance walked [m], motor commands per physics step) through World."""
    with PyBulletWorld(physics=physics) as world:
        start = world.reset(load_course(course), seed).base_position[0]
        recorder = RecordingServos(world.servos) if log_commands else None
        if recorder:
            world.servos = recorder
        t0 = time.perf_counter()
        for goal in targets:
            if recorder:
                recorder.log.append("tick")
            state = world.step(goal)
        wall = time.perf_counter() - t0
        return wall, float(state.base_position[0] - start), (recorder.log if recorder else None)


def bare_trial(course: str, seed: int, physics: PhysicsConfig, commands: list) -> float:
    """Wall seconds of the same physics steps with the same motor commands, no project code in the loop.

    The world is built and settled by World (so the start state is the project's, bit for bit);
    then the loop is only setJointMotorControlArray (where the servo model issued a command)
    and stepSimulation.
    """
    with PyBulletWorld(physics=physics) as world:
        world.reset(load_course(course), seed)
        c, robot, joints = world.client, world.robot, world._joints
        kp, kd = [physics.servo_position_gain] * 18, [physics.servo_velocity_gain] * 18
        substeps = physics.substeps
        plan, i = [], 0
        while i < len(commands):  # per tick: the commands issued before each of its physics steps
            assert commands[i] == "tick"
            i += 1
            tick = []
            while i < len(commands) and not isinstance(commands[i], str):
                tick.append(commands[i])
                i += 1
            plan.append(tick)
        t0 = time.perf_counter()
        for tick in plan:
            for k in range(substeps):
                if k < len(tick):
                    setpoint, rate, torque = tick[k]
                    pb.setJointMotorControlArray(robot, joints, pb.POSITION_CONTROL, targetPositions=setpoint,
                                                 targetVelocities=rate, forces=torque, positionGains=kp,
                                                 velocityGains=kd, physicsClientId=c)
                pb.stepSimulation(physicsClientId=c)
        return time.perf_counter() - t0


def speed(courses, repeats: int) -> list[dict]:
    """Per course: the default physics, and (on the last course) the same without leg self-collision."""
    rows = []
    for course, physics in [(c, PhysicsConfig()) for c in courses] + [(courses[-1], PhysicsConfig(self_collision=False))]:
        targets = gait_targets(physics, TRIAL)
        steps = len(targets) * physics.substeps
        project, bare = [], []
        _, _, commands = project_trial(course, 0, physics, targets, log_commands=True)
        for _ in range(repeats):
            bare.append(bare_trial(course, 0, physics, commands))
            project.append(project_trial(course, 0, physics, targets)[0])
        p, b = min(project), min(bare)
        course = course if physics.self_collision else f"{course}, no self-collision"
        rows.append({"course": course, "physics_steps": steps, "project_wall_s": p, "bare_wall_s": b,
                     "project_steps_per_s": steps / p, "bare_steps_per_s": steps / b,
                     "real_time_factor": TRIAL / p, "ratio_project_over_bare": b / p})
    return rows


SETTINGS = {
    "default (240 Hz, 10 it)": PhysicsConfig(),
    "200 Hz, 10 it": PhysicsConfig(physics_rate=200.0),
    "480 Hz, 20 it": PhysicsConfig(physics_rate=480.0, solver_iterations=20),
    "240 Hz, 50 it": PhysicsConfig(solver_iterations=50),
    "reference (960 Hz, 50 it)": PhysicsConfig(physics_rate=960.0, solver_iterations=50),
}


def fidelity(courses, seeds, duration: float) -> list[dict]:
    """Distance of real trials (the listener's rules end them) for each physics setting."""
    rows = []
    for name, physics in SETTINGS.items():
        for course in courses:
            for gait in ("flat_tripod", "all_terrain"):
                genome, config = load_gait(gait)
                results = []
                for s in seeds:
                    t0 = time.perf_counter()
                    r = run_inproc(TrialSpec(genome=tuple(genome), gait=config, course=course, seed=s,
                                             duration=duration, physics=physics))
                    results.append((time.perf_counter() - t0, r))
                rows.append({"setting": name, "course": course, "gait": gait, "seeds": list(seeds),
                             "distances": [r.distance for _, r in results],
                             "end_reasons": [r.end_reason for _, r in results],
                             "mean_distance": float(np.mean([r.distance for _, r in results])),
                             "wall_s_per_trial": float(np.mean([w for w, _ in results]))})
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="1 repeat, 1 seed, 30 s fidelity trials")
    parser.add_argument("--json", help="also write the figures to this file")
    parser.add_argument("--speed-only", action="store_true", help="part 1 only")
    opts = parser.parse_args()
    repeats, seeds, duration = (1, (0,), 30.0) if opts.quick else (3, (0, 1, 2), TRIAL)
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"python {platform.python_version()}, pybullet {pb.getAPIVersion()}")
    rows = speed(["flat", "paper"], repeats)
    print("\n| course | project steps/s | bare steps/s | project / bare | 90 s trial wall | real-time factor |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['course']} | {r['project_steps_per_s']:.0f} | {r['bare_steps_per_s']:.0f} | "
              f"{r['ratio_project_over_bare']:.2f} | {r['project_wall_s']:.2f} s | {r['real_time_factor']:.0f} |")
    if opts.speed_only:
        return
    fid = fidelity(["flat", "step_field", "paper"], seeds, duration)
    print(f"\n| physics | course | gait | trial distance ({duration:.0f} s limit), mean over seeds {list(seeds)} "
          "| per seed (end reason) | wall per trial |")
    print("|---|---|---|---|---|---|")
    for r in fid:
        per_seed = ", ".join(f"{d:.2f} ({e})" for d, e in zip(r["distances"], r["end_reasons"]))
        print(f"| {r['setting']} | {r['course']} | {r['gait']} | {r['mean_distance']:.2f} m | {per_seed} | "
              f"{r['wall_s_per_trial']:.2f} s |")
    if opts.json:
        with open(opts.json, "w") as f:
            json.dump({"speed": rows, "fidelity": fid}, f, indent=2)


if __name__ == "__main__":
    main()
