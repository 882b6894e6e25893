//! Every message type decodes to what was encoded, and its `ros2msg` definition lists each
//! nested type once, after rosbag2's separator.

use rosmsg::message::DEFINITION_SEPARATOR;
use rosmsg::*;

fn round_trip<M: Message + PartialEq + std::fmt::Debug>(msg: M) {
    let bytes = msg.to_cdr();
    assert_eq!(&bytes[..4], &[0, 1, 0, 0]);
    assert_eq!(M::from_cdr(&bytes).unwrap(), msg, "{}", M::TYPE_NAME);
}

#[test]
fn all_types_round_trip() {
    let stamp = Time {
        sec: 1_700_000_000,
        nanosec: 123_456_789,
    };
    round_trip(stamp);
    round_trip(Header::new(stamp, "wörld"));
    round_trip(Empty::default());
    round_trip(Float64MultiArray::vector(
        "thrust_n",
        &[-800.0, 0.0, 1e-300, 3.5, 7.0, -0.0],
    ));
    round_trip(FloatStamped {
        header: Header::new(stamp, ""),
        data: -173.6,
    });
    round_trip(Point::from_array([1.0, 2.0, 3.0]));
    round_trip(Vector3::from_array([-1.0, 0.5, 1e9]));
    round_trip(quaternion_from_euler([0.1, -0.2, 2.9]));
    let mut odom = odometry_from_state(
        stamp,
        "world",
        "rexrov2/base_link",
        &[
            33.75, 0.0, -1.0, 0.01, -0.02, 1.57, 0.28, 0.0, 0.01, 0.0, 0.0, 0.05,
        ],
    );
    for (i, c) in odom.pose.covariance.iter_mut().enumerate() {
        *c = i as f64;
    }
    round_trip(odom);
    round_trip(WrenchStamped::default());
    let mut status = DiagnosticStatus::new(
        Level::Error,
        "rexrov2/eompc: controller",
        "stale",
        "rexrov2",
    );
    status.push("iterations", 12);
    status.push("solve_time_us", 1234.5);
    round_trip(DiagnosticArray {
        header: Header::new(stamp, ""),
        status: vec![status.clone(), DiagnosticStatus::default()],
    });
    round_trip(status);
    let pose = odometry_from_state(
        stamp,
        "world",
        "",
        &[1.0, -2.0, -3.0, 0.1, 0.2, 0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    )
    .pose
    .pose;
    let pose_stamped = PoseStamped {
        header: Header::new(stamp, "world"),
        pose: pose.clone(),
    };
    round_trip(pose_stamped.clone());
    let position = pose.position;
    let orientation = pose.orientation;
    round_trip(Path {
        header: Header::new(stamp, "world"),
        poses: vec![pose_stamped.clone(), PoseStamped::default(), pose_stamped],
    });
    let transform = TransformStamped {
        header: Header::new(stamp, "world"),
        child_frame_id: "rexrov2/base_link".into(),
        transform: Transform {
            translation: Vector3::from_array(position.to_array()),
            rotation: orientation,
        },
    };
    round_trip(transform.clone());
    round_trip(TFMessage {
        transforms: vec![transform, TransformStamped::default()],
    });
    round_trip(TFMessage::default());
}

#[test]
fn dds_type_names() {
    assert_eq!(Odometry::dds_type_name(), "nav_msgs::msg::dds_::Odometry_");
    assert_eq!(
        FloatStamped::dds_type_name(),
        "uuv_gazebo_ros_plugins_msgs::msg::dds_::FloatStamped_"
    );
    assert_eq!(dds_type_name("no_slashes"), "no_slashes");
}

#[test]
fn float_stamped_definition_is_exact() {
    let expected = format!(
        "std_msgs/Header header\nfloat64 data\n{DEFINITION_SEPARATOR}\nMSG: std_msgs/msg/Header\n\
builtin_interfaces/Time stamp\nstring frame_id\n{DEFINITION_SEPARATOR}\n\
MSG: builtin_interfaces/msg/Time\nint32 sec\nuint32 nanosec\n"
    );
    assert_eq!(FloatStamped::definition(), expected);
    assert_eq!(DEFINITION_SEPARATOR.len(), 80);
}

#[test]
fn odometry_definition_lists_each_nested_type_once() {
    let text = Odometry::definition();
    let nested = [
        "std_msgs/msg/Header",
        "builtin_interfaces/msg/Time",
        "geometry_msgs/msg/PoseWithCovariance",
        "geometry_msgs/msg/Pose",
        "geometry_msgs/msg/Point",
        "geometry_msgs/msg/Quaternion",
        "geometry_msgs/msg/TwistWithCovariance",
        "geometry_msgs/msg/Twist",
        "geometry_msgs/msg/Vector3",
    ];
    for name in nested {
        assert_eq!(
            text.matches(&format!("\nMSG: {name}\n")).count(),
            1,
            "{name}"
        );
    }
    assert_eq!(text.matches(DEFINITION_SEPARATOR).count(), nested.len());
    assert!(text.starts_with("std_msgs/Header header\nstring child_frame_id\n"));
    // Every field type named in the text is either primitive or has its own section.
    for line in text
        .lines()
        .filter(|l| !l.starts_with("MSG:") && !l.starts_with('='))
    {
        let ty = line.split_whitespace().next().unwrap_or("");
        let ty = ty.trim_end_matches("[]").split('[').next().unwrap_or("");
        if let Some((pkg, name)) = ty.split_once('/') {
            let full = format!("{pkg}/msg/{name}");
            assert!(text.contains(&format!("MSG: {full}\n")), "{full} missing");
        }
    }
}
