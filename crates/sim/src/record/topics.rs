//! The topics of a recording (after the namespace, `/rexrov2`, but for `/tf`) and the labels
//! of their arrays. The same names as the ROS 2 node's where the node has the topic.

/// nav_msgs/Odometry: the measured state ζ, UUV Simulator's ground-truth topic.
pub const POSE: &str = "/pose_gt";
/// tf2_msgs/TFMessage: world → body, the vehicle's pose for 3-D views.
pub const TF: &str = "/tf";
/// nav_msgs/Odometry: the reference ζ_d(t).
pub const REFERENCE: &str = "/eompc/reference";
/// nav_msgs/Path: the whole reference path, once at the start.
pub const PATH: &str = "/eompc/path";
/// std_msgs/Float64MultiArray: the thrust command f_T [N].
pub const THRUST: &str = "/eompc/thrust";
/// std_msgs/Float64MultiArray: each thruster's electrical power (Eq. 34, actual thrust) [W].
pub const THRUSTER_POWER: &str = "/eompc/thruster_power";
/// std_msgs/Float64MultiArray: the four tracking-error norms of Eq. 36.
pub const TRACKING_ERROR: &str = "/eompc/tracking_error";
/// std_msgs/Float64MultiArray: a control cycle's numbers ([`CYCLE_LABEL`]).
pub const CYCLE: &str = "/eompc/cycle";
/// diagnostic_msgs/DiagnosticArray: a control cycle's report.
pub const DIAGNOSTICS: &str = "/eompc/diagnostics";

/// The dimension label of [`THRUST`].
pub const THRUST_LABEL: &str = "thrust_n";
/// The dimension label of [`THRUSTER_POWER`].
pub const THRUSTER_POWER_LABEL: &str = "thruster_power_w";
/// The dimension label of [`TRACKING_ERROR`]: its elements, in order (as `log.csv`'s columns).
pub const TRACKING_ERROR_LABEL: &str =
    "position_error_m,orientation_error_deg,linear_velocity_error_mps,angular_velocity_error_radps";
/// The dimension label of [`CYCLE`]: its elements, in order.
pub const CYCLE_LABEL: &str = "iterations,solve_time_us,system_power_w,thruster_power_w,energy_wh";
