//! Reading the point after a solve (in the solver's scaled units or the problem's own) and
//! shifting it one stage for the next MPC step.

use super::Solver;
use crate::iterate::Iterate;
use crate::layout::Layout;
use crate::problem::OcpProblem;
use crate::status::SolveInfo;

impl Solver {
    /// The stage layout.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// The point the next solve starts from (and, after a solve, its result). Cost-related
    /// multipliers are stored scaled by [`Solver::objective_scale`].
    pub fn iterate(&self) -> &Iterate {
        &self.cur
    }

    /// Mutable access to the starting point (set x, u and, for `WarmPrimalDual`, the duals).
    pub fn iterate_mut(&mut self) -> &mut Iterate {
        &mut self.cur
    }

    /// Objective scaling factor of the last solve (multipliers are in these units).
    pub fn objective_scale(&self) -> f64 {
        self.obj_scale
    }

    /// The summary of the last solve, if any.
    pub fn last_info(&self) -> Option<&SolveInfo> {
        self.last.as_ref()
    }

    /// x_k of the current point.
    pub fn state(&self, k: usize) -> &[f64] {
        &self.cur.z[self.layout.zx(k)]
    }

    /// u_k of the current point.
    pub fn input(&self, k: usize) -> &[f64] {
        &self.cur.z[self.layout.zu(k)]
    }

    /// Write the multipliers of the last solve in the problem's own (unscaled) units and
    /// sign convention of [`crate::kkt`]: `pi` (flat over states), `bound` (= z_U − z_L,
    /// flat over z) and `path` (per row: positive when the upper side is active).
    pub fn unscaled_multipliers(&self, pi: &mut [f64], bound: &mut [f64], path: &mut [f64]) {
        let inv = 1.0 / self.obj_scale;
        for (o, v) in pi.iter_mut().zip(&self.cur.pi) {
            *o = v * inv;
        }
        for ((o, l), u) in bound.iter_mut().zip(&self.cur.zl).zip(&self.cur.zu) {
            *o = (u - l) * inv;
        }
        for ((o, y), d) in path.iter_mut().zip(&self.cur.y).zip(&self.data.gscale) {
            *o = y * d * inv;
        }
    }

    /// Shift the point one stage towards the start, for warm-starting the next MPC step
    /// (Algorithm 6): stage k takes stage k+1's values (states, inputs, path rows and all their
    /// multipliers, component by component where the dimensions overlap); the last stage keeps
    /// its own, so it is repeated.
    pub fn shift_stages(&mut self) {
        let lay = &self.layout;
        let it = &mut self.cur;
        for k in 0..lay.horizon() {
            let (a, b) = (lay.dims[k], lay.dims[k + 1]);
            let (za, zb) = (lay.z_off[k], lay.z_off[k + 1]);
            let nxm = a.nx.min(b.nx);
            let num = a.nu.min(b.nu);
            for v in [&mut it.z, &mut it.zl, &mut it.zu] {
                v.copy_within(zb..zb + nxm, za);
                v.copy_within(zb + b.nx..zb + b.nx + num, za + a.nx);
            }
            let (xa, xb) = (lay.x_off[k], lay.x_off[k + 1]);
            it.pi.copy_within(xb..xb + nxm, xa);
            let ngm = a.ng.min(b.ng);
            let (ga, gb) = (lay.g_off[k], lay.g_off[k + 1]);
            for v in [&mut it.s, &mut it.y, &mut it.vl, &mut it.vu] {
                v.copy_within(gb..gb + ngm, ga);
            }
        }
    }

    /// [`Solver::shift_stages`], then the last state the model's: x_N = F_{N−1}(x_{N−1},
    /// u_{N−1}) instead of the old x_N repeated, which leaves one interval's motion as a defect
    /// at the horizon's end. Where the dynamics cannot be evaluated there, or give a non-finite
    /// state, the repeat stays.
    pub fn shift_stages_simulated<P: OcpProblem + ?Sized>(&mut self, problem: &P) {
        self.shift_stages();
        let lay = &self.layout;
        let n = lay.horizon();
        if n == 0 {
            return;
        }
        let z = &self.cur.z;
        let next = &mut self.scratch.end_state;
        let evaluated = problem.dynamics(n - 1, &z[lay.zx(n - 1)], &z[lay.zu(n - 1)], next, None);
        if evaluated.is_ok() && next.iter().all(|v| v.is_finite()) {
            self.cur.z[lay.zx(n)].copy_from_slice(next);
        }
    }

    /// Move the point by a fraction α ∈ (0, 1] of a stage on a grid whose first interval is
    /// α times the others (a non-uniform grid's warm start: the new node k ≥ 1 lies α of the
    /// way from old node k to old node k+1, the new node 0 is the old node 1): stage 0 takes
    /// stage 1's values and stage k ≥ 1 the blend (1 − α)·(its own) + α·(stage k+1's), for
    /// every variable and multiplier where the dimensions overlap; the last stage keeps its
    /// own. α = 1 is [`Solver::shift_stages`].
    pub fn shift_stages_by(&mut self, alpha: f64) {
        if alpha >= 1.0 || !alpha.is_finite() {
            self.shift_stages();
            return;
        }
        let alpha = alpha.max(0.0);
        let lay = &self.layout;
        let it = &mut self.cur;
        let blend = |v: &mut [f64], dst: usize, src: usize, n: usize, a: f64| {
            for i in 0..n {
                v[dst + i] = (1.0 - a) * v[dst + i] + a * v[src + i];
            }
        };
        for k in 0..lay.horizon() {
            let a = if k == 0 { 1.0 } else { alpha };
            let (da, db) = (lay.dims[k], lay.dims[k + 1]);
            let (za, zb) = (lay.z_off[k], lay.z_off[k + 1]);
            let nxm = da.nx.min(db.nx);
            let num = da.nu.min(db.nu);
            for v in [&mut it.z, &mut it.zl, &mut it.zu] {
                blend(v, za, zb, nxm, a);
                blend(v, za + da.nx, zb + db.nx, num, a);
            }
            let (xa, xb) = (lay.x_off[k], lay.x_off[k + 1]);
            blend(&mut it.pi, xa, xb, nxm, a);
            let ngm = da.ng.min(db.ng);
            let (ga, gb) = (lay.g_off[k], lay.g_off[k + 1]);
            for v in [&mut it.s, &mut it.y, &mut it.vl, &mut it.vu] {
                blend(v, ga, gb, ngm, a);
            }
        }
    }

    /// The current point as an independent [`KktPoint`](crate::KktPoint) in the problem's
    /// units (allocates; for checking, not for the control loop).
    pub fn kkt_point(&self) -> crate::KktPoint {
        let lay = &self.layout;
        let mut pi = vec![0.0; lay.nx_total()];
        let mut bound = vec![0.0; lay.nz_total()];
        let mut path = vec![0.0; lay.ng_total()];
        self.unscaled_multipliers(&mut pi, &mut bound, &mut path);
        let n = lay.horizon();
        crate::KktPoint {
            x: (0..=n).map(|k| self.cur.z[lay.zx(k)].to_vec()).collect(),
            u: (0..=n).map(|k| self.cur.z[lay.zu(k)].to_vec()).collect(),
            pi: (0..=n).map(|k| pi[lay.x(k)].to_vec()).collect(),
            bound: (0..=n).map(|k| bound[lay.z(k)].to_vec()).collect(),
            path: (0..=n).map(|k| path[lay.g(k)].to_vec()).collect(),
        }
    }
}
