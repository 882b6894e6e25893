//! What a net-pen inspection asks of a vehicle, shared by the whole-mission planner (crate
//! `plan`) and the energy-optimal path follower: the limits, the thrusters' electrical power
//! as a smooth cost, the corridor constraints with their derivatives, and a plan as data.

pub mod corridor;
pub mod energy;
pub mod limits;
pub mod plan;

pub use corridor::{CorridorPoint, StageIndex};
pub use energy::ThrusterPower;
pub use limits::InspectionLimits;
pub use plan::{Plan, PlanError};
