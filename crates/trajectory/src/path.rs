//! The LIPB path: lines joined by quintic blends, and its knots s_k
//! (UUV Simulator `path_generator/lipb_interpolator.py`, `init_interpolator`; plant-notes §2.2–2.3).

use crate::blend::QuinticBlend;
use crate::error::TrajectoryError;
use crate::segment::Segment;
use crate::vec3::{distance, lerp, Vec3};

/// Where on the path: segment index and the segment's own parameter u ∈ [0, 1].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPoint {
    /// Index into [`Path::segments`].
    pub segment: usize,
    /// Parameter within the segment.
    pub u: f64,
}

/// Lines and blends through a waypoint list, with the normalised knots LIPB times them by.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    segments: Vec<Segment>,
    /// s_0 = 0 < s_1 < … < s_m = 1: cumulative nominal lengths over their sum.
    knots: Vec<f64>,
    /// For each segment, the waypoint it leads to (a line) or blends at (a blend).
    waypoint_of: Vec<usize>,
    nominal_length: f64,
}

impl Path {
    /// Build the LIPB path through `points` with blend radius `radius` (m).
    ///
    /// For each interior waypoint p_i the blend radius is min(R, L1/2, L2/2), where L1 is
    /// measured from the end of the previous blend and L2 = ‖p_{i+1} − p_i‖.
    pub fn lipb(points: &[Vec3], radius: f64) -> Result<Path, TrajectoryError> {
        let n = points.len();
        if n < 2 {
            return Err(TrajectoryError::TooFewWaypoints { count: n });
        }
        if !(radius.is_finite() && radius > 0.0) {
            return Err(TrajectoryError::Option {
                name: "radius",
                message: format!("must be a positive number of metres, got {radius}"),
            });
        }
        let mut segments = Vec::with_capacity(2 * n);
        let mut waypoint_of = Vec::with_capacity(2 * n);
        if n == 2 {
            segments.push(Segment::Line {
                start: points[0],
                end: points[1],
            });
            waypoint_of.push(1);
        } else {
            let mut q = points[0];
            for i in 1..n {
                let p = points[i];
                if i == n - 1 {
                    segments.push(Segment::Line { start: q, end: p });
                    waypoint_of.push(i);
                    break;
                }
                let next = points[i + 1];
                let l1 = distance(q, p);
                let l2 = distance(p, next);
                let r = radius.min(l1 / 2.0).min(l2 / 2.0);
                let a = lerp(q, p, (l1 - r) / l1);
                let b = lerp(p, next, r / l2);
                let blend =
                    QuinticBlend::new(a, p, b).ok_or(TrajectoryError::Reversal { index: i })?;
                segments.push(Segment::Line { start: q, end: a });
                segments.push(Segment::Blend(blend));
                waypoint_of.extend([i, i]);
                q = b;
            }
        }
        let lengths: Vec<f64> = segments.iter().map(Segment::nominal_length).collect();
        let nominal_length: f64 = lengths.iter().sum();
        let mut knots = Vec::with_capacity(lengths.len() + 1);
        let mut acc = 0.0;
        knots.push(0.0);
        for l in &lengths {
            acc += l;
            knots.push(acc / nominal_length);
        }
        Ok(Path {
            segments,
            knots,
            waypoint_of,
            nominal_length,
        })
    }

    /// The segments in order (2(n − 2) + 1 for n > 2 waypoints).
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// The knots s_0 = 0 … s_m = 1, one more than there are segments.
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// The waypoint index each segment leads to (line) or blends at (blend).
    pub fn waypoint_of_segment(&self) -> &[usize] {
        &self.waypoint_of
    }

    /// Σℓ: the sum of nominal lengths (α for blends), which sets LIPB's duration.
    pub fn nominal_length(&self) -> f64 {
        self.nominal_length
    }

    /// LIPB's map from s ∈ [0, 1] to a segment: the first knot k with s_k ≥ s, then
    /// u = (s − s_{k−1}) / (s_k − s_{k−1}) on segment k − 1 (`get_segment_idx`, `generate_pos`).
    pub fn locate(&self, s: f64) -> PathPoint {
        let s = s.clamp(0.0, 1.0);
        let k = if s >= 1.0 {
            self.knots.len() - 1
        } else {
            self.knots.partition_point(|&knot| knot < s)
        };
        if k == 0 {
            return PathPoint { segment: 0, u: 0.0 };
        }
        let (lo, hi) = (self.knots[k - 1], self.knots[k]);
        PathPoint {
            segment: k - 1,
            u: (s - lo) / (hi - lo),
        }
    }

    /// s of a path point: the inverse of [`Path::locate`].
    pub fn parameter(&self, at: PathPoint) -> f64 {
        let (lo, hi) = (self.knots[at.segment], self.knots[at.segment + 1]);
        lo + at.u * (hi - lo)
    }

    /// Position at a path point.
    pub fn point(&self, at: PathPoint) -> Vec3 {
        self.segments[at.segment].point(at.u)
    }

    /// Position at s (LIPB parametrisation).
    pub fn position(&self, s: f64) -> Vec3 {
        self.point(self.locate(s))
    }
}
