//! Figures and reports. Every figure is drawn once per backend and written as PNG and SVG of
//! the same content; text uses an embedded DejaVu Sans through plotters' pure-Rust `ab_glyph`
//! path (no fontconfig or freetype on the machine).
//!
//! The study's reproduction: collect the runs in a [`Reproduction`] (one [`RunData`] per
//! controller and current), then [`tables::write_tables`] (Tables 3–7, ours beside
//! [`paper`]'s, Markdown and CSV), [`figures::write_figures`] (Figs. 5–18, PNG and SVG) and
//! [`convexity::convexity_test`] (§4.1).

#![deny(missing_docs)]

pub mod clip;
pub mod convexity;
pub mod error;
pub mod figure;
pub mod figures;
pub mod findings;
pub mod font;
pub mod key;
pub mod line_chart;
pub mod palette;
pub mod panel_figure;
pub mod paper;
pub mod quantity;
pub mod reference_csv;
pub mod reproduction;
pub mod reproduction_report;
pub mod series;
pub mod style;
pub mod synthetic;
pub mod tables;
pub mod trajectory_figures;

pub use error::{DrawError, ReportError};
pub use figure::{save, Figure, FigureFiles};
pub use line_chart::{LineChart, Series};
pub use panel_figure::{Bound, Line, Panel, PanelFigure};
pub use quantity::Quantity;
pub use reproduction::{Reproduction, ReproductionError, RunData};
pub use trajectory_figures::{TopView, Track, TrajectoryDrawing, View3d};
