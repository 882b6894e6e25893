//! The mission's duration: E(T), the least energy of a mission of duration T, is unimodal on
//! [T_min, T_budget] (hovering costs power every second, drag grows faster than linearly with
//! the speed), so a golden-section search finds its minimiser. Each E(T) is a full solve of
//! the NLP, warm-started from the solved duration nearest to it. A minimiser at an end of the
//! interval is recognised first, from E at the end and a little inside it.

use ocp::{Iterate, Solver, Start};
use uuv::power::PowerModel;

use crate::solve::{solve, Solved};
use mpc::inspection::PathNlp;

/// One E(T) of the search.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Sample {
    /// T (s).
    pub duration_s: f64,
    /// E(T) (Wh), infinite when the solve did not converge.
    pub energy_wh: f64,
    /// Iterations of its solve.
    pub iterations: usize,
}

/// The solved durations, to warm-start from and to report.
pub struct Search<'a> {
    nlp: &'a mut PathNlp,
    solver: &'a mut Solver,
    power: PowerModel,
    solved: Vec<(f64, Iterate, Solved)>,
}

impl<'a> Search<'a> {
    /// A search on `nlp` with `solver`, whose point is the starting point of the first solve.
    pub fn new(nlp: &'a mut PathNlp, solver: &'a mut Solver, power: PowerModel) -> Self {
        Search {
            nlp,
            solver,
            power,
            solved: Vec::new(),
        }
    }

    /// E(T): solved once, from the nearest solved duration's point (or the solver's).
    pub fn energy(&mut self, duration: f64) -> f64 {
        if let Some((_, _, s)) = self
            .solved
            .iter()
            .find(|(t, _, _)| (t - duration).abs() < 1e-9)
        {
            return energy_of(s);
        }
        let start = match self
            .solved
            .iter()
            .filter(|(_, _, s)| s.converged())
            .min_by(|a, b| (a.0 - duration).abs().total_cmp(&(b.0 - duration).abs()))
        {
            Some((_, point, _)) => {
                self.solver.iterate_mut().copy_from(point);
                Start::WarmPrimalDual
            }
            None => Start::Cold,
        };
        let solved = solve(self.nlp, self.solver, duration, start, &self.power);
        let e = energy_of(&solved);
        let point = self.solver.iterate().clone();
        self.solved.push((duration, point, solved));
        e
    }

    /// The minimiser of E on [lo, hi] to within `tolerance` s. Where the low end is infeasible
    /// (E infinite) the shortest feasible duration is found first by bisection.
    pub fn minimise(&mut self, lo: f64, hi: f64, tolerance: f64) -> f64 {
        if hi - lo <= tolerance {
            self.energy(hi);
            return hi;
        }
        if !self.energy(hi).is_finite() {
            return hi;
        }
        let mut lo = lo;
        if !self.energy(lo).is_finite() {
            let (mut bad, mut good) = (lo, hi);
            while good - bad > tolerance {
                let mid = 0.5 * (bad + good);
                if self.energy(mid).is_finite() {
                    good = mid;
                } else {
                    bad = mid;
                }
            }
            lo = good;
        }
        if hi - lo <= tolerance {
            return if self.energy(hi) <= self.energy(lo) {
                hi
            } else {
                lo
            };
        }
        let delta = tolerance.min((hi - lo) / 4.0);
        if self.energy(lo) <= self.energy(lo + delta) {
            return lo;
        }
        if self.energy(hi) <= self.energy(hi - delta) {
            return hi;
        }
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let (mut a, mut b) = (lo + delta, hi - delta);
        let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
        let (mut fc, mut fd) = (self.energy(c), self.energy(d));
        while b - a > tolerance {
            if fc <= fd {
                b = d;
                d = c;
                fd = fc;
                c = b - g * (b - a);
                fc = self.energy(c);
            } else {
                a = c;
                c = d;
                fc = fd;
                d = a + g * (b - a);
                fd = self.energy(d);
            }
        }
        if fc <= fd {
            c
        } else {
            d
        }
    }

    /// Every E(T) solved, by T.
    pub fn samples(&self) -> Vec<Sample> {
        let mut v: Vec<Sample> = self
            .solved
            .iter()
            .map(|(t, _, s)| Sample {
                duration_s: *t,
                energy_wh: energy_of(s),
                iterations: s.info.iterations,
            })
            .collect();
        v.sort_by(|a, b| a.duration_s.total_cmp(&b.duration_s));
        v
    }

    /// The solve at T, if done.
    pub fn solved(&self, duration: f64) -> Option<&Solved> {
        self.solved
            .iter()
            .find(|(t, _, _)| (t - duration).abs() < 1e-9)
            .map(|(_, _, s)| s)
    }

    /// Put the point solved at T into the solver.
    pub fn restore(&mut self, duration: f64) {
        if let Some((_, point, _)) = self
            .solved
            .iter()
            .find(|(t, _, _)| (t - duration).abs() < 1e-9)
        {
            self.solver.iterate_mut().copy_from(point);
        }
    }
}

fn energy_of(s: &Solved) -> f64 {
    if s.converged() {
        s.energy_wh
    } else {
        f64::INFINITY
    }
}
