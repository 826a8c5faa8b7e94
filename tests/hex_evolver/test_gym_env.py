"""HexCourse, the gymnasium environment: the checker passes, an episode driven by a gait is that trial."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import gymnasium as gym
from gymnasium.utils.env_checker import check_env

from hex_controller.gait import joint_angles
from hex_controller.genome_io import load_gait
from hex_common.timebase import control_period_ns, trial_time
from hex_evolver.spec import TrialSpec
from hex_evolver.trials.gym_env import ENV_ID, OBSERVATION_NAMES, HexCourse
from hex_evolver.trials.inproc import run_inproc
from hex_sim.world import ENGINES, PhysicsConfig


@pytest.fixture(scope="module")
def env():
    made = HexCourse(course="step_field", duration=2.0)
    yield made
    made.close()


@pytest.mark.filterwarnings("ignore::UserWarning")  # its advice: normalised actions (RescaleAction), finite bounds
def test_the_environment_checker_passes_and_it_is_registered(env):
    check_env(env, skip_render_check=True)
    made = gym.make(ENV_ID, course="flat", duration=1.0)
    try:
        obs, info = made.reset(seed=3)
        assert obs.shape == (len(OBSERVATION_NAMES),) and made.observation_space.contains(obs)
        assert info["course"] == "flat"
    finally:
        made.close()


@pytest.mark.parametrize("engine", sorted(ENGINES))
def test_an_episode_driven_by_a_gait_is_that_trial_and_its_return_is_the_fitness(engine):
    genome, gait = load_gait("all_terrain")
    spec = TrialSpec(genome=tuple(genome), gait=gait, course="step_field", seed=2, duration=4.0,
                     physics=PhysicsConfig(engine=engine))
    env = HexCourse(course="step_field", duration=4.0, engine=engine)
    try:
        env.reset(options={"course_seed": 2})
        period = control_period_ns(env.world.physics.control_rate)
        total, parts, tick = 0.0, {"distance": 0.0, "stability": 0.0}, 0
        while True:
            action = joint_angles(np.array(genome), trial_time(tick * period), gait)
            obs, reward, terminated, truncated, info = env.step(action)
            total += reward
            parts = {k: parts[k] + v for k, v in info["reward_parts"].items()}
            tick += 1
            if terminated or truncated:
                break
        with pytest.raises(RuntimeError, match="the episode has ended"):
            env.step(action)
    finally:
        env.close()
    trial = run_inproc(spec)
    assert info["result"] == trial.as_dict()  # the very trial, to the bit
    assert truncated == (trial.end_reason == "time_limit") and terminated != truncated
    assert total == pytest.approx(trial.fitness, abs=1e-9)
    assert sum(parts.values()) == pytest.approx(total, abs=1e-9)


def test_the_course_instance_is_drawn_from_the_seed_or_chosen(env):
    _, a = env.reset(seed=11)
    _, b = env.reset(seed=11)
    _, c = env.reset(seed=12)
    assert a["course_seed"] == b["course_seed"] != c["course_seed"]
    _, d = env.reset(options={"course_seed": 105})
    assert d["course_seed"] == 105


@settings(max_examples=25, deadline=None)  # each resets the world (the same 25 every run)
@given(st.one_of(st.lists(st.floats(), min_size=0, max_size=20), st.lists(st.sampled_from([np.nan, np.inf]),
                                                                          min_size=18, max_size=18)))
def test_an_action_that_is_not_18_finite_goals_is_refused_naming_it(env, action):
    env.reset(options={"course_seed": 0})
    goals = np.asarray(action, dtype=float)
    if goals.shape == (18,) and np.all(np.isfinite(goals)):
        env.step(goals)
        return
    with pytest.raises(ValueError, match="an action is 18 finite joint goals"):
        env.step(goals)


@pytest.mark.parametrize("kwargs, message", [
    ({"course": "moon"}, "unknown course 'moon'"),
    ({"duration": 0}, "duration must be a positive number"),
    ({"engine": "gazebo"}, "engine"),
    ({"max_drag_share": 1.0}, "max_drag_share must be a share between 0 and 1"),
    ({"max_drag_share": 0.3, "duration": 1.5}, "max_drag_share is measured over the last 2 s of a trial"),
    ({"max_body_contact": -1.0}, "max_body_contact must be a positive number of seconds"),
    ({"stability_weight": 1.0}, "stability_weight must be below 1"),
])
def test_bad_settings_are_refused_naming_them(kwargs, message):
    with pytest.raises(ValueError, match=message):
        HexCourse(**kwargs)


def test_a_gait_on_its_knees_is_terminated_by_the_drag_limit_as_its_trial_is():
    """tests/data/dragging.yaml on flat ground with max_drag_share=0.3: terminated at 2 s, as run_inproc ends it."""
    from pathlib import Path

    path = str(Path(__file__).resolve().parents[1] / "data" / "dragging.yaml")
    genome, gait = load_gait(path)
    env = HexCourse(course="flat", duration=6.0, max_drag_share=0.3, max_body_contact=float("inf"))
    try:
        env.reset(options={"course_seed": 0})
        period, tick = control_period_ns(env.world.physics.control_rate), 0
        while True:
            _, _, terminated, truncated, info = env.step(joint_angles(np.array(genome), trial_time(tick * period), gait))
            tick += 1
            if terminated or truncated:
                break
    finally:
        env.close()
    trial = run_inproc(TrialSpec(genome=tuple(genome), gait=gait, course="flat", duration=6.0, max_drag_share=0.3))
    assert terminated and not truncated and info["result"]["end_reason"] == "drag"
    assert info["result"] == trial.as_dict()


@pytest.mark.parametrize("seed", [-1, 2**31, "7", True])
def test_a_bad_course_seed_is_refused(env, seed):
    with pytest.raises(ValueError, match=r"course_seed'\] must be an integer"):
        env.reset(options={"course_seed": seed})
