//! Memo of the shooting intervals' derivatives, keyed by their exact inputs.
//!
//! A warm start shifts the previous solution by one stage (Algorithm 6), so the first
//! evaluation of a solve meets, at stages 1…N−2, exactly the (ζ, f_T, λ) of the previous
//! solve's last evaluation at stages 2…N−1. Their Jacobians and Hessians are the same
//! numbers; this memo hands them back instead of recomputing them (the derivatives are
//! three quarters of a solve's time). A hit needs bit-identical inputs, so it can never
//! return anything but what the computation would give (the key holds the interval's length
//! too: a non-uniform grid's first interval is shorter than the rest).

use uuv::{IntervalHessian, IntervalJacobian, Model, NU, NX};

#[derive(Clone, Debug)]
struct Entry {
    zeta: [f64; NX],
    thrust: [f64; NU],
    /// The interval's length (a non-uniform grid has two).
    dt: f64,
    /// The multipliers of `hessian`, if it was computed.
    lambda: Option<[f64; NX]>,
    jacobian: IntervalJacobian,
    hessian: IntervalHessian,
}

/// The most recent `capacity` interval evaluations (a ring, allocated once).
#[derive(Clone, Debug)]
pub(crate) struct IntervalCache {
    entries: Vec<Entry>,
    capacity: usize,
    next: usize,
    /// Hits and lookups, for the benchmark's breakdown.
    pub hits: u64,
    pub lookups: u64,
}

impl IntervalCache {
    pub(crate) fn new(capacity: usize) -> Self {
        IntervalCache {
            entries: Vec::with_capacity(capacity),
            capacity: capacity.max(1),
            next: 0,
            hits: 0,
            lookups: 0,
        }
    }

    fn find(&self, zeta: &[f64; NX], thrust: &[f64; NU], dt: f64) -> Option<usize> {
        // newest first: a shifted stage was evaluated in the last pass
        let n = self.entries.len();
        (0..n).map(|i| (self.next + n - 1 - i) % n).find(|&i| {
            let e = &self.entries[i];
            e.zeta == *zeta && e.thrust == *thrust && e.dt == dt
        })
    }

    /// The Jacobian at (ζ, f_T), if memoised.
    pub(crate) fn jacobian(
        &mut self,
        zeta: &[f64; NX],
        thrust: &[f64; NU],
        dt: f64,
    ) -> Option<IntervalJacobian> {
        self.lookups += 1;
        let i = self.find(zeta, thrust, dt)?;
        self.hits += 1;
        Some(self.entries[i].jacobian.clone())
    }

    /// The Jacobian and ∇²(λᵀF) at (ζ, f_T, λ), if memoised.
    pub(crate) fn jacobian_hessian(
        &mut self,
        zeta: &[f64; NX],
        thrust: &[f64; NU],
        lambda: &[f64; NX],
        dt: f64,
    ) -> Option<(IntervalJacobian, IntervalHessian)> {
        self.lookups += 1;
        let i = self.find(zeta, thrust, dt)?;
        let e = &self.entries[i];
        if e.lambda.as_ref() != Some(lambda) {
            return None;
        }
        self.hits += 1;
        Some((e.jacobian.clone(), e.hessian))
    }

    /// Remember an evaluation (the oldest entry makes room).
    pub(crate) fn store(
        &mut self,
        zeta: &[f64; NX],
        thrust: &[f64; NU],
        dt: f64,
        lambda: Option<&[f64; NX]>,
        jacobian: &IntervalJacobian,
        hessian: Option<&IntervalHessian>,
    ) {
        let entry = Entry {
            zeta: *zeta,
            thrust: *thrust,
            dt,
            lambda: lambda.copied(),
            jacobian: jacobian.clone(),
            hessian: hessian.copied().unwrap_or_else(IntervalHessian::zeros),
        };
        if self.entries.len() < self.capacity {
            self.entries.push(entry);
            self.next = self.entries.len() % self.capacity;
        } else {
            self.entries[self.next] = entry;
            self.next = (self.next + 1) % self.capacity;
        }
    }
}

/// The memo behind a lock, so that the NLP can be evaluated from two threads
/// (`stage_threads = 2`); each call holds it for a lookup or a store only.
#[derive(Debug)]
pub(crate) struct SharedCache(std::sync::Mutex<IntervalCache>);

impl SharedCache {
    pub(crate) fn new(capacity: usize) -> Self {
        SharedCache(std::sync::Mutex::new(IntervalCache::new(capacity)))
    }

    pub(crate) fn lock(&self) -> std::sync::MutexGuard<'_, IntervalCache> {
        // the memo holds plain numbers: a panic elsewhere cannot leave it inconsistent
        self.0.lock().unwrap_or_else(|e| e.into_inner())
    }
}

impl SharedCache {
    /// The RK4 interval's Jacobian at (ζ, f_T), from the memo or computed (and remembered).
    /// The lock is held for the lookup and the store, not for the computation.
    pub(crate) fn jacobian(
        &self,
        model: &Model,
        zeta: &[f64; NX],
        thrust: &[f64; NU],
        (dt, substeps): (f64, usize),
    ) -> IntervalJacobian {
        if let Some(ij) = self.lock().jacobian(zeta, thrust, dt) {
            return ij;
        }
        let ij = uuv::interval_jacobian(model, zeta, thrust, dt, substeps);
        self.lock().store(zeta, thrust, dt, None, &ij, None);
        ij
    }

    /// The interval's Jacobian and ∇²(λᵀF) at (ζ, f_T, λ), as [`SharedCache::jacobian`].
    pub(crate) fn jacobian_hessian(
        &self,
        model: &Model,
        zeta: &[f64; NX],
        thrust: &[f64; NU],
        lambda: &[f64; NX],
        (dt, substeps): (f64, usize),
    ) -> (IntervalJacobian, IntervalHessian) {
        if let Some(both) = self.lock().jacobian_hessian(zeta, thrust, lambda, dt) {
            return both;
        }
        let (ij, h) = uuv::interval_jacobian_hessian(model, zeta, thrust, dt, substeps, lambda);
        self.lock()
            .store(zeta, thrust, dt, Some(lambda), &ij, Some(&h));
        (ij, h)
    }
}

impl Clone for SharedCache {
    fn clone(&self) -> Self {
        SharedCache(std::sync::Mutex::new(self.lock().clone()))
    }
}
