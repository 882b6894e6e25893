//! The warm start of the next solve: the previous solution shifted by one stage, made to meet
//! the problem's dynamics where a plain shift leaves defects.
//!
//! A plain shift repeats the last stage (the horizon's end then misses one interval's motion)
//! and starts σ at the vehicle's projection while the shifted σ_1 is the previous solution's
//! σ_2: on the stages before the corridor's rows nothing holds σ to the vehicle, so the two
//! disagree by centimetres. In `eompc bench solver --variant eo-pf` at cruise the start's
//! constraint violation θ (the solver's verbose log) was 0.18, 0.066 of it this σ defect and
//! most of the rest the repeated end; with both mended 0.024, the new last stage's rows. The
//! bench's median solve takes 9 iterations instead of 10 (docs/measurements/energy-optimal/
//! attitude). The first steps after a shift are still short: the new last stages' lag rows
//! (±1 mm) cut them to 1–2 % while the horizon's end settles.

use super::PathFollower;
use crate::inspection::path_nlp::{INPUTS, SIGMA, THRUST};

/// σ̇ in z_k.
const RATE: usize = THRUST + INPUTS - 1;

impl PathFollower {
    /// Shift the solver's point one stage: the new last state simulated from the one before it
    /// ([`ocp::Solver::shift_stages_simulated`]) and put at its projection on the path, σ from
    /// the vehicle's projection to the first corridor stage's at an even rate.
    pub(super) fn shift_warm_start(&mut self) {
        self.solver.shift_stages_simulated(&self.nlp);
        self.retime_first_stages();
        self.settle_end_sigma();
    }

    /// σ on stages 0 … m − 1 (m the first corridor stage, where the lag row holds σ to the
    /// vehicle's projection): from σ̂ (the projection now) to σ_m at an even rate, within the
    /// rate's bounds.
    fn retime_first_stages(&mut self) {
        let m = self.nlp.first_corridor_stage();
        let h = self.config.horizon.stage_s;
        let start = self.sigma;
        let rate = self.progress_rate(start, self.solver.state(m)[SIGMA], m);
        for k in 0..m {
            let range = self.solver.layout().z(k);
            let zk = &mut self.solver.iterate_mut().z[range];
            zk[SIGMA] = start + k as f64 * h * rate;
            zk[RATE] = rate;
        }
    }

    /// σ_N at the projection of the simulated x_N (the last stage's lag row), and σ̇_{N−1}
    /// that reaches it, within the rate's bounds.
    fn settle_end_sigma(&mut self) {
        let n = self.config.horizon.stages;
        let h = self.config.horizon.stage_s;
        let before = self.solver.state(n - 1)[SIGMA];
        let last = self.solver.state(n);
        let p = [last[0], last[1], last[2]];
        let end = self
            .geometry
            .project_horizontal(&p, last[SIGMA], super::PROJECTION_WINDOW_M);
        let rate = self.progress_rate(before, end, 1);
        let (r_prev, r_last) = (self.solver.layout().z(n - 1), self.solver.layout().z(n));
        let z = &mut self.solver.iterate_mut().z;
        z[r_prev][RATE] = rate;
        z[r_last][SIGMA] = before + h * rate;
    }

    /// The even progress rate from σ = `from` to `to` over `stages` stages, within the rate's
    /// bounds [0, σ̇_max].
    fn progress_rate(&self, from: f64, to: f64, stages: usize) -> f64 {
        let span = stages as f64 * self.config.horizon.stage_s;
        ((to - from) / span).clamp(0.0, self.nlp.max_progress_rate())
    }
}
