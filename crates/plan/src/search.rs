//! The mission's duration: E(T), the least energy of a mission of duration T, is unimodal on
//! [T_min, T_budget] up to the solver's local optima (hovering costs power every second, drag
//! grows faster than linearly with the speed), so a golden-section search finds its minimiser.
//! Each E(T) is a full solve of the NLP, warm-started from the solved duration nearest to it
//! (from the centre line at T if that does not converge: a warm start from far away can fail
//! where T is feasible). A minimiser at an end of the interval is recognised first, from E at
//! the end and a little inside it: the budget's end first (in still water the longest plan is
//! the cheapest, and two solves say so), then the short end, whose infeasible durations are cut
//! off by bisection.

use ocp::{Iterate, Settings, Solver, Start};
use uuv::power::PowerModel;

use crate::solve::{set_primal, solve, Solved};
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
pub struct Search<'a, G: Fn(f64) -> Vec<Vec<f64>>> {
    nlp: &'a mut PathNlp,
    solver: &'a mut Solver,
    power: PowerModel,
    /// Stage k's z_k of the starting point for a duration T: `guess(T)[k]`.
    guess: G,
    /// The iteration limit of every solve but the first.
    warm_max_iter: usize,
    solved: Vec<(f64, Iterate, Solved)>,
}

impl<'a, G: Fn(f64) -> Vec<Vec<f64>>> Search<'a, G> {
    /// A search on `nlp` with `solver`, each duration T solved from the nearest one solved
    /// or from `guess(T)`; the first solve (from the guess) has the solver's iteration limit,
    /// every later one `warm_max_iter`.
    pub fn new(
        nlp: &'a mut PathNlp,
        solver: &'a mut Solver,
        power: PowerModel,
        guess: G,
        warm_max_iter: usize,
    ) -> Self {
        Search {
            nlp,
            solver,
            power,
            guess,
            warm_max_iter,
            solved: Vec::new(),
        }
    }

    /// E(T): solved once, warm-started from the nearest solved duration's point; if that
    /// solve does not converge (or none has yet), from `guess(T)`. Infinite when neither
    /// converges.
    pub fn energy(&mut self, duration: f64) -> f64 {
        if let Some((_, _, s)) = self
            .solved
            .iter()
            .find(|(t, _, _)| (t - duration).abs() < 1e-9)
        {
            return energy_of(s);
        }
        let nearest = self
            .solved
            .iter()
            .filter(|(_, _, s)| s.converged())
            .min_by(|a, b| (a.0 - duration).abs().total_cmp(&(b.0 - duration).abs()));
        let warm = match nearest {
            Some((_, point, _)) => {
                self.solver.iterate_mut().copy_from(point);
                Some(self.limited_solve(duration, Start::WarmPrimalDual))
            }
            None => None,
        };
        let solved = match warm {
            Some(s) if s.converged() => s,
            _ => {
                let start = (self.guess)(duration);
                set_primal(self.solver, self.nlp.stages(), |k| &start[k]);
                if self.solved.is_empty() {
                    solve(self.nlp, self.solver, duration, Start::Cold, &self.power)
                } else {
                    self.limited_solve(duration, Start::Cold)
                }
            }
        };
        let e = energy_of(&solved);
        let point = self.solver.iterate().clone();
        self.solved.push((duration, point, solved));
        e
    }

    /// A solve from the solver's point with the iteration limit of the search's later solves.
    fn limited_solve(&mut self, duration: f64, start: Start) -> Solved {
        let settings = self.solver.settings().clone();
        let limited = settings.max_iter > self.warm_max_iter;
        if limited {
            let warm = Settings {
                max_iter: self.warm_max_iter,
                ..settings.clone()
            };
            self.solver
                .set_settings(warm)
                .expect("a lower iteration limit of valid settings is valid");
        }
        let solved = solve(self.nlp, self.solver, duration, start, &self.power);
        if limited {
            self.solver
                .set_settings(settings)
                .expect("the solver's own settings are valid");
        }
        solved
    }

    /// The minimiser of E on [lo, hi] to within `tolerance` s. The budget's end `hi` is kept
    /// unless E a little inside it is lower by more than the fraction `min_gain` (E(T) of
    /// neighbouring durations differs by ≈ 1e-5 between local optima where it is flat). Below
    /// it, infeasible durations (E infinite) are cut off by bisection, then a golden-section
    /// search; the answer is the cheapest duration solved, since E(T) on the solver's local
    /// optima is not exactly unimodal.
    pub fn minimise(&mut self, lo: f64, hi: f64, tolerance: f64, min_gain: f64) -> f64 {
        if hi - lo <= tolerance {
            self.energy(hi);
            return hi;
        }
        let at_hi = self.energy(hi);
        if !at_hi.is_finite() {
            return hi;
        }
        let hi_inside = hi - tolerance.min((hi - lo) / 4.0);
        if self.energy(hi_inside) >= at_hi * (1.0 - min_gain) {
            return hi;
        }
        self.below(lo, hi_inside, tolerance);
        self.solved
            .iter()
            .filter(|(_, _, s)| s.converged())
            .min_by(|a, b| energy_of(&a.2).total_cmp(&energy_of(&b.2)))
            .map_or(hi, |(t, _, _)| *t)
    }

    /// E on [lo, hi], E(hi) finite: bisection for the shortest feasible duration, the low
    /// end's own test, then golden sections down to `tolerance` s.
    fn below(&mut self, lo: f64, hi: f64, tolerance: f64) {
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
            return;
        }
        let delta = tolerance.min((hi - lo) / 4.0);
        if self.energy(lo) <= self.energy(lo + delta) {
            return;
        }
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let (mut a, mut b) = (lo + delta, hi);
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
