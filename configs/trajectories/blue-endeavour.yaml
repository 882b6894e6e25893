# Blue Endeavour net-pen inspection path: OUR RECONSTRUCTION, not the paper's waypoints.
# The EO-MPC paper (sec. 6.1) gives only: start [33.75, 0, -1] m, end [33.75, 0, -5] m,
# 88 waypoints, LIPB interpolation, about 7 min, max forward speed 0.28 m/s, with sharp turns,
# a half-circle and upward/downward slopes. Its waypoint list (Tun et al. 2023) is not public.
# World frame: x, y horizontal, z up; pen axis at the origin, net radius 26.75 m, depth 15 m.
# Route: out counter-clockwise 7 m off the net (with a +y current), descending; a vertical
# lawn-mower of 4 passes (2.5-6.5 m deep); a close look 4 m off the net (4 sharp turns); a climb;
# a half-circle turn outward at 74 deg; back clockwise 11 m off the net (against the current),
# down to 7 m and up to 5 m; a sharp turn in to the end point.
# Flown by default with blend radius 10 m (UUV Simulator's) and the arc-length time law at
# 0.28 m/s with 4 s ramps; LIPB's own time law would reach 0.2807 m/s on the blends.
# Written by crates/trajectory/src/presets/blue_endeavour.rs; do not edit by hand, regenerate with
#   cargo run -p trajectory --example write_presets
inertial_frame_id: world
waypoints:
- point: [33.75, 0.0, -1.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [33.723, 1.346, -1.214]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [33.643, 2.69, -1.429]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [33.509, 4.03, -1.643]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [33.321, 5.363, -1.857]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [33.081, 6.687, -2.071]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [32.788, 8.001, -2.286]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [32.443, 9.303, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [32.318, 9.727, -3.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [32.188, 10.149, -4.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [32.052, 10.569, -5.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [31.911, 10.988, -6.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [31.765, 11.405, -5.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [31.613, 11.819, -4.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [31.455, 12.232, -3.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [31.292, 12.643, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [31.124, 13.051, -3.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [30.951, 13.458, -4.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [30.772, 13.862, -5.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [30.588, 14.263, -6.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [30.399, 14.663, -5.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [30.204, 15.059, -4.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [30.004, 15.453, -3.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [29.799, 15.845, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [29.08, 17.129, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [28.305, 18.382, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [25.789, 16.748, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [25.189, 17.637, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [24.558, 18.506, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [23.897, 19.352, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [26.229, 21.24, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [25.228, 22.419, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [24.175, 23.55, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [23.071, 24.633, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [21.919, 25.664, -2.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [20.923, 26.482, -2.25]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [19.897, 27.261, -2.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [18.842, 28.001, -1.75]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [17.76, 28.699, -1.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [16.619, 29.375, -1.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [15.453, 30.004, -1.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [14.263, 30.588, -1.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [13.051, 31.124, -1.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [11.819, 31.613, -1.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [10.569, 32.052, -1.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [9.303, 32.443, -1.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [8.609, 32.8, -1.563]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [8.105, 33.395, -1.625]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [7.867, 34.139, -1.688]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [7.932, 34.916, -1.75]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [8.289, 35.61, -1.813]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [8.884, 36.114, -1.875]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [9.628, 36.352, -1.938]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [10.405, 36.288, -2.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [11.832, 35.848, -2.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [13.241, 35.352, -2.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [14.629, 34.8, -2.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [15.994, 34.195, -2.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [17.334, 33.535, -2.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [18.646, 32.823, -2.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [19.851, 32.109, -2.625]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [21.028, 31.351, -3.25]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [22.176, 30.55, -3.875]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [23.293, 29.707, -4.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [24.379, 28.823, -5.125]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [25.431, 27.899, -5.75]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [26.448, 26.937, -6.375]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [27.428, 25.938, -7.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [28.371, 24.903, -7.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [29.275, 23.834, -7.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [30.139, 22.732, -7.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [30.961, 21.599, -7.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [31.74, 20.436, -7.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [32.476, 19.245, -7.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [33.167, 18.027, -7.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [33.813, 16.785, -7.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [34.526, 15.264, -6.75]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [35.171, 13.713, -6.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [35.747, 12.134, -6.25]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [36.251, 10.532, -6.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [36.684, 8.909, -5.75]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [37.044, 7.268, -5.5]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [37.33, 5.612, -5.25]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [37.543, 3.946, -5.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [33.565, 3.528, -5.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [33.668, 2.354, -5.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [33.729, 1.178, -5.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
- point: [33.75, 0.0, -5.0]
  max_forward_speed: 0.28
  heading: 0.0
  use_fixed_heading: false
