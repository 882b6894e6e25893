//! A vehicle along an inspection path as a multi-stage OCP on N stages of h seconds — the
//! whole mission for the planner (crate `plan`, [`Ending::AtRest`] at the path's end), or a
//! receding horizon for the energy-optimal path follower ([`Ending::Open`], its progress
//! guided by the plan's schedule):
//!
//! ```text
//! min  Σ_k h [Σ_j P̃(f_j,k) + w_lag lag_k²]                   (Eq. 34 per thruster, smoothed)
//! s.t. ζ_{k+1} = F(ζ_k, f_k; h)    RK4 of the controllers' model (in a known current)
//!      σ_{k+1} = σ_k + h v_k,   0 ≤ v_k                        (progress along the path)
//!      ‖p_k − P(σ_k)‖ ≤ d,  ‖v_k‖ ≤ v_max,  |ψ_k − ψ_path(σ_k)| ≤ band,  |φ|, |θ| ≤ a_max,
//!      |f_j| ≤ f_max,  σ_N ≈ L,  ν_N ≈ 0,  (ζ_0, σ_0) = (start at rest, 0)
//! ```
//!
//! The planner's end (σ_N = L at rest) is a box of [`END_TOLERANCE`] on the last stage's bounds, not
//! seven equality rows: the solver's exact equality rows weigh the Hessian by ρ GᵀG, which on
//! a long horizon near the optimum spoils the Riccati's pivots.
//!
//! Stage k < N holds z = (ζ, σ, f, v) (13 states, 7 inputs), the last one (ζ, σ).

mod problem;
mod rows;

use super::corridor::{HeadingPointRule, ProjectionRows, RowCurvature};
use super::heading::enforced_heading_band;
pub use super::progress::{Deadline, Guidance};
pub use super::regularisation::Regularisation;
use super::{InspectionLimits, StageIndex, ThrusterPower};
use ocp::EvalError;
use trajectory::PathGeometry;
use uuv::{Model, NU, NX};

/// States per stage: ζ and σ.
pub const STATES: usize = NX + 1;
/// Inputs per stage: f and v = σ̇.
pub const INPUTS: usize = NU + 1;
/// Where σ is in z_k.
pub const SIGMA: usize = NX;
/// Where f starts in z_k (k < N).
pub const THRUST: usize = STATES;
/// Where v = σ̇ is in z_k (k < N).
pub const PROGRESS_RATE: usize = STATES + NU;
/// How closely the plan ends at the path's end at rest: σ_N within this of L (m), ν_N within
/// this of 0 (m/s, rad/s).
pub const END_TOLERANCE: f64 = 0.01;
const IDX: StageIndex = StageIndex {
    zeta: 0,
    sigma: SIGMA,
};

/// How the horizon ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Ending {
    /// At the path's end, at rest (the whole mission).
    AtRest,
    /// Anywhere (a receding horizon); σ may run past the path's end.
    Open,
}

/// The NLP of a vehicle along the path.
#[derive(Clone, Debug)]
pub struct PathNlp {
    model: Model,
    geometry: PathGeometry,
    limits: InspectionLimits,
    stages: usize,
    h: f64,
    substeps: usize,
    power: ThrusterPower,
    weights: Regularisation,
    start: [f64; NX],
    current: [f64; 3],
    /// The largest progress rate (m/s).
    max_progress_rate: f64,
    /// The objective's scale (1: joules).
    objective_scale: f64,
    /// How the horizon ends.
    ending: Ending,
    /// σ at stage 0.
    start_sigma: f64,
    /// The first stage with the corridor's rows (≥ 1).
    first_corridor: usize,
    /// The first stage with the speed row (≥ 1, ≤ `first_corridor`): before the corridor's
    /// stages it is their only row.
    first_speed: usize,
    /// The progress schedule, if any.
    guidance: Option<Guidance>,
    /// The time budget, if the horizon reaches it.
    deadline: Option<Deadline>,
    /// The estimated disturbance as a thrust added to f in the dynamics (none: the model's
    /// own sea, `current`).
    disturbance_thrust: Option<[f64; NU]>,
    /// The heading band the rows enforce at σ (rad): see [`enforced_heading_band`].
    heading_band: f64,
    /// The roll and pitch bound on the states (rad).
    attitude_bound: f64,
    /// Which of the rows that hold σ to the vehicle's projection bind.
    projection_rows: ProjectionRows,
    /// Where the heading row takes the path's heading.
    heading_rule: HeadingPointRule,
    /// The thrust variables are f / this (N): 1 for EO-PF, whose horizon reads and writes
    /// thrusts in newtons; the planner's may be larger ([`PathNlp::set_thrust_unit`]).
    thrust_unit: f64,
    /// The curvature the corridor's rows hold ([`PathNlp::set_row_curvature`]).
    row_curvature: RowCurvature,
}

impl PathNlp {
    /// The NLP of a mission of `stages` stages of `h` seconds along `geometry`, from `start`
    /// (at rest on the path's start), in the world-frame `current`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        model: Model,
        geometry: PathGeometry,
        limits: InspectionLimits,
        stages: usize,
        h: f64,
        substeps: usize,
        power: ThrusterPower,
        weights: Regularisation,
        start: [f64; NX],
        current: [f64; 3],
    ) -> PathNlp {
        let max_progress_rate = 2.0 * limits.max_ground_speed_mps + 0.5;
        let heading_band = enforced_heading_band(limits.heading_band(), &geometry);
        let attitude_bound = limits.max_roll_pitch();
        PathNlp {
            model,
            geometry,
            limits,
            stages,
            h,
            substeps,
            power,
            weights,
            start,
            current,
            max_progress_rate,
            objective_scale: 1.0,
            ending: Ending::AtRest,
            start_sigma: 0.0,
            first_corridor: 1,
            first_speed: 1,
            guidance: None,
            deadline: None,
            disturbance_thrust: None,
            thrust_unit: 1.0,
            row_curvature: RowCurvature::Spline,
            heading_band,
            attitude_bound,
            projection_rows: ProjectionRows::Both,
            heading_rule: HeadingPointRule::Newton,
        }
    }

    /// Narrow the enforced heading band by `margin` (rad ≥ 0), to no less than half of it.
    pub fn narrow_heading_band(&mut self, margin: f64) {
        self.heading_band = (self.heading_band - margin).max(0.5 * self.heading_band);
    }

    /// Narrow the roll and pitch bound on the states by `margin` (rad ≥ 0), to no less than
    /// half of it.
    pub fn narrow_attitude_bound(&mut self, margin: f64) {
        self.attitude_bound = (self.attitude_bound - margin).max(0.5 * self.attitude_bound);
    }

    /// Where the heading row takes the path's heading (default: the Newton step) while the
    /// rows that hold σ to the projection bind; relaxed, it is the first-order point.
    pub fn set_heading_rule(&mut self, rule: HeadingPointRule) {
        self.heading_rule = rule;
    }

    /// The heading point's rule in force: with the projection rows relaxed σ need not be the
    /// projection, and the Newton step's ℓ is only the lag's depth part (with it there a
    /// vehicle 0.95 r inside a sharp corner got a numerical error instead of a relaxed solve);
    /// the first-order point takes the whole lag.
    fn heading_rule(&self) -> HeadingPointRule {
        match self.projection_rows {
            ProjectionRows::Both => self.heading_rule,
            ProjectionRows::LagOnly | ProjectionRows::Neither => HeadingPointRule::FirstOrder,
        }
    }

    /// Which of the rows that hold σ to the vehicle's projection bind.
    pub fn set_projection_rows(&mut self, rows: ProjectionRows) {
        self.projection_rows = rows;
    }

    /// End the horizon anywhere, with the corridor's rows from stage `first_corridor` on (a
    /// vehicle pushed off the corridor gets that many stages to return), for a receding
    /// horizon.
    pub fn open(mut self, first_corridor: usize) -> PathNlp {
        self.ending = Ending::Open;
        self.first_corridor = first_corridor.clamp(1, self.stages);
        self.first_speed = self.first_corridor;
        self
    }

    /// Bound the speed over ground from stage `first` on (≥ 1), before the corridor's other
    /// rows if earlier than them: what the horizon's first stages leave unbounded the plant
    /// does (the closed loop applies stage 0's thrust, which drives stages 1 and 2).
    pub fn bound_speed_from(&mut self, first: usize) {
        self.first_speed = first.clamp(1, self.first_corridor);
    }

    /// The first stage whose rows hold σ to the vehicle's projection.
    pub fn first_corridor_stage(&self) -> usize {
        self.first_corridor
    }

    /// The largest progress rate σ̇ (m/s).
    pub fn max_progress_rate(&self) -> f64 {
        self.max_progress_rate
    }

    /// The stage-0 state (ζ, σ) of the next solve.
    pub fn set_start(&mut self, zeta: &[f64; NX], sigma: f64) {
        self.start = *zeta;
        self.start_sigma = sigma;
    }

    /// The progress schedule (its `sigma` of length N + 1), or none.
    pub fn set_guidance(&mut self, guidance: Option<Guidance>) {
        self.guidance = guidance;
    }

    /// The time budget's penalty on the stages past it, or none.
    pub fn set_deadline(&mut self, deadline: Option<Deadline>) {
        self.deadline = deadline;
    }

    /// The progress schedule's σ*, to be updated in place.
    pub fn guidance_mut(&mut self) -> Option<&mut Guidance> {
        self.guidance.as_mut()
    }

    /// The stage length h (s).
    pub fn stage_length(&self) -> f64 {
        self.h
    }

    /// Set the stage length (the mission's duration over N).
    pub fn set_stage_length(&mut self, h: f64) {
        self.h = h;
    }

    /// The number of stages N.
    pub fn stages(&self) -> usize {
        self.stages
    }

    /// The path.
    pub fn geometry(&self) -> &PathGeometry {
        &self.geometry
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The world-frame current (m/s).
    pub fn current(&self) -> [f64; 3] {
        self.current
    }

    /// Predict with the world-frame current `current` (m/s) from now on.
    pub fn set_current(&mut self, current: [f64; 3]) {
        self.current = current;
    }

    /// ζ and the thrust the model integrates: f plus the disturbance's equivalent.
    fn zeta_model_thrust(&self, x: &[f64], u: &[f64]) -> ([f64; NX], [f64; NU]) {
        let (zeta, f) = self.zeta_f(x, u);
        (
            zeta,
            crate::sea::with_disturbance(&f, self.disturbance_thrust.as_ref()),
        )
    }

    /// Hold the thrusts as f / `unit` (N) in the stage vectors: the solver's regularisation and
    /// steps then see them in units near their size (the energy's curvature in f is tiny in
    /// newtons). Every thrust read from or written to the solver's point is in this unit.
    pub fn set_thrust_unit(&mut self, unit: f64) {
        self.thrust_unit = unit;
    }

    /// Which curvature the corridor's rows hold in their values: the path spline's P″ (the
    /// default, EO-PF's) or the C² bend (the plan's; see [`super::corridor`]).
    pub fn set_row_curvature(&mut self, curvature: RowCurvature) {
        self.row_curvature = curvature;
    }

    /// The thrusts' unit in the stage vectors (N).
    pub fn thrust_unit(&self) -> f64 {
        self.thrust_unit
    }

    /// The estimated disturbance's equivalent thrust (N), added to f in the dynamics only
    /// (the energy and limits see the commanded thrust); none for the model's own sea.
    pub fn set_disturbance_thrust(&mut self, f: Option<[f64; NU]>) {
        self.disturbance_thrust = f;
    }

    fn zeta_f(&self, x: &[f64], u: &[f64]) -> ([f64; NX], [f64; NU]) {
        let zeta: [f64; NX] = x[..NX].try_into().expect("12 states");
        let f: [f64; NU] = std::array::from_fn(|j| u[j] * self.thrust_unit);
        (zeta, f)
    }

    /// z_k = (x, u) as one vector (20 entries at most).
    fn stage_vector(x: &[f64], u: &[f64]) -> [f64; STATES + INPUTS] {
        let mut z = [0.0; STATES + INPUTS];
        z[..x.len()].copy_from_slice(x);
        z[x.len()..x.len() + u.len()].copy_from_slice(u);
        z
    }

    fn write_jacobian(&self, ij: &uuv::IntervalJacobian, next: &mut [f64], jac: &mut [f64]) {
        let nz = STATES + INPUTS;
        let rows = STATES;
        jac[..rows * nz].iter_mut().for_each(|v| *v = 0.0);
        next[..NX].copy_from_slice(&ij.x_next);
        for c in 0..NX {
            for r in 0..NX {
                jac[c * rows + r] = ij.a[(r, c)];
            }
        }
        for c in 0..NU {
            for r in 0..NX {
                jac[(THRUST + c) * rows + r] = ij.b[(r, c)] * self.thrust_unit;
            }
        }
        jac[SIGMA * rows + SIGMA] = 1.0;
        jac[PROGRESS_RATE * rows + SIGMA] = self.h;
    }

    /// The weight of a stage's power in the objective: its length h times the objective's
    /// scale.
    fn w(&self) -> f64 {
        self.h * self.objective_scale
    }

    /// Scale the objective by `factor` (the plan's energy is reported unscaled).
    pub fn set_objective_scale(&mut self, factor: f64) {
        self.objective_scale = factor;
    }

    fn terminal(&self, k: usize) -> bool {
        k == self.stages
    }

    /// σ_{k+1} = σ_k + h v_k into `next`, and the check that the whole next state is finite.
    fn progress(&self, k: usize, x: &[f64], u: &[f64], next: &mut [f64]) -> Result<(), EvalError> {
        next[SIGMA] = x[SIGMA] + self.h * u[NU];
        if next[..STATES].iter().any(|v| !v.is_finite()) {
            return Err(EvalError {
                function: "dynamics",
                stage: k,
                message: "non-finite state".into(),
            });
        }
        Ok(())
    }

    /// The guidance's and the deadline's value at stage k and its derivatives in σ_k, each
    /// times the stage's weight.
    fn progress_terms(&self, k: usize, sigma: f64) -> (f64, f64, f64) {
        let (g, d) = (self.guidance.as_ref(), self.deadline.as_ref());
        super::progress::terms(g, d, k, sigma, self.w())
    }

    /// The guidance's pull on stage k's position p (depth and across the path): value,
    /// gradient and Hessian in p, times the stage's weight; none without a plan.
    fn position_pull(&self, k: usize, p: &[f64]) -> Option<(f64, [f64; 3], [[f64; 3]; 3])> {
        super::progress::position_terms(self.guidance.as_ref(), k, p, self.w())
    }
}
