//! What the controller knows of the sea: an extended Kalman filter on the measured pose and
//! body twist that estimates the world-frame current and a generalised force bias (offset-free
//! MPC in the sense of Pannocchia & Bemporad, 2007), and the thrust by which the controllers'
//! model carries that disturbance in its prediction.
#![deny(missing_docs)]
// Index loops mirror the filter equations (z, P and the measurement share their indices).
#![allow(clippy::needless_range_loop)]

pub mod augmented;
mod config;
mod detect;
mod ekf;
mod error;
mod offset;

pub use config::{
    CurrentComponents, Dof, EstimatorConfig, InitialUncertainty, MeasurementNoise, ProcessNoise,
};
pub use detect::disturbance_rank;
pub use ekf::{Ekf, Estimate, MAX_GAP_S};
pub use error::EstimatorError;
pub use offset::EquivalentThrust;
