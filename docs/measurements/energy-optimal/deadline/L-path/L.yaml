inertial_frame_id: world
waypoints:
- point: [0.0, 0.0, -5.0]
  max_forward_speed: 0.28
- point: [5.0, 0.0, -5.0]
  max_forward_speed: 0.28
- point: [5.0, 3.0, -5.0]
  max_forward_speed: 0.28
