//! Reference trajectories: waypoint sets, the LIPB interpolator, net-pen pattern generators and presets.
