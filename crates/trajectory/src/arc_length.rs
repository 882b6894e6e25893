//! True arc length along a path, and its inverse, for the arc-length time law.
//! Lines are exact; blends integrate ‖B′(u)‖ with composite 5-point Gauss–Legendre and are
//! inverted by safeguarded Newton steps, so positions are exact to about 1e-12 m.

use crate::path::{Path, PathPoint};
use crate::segment::Segment;
use crate::vec3::norm;

/// Sub-intervals per blend in the arc-length table.
const INTERVALS: usize = 32;

/// Gauss–Legendre 5-point nodes and weights on [0, 1].
const GL_NODES: [f64; 5] = [
    0.046_910_077_030_668_004,
    0.230_765_344_947_158_45,
    0.5,
    0.769_234_655_052_841_6,
    0.953_089_922_969_332,
];
const GL_WEIGHTS: [f64; 5] = [
    0.118_463_442_528_094_54,
    0.239_314_335_249_683_23,
    0.284_444_444_444_444_45,
    0.239_314_335_249_683_23,
    0.118_463_442_528_094_54,
];

/// Cumulative arc length of each segment, with a table per blend.
#[derive(Debug, Clone, PartialEq)]
pub struct ArcLength {
    /// Distance along the path at the start of each segment; the last entry is the total.
    start_of: Vec<f64>,
    /// For a blend: arc length at u = i / INTERVALS, i = 0..=INTERVALS. Empty for lines.
    tables: Vec<Vec<f64>>,
}

/// ∫ₐᵇ ‖dx/du‖ du on one segment.
pub fn segment_length_between(segment: &Segment, a: f64, b: f64) -> f64 {
    let h = b - a;
    GL_NODES
        .iter()
        .zip(GL_WEIGHTS)
        .map(|(x, w)| w * norm(segment.derivative(a + x * h)))
        .sum::<f64>()
        * h
}

impl ArcLength {
    /// Integrate the lengths of all segments of `path`.
    pub fn new(path: &Path) -> ArcLength {
        let mut start_of = vec![0.0];
        let mut tables = Vec::with_capacity(path.segments().len());
        for segment in path.segments() {
            let (length, table) = match segment {
                Segment::Line { .. } => (segment.nominal_length(), Vec::new()),
                Segment::Blend(_) => {
                    let mut table = vec![0.0; INTERVALS + 1];
                    for i in 0..INTERVALS {
                        let (a, b) = (
                            i as f64 / INTERVALS as f64,
                            (i + 1) as f64 / INTERVALS as f64,
                        );
                        table[i + 1] = table[i] + segment_length_between(segment, a, b);
                    }
                    (table[INTERVALS], table)
                }
            };
            let last = *start_of.last().unwrap_or(&0.0);
            start_of.push(last + length);
            tables.push(table);
        }
        ArcLength { start_of, tables }
    }

    /// Total arc length of the path, m.
    pub fn total(&self) -> f64 {
        *self.start_of.last().unwrap_or(&0.0)
    }

    /// Arc length of one segment, m.
    pub fn segment_length(&self, segment: usize) -> f64 {
        self.start_of[segment + 1] - self.start_of[segment]
    }

    /// The path point at distance `sigma` from the start (clamped to [0, total]).
    pub fn locate(&self, path: &Path, sigma: f64) -> PathPoint {
        let sigma = sigma.clamp(0.0, self.total());
        let count = path.segments().len();
        // The last segment whose start is at or before sigma.
        let segment = (self.start_of.partition_point(|&d| d <= sigma)).clamp(1, count) - 1;
        let local = sigma - self.start_of[segment];
        let length = self.segment_length(segment);
        let u = match &path.segments()[segment] {
            Segment::Line { .. } => (local / length).clamp(0.0, 1.0),
            blend @ Segment::Blend(_) => invert_blend(blend, &self.tables[segment], local),
        };
        PathPoint { segment, u }
    }
}

/// u with arc length `local` from the blend's start.
fn invert_blend(blend: &Segment, table: &[f64], local: f64) -> f64 {
    let i = table.partition_point(|&d| d <= local).clamp(1, INTERVALS) - 1;
    let (mut lo, mut hi) = (
        i as f64 / INTERVALS as f64,
        (i + 1) as f64 / INTERVALS as f64,
    );
    let u_start = lo;
    let target = local - table[i];
    let span = table[i + 1] - table[i];
    let mut u = lo + (hi - lo) * (target / span).clamp(0.0, 1.0);
    for _ in 0..50 {
        let f = segment_length_between(blend, u_start, u) - target;
        if f > 0.0 {
            hi = u;
        } else {
            lo = u;
        }
        let newton = u - f / norm(blend.derivative(u));
        let converged = f.abs() < 1e-12;
        u = if newton >= lo && newton <= hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        // One Newton step past 1e-12 m lands at rounding level.
        if converged {
            break;
        }
    }
    u
}
