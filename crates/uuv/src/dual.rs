//! Forward-mode dual numbers `re + Σ eps_i ε_i` with a fixed number of directions.
//!
//! Generic over the inner scalar, so `Dual<Dual<f64, N>, N>` carries second derivatives.
//! Fixed arrays, no allocation; an operation with an `f64` constant costs N (not 2N) flops.
#![allow(clippy::suspicious_arithmetic_impl)]

use crate::real::build;
use crate::Real;
use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A dual number: value `re` and its derivatives `eps` along N directions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<T, const N: usize> {
    /// The value.
    pub re: T,
    /// The derivatives along each of the N directions.
    pub eps: [T; N],
}

impl<T: Real, const N: usize> Dual<T, N> {
    /// A constant: all derivatives zero.
    #[inline(always)]
    pub fn constant(re: T) -> Self {
        Dual {
            re,
            eps: [T::zero(); N],
        }
    }

    /// The independent variable number `direction` with value `re` (derivative 1 along it).
    /// A `direction` outside `0..N` gives a constant.
    #[inline(always)]
    pub fn variable(re: T, direction: usize) -> Self {
        let mut d = Self::constant(re);
        if let Some(e) = d.eps.get_mut(direction) {
            *e = T::from_f64(1.0);
        }
        d
    }

    /// Chain rule for a scalar function with value `f` and derivative `df` at `re`.
    #[inline(always)]
    fn chain(&self, f: T, df: T) -> Self {
        Dual {
            re: f,
            eps: build(|i| self.eps[i] * df),
        }
    }
}

impl<T: Real, const N: usize> Add for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, b: Self) -> Self {
        Dual {
            re: self.re + b.re,
            eps: build(|i| self.eps[i] + b.eps[i]),
        }
    }
}

impl<T: Real, const N: usize> Sub for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, b: Self) -> Self {
        Dual {
            re: self.re - b.re,
            eps: build(|i| self.eps[i] - b.eps[i]),
        }
    }
}

impl<T: Real, const N: usize> Mul for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, b: Self) -> Self {
        Dual {
            re: self.re * b.re,
            eps: build(|i| self.re * b.eps[i] + self.eps[i] * b.re),
        }
    }
}

impl<T: Real, const N: usize> Div for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, b: Self) -> Self {
        let inv = b.re.recip();
        let q = self.re * inv;
        Dual {
            re: q,
            eps: build(|i| (self.eps[i] - q * b.eps[i]) * inv),
        }
    }
}

impl<T: Real, const N: usize> Neg for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Dual {
            re: -self.re,
            eps: build(|i| -self.eps[i]),
        }
    }
}

impl<T: Real, const N: usize> Add<f64> for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, c: f64) -> Self {
        Dual {
            re: self.re + c,
            eps: self.eps,
        }
    }
}

impl<T: Real, const N: usize> Sub<f64> for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, c: f64) -> Self {
        Dual {
            re: self.re - c,
            eps: self.eps,
        }
    }
}

impl<T: Real, const N: usize> Mul<f64> for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, c: f64) -> Self {
        Dual {
            re: self.re * c,
            eps: build(|i| self.eps[i] * c),
        }
    }
}

impl<T: Real, const N: usize> Div<f64> for Dual<T, N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, c: f64) -> Self {
        Dual {
            re: self.re / c,
            eps: build(|i| self.eps[i] / c),
        }
    }
}

impl<T: Real, const N: usize> AddAssign for Dual<T, N> {
    #[inline(always)]
    fn add_assign(&mut self, b: Self) {
        self.re += b.re;
        for i in 0..N {
            self.eps[i] += b.eps[i];
        }
    }
}

impl<T: Real, const N: usize> SubAssign for Dual<T, N> {
    #[inline(always)]
    fn sub_assign(&mut self, b: Self) {
        self.re -= b.re;
        for i in 0..N {
            self.eps[i] -= b.eps[i];
        }
    }
}

impl<T: Real, const N: usize> MulAssign<f64> for Dual<T, N> {
    #[inline(always)]
    fn mul_assign(&mut self, c: f64) {
        self.re *= c;
        for i in 0..N {
            self.eps[i] *= c;
        }
    }
}

impl<T: Real, const N: usize> Real for Dual<T, N> {
    const SKIP_ZERO_COEFFICIENTS: bool = true;
    #[inline(always)]
    fn from_f64(value: f64) -> Self {
        Self::constant(T::from_f64(value))
    }
    #[inline(always)]
    fn re(&self) -> f64 {
        self.re.re()
    }
    #[inline(always)]
    fn sin(self) -> Self {
        let (s, c) = self.re.sin_cos();
        self.chain(s, c)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        let (s, c) = self.re.sin_cos();
        self.chain(c, -s)
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.re.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }
    #[inline(always)]
    fn tan(self) -> Self {
        let t = self.re.tan();
        self.chain(t, t * t + 1.0)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let r = self.re.sqrt();
        self.chain(r, (r * 2.0).recip())
    }
    #[inline(always)]
    fn abs(self) -> Self {
        if self.re.re() < 0.0 {
            -self
        } else {
            self
        }
    }
    #[inline(always)]
    fn recip(self) -> Self {
        let r = self.re.recip();
        self.chain(r, -(r * r))
    }
}
