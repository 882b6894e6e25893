//! The world the controllers are tested in: plant simulator, ocean current, closed-loop runner, logs and metrics.

pub mod closed_loop;
pub mod current;
pub mod plant;
pub mod record;
