"""The two physics engines side by side: a 90 s trial through each World, against each bare engine.

    python bench/bench_engines.py [--repeats N] [--json OUT.json] [--profile]

Per engine, on the `paper` course (seed 0) with the all-terrain seed gait:
- world: 90 s of World.step with the gait's goals (servo model, contacts, state, sanity checks);
- bare: the same physics steps with the very motor commands World issued, replayed into the same
  settled engine with nothing but the engine's own calls (PyBullet: setJointMotorControlArray +
  stepSimulation; MuJoCo: ctrl and force range + mj_step), so the ratio is the project's overhead;
- trial: a whole in-process trial (run_inproc: gait, fitness monitor, early termination).
Interleaved, best of N, one process on one core. `--profile` prints where the MuJoCo World spends
its time (cProfile, top 15 by own time).
"""
from __future__ import annotations

import argparse
import cProfile
import json
import os
import platform
import pstats
import time

import mujoco
import numpy as np
import pybullet as pb

from hex_controller.gait import joint_angles
from hex_controller.genome_io import load_gait
from hex_evolver.spec import TrialSpec
from hex_evolver.trials.inproc import run_inproc
from hex_sim.course import load_course
from hex_sim.world import PhysicsConfig, engine_version, make_world
from _cli import count  # bench/_cli.py

TRIAL, COURSE, SEED = 90.0, "paper", 0


def targets(physics: PhysicsConfig) -> np.ndarray:
    genome, config = load_gait("all_terrain")
    return np.array([joint_angles(genome, k / physics.control_rate, config)
                     for k in range(round(TRIAL * physics.control_rate))])


def world_run(engine: str, goals: np.ndarray, log: bool = False):
    """(wall seconds, distance [m], the per-step engine commands if `log`) of 90 s through World."""
    world = make_world(engine)
    start = world.reset(load_course(COURSE), SEED).base_position[0]
    commands = []
    if log:
        step = world._physics_step

        def logged(command):
            commands.append(tuple(np.array(c) for c in command))
            step(command)
        world._physics_step = logged
    t0 = time.perf_counter()
    for goal in goals:
        state = world.step(goal)
    wall = time.perf_counter() - t0
    world.close()
    return wall, float(state.base_position[0] - start), commands


def bare_run(engine: str, commands: list) -> float:
    """Wall seconds of the same steps and commands with only the engine's own calls in the loop."""
    world = make_world(engine)
    world.reset(load_course(COURSE), SEED)
    if engine == "mujoco":
        m, d = world.mj_model, world.mj_data
        t0 = time.perf_counter()
        for ctrl, live in commands:
            m.actuator_forcerange[:, 0] = -live
            m.actuator_forcerange[:, 1] = live
            d.ctrl[:] = ctrl
            mujoco.mj_step(m, d)
        wall = time.perf_counter() - t0
    else:
        c, robot, joints, p = world.client, world.robot, world._joints, world.physics
        kp, kd = [p.servo_position_gain] * 18, [p.servo_velocity_gain] * 18
        t0 = time.perf_counter()
        for setpoint, rate, torque in commands:
            pb.setJointMotorControlArray(robot, joints, pb.POSITION_CONTROL, targetPositions=setpoint,
                                         targetVelocities=rate, forces=torque, positionGains=kp, velocityGains=kd,
                                         physicsClientId=c)
            pb.stepSimulation(physicsClientId=c)
        wall = time.perf_counter() - t0
    world.close()
    return wall


def trial_run(engine: str) -> tuple[float, float, str]:
    genome, config = load_gait("all_terrain")
    spec = TrialSpec(genome=tuple(genome), gait=config, course=COURSE, seed=SEED, duration=TRIAL,
                     physics=PhysicsConfig(engine=engine))
    t0 = time.perf_counter()
    result = run_inproc(spec)
    return time.perf_counter() - t0, result.distance, result.end_reason


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=count, default=3)
    parser.add_argument("--json", help="write the figures to this file")
    parser.add_argument("--profile", action="store_true", help="profile the MuJoCo World's 90 s")
    opts = parser.parse_args()
    physics = PhysicsConfig()
    goals = targets(physics)
    steps = len(goals) * physics.substeps
    engines = ("pybullet", "mujoco")
    commands = {e: world_run(e, goals, log=True)[2] for e in engines}
    best = {e: {"world": np.inf, "bare": np.inf, "trial": np.inf} for e in engines}
    detail = {}
    for _ in range(opts.repeats):
        for e in engines:
            wall, distance, _ = world_run(e, goals)
            best[e]["world"] = min(best[e]["world"], wall)
            best[e]["bare"] = min(best[e]["bare"], bare_run(e, commands[e]))
            trial_wall, trial_distance, reason = trial_run(e)
            best[e]["trial"] = min(best[e]["trial"], trial_wall)
            detail[e] = {"world_distance_m": distance, "trial_distance_m": trial_distance, "trial_end": reason}
    rows = []
    for e in engines:
        b = best[e]
        rows.append({"engine": e, "version": engine_version(e), "physics_steps": steps, **detail[e],
                     "world_s": b["world"], "bare_s": b["bare"], "trial_s": b["trial"],
                     "world_steps_per_s": steps / b["world"], "bare_steps_per_s": steps / b["bare"],
                     "bare_over_world": b["bare"] / b["world"]})
    ratio = best["pybullet"]["trial"] / best["mujoco"]["trial"]
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, python "
          f"{platform.python_version()}; 90 s of all_terrain on {COURSE} seed {SEED}, best of {opts.repeats}")
    print("| engine | world [s] | bare engine [s] | bare/world | world steps/s | whole trial [s] | distance [m] |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['engine']} {r['version']} | {r['world_s']:.2f} | {r['bare_s']:.2f} | {r['bare_over_world']:.2f} | "
              f"{r['world_steps_per_s']:.0f} | {r['trial_s']:.2f} | {r['trial_distance_m']:.2f} ({r['trial_end']}) |")
    print(f"whole trial, PyBullet / MuJoCo: {ratio:.2f}x")
    if opts.json:
        with open(opts.json, "w") as f:
            json.dump({"rows": rows, "trial_speedup": ratio, "repeats": opts.repeats}, f, indent=2)
    if opts.profile:
        profiler = cProfile.Profile()
        profiler.runcall(world_run, "mujoco", goals)
        pstats.Stats(profiler).sort_stats("tottime").print_stats(15)


if __name__ == "__main__":
    main()
