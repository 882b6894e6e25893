//! Shared test helpers: a seeded PRNG, random states, central finite differences.
#![allow(dead_code)]

/// SplitMix64: small, deterministic.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

/// A random state in the range the controller sees (angles up to ~0.5 rad, twist up to ~1).
pub fn random_state(rng: &mut Rng) -> [f64; 12] {
    let mut x = [0.0; 12];
    for (i, xi) in x.iter_mut().enumerate() {
        *xi = match i {
            0..=2 => rng.uniform(-30.0, 30.0),
            3 | 4 => rng.uniform(-0.5, 0.5),
            5 => rng.uniform(-3.0, 3.0),
            6..=8 => rng.uniform(-1.0, 1.0),
            _ => rng.uniform(-0.4, 0.4),
        };
    }
    x
}

pub fn random_thrust(rng: &mut Rng) -> [f64; 6] {
    core::array::from_fn(|_| rng.uniform(-800.0, 800.0))
}

/// Central difference step for a variable of typical size `scale`.
pub fn fd_step(scale: f64) -> f64 {
    1e-6 * scale.abs().max(1.0)
}

/// |a − b| ≤ rel · max(|b|, floor): relative agreement, with `floor` for entries near zero.
pub fn assert_close(what: &str, a: f64, b: f64, rel: f64, floor: f64) {
    let tol = rel * b.abs().max(floor);
    assert!(
        (a - b).abs() <= tol,
        "{what}: {a} vs {b} (diff {:e}, tol {:e})",
        (a - b).abs(),
        tol
    );
}

/// ∇_{(x,u)}(λᵀF) = λᵀ[A B] from an interval's exact Jacobian (what a Hessian test differences).
pub fn lambda_gradient(j: &uuv::IntervalJacobian, lambda: &[f64; 12]) -> [f64; 18] {
    core::array::from_fn(|c| {
        (0..12)
            .map(|r| {
                lambda[r]
                    * if c < 12 {
                        j.a[(r, c)]
                    } else {
                        j.b[(r, c - 12)]
                    }
            })
            .sum()
    })
}

/// The two points of a central difference in column `col` of (x, u) and its step: relative
/// 1e-6 in a state, `thrust_rel` in a thrust (both with a floor of 1).
pub fn central_pair(
    x: &[f64; 12],
    u: &[f64; 6],
    col: usize,
    thrust_rel: f64,
) -> (([f64; 12], [f64; 6]), ([f64; 12], [f64; 6]), f64) {
    let (mut xp, mut xm, mut up, mut um) = (*x, *x, *u, *u);
    let step = if col < 12 {
        1e-6 * x[col].abs().max(1.0)
    } else {
        thrust_rel * u[col - 12].abs().max(1.0)
    };
    if col < 12 {
        xp[col] += step;
        xm[col] -= step;
    } else {
        up[col - 12] += step;
        um[col - 12] -= step;
    }
    ((xp, up), (xm, um), step)
}
