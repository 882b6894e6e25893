//! Figures and reports, in two parts:
//! - [`draw`]: the drawing primitives — a figure written once per backend as PNG and SVG of
//!   the same content, panels with one shared key, line charts, series thinned for print,
//!   palette and style, and the path drawings (top view, 3-D). Text uses an embedded DejaVu
//!   Sans through plotters' pure-Rust `ab_glyph` path (no fontconfig or freetype).
//! - [`study`]: the study's content — its runs checked into a [`Reproduction`], Tables 3–7
//!   beside the paper's ([`study::tables`]), Figs. 5–18 ([`study::figures`]), the convexity
//!   test of §4.1 ([`study::convexity`]), the findings computed from the runs
//!   ([`study::findings`]) and `report.md` ([`study::report`]).
//! - [`plan`]: a whole-mission plan's figures (speed along the path, power, from above).
//! - [`campaign`]: a fault campaign's `report.md` and figures (MAE CDF, energy histogram,
//!   misses by fault).

#![deny(missing_docs)]

pub mod campaign;
pub mod draw;
pub mod error;
pub mod plan;
pub mod reference_csv;
pub mod study;

pub use draw::figure::{save, Figure, FigureFiles};
pub use draw::line_chart::{LineChart, Series};
pub use draw::panel_figure::{Bound, Line, Panel, PanelFigure};
pub use draw::trajectory_figures::{TopView, Track, TrajectoryDrawing, View3d};
pub use error::{DrawError, ReportError};
pub use study::quantity::Quantity;
pub use study::reproduction::{Reproduction, ReproductionError};
