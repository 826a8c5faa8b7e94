# A full ROS 2 Jazzy with the workspace built: `ros2 run hex_<pkg> <exe>` works inside.
#   docker build -f docker/Dockerfile -t hex-evolver .
#   docker run --rm -v "$PWD/runs:/ws/runs" hex-evolver
FROM ros:jazzy-ros-base

RUN apt-get update && apt-get install -y --no-install-recommends \
        python3-pip python3-numpy python3-scipy python3-yaml python3-matplotlib python3-pytest python3-colcon-common-extensions \
    && rm -rf /var/lib/apt/lists/*
# Not packaged for Jazzy's Ubuntu (24.04) in apt: from PyPI, pinned as in requirements.txt.
RUN pip3 install --no-cache-dir --break-system-packages \
        pybullet==3.2.7 mujoco==4.0.0 deap==1.4.4 cma==4.6.0 ribs==0.12.0 dask==2026.11.0 distributed==2026.11.0 mcap==1.6.0 mcap-ros2-support==0.6.0 \
        dynamixel-sdk==4.1.0

WORKDIR /ws
COPY src /ws/src
RUN . /opt/ros/jazzy/setup.sh && colcon build --base-paths src
COPY docker/entrypoint.sh /entrypoint.sh
ENV ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
ENTRYPOINT ["/entrypoint.sh"]
# The main job: the small evolution preset; `--preset paper` for the paper's experiment.
CMD ["ros2", "run", "hex_evolver", "evolve", "--out", "/ws/runs"]
