//! The recorder: ROS 2 messages into the MCAP file of a bag folder, counted per topic for the
//! folder's `metadata.yaml`.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::PathBuf;

use rosmsg::{
    odometry_from_state, quaternion_from_euler, DiagnosticArray, DiagnosticStatus,
    Float64MultiArray, FloatStamped, Header, Message, Odometry, Path, Point, Pose, PoseStamped,
    TFMessage, Time, Transform, TransformStamped, Vector3,
};

use super::bag::BagFolder;
use super::metadata::{BagMetadata, Qos, TopicCount};
use super::{topics, CycleDiagnostics, RecordError, RecorderOptions};

type Writer = mcap::Writer<BufWriter<File>>;

/// The topics of a recording, as indices into the recorder's counts.
struct Channels {
    odometry: usize,
    transform: usize,
    reference: usize,
    path: usize,
    thrusters: Vec<usize>,
    thrust: usize,
    thruster_power: usize,
    tracking_error: usize,
    cycle: usize,
    diagnostics: usize,
}

/// A topic of the file: its MCAP channel and what was written on it.
struct Topic {
    channel: u16,
    count: TopicCount,
}

/// Records a run as a ROS 2 bag folder (MCAP storage).
pub struct McapRecorder {
    writer: Option<Writer>,
    channels: Channels,
    topics: Vec<Topic>,
    options: RecorderOptions,
    bag: BagFolder,
    sequence: u32,
    /// Log times of the first and the last message [ns since the epoch].
    span: Option<(u64, u64)>,
}

/// The log time of run time `t` [s]: `start_ns` + t in nanoseconds.
fn log_time(start_ns: u64, t: f64) -> Result<u64, RecordError> {
    if (0.0..1.8e10).contains(&t) {
        Ok(start_ns + (t * 1e9).round() as u64)
    } else {
        Err(RecordError::BadTime { t })
    }
}

fn add_topic<M: Message>(
    w: &mut Writer,
    topics: &mut Vec<Topic>,
    name: String,
) -> Result<usize, String> {
    let meta: BTreeMap<String, String> =
        [("offered_qos_profiles".to_string(), Qos::yaml(""))].into();
    let schema = w
        .add_schema(M::TYPE_NAME, "ros2msg", M::definition().as_bytes())
        .map_err(|e| e.to_string())?;
    let channel = w
        .add_channel(schema, &name, "cdr", &meta)
        .map_err(|e| e.to_string())?;
    topics.push(Topic {
        channel,
        count: TopicCount {
            name,
            type_name: M::TYPE_NAME.into(),
            count: 0,
        },
    });
    Ok(topics.len() - 1)
}

impl McapRecorder {
    /// Record to the bag folder `path` with the default options.
    pub fn create(path: impl AsRef<std::path::Path>) -> Result<McapRecorder, RecordError> {
        Self::create_with(path, RecorderOptions::default())
    }

    /// Record to the bag folder `path` (written as `<path>.partial/` until finished).
    pub fn create_with(
        path: impl AsRef<std::path::Path>,
        options: RecorderOptions,
    ) -> Result<McapRecorder, RecordError> {
        if options.start_time_ns > super::clock::MAX_START_NS {
            return Err(RecordError::BadStartTime {
                ns: options.start_time_ns,
            });
        }
        let bag = BagFolder::create(path.as_ref())?;
        let file_path = bag.storage_path();
        let file = File::create(&file_path).map_err(|e| RecordError::Io {
            path: file_path.clone(),
            reason: e.to_string(),
        })?;
        let mut topics = Vec::new();
        let (writer, channels) =
            Self::open(BufWriter::new(file), &options, &mut topics).map_err(|reason| {
                RecordError::Mcap {
                    path: file_path,
                    reason,
                }
            })?;
        Ok(McapRecorder {
            writer: Some(writer),
            channels,
            topics,
            options,
            bag,
            sequence: 0,
            span: None,
        })
    }

    fn open(
        out: BufWriter<File>,
        o: &RecorderOptions,
        topics: &mut Vec<Topic>,
    ) -> Result<(Writer, Channels), String> {
        let mut w = mcap::WriteOptions::new()
            .compression(None)
            .profile("ros2")
            .library(concat!("eompc ", env!("CARGO_PKG_VERSION")))
            .create(out)
            .map_err(|e| e.to_string())?;
        let ns = o.namespace.trim_end_matches('/');
        let odometry = add_topic::<Odometry>(&mut w, topics, format!("{ns}{}", topics::POSE))?;
        let transform = add_topic::<TFMessage>(&mut w, topics, topics::TF.into())?;
        let reference =
            add_topic::<Odometry>(&mut w, topics, format!("{ns}{}", topics::REFERENCE))?;
        let path = add_topic::<Path>(&mut w, topics, format!("{ns}{}", topics::PATH))?;
        let thrusters = if o.rotor_coefficient.is_some() {
            (0..6)
                .map(|i| {
                    add_topic::<FloatStamped>(
                        &mut w,
                        topics,
                        format!("{ns}/thrusters/id_{i}/input"),
                    )
                })
                .collect::<Result<_, _>>()?
        } else {
            Vec::new()
        };
        let mut array = |w: &mut Writer, topic: &str| {
            add_topic::<Float64MultiArray>(w, topics, format!("{ns}{topic}"))
        };
        let thrust = array(&mut w, topics::THRUST)?;
        let thruster_power = array(&mut w, topics::THRUSTER_POWER)?;
        let tracking_error = array(&mut w, topics::TRACKING_ERROR)?;
        let cycle = array(&mut w, topics::CYCLE)?;
        let diagnostics =
            add_topic::<DiagnosticArray>(&mut w, topics, format!("{ns}{}", topics::DIAGNOSTICS))?;
        Ok((
            w,
            Channels {
                odometry,
                transform,
                reference,
                path,
                thrusters,
                thrust,
                thruster_power,
                tracking_error,
                cycle,
                diagnostics,
            },
        ))
    }

    /// The header stamp of run time `t` (the bag's clock).
    fn stamp(&self, t: f64) -> Result<Time, RecordError> {
        let ns = log_time(self.options.start_time_ns, t)?;
        Ok(Time::from_nanos(i64::try_from(ns).unwrap_or(i64::MAX)))
    }

    fn write<M: Message>(&mut self, topic: usize, t: f64, msg: &M) -> Result<(), RecordError> {
        let time = log_time(self.options.start_time_ns, t)?;
        let writer = self.writer.as_mut().ok_or(RecordError::Closed)?;
        let header = mcap::records::MessageHeader {
            channel_id: self.topics[topic].channel,
            sequence: self.sequence,
            log_time: time,
            publish_time: time,
        };
        if let Err(e) = writer.write_to_known_channel(&header, &msg.to_cdr()) {
            // Keep what was written: the partial folder stays for a look.
            self.writer = None;
            return Err(RecordError::Mcap {
                path: self.bag.partial.clone(),
                reason: e.to_string(),
            });
        }
        self.sequence = self.sequence.wrapping_add(1);
        self.topics[topic].count.count += 1;
        self.span = Some(match self.span {
            None => (time, time),
            Some((first, last)) => (first.min(time), last.max(time)),
        });
        Ok(())
    }

    /// The measured vehicle state ζ at t, on `pose_gt`.
    pub fn record_odometry(&mut self, t: f64, state: &[f64; 12]) -> Result<(), RecordError> {
        let o = &self.options;
        let msg = odometry_from_state(self.stamp(t)?, &o.world_frame, &o.body_frame, state);
        self.write(self.channels.odometry, t, &msg)
    }

    /// The vehicle's pose at t as the transform world → body, on `/tf`.
    pub fn record_transform(&mut self, t: f64, state: &[f64; 12]) -> Result<(), RecordError> {
        let o = &self.options;
        let msg = TFMessage {
            transforms: vec![TransformStamped {
                header: Header::new(self.stamp(t)?, &o.world_frame),
                child_frame_id: o.body_frame.clone(),
                transform: Transform {
                    translation: Vector3::from_array([state[0], state[1], state[2]]),
                    rotation: quaternion_from_euler([state[3], state[4], state[5]]),
                },
            }],
        };
        self.write(self.channels.transform, t, &msg)
    }

    /// The target ζ_d at t, on `eompc/reference`.
    pub fn record_reference(&mut self, t: f64, state: &[f64; 12]) -> Result<(), RecordError> {
        let o = &self.options;
        let msg = odometry_from_state(self.stamp(t)?, &o.world_frame, &o.body_frame, state);
        self.write(self.channels.reference, t, &msg)
    }

    /// The reference path, at t, on `eompc/path`: one pose per (time, ζ_d) in `poses`.
    pub fn record_path(&mut self, t: f64, poses: &[(f64, [f64; 12])]) -> Result<(), RecordError> {
        let frame = self.options.world_frame.clone();
        let poses = poses
            .iter()
            .map(|(tk, s)| {
                Ok(PoseStamped {
                    header: Header::new(self.stamp(*tk)?, &frame),
                    pose: Pose {
                        position: Point::from_array([s[0], s[1], s[2]]),
                        orientation: quaternion_from_euler([s[3], s[4], s[5]]),
                    },
                })
            })
            .collect::<Result<_, RecordError>>()?;
        let msg = Path {
            header: Header::new(self.stamp(t)?, &frame),
            poses,
        };
        self.write(self.channels.path, t, &msg)
    }

    /// The thrust command f_T at t: on `eompc/thrust`, and as rotor speeds on the thruster
    /// inputs when the options have C_T.
    pub fn record_thrust(&mut self, t: f64, thrust: &[f64; 6]) -> Result<(), RecordError> {
        self.write(
            self.channels.thrust,
            t,
            &Float64MultiArray::vector(topics::THRUST_LABEL, thrust),
        )?;
        if let Some(c_t) = self.options.rotor_coefficient {
            for (i, f) in thrust.iter().enumerate() {
                let msg = FloatStamped {
                    header: Header::new(self.stamp(t)?, ""),
                    data: (f.abs() / c_t).sqrt().copysign(*f),
                };
                self.write(self.channels.thrusters[i], t, &msg)?;
            }
        }
        Ok(())
    }

    /// Each thruster's electrical power at t [W], on `eompc/thruster_power`.
    pub fn record_thruster_power(&mut self, t: f64, power: &[f64; 6]) -> Result<(), RecordError> {
        let msg = Float64MultiArray::vector(topics::THRUSTER_POWER_LABEL, power);
        self.write(self.channels.thruster_power, t, &msg)
    }

    /// The tracking errors at t (position m, orientation °, linear m/s, angular rad/s), on
    /// `eompc/tracking_error`.
    pub fn record_tracking_error(&mut self, t: f64, errors: &[f64; 4]) -> Result<(), RecordError> {
        let msg = Float64MultiArray::vector(topics::TRACKING_ERROR_LABEL, errors);
        self.write(self.channels.tracking_error, t, &msg)
    }

    /// A control cycle's report at t: on `eompc/diagnostics`, and its numbers on `eompc/cycle`.
    pub fn record_diagnostics(
        &mut self,
        t: f64,
        cycle: &CycleDiagnostics,
    ) -> Result<(), RecordError> {
        let ns = self.options.namespace.trim_matches('/').to_string();
        let status = cycle.to_status(&format!("{ns}/eompc: controller"), &ns);
        self.record_status(t, status)?;
        let msg = Float64MultiArray::vector(topics::CYCLE_LABEL, &cycle.numbers());
        self.write(self.channels.cycle, t, &msg)
    }

    /// Any diagnostic status at t, on `eompc/diagnostics`.
    pub fn record_status(&mut self, t: f64, status: DiagnosticStatus) -> Result<(), RecordError> {
        let msg = DiagnosticArray {
            header: Header::new(self.stamp(t)?, ""),
            status: vec![status],
        };
        self.write(self.channels.diagnostics, t, &msg)
    }

    /// What the bag holds so far: its file, time span and each topic's count.
    pub fn metadata(&self) -> BagMetadata {
        let (first, last) = self.span.unwrap_or((0, 0));
        BagMetadata {
            file: self.bag.file_name.clone(),
            starting_time_ns: first,
            duration_ns: last - first,
            topics: self.topics.iter().map(|t| t.count.clone()).collect(),
        }
    }

    /// Write the MCAP summary and `metadata.yaml`, and give the folder its name.
    pub fn finish(mut self) -> Result<PathBuf, RecordError> {
        self.close()?;
        self.bag.complete()
    }

    /// Finish the MCAP file and write `metadata.yaml`, still in the partial folder.
    fn close(&mut self) -> Result<(), RecordError> {
        let mut writer = self.writer.take().ok_or(RecordError::Closed)?;
        let file_path = self.bag.storage_path();
        let io = |reason: String| RecordError::Io {
            path: file_path.clone(),
            reason,
        };
        writer.finish().map_err(|e| RecordError::Mcap {
            path: file_path.clone(),
            reason: e.to_string(),
        })?;
        let file = writer
            .into_inner()
            .into_inner()
            .map_err(|e| io(e.error().to_string()))?;
        file.sync_all().map_err(|e| io(e.to_string()))?;
        drop(file);
        self.bag.write_metadata(&self.metadata())
    }
}

impl Drop for McapRecorder {
    /// A recorder dropped unfinished (an error or a panic in the run) closes its file and
    /// writes `metadata.yaml` but leaves the folder under its `.partial` name.
    fn drop(&mut self) {
        if self.writer.is_some() {
            let _ = self.close();
        }
    }
}
