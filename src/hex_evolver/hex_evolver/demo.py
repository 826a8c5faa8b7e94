"""The main job until the evolver lands: the shipped tripod walks each course in process.

Writes into runs/demo-<time>/: the URDF, a picture of the paper course, and
summary.json with distance and real-time factor per course.
"""
from __future__ import annotations

import argparse
import json
import time
from datetime import datetime
from pathlib import Path

from hex_controller.gait import joint_angles
from hex_controller.genome_io import load_gait
from hex_sim.course import load_course
from hex_sim.render import render_course
from hex_sim.robot_model import urdf
from hex_sim.world import World


def walk(world: World, course: str, seed: int, gait: str, duration: float) -> dict:
    genome, config = load_gait(gait)
    state = world.reset(load_course(course), seed)
    start = state.base_position.copy()
    ticks = round(duration * world.physics.control_rate)
    wall = time.perf_counter()
    for k in range(ticks):
        state = world.step(joint_angles(genome, k / world.physics.control_rate, config))
    wall = time.perf_counter() - wall
    return {"course": course, "seed": seed, "gait": gait, "sim_time": duration,
            "distance": float(state.base_position[0] - start[0]), "lateral": float(state.base_position[1] - start[1]),
            "wall_time": wall, "real_time_factor": duration / wall}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="hex-demo", description=__doc__)
    parser.add_argument("--out", default="runs", help="parent folder of the run folder (default runs/)")
    parser.add_argument("--duration", type=float, default=30.0, help="sim seconds per course (default 30)")
    parser.add_argument("--seed", type=int, default=0, help="course seed (default 0)")
    parser.add_argument("--gait", default="all_terrain", help="shipped gait name or genome YAML (default all_terrain)")
    opts = parser.parse_args(argv)
    run_dir = Path(opts.out) / datetime.now().strftime("demo-%Y%m%d-%H%M%S")
    run_dir.mkdir(parents=True, exist_ok=True)
    (run_dir / "phantomx.urdf").write_text(urdf())
    render_course(load_course("paper"), opts.seed, run_dir / "paper_course.png")
    results = []
    with World() as world:
        for course in ("flat", "step_field", "paper"):
            r = walk(world, course, opts.seed, opts.gait, opts.duration)
            results.append(r)
            print(f"{course:10s}  {r['distance']:6.2f} m in {r['sim_time']:.0f} s sim time, "
                  f"{r['wall_time']:.2f} s wall (x{r['real_time_factor']:.0f} real time)")
    (run_dir / "summary.json").write_text(json.dumps(results, indent=2))
    print(f"results in {run_dir}/ (summary.json, paper_course.png, phantomx.urdf)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
