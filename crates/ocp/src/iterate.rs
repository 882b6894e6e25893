//! The primal–dual point of the interior-point method, in flat per-stage storage.

use crate::layout::Layout;

/// A primal–dual point. Cost-related duals are in the solver's scaled units while it runs.
#[derive(Clone, Debug, Default)]
pub struct Iterate {
    /// Stage variables z_k = (x_k, u_k), flat.
    pub z: Vec<f64>,
    /// Dynamics multipliers π_k (π_0 for x_0 = x̂), flat over states.
    pub pi: Vec<f64>,
    /// Multipliers of z ≥ lower (0 where unbounded).
    pub zl: Vec<f64>,
    /// Multipliers of z ≤ upper.
    pub zu: Vec<f64>,
    /// Slacks of inequality path constraints (s = g at a solution).
    pub s: Vec<f64>,
    /// Multipliers of the path constraints (of g − s = 0, or of g = c for an equality).
    pub y: Vec<f64>,
    /// Multipliers of s ≥ g_lo.
    pub vl: Vec<f64>,
    /// Multipliers of s ≤ g_hi.
    pub vu: Vec<f64>,
}

impl Iterate {
    /// Zero point for a layout.
    pub fn new(layout: &Layout) -> Self {
        let (nz, nx, ng) = (layout.nz_total(), layout.nx_total(), layout.ng_total());
        Iterate {
            z: vec![0.0; nz],
            pi: vec![0.0; nx],
            zl: vec![0.0; nz],
            zu: vec![0.0; nz],
            s: vec![0.0; ng],
            y: vec![0.0; ng],
            vl: vec![0.0; ng],
            vu: vec![0.0; ng],
        }
    }

    /// Copy another point of the same layout (no allocation).
    pub fn copy_from(&mut self, other: &Iterate) {
        self.z.copy_from_slice(&other.z);
        self.pi.copy_from_slice(&other.pi);
        self.zl.copy_from_slice(&other.zl);
        self.zu.copy_from_slice(&other.zu);
        self.s.copy_from_slice(&other.s);
        self.y.copy_from_slice(&other.y);
        self.vl.copy_from_slice(&other.vl);
        self.vu.copy_from_slice(&other.vu);
    }
}
