//! What a net-pen inspection asks of a vehicle, shared by the whole-mission planner (crate
//! `plan`) and the energy-optimal path follower: the limits, the thrusters' electrical power
//! as a smooth cost, the corridor constraints with their derivatives, the NLP of a vehicle
//! along the path (the whole mission, or a receding horizon), and a plan as data.

pub mod corridor;
pub mod cost;
pub mod energy;
pub mod heading;
pub mod limits;
pub mod path_nlp;
pub mod plan;
pub mod progress;
pub mod regularisation;

pub use corridor::{CorridorPoint, RowCurvature, StageIndex};
pub use cost::PathCost;
pub use energy::ThrusterPower;
pub use limits::InspectionLimits;
pub use path_nlp::{Ending, PathNlp, Regularisation};
pub use plan::{Plan, PlanError};
pub use progress::{Deadline, Guidance};
