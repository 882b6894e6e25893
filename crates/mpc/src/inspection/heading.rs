//! The heading band: the narrowest one the plan keeps to at the vehicle's projection, what the
//! heading error costs inside it, and the band the path NLP enforces at its progress point σ
//! so that it holds at the projection.

use super::corridor;
use trajectory::PathGeometry;

/// The narrowest heading band the plan keeps to at the vehicle's projection (rad): 2°. A band
/// of 0 (the study's yaw law) is this inequality plus a penalty that keeps the heading near
/// the path's ([`heading_weight`]), not an equality at every stage: the solver's exact
/// equality rows are made for a few terminal rows (one Schur complement over all of them), and
/// a near-equality inequality at every stage is a boundary an interior-point method can only
/// crawl along.
pub const MIN_HEADING_BAND: f64 = 2.0 * std::f64::consts::PI / 180.0;

/// What the heading error costs at the edge of a narrow band (W): the heading weight is at
/// least this over the band² (0.5 W at 1° off a 2° band).
pub const HEADING_EDGE_COST_W: f64 = 2.0;

/// The heading error's weight (W/rad²) for a band (rad) and the configured weight: at least
/// [`HEADING_EDGE_COST_W`] at the edge of the enforced band.
pub fn heading_weight(band: f64, configured: f64) -> f64 {
    let band = band.max(MIN_HEADING_BAND);
    configured.max(HEADING_EDGE_COST_W / (band * band))
}

/// The heading band to enforce at σ (rad) so that the heading is within `band` (at least
/// [`MIN_HEADING_BAND`]) of the path's at the vehicle's projection: σ is within
/// [`corridor::LAG_TOLERANCE_M`] of the projection along the path, over 1 − (p − P)·P″ ≥
/// 1 − [`corridor::MAX_INSIDE`], so (to first order) the projection is within
/// tolerance / (1 − MAX_INSIDE) of σ, where the path's heading moves by at most its largest
/// rate times that. On the preset (3.8 rad/m, 1 mm) the margin is 0.44°; a path that turns
/// faster than 2 rad/mm loses at most half the band to it (and the plan's check then says
/// where the heading left the band).
pub fn enforced_heading_band(band: f64, geometry: &PathGeometry) -> f64 {
    let band = band.max(MIN_HEADING_BAND);
    let reach = corridor::LAG_TOLERANCE_M / (1.0 - corridor::MAX_INSIDE);
    (band - geometry.max_yaw_rate() * reach).max(0.5 * band)
}
