//! `geometry_msgs`: points, orientations, twists, wrenches.

use crate::cdr::{CdrReader, CdrWriter, DecodeError};
use crate::message::{push_dependency, Message};
use crate::std_msgs::Header;
use serde::{Deserialize, Serialize};

/// A message of three `float64` named x, y, z.
macro_rules! xyz_message {
    ($(#[$doc:meta])* $name:ident, $type_name:literal) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
        pub struct $name {
            /// x component.
            pub x: f64,
            /// y component.
            pub y: f64,
            /// z component.
            pub z: f64,
        }

        impl $name {
            /// From an `[x, y, z]` array.
            pub fn from_array(v: [f64; 3]) -> Self {
                $name { x: v[0], y: v[1], z: v[2] }
            }

            /// As an `[x, y, z]` array.
            pub fn to_array(&self) -> [f64; 3] {
                [self.x, self.y, self.z]
            }
        }

        impl Message for $name {
            const TYPE_NAME: &'static str = $type_name;
            const FIELDS: &'static str = "float64 x\nfloat64 y\nfloat64 z\n";
            fn dependencies(_: &mut Vec<(&'static str, &'static str)>) {}
            fn encode(&self, w: &mut CdrWriter) {
                w.f64(self.x);
                w.f64(self.y);
                w.f64(self.z);
            }
            fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
                Ok($name { x: r.f64("x")?, y: r.f64("y")?, z: r.f64("z")? })
            }
        }
    };
}

xyz_message!(
    /// `geometry_msgs/msg/Point`: a position [m].
    Point,
    "geometry_msgs/msg/Point"
);
xyz_message!(
    /// `geometry_msgs/msg/Vector3`: a free vector (velocity, force, …).
    Vector3,
    "geometry_msgs/msg/Vector3"
);

/// A message of two nested messages.
macro_rules! pair_message {
    ($(#[$doc:meta])* $name:ident, $type_name:literal, $fields:literal,
     $adoc:literal $a:ident: $ta:ty, $bdoc:literal $b:ident: $tb:ty) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
        pub struct $name {
            #[doc = $adoc]
            pub $a: $ta,
            #[doc = $bdoc]
            pub $b: $tb,
        }

        impl Message for $name {
            const TYPE_NAME: &'static str = $type_name;
            const FIELDS: &'static str = $fields;
            fn dependencies(out: &mut Vec<(&'static str, &'static str)>) {
                push_dependency::<$ta>(out);
                push_dependency::<$tb>(out);
            }
            fn encode(&self, w: &mut CdrWriter) {
                self.$a.encode(w);
                self.$b.encode(w);
            }
            fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
                Ok($name { $a: <$ta>::decode(r)?, $b: <$tb>::decode(r)? })
            }
        }
    };
}

/// `geometry_msgs/msg/Quaternion`: an orientation (x, y, z, w); the default is the identity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Quaternion {
    /// i component.
    pub x: f64,
    /// j component.
    pub y: f64,
    /// k component.
    pub z: f64,
    /// Real part.
    pub w: f64,
}

impl Default for Quaternion {
    fn default() -> Self {
        Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        }
    }
}

impl Message for Quaternion {
    const TYPE_NAME: &'static str = "geometry_msgs/msg/Quaternion";
    const FIELDS: &'static str = "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n";
    fn dependencies(_: &mut Vec<(&'static str, &'static str)>) {}
    fn encode(&self, w: &mut CdrWriter) {
        w.f64(self.x);
        w.f64(self.y);
        w.f64(self.z);
        w.f64(self.w);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        Ok(Quaternion {
            x: r.f64("orientation.x")?,
            y: r.f64("orientation.y")?,
            z: r.f64("orientation.z")?,
            w: r.f64("orientation.w")?,
        })
    }
}

pair_message!(
    /// `geometry_msgs/msg/Pose`: `position` [m] and `orientation`.
    Pose,
    "geometry_msgs/msg/Pose",
    "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation\n",
    "Position [m]." position: Point,
    "Orientation (unit quaternion)." orientation: Quaternion
);
pair_message!(
    /// `geometry_msgs/msg/Twist`: `linear` [m/s] and `angular` [rad/s] velocity.
    Twist,
    "geometry_msgs/msg/Twist",
    "geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n",
    "Linear velocity [m/s]." linear: Vector3,
    "Angular velocity [rad/s]." angular: Vector3
);
pair_message!(
    /// `geometry_msgs/msg/Wrench`: `force` [N] and `torque` [N m].
    Wrench,
    "geometry_msgs/msg/Wrench",
    "geometry_msgs/Vector3 force\ngeometry_msgs/Vector3 torque\n",
    "Force [N]." force: Vector3,
    "Torque [N m]." torque: Vector3
);
pair_message!(
    /// `geometry_msgs/msg/WrenchStamped`: a wrench in `header.frame_id` at `header.stamp`.
    WrenchStamped,
    "geometry_msgs/msg/WrenchStamped",
    "std_msgs/Header header\ngeometry_msgs/Wrench wrench\n",
    "Stamp and frame." header: Header,
    "The wrench." wrench: Wrench
);

/// A nested message with a row-major 6×6 covariance.
macro_rules! covariance_message {
    ($(#[$doc:meta])* $name:ident, $type_name:literal, $fields:literal,
     $adoc:literal $a:ident: $ta:ty) => {
        $(#[$doc])*
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
        pub struct $name {
            #[doc = $adoc]
            pub $a: $ta,
            /// Row-major 6×6 covariance (x, y, z, rotation about x, y, z).
            #[serde(with = "crate::fixed_array")]
            pub covariance: [f64; 36],
        }

        impl Default for $name {
            fn default() -> Self {
                $name { $a: <$ta>::default(), covariance: [0.0; 36] }
            }
        }

        impl Message for $name {
            const TYPE_NAME: &'static str = $type_name;
            const FIELDS: &'static str = $fields;
            fn dependencies(out: &mut Vec<(&'static str, &'static str)>) {
                push_dependency::<$ta>(out);
            }
            fn encode(&self, w: &mut CdrWriter) {
                self.$a.encode(w);
                w.f64_array(&self.covariance);
            }
            fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
                Ok($name { $a: <$ta>::decode(r)?, covariance: r.f64_array("covariance")? })
            }
        }
    };
}

covariance_message!(
    /// `geometry_msgs/msg/PoseWithCovariance`.
    PoseWithCovariance,
    "geometry_msgs/msg/PoseWithCovariance",
    "geometry_msgs/Pose pose\nfloat64[36] covariance\n",
    "The pose." pose: Pose
);
covariance_message!(
    /// `geometry_msgs/msg/TwistWithCovariance`.
    TwistWithCovariance,
    "geometry_msgs/msg/TwistWithCovariance",
    "geometry_msgs/Twist twist\nfloat64[36] covariance\n",
    "The twist." twist: Twist
);

pair_message!(
    /// `geometry_msgs/msg/TwistWithCovarianceStamped`: a twist with its covariance in
    /// `header.frame_id` at `header.stamp` (eompc publishes its current estimate as one).
    TwistWithCovarianceStamped,
    "geometry_msgs/msg/TwistWithCovarianceStamped",
    "std_msgs/Header header\ngeometry_msgs/TwistWithCovariance twist\n",
    "Stamp and frame." header: Header,
    "The twist and its covariance." twist: TwistWithCovariance
);

pair_message!(
    /// `geometry_msgs/msg/PoseStamped`: a pose in `header.frame_id` at `header.stamp`.
    PoseStamped,
    "geometry_msgs/msg/PoseStamped",
    "std_msgs/Header header\ngeometry_msgs/Pose pose\n",
    "Stamp and frame." header: Header,
    "The pose." pose: Pose
);
pair_message!(
    /// `geometry_msgs/msg/Transform`: where a child frame is in its parent.
    Transform,
    "geometry_msgs/msg/Transform",
    "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n",
    "Origin of the child in the parent [m]." translation: Vector3,
    "Orientation of the child in the parent." rotation: Quaternion
);

/// `geometry_msgs/msg/TransformStamped`: the transform from `header.frame_id` (the parent)
/// to `child_frame_id`, as tf2 broadcasts it.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TransformStamped {
    /// Stamp, and the parent frame.
    pub header: Header,
    /// The child frame.
    pub child_frame_id: String,
    /// The child's pose in the parent.
    pub transform: Transform,
}

impl Message for TransformStamped {
    const TYPE_NAME: &'static str = "geometry_msgs/msg/TransformStamped";
    const FIELDS: &'static str =
        "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n";
    fn dependencies(out: &mut Vec<(&'static str, &'static str)>) {
        push_dependency::<Header>(out);
        push_dependency::<Transform>(out);
    }
    fn encode(&self, w: &mut CdrWriter) {
        self.header.encode(w);
        w.string(&self.child_frame_id);
        self.transform.encode(w);
    }
    fn decode(r: &mut CdrReader<'_>) -> Result<Self, DecodeError> {
        Ok(TransformStamped {
            header: Header::decode(r)?,
            child_frame_id: r.string("child_frame_id")?,
            transform: Transform::decode(r)?,
        })
    }
}
