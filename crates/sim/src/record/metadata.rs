//! `metadata.yaml` of a rosbag2 folder (version 9, as ROS 2 Jazzy writes it), which `ros2 bag
//! info/play` and other bag readers need beside the `.mcap` to open the folder as a bag.

/// The quality of service the recorder says each topic was offered with: ROS 2's default
/// (reliable, volatile, keep-last 10). rosbag2 `ros2 bag play` republishes with it.
pub struct Qos;

impl Qos {
    /// The profile in version 9's form, as the YAML list under `offered_qos_profiles`,
    /// each line indented by `indent`.
    pub fn yaml(indent: &str) -> String {
        [
            "- history: keep_last",
            "  depth: 10",
            "  reliability: reliable",
            "  durability: volatile",
            "  deadline:",
            "    sec: 0",
            "    nsec: 0",
            "  lifespan:",
            "    sec: 0",
            "    nsec: 0",
            "  liveliness: automatic",
            "  liveliness_lease_duration:",
            "    sec: 0",
            "    nsec: 0",
            "  avoid_ros_namespace_conventions: false",
        ]
        .iter()
        .map(|line| format!("{indent}{line}\n"))
        .collect()
    }
}

/// One topic of a bag and how many messages it holds.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TopicCount {
    /// Topic name, `/rexrov2/pose_gt`.
    pub name: String,
    /// ROS 2 type, `nav_msgs/msg/Odometry`.
    pub type_name: String,
    /// Messages written on it.
    pub count: u64,
}

/// What `metadata.yaml` says of a bag of one MCAP file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BagMetadata {
    /// The storage file, relative to the folder (`run_0.mcap`).
    pub file: String,
    /// Log time of the first message [ns since the epoch] (0 with no message).
    pub starting_time_ns: u64,
    /// Last log time less the first [ns].
    pub duration_ns: u64,
    /// The topics in the order they were added.
    pub topics: Vec<TopicCount>,
}

impl BagMetadata {
    /// Messages in the bag.
    pub fn message_count(&self) -> u64 {
        self.topics.iter().map(|t| t.count).sum()
    }

    /// The text of `metadata.yaml`.
    pub fn to_yaml(&self) -> String {
        let count = self.message_count();
        let (start, duration) = (self.starting_time_ns, self.duration_ns);
        let mut y = String::from("rosbag2_bagfile_information:\n  version: 9\n");
        y.push_str("  storage_identifier: mcap\n");
        y.push_str(&format!("  duration:\n    nanoseconds: {duration}\n"));
        y.push_str(&format!(
            "  starting_time:\n    nanoseconds_since_epoch: {start}\n"
        ));
        y.push_str(&format!("  message_count: {count}\n"));
        y.push_str("  topics_with_message_count:\n");
        for t in &self.topics {
            y.push_str("    - topic_metadata:\n");
            y.push_str(&format!("        name: {}\n", quoted(&t.name)));
            y.push_str(&format!("        type: {}\n", quoted(&t.type_name)));
            y.push_str("        serialization_format: cdr\n");
            y.push_str("        offered_qos_profiles:\n");
            y.push_str(&Qos::yaml("          "));
            y.push_str("        type_description_hash: \"\"\n");
            y.push_str(&format!("      message_count: {}\n", t.count));
        }
        y.push_str("  compression_format: \"\"\n  compression_mode: \"\"\n");
        y.push_str(&format!(
            "  relative_file_paths:\n    - {}\n",
            quoted(&self.file)
        ));
        y.push_str(&format!("  files:\n    - path: {}\n", quoted(&self.file)));
        y.push_str(&format!(
            "      starting_time:\n        nanoseconds_since_epoch: {start}\n"
        ));
        y.push_str(&format!(
            "      duration:\n        nanoseconds: {duration}\n"
        ));
        y.push_str(&format!("      message_count: {count}\n"));
        y.push_str("  custom_data: ~\n  ros_distro: \"\"\n");
        y
    }
}

/// A YAML double-quoted scalar of `s` (names may hold any character a path can).
fn quoted(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}
