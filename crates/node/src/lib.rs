//! The controller as a real-time ROS 2 node.
