//! The scalar type the vehicle model is written for: `f64` for values, [`Dual`](crate::Dual)
//! numbers for exact derivatives.

use core::fmt::Debug;
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A real scalar: arithmetic with itself and with `f64` constants, and the elementary
/// functions the vehicle model needs. Implemented for `f64` and for `Dual<T, N>` with `T: Real`.
pub trait Real:
    Copy
    + Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign<f64>
{
    /// A constant (all derivative parts zero).
    fn from_f64(value: f64) -> Self;
    /// The value part (the innermost real part of a nested dual number).
    fn re(&self) -> f64;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// Sine and cosine together (one evaluation of each for the value part).
    fn sin_cos(self) -> (Self, Self);
    /// Tangent.
    fn tan(self) -> Self;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Absolute value (derivative `sign(x)`, taken as +1 at 0).
    fn abs(self) -> Self;
    /// Reciprocal `1 / x`.
    fn recip(self) -> Self;
    /// True when multiplying by a constant costs more than a branch (dual numbers), so the
    /// model's constant-matrix products skip zero coefficients; false for `f64`.
    const SKIP_ZERO_COEFFICIENTS: bool;
    /// Zero.
    fn zero() -> Self {
        Self::from_f64(0.0)
    }
}

impl Real for f64 {
    const SKIP_ZERO_COEFFICIENTS: bool = false;
    #[inline(always)]
    fn from_f64(value: f64) -> Self {
        value
    }
    #[inline(always)]
    fn re(&self) -> f64 {
        *self
    }
    #[inline(always)]
    fn sin(self) -> Self {
        f64::sin(self)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        f64::cos(self)
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }
    #[inline(always)]
    fn tan(self) -> Self {
        f64::tan(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn recip(self) -> Self {
        f64::recip(self)
    }
}

/// `[f(0), …, f(N−1)]`, written as a plain loop so that it inlines into vectorised callers
/// (`core::array::from_fn` does not always).
#[inline(always)]
pub(crate) fn build<S: Real, const N: usize>(mut f: impl FnMut(usize) -> S) -> [S; N] {
    let mut out = [S::zero(); N];
    for (i, o) in out.iter_mut().enumerate() {
        *o = f(i);
    }
    out
}
