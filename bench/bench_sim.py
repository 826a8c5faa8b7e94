"""Sim speed against a bare PyBullet loop, and what the physics settings do to a walking gait.

    python bench/bench_sim.py [--quick] [--json OUT.json]

Part 1: a 90 s tripod-gait trial on `flat` and `paper`, through World (servo model,
state read-back, sanity checks) and through a bare loop that steps the same URDF on
the same terrain mesh with only setJointMotorControlArray + stepSimulation. Both are
measured in this run, interleaved, best of N, on one core.
Part 2: the distance of real 90 s trials (ended early by the listener's rules) of both
shipped gaits at the default physics settings and at coarser and finer ones (up to a
4x finer time step with 5x the solver iterations), over several course seeds.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time

import numpy as np
import pybullet as pb

from hex_controller.gait import joint_angles
from hex_controller.genome_io import load_gait
from hex_evolver.trial import TrialSpec, run_inproc
from hex_sim.course import build_terrain, load_course, terrain_mesh
from hex_sim.robot_model import JOINT_NAMES, urdf
from hex_sim.world import PhysicsConfig, World

TRIAL = 90.0  # [s] sim time, the paper's trial length


def gait_targets(physics: PhysicsConfig, duration: float) -> np.ndarray:
    genome, config = load_gait("flat_tripod")
    ticks = round(duration * physics.control_rate)
    return np.array([joint_angles(genome, k / physics.control_rate, config) for k in range(ticks)])


def project_trial(course: str, seed: int, physics: PhysicsConfig, targets: np.ndarray) -> tuple[float, float]:
    """(wall seconds of the stepping, distance walked [m]) through World."""
    with World(physics=physics) as world:
        start = world.reset(load_course(course), seed).base_position[0]
        t0 = time.perf_counter()
        for goal in targets:
            state = world.step(goal)
        return time.perf_counter() - t0, float(state.base_position[0] - start)


def bare_trial(course: str, seed: int, physics: PhysicsConfig, targets: np.ndarray) -> float:
    """Wall seconds of the same number of physics steps with no project code in the loop."""
    c = pb.connect(pb.DIRECT)
    try:
        pb.setGravity(0, 0, -physics.gravity, physicsClientId=c)
        pb.setPhysicsEngineParameter(fixedTimeStep=1 / physics.physics_rate,
                                     numSolverIterations=physics.solver_iterations, physicsClientId=c)
        pb.createMultiBody(0, pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=c), physicsClientId=c)
        vertices, faces = terrain_mesh(build_terrain(load_course(course), seed))
        mesh = pb.createCollisionShape(pb.GEOM_MESH, vertices=vertices.tolist(), indices=faces.ravel().tolist(),
                                       flags=pb.GEOM_FORCE_CONCAVE_TRIMESH, physicsClientId=c)
        pb.createMultiBody(0, mesh, physicsClientId=c)
        with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as f:
            f.write(urdf())
        robot = pb.loadURDF(f.name, [0, 0, 0.2], flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=c)
        os.unlink(f.name)
        names = {pb.getJointInfo(robot, i, physicsClientId=c)[1].decode(): i
                 for i in range(pb.getNumJoints(robot, physicsClientId=c))}
        joints = [names[n] for n in JOINT_NAMES]
        forces = [1.5] * len(joints)
        substeps = physics.substeps
        t0 = time.perf_counter()
        for goal in targets:
            for _ in range(substeps):
                pb.setJointMotorControlArray(robot, joints, pb.POSITION_CONTROL, targetPositions=goal,
                                             forces=forces, physicsClientId=c)
                pb.stepSimulation(physicsClientId=c)
        return time.perf_counter() - t0
    finally:
        pb.disconnect(c)


def speed(courses, repeats: int) -> list[dict]:
    physics = PhysicsConfig()
    targets = gait_targets(physics, TRIAL)
    steps = len(targets) * physics.substeps
    rows = []
    for course in courses:
        project, bare = [], []
        for _ in range(repeats):
            bare.append(bare_trial(course, 0, physics, targets))
            project.append(project_trial(course, 0, physics, targets)[0])
        p, b = min(project), min(bare)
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
