"""Plan results: JSON, CSV, ROS-style exports, plots, the HTML viewer."""
