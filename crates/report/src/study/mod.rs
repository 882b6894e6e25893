//! The study's content: its runs, the paper's numbers, the tables, the figures, the convexity
//! test, the findings, the report and what lies beyond the study (EO-PF and the plan).

pub mod beyond;
pub mod convexity;
pub mod figures;
pub mod findings;
pub mod paper;
pub mod quantity;
pub mod report;
pub mod reproduction;
pub mod setup;
pub mod synthetic;
pub mod tables;
pub mod write;
