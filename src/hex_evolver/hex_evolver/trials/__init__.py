"""Running trials: the spec, in process or on worker graphs over ROS 2, one at a time or many (Evaluator seam)."""
