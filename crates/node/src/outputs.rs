//! The controller's publishers and how one cycle is put on the wire.

use crate::cycle::CycleResult;
use crate::error::NodeError;
use rosio::ros2_client::Publisher;
use rosio::{RosNode, Topics, THRUSTERS};
use rosmsg::{
    odometry_from_state, DiagnosticArray, Float64MultiArray, FloatStamped, Header, Odometry, Time,
    Twist, TwistWithCovariance, TwistWithCovarianceStamped, Vector3, Wrench, WrenchStamped,
};

/// Every publisher of the controller node.
pub struct Outputs {
    thrusters: Vec<Publisher<FloatStamped>>,
    thrust: Publisher<Float64MultiArray>,
    wrench: Publisher<WrenchStamped>,
    reference: Publisher<Odometry>,
    diagnostics: Publisher<DiagnosticArray>,
    current_estimate: Publisher<TwistWithCovarianceStamped>,
    world_frame: String,
    body_frame: String,
    errors: u64,
}

impl Outputs {
    /// Create the publishers on `node`.
    pub fn new(
        node: &mut RosNode,
        topics: &Topics,
        world_frame: &str,
        body_frame: &str,
    ) -> Result<Outputs, NodeError> {
        let thrusters = (0..THRUSTERS)
            .map(|i| node.publisher(&topics.thruster_input(i)))
            .collect::<Result<_, _>>()?;
        Ok(Outputs {
            thrusters,
            thrust: node.publisher(&topics.thrust())?,
            wrench: node.publisher(&topics.wrench())?,
            reference: node.publisher(&topics.reference())?,
            diagnostics: node.publisher(&topics.diagnostics())?,
            current_estimate: node.publisher(&topics.current_estimate())?,
            world_frame: world_frame.into(),
            body_frame: body_frame.into(),
            errors: 0,
        })
    }

    fn count<T, E>(&mut self, r: Result<T, E>) {
        if r.is_err() {
            self.errors += 1;
        }
    }

    /// The commands: rotor speeds on the six thruster topics, then f_T and the wrench.
    pub fn publish_command(&mut self, stamp: Time, result: &CycleResult) {
        for i in 0..THRUSTERS {
            let msg = FloatStamped {
                header: Header::new(stamp, ""),
                data: result.rotor_speed[i],
            };
            let r = self.thrusters[i].publish(msg);
            self.count(r);
        }
        let r = self
            .thrust
            .publish(Float64MultiArray::vector("thrust_n", &result.thrust));
        self.count(r);
        let w = &result.wrench;
        let r = self.wrench.publish(WrenchStamped {
            header: Header::new(stamp, self.body_frame.clone()),
            wrench: Wrench {
                force: Vector3::from_array([w[0], w[1], w[2]]),
                torque: Vector3::from_array([w[3], w[4], w[5]]),
            },
        });
        self.count(r);
    }

    /// The target of the cycle.
    pub fn publish_reference(&mut self, stamp: Time, target: &[f64; 12]) {
        let msg = odometry_from_state(stamp, &self.world_frame, &self.body_frame, target);
        let r = self.reference.publish(msg);
        self.count(r);
    }

    /// The controller's current estimate in the world frame (linear part; m/s, variances on
    /// the diagonal), if its law has an estimator.
    pub fn publish_current_estimate(&mut self, stamp: Time, result: &CycleResult) {
        let Some((v, sd)) = result.command.as_ref().and_then(|c| c.current_estimate) else {
            return;
        };
        let mut covariance = [0.0; 36];
        for i in 0..3 {
            covariance[i * 7] = sd[i] * sd[i];
        }
        let msg = TwistWithCovarianceStamped {
            header: Header::new(stamp, self.world_frame.clone()),
            twist: TwistWithCovariance {
                twist: Twist {
                    linear: Vector3::from_array(v),
                    angular: Vector3::default(),
                },
                covariance,
            },
        };
        let r = self.current_estimate.publish(msg);
        self.count(r);
    }

    /// The cycle's diagnostics.
    pub fn publish_diagnostics(&mut self, msg: DiagnosticArray) {
        let r = self.diagnostics.publish(msg);
        self.count(r);
    }

    /// Publications that failed so far.
    pub fn errors(&self) -> u64 {
        self.errors
    }
}
