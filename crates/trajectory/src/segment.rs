//! One piece of an LIPB path: a straight line or a quintic blend, parametrised by u ∈ [0, 1].

use crate::blend::QuinticBlend;
use crate::vec3::{distance, lerp, sub, Vec3};

/// A path segment (UUV Simulator's `LineSegment` or `BezierCurve`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Segment {
    /// x(u) = (1 − u) start + u end.
    Line {
        /// Where the line starts.
        start: Vec3,
        /// Where the line ends.
        end: Vec3,
    },
    /// A quintic Bézier blend at an interior waypoint.
    Blend(QuinticBlend),
}

impl Segment {
    /// Position at u (clamped to [0, 1]).
    pub fn point(&self, u: f64) -> Vec3 {
        match self {
            Segment::Line { start, end } => lerp(*start, *end, u.clamp(0.0, 1.0)),
            Segment::Blend(b) => b.point(u),
        }
    }

    /// dx/du at u.
    pub fn derivative(&self, u: f64) -> Vec3 {
        match self {
            Segment::Line { start, end } => sub(*end, *start),
            Segment::Blend(b) => b.derivative(u),
        }
    }

    /// The length LIPB uses to place the knots: ‖end − start‖ for a line, α for a blend
    /// (`BezierCurve.get_length` = 5‖P1 − P0‖, an approximation of the arc length).
    pub fn nominal_length(&self) -> f64 {
        match self {
            Segment::Line { start, end } => distance(*start, *end),
            Segment::Blend(b) => b.alpha,
        }
    }

    /// True for a blend.
    pub fn is_blend(&self) -> bool {
        matches!(self, Segment::Blend(_))
    }
}
