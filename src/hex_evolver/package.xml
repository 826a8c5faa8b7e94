<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hex_evolver</name>
  <version>0.1.0</version>
  <description>The paper's evolutionary algorithm, trial orchestration, MCAP recording and the evolve command</description>
  <maintainer email="dev@hex-evolver.local">hex-evolver developers</maintainer>
  <license>Apache-2.0</license>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>hex_common</exec_depend>
  <exec_depend>hex_sim</exec_depend>
  <exec_depend>hex_controller</exec_depend>
  <exec_depend>hex_listener</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-deap</exec_depend>
  <!-- cma (CMA-ES), mcap, mcap-ros2-support: from PyPI, pinned in requirements.txt; their rosdep keys are issue 16 -->
  <exec_depend>python3-matplotlib</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
