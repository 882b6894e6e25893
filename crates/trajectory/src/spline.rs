//! The interpolating cubic spline with not-a-knot ends, which is what scipy's
//! `splrep(x, y, k=3, s=0)` builds (FITPACK leaves out the knots at x_1 and x_{m−2}).
//! LIPB uses it for the heading offset over the knots.

use std::cmp::Ordering;

/// A C² piecewise cubic through (x_i, y_i), x strictly increasing.
#[derive(Debug, Clone, PartialEq)]
pub struct CubicSpline {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Second derivatives at the nodes.
    m: Vec<f64>,
}

impl CubicSpline {
    /// The not-a-knot spline; with 2 points a line, with 3 a parabola. `None` unless
    /// `x.len() == y.len() ≥ 2` and x strictly increases.
    pub fn not_a_knot(x: &[f64], y: &[f64]) -> Option<CubicSpline> {
        let n = x.len();
        if n < 2
            || y.len() != n
            || x.windows(2)
                .any(|w| w[0].partial_cmp(&w[1]) != Some(Ordering::Less))
        {
            return None;
        }
        let m = if n < 4 {
            // One polynomial of degree n − 1: constant second derivative (parabola) or zero.
            let c = if n == 3 {
                let d0 = (y[1] - y[0]) / (x[1] - x[0]);
                let d1 = (y[2] - y[1]) / (x[2] - x[1]);
                2.0 * (d1 - d0) / (x[2] - x[0])
            } else {
                0.0
            };
            vec![c; n]
        } else {
            solve(&second_derivative_system(x, y))?
        };
        Some(CubicSpline {
            x: x.to_vec(),
            y: y.to_vec(),
            m,
        })
    }

    /// Value at t; outside [x_0, x_{n−1}] the end pieces are extended.
    pub fn value(&self, t: f64) -> f64 {
        let n = self.x.len();
        let i = self.x.partition_point(|&xi| xi <= t).clamp(1, n - 1) - 1;
        let h = self.x[i + 1] - self.x[i];
        let a = (self.x[i + 1] - t) / h;
        let b = (t - self.x[i]) / h;
        a * self.y[i]
            + b * self.y[i + 1]
            + ((a.powi(3) - a) * self.m[i] + (b.powi(3) - b) * self.m[i + 1]) * h * h / 6.0
    }
}

/// The n × (n + 1) augmented system for the second derivatives: interior C² conditions and
/// continuous third derivatives at x_1 and x_{n−2}.
fn second_derivative_system(x: &[f64], y: &[f64]) -> Vec<Vec<f64>> {
    let n = x.len();
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let slope: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    let mut rows = vec![vec![0.0; n + 1]; n];
    // (M1 − M0)/h0 = (M2 − M1)/h1
    rows[0][0] = h[1];
    rows[0][1] = -(h[0] + h[1]);
    rows[0][2] = h[0];
    for i in 1..n - 1 {
        rows[i][i - 1] = h[i - 1];
        rows[i][i] = 2.0 * (h[i - 1] + h[i]);
        rows[i][i + 1] = h[i];
        rows[i][n] = 6.0 * (slope[i] - slope[i - 1]);
    }
    rows[n - 1][n - 3] = h[n - 2];
    rows[n - 1][n - 2] = -(h[n - 3] + h[n - 2]);
    rows[n - 1][n - 1] = h[n - 3];
    rows
}

/// Gaussian elimination with partial pivoting on an augmented matrix.
fn solve(rows: &[Vec<f64>]) -> Option<Vec<f64>> {
    let n = rows.len();
    let mut a = rows.to_vec();
    for col in 0..n {
        let pivot = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col] == 0.0 {
            return None;
        }
        a.swap(col, pivot);
        for row in col + 1..n {
            let f = a[row][col] / a[col][col];
            if f != 0.0 {
                let (upper, lower) = a.split_at_mut(row);
                for (target, source) in lower[0][col..].iter_mut().zip(&upper[col][col..]) {
                    *target -= f * source;
                }
            }
        }
    }
    let mut m = vec![0.0; n];
    for row in (0..n).rev() {
        let tail: f64 = (row + 1..n).map(|k| a[row][k] * m[k]).sum();
        m[row] = (a[row][n] - tail) / a[row][row];
    }
    Some(m)
}

#[cfg(test)]
mod tests {
    use super::CubicSpline;

    #[test]
    fn reproduces_a_cubic_exactly() {
        // Not-a-knot interpolation is exact for any cubic, on uneven nodes too.
        let f = |x: f64| 2.0 - x + 0.5 * x * x - 0.3 * x * x * x;
        let x = [0.0, 0.3, 0.35, 0.8, 1.0, 1.7];
        let y: Vec<f64> = x.iter().map(|&x| f(x)).collect();
        let spline = CubicSpline::not_a_knot(&x, &y).unwrap();
        for i in 0..=40 {
            let t = 1.7 * i as f64 / 40.0;
            assert!((spline.value(t) - f(t)).abs() < 1e-12, "at {t}");
        }
    }

    #[test]
    fn three_points_give_the_parabola_through_them() {
        let spline = CubicSpline::not_a_knot(&[0.0, 1.0, 3.0], &[1.0, 0.0, 4.0]).unwrap();
        // y = 1 − 2x + x² passes through all three
        let f = |x: f64| 1.0 - 2.0 * x + x * x;
        for t in [0.0, 0.5, 1.0, 2.2, 3.0] {
            assert!((spline.value(t) - f(t)).abs() < 1e-12, "at {t}");
        }
    }

    #[test]
    fn rejects_bad_nodes() {
        assert!(CubicSpline::not_a_knot(&[0.0, 0.0, 1.0], &[1.0, 2.0, 3.0]).is_none());
        assert!(CubicSpline::not_a_knot(&[0.0], &[1.0]).is_none());
        assert!(CubicSpline::not_a_knot(&[0.0, 1.0], &[1.0]).is_none());
    }
}
