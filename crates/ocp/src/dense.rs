//! Small dense kernels on column-major slices (leading dimension = number of rows).
//!
//! The stage blocks of an OCP are small (≲ 30), so plain loops written so that the
//! compiler vectorises them (axpy forms and dot products with independent accumulators)
//! beat calls into a general BLAS. None of these allocate.

/// Dot product of two equal-length slices, with four independent accumulators.
#[inline(always)]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    debug_assert_eq!(a.len(), b.len());
    let mut acc = [0.0f64; 4];
    let (ac, ar) = a.split_at(a.len() - a.len() % 4);
    let (bc, br) = b.split_at(ac.len());
    for (x, y) in ac.chunks_exact(4).zip(bc.chunks_exact(4)) {
        acc[0] += x[0] * y[0];
        acc[1] += x[1] * y[1];
        acc[2] += x[2] * y[2];
        acc[3] += x[3] * y[3];
    }
    let mut s = (acc[0] + acc[2]) + (acc[1] + acc[3]);
    for (x, y) in ar.iter().zip(br) {
        s += x * y;
    }
    s
}

/// y += alpha * x.
#[inline(always)]
pub fn axpy(alpha: f64, x: &[f64], y: &mut [f64]) {
    debug_assert_eq!(x.len(), y.len());
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += alpha * xi;
    }
}

/// ∞-norm of a slice (0 for an empty one).
#[inline]
pub fn norm_inf(a: &[f64]) -> f64 {
    a.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// C (m×n) += A (m×k) · B (k×n), register-blocked in tiles of up to 4×4 (the compiler keeps a
/// tile in vector registers when built with AVX2/FMA). With `lower`, tiles entirely above the
/// diagonal are skipped (only the lower triangle of a square C is wanted).
#[inline(always)]
pub fn gemm_nn_acc(m: usize, n: usize, k: usize, a: &[f64], b: &[f64], c: &mut [f64], lower: bool) {
    debug_assert!(a.len() >= m * k && b.len() >= k * n && c.len() >= m * n);
    let mut j0 = 0;
    while j0 < n {
        let nj = (n - j0).min(4);
        let mut i0 = if lower { j0 - j0 % 4 } else { 0 };
        while i0 < m {
            let mi = (m - i0).min(4);
            macro_rules! dispatch {
                ($($mi:literal, $nj:literal);*) => {
                    match (mi, nj) {
                        $(($mi, $nj) => tile::<$mi, $nj>(m, k, a, b, c, i0, j0),)*
                        _ => unreachable!(),
                    }
                };
            }
            dispatch!(4,4; 4,3; 4,2; 4,1; 3,4; 3,3; 3,2; 3,1; 2,4; 2,3; 2,2; 2,1; 1,4; 1,3; 1,2; 1,1);
            i0 += 4;
        }
        j0 += 4;
    }
}

/// One MI×NJ tile of C += A B, accumulated in registers over the whole inner dimension.
#[inline(always)]
fn tile<const MI: usize, const NJ: usize>(
    m: usize,
    k: usize,
    a: &[f64],
    b: &[f64],
    c: &mut [f64],
    i0: usize,
    j0: usize,
) {
    let mut acc = [[0.0f64; MI]; NJ];
    let bcols: [&[f64]; NJ] = core::array::from_fn(|q| &b[(j0 + q) * k..(j0 + q + 1) * k]);
    for p in 0..k {
        let ap: &[f64; MI] = a[p * m + i0..p * m + i0 + MI].try_into().unwrap();
        for q in 0..NJ {
            let bv = bcols[q][p];
            for r in 0..MI {
                acc[q][r] += ap[r] * bv;
            }
        }
    }
    for q in 0..NJ {
        let col: &mut [f64; MI] = (&mut c[(j0 + q) * m + i0..(j0 + q) * m + i0 + MI])
            .try_into()
            .unwrap();
        for r in 0..MI {
            col[r] += acc[q][r];
        }
    }
}

/// Bᵀ (n×m) of A (m×n).
#[inline(always)]
pub fn transpose(m: usize, n: usize, a: &[f64], at: &mut [f64]) {
    for j in 0..n {
        for i in 0..m {
            at[i * n + j] = a[j * m + i];
        }
    }
}

/// C (m×n) = beta·C + A (m×k) · B (k×n).
#[inline(always)]
pub fn gemm_nn(m: usize, n: usize, k: usize, a: &[f64], b: &[f64], beta: f64, c: &mut [f64]) {
    debug_assert!(a.len() >= m * k && b.len() >= k * n && c.len() >= m * n);
    for j in 0..n {
        let cj = &mut c[j * m..(j + 1) * m];
        if beta == 0.0 {
            cj.iter_mut().for_each(|v| *v = 0.0);
        } else if beta != 1.0 {
            cj.iter_mut().for_each(|v| *v *= beta);
        }
        for p in 0..k {
            let bpj = b[j * k + p];
            if bpj != 0.0 {
                axpy(bpj, &a[p * m..(p + 1) * m], cj);
            }
        }
    }
}

/// C (m×n) = beta·C + Aᵀ B with A (k×m), B (k×n).
#[inline(always)]
pub fn gemm_tn(m: usize, n: usize, k: usize, a: &[f64], b: &[f64], beta: f64, c: &mut [f64]) {
    debug_assert!(a.len() >= m * k && b.len() >= k * n && c.len() >= m * n);
    for j in 0..n {
        let bj = &b[j * k..(j + 1) * k];
        for i in 0..m {
            let v = dot(&a[i * k..(i + 1) * k], bj);
            let cij = &mut c[j * m + i];
            *cij = if beta == 0.0 { v } else { beta * *cij + v };
        }
    }
}

/// y (m) = beta·y + A (m×n) x.
#[inline(always)]
pub fn gemv_n(m: usize, n: usize, a: &[f64], x: &[f64], beta: f64, y: &mut [f64]) {
    if beta == 0.0 {
        y[..m].iter_mut().for_each(|v| *v = 0.0);
    } else if beta != 1.0 {
        y[..m].iter_mut().for_each(|v| *v *= beta);
    }
    for (j, xj) in x[..n].iter().enumerate() {
        if *xj != 0.0 {
            axpy(*xj, &a[j * m..(j + 1) * m], &mut y[..m]);
        }
    }
}

/// y (n) = beta·y + Aᵀ x with A (m×n).
#[inline(always)]
pub fn gemv_t(m: usize, n: usize, a: &[f64], x: &[f64], beta: f64, y: &mut [f64]) {
    for j in 0..n {
        let v = dot(&a[j * m..(j + 1) * m], &x[..m]);
        y[j] = if beta == 0.0 { v } else { beta * y[j] + v };
    }
}

/// In-place lower Cholesky factor of the symmetric n×n matrix `a` (reads the lower
/// triangle, writes L there and zeros above). Fails with the pivot index if a pivot is not
/// positive (the matrix is not positive definite) or not finite.
#[inline(always)]
pub fn potrf(n: usize, a: &mut [f64]) -> Result<(), usize> {
    for j in 0..n {
        // a[j..n, j] -= L[j..n, 0..j] · L[j, 0..j]ᵀ
        for p in 0..j {
            let ljp = a[p * n + j];
            if ljp != 0.0 {
                let (left, right) = a.split_at_mut(j * n);
                let colp = &left[p * n + j..p * n + n];
                let colj = &mut right[j..n];
                axpy(-ljp, colp, colj);
            }
        }
        let d = a[j * n + j];
        if !(d > 0.0) || !d.is_finite() {
            return Err(j);
        }
        let l = d.sqrt();
        a[j * n + j] = l;
        let inv = 1.0 / l;
        for v in &mut a[j * n + j + 1..j * n + n] {
            *v *= inv;
        }
        for i in 0..j {
            a[j * n + i] = 0.0;
        }
    }
    Ok(())
}

/// Solve L X = B in place (L n×n lower, B n×m).
#[inline(always)]
pub fn trsm_lower(n: usize, m: usize, l: &[f64], b: &mut [f64]) {
    for c in 0..m {
        let col = &mut b[c * n..(c + 1) * n];
        trsv_lower(n, l, col);
    }
}

/// Solve L x = b in place.
#[inline(always)]
pub fn trsv_lower(n: usize, l: &[f64], b: &mut [f64]) {
    for j in 0..n {
        let xj = b[j] / l[j * n + j];
        b[j] = xj;
        if xj != 0.0 {
            axpy(-xj, &l[j * n + j + 1..(j + 1) * n], &mut b[j + 1..n]);
        }
    }
}

/// Solve Lᵀ x = b in place.
#[inline(always)]
pub fn trsv_lower_t(n: usize, l: &[f64], b: &mut [f64]) {
    for j in (0..n).rev() {
        let s = dot(&l[j * n + j + 1..(j + 1) * n], &b[j + 1..n]);
        b[j] = (b[j] - s) / l[j * n + j];
    }
}

/// C (n×n) −= Yᵀ Y with Y (k×n); writes both triangles.
#[inline(always)]
pub fn syrk_tn_sub(n: usize, k: usize, y: &[f64], c: &mut [f64]) {
    for j in 0..n {
        for i in j..n {
            let v = dot(&y[i * k..(i + 1) * k], &y[j * k..(j + 1) * k]);
            c[j * n + i] -= v;
            if i != j {
                c[i * n + j] -= v;
            }
        }
    }
}

/// C (n×n) −= Yᵀ Y with Y (k×n); writes the lower triangle only.
#[inline(always)]
pub fn syrk_tn_sub_lower(n: usize, k: usize, y: &[f64], c: &mut [f64], scratch: &mut [f64]) {
    // −Yᵀ into scratch (n×k), then C += (−Yᵀ) Y by the blocked product.
    for j in 0..n {
        for i in 0..k {
            scratch[i * n + j] = -y[j * k + i];
        }
    }
    gemm_nn_acc(n, n, k, scratch, y, c, true);
}

/// Copy the lower triangle of a square matrix onto its upper triangle.
#[inline(always)]
pub fn symmetrize_from_lower(n: usize, a: &mut [f64]) {
    for j in 0..n {
        for i in j + 1..n {
            a[i * n + j] = a[j * n + i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn naive_mul(m: usize, n: usize, k: usize, a: &[f64], b: &[f64]) -> Vec<f64> {
        let mut c = vec![0.0; m * n];
        for i in 0..m {
            for j in 0..n {
                for p in 0..k {
                    c[j * m + i] += a[p * m + i] * b[j * k + p];
                }
            }
        }
        c
    }

    fn pseudo(n: usize, seed: u64) -> Vec<f64> {
        let mut s = seed;
        (0..n)
            .map(|_| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
            })
            .collect()
    }

    #[test]
    fn gemm_forms_match_naive_products() {
        let (m, n, k) = (7, 5, 9);
        let a = pseudo(m * k, 1);
        let b = pseudo(k * n, 2);
        let want = naive_mul(m, n, k, &a, &b);
        let mut c = vec![1.0; m * n];
        gemm_nn(m, n, k, &a, &b, 0.0, &mut c);
        for (x, y) in c.iter().zip(&want) {
            assert!((x - y).abs() < 1e-13);
        }
        // Aᵀ B with A stored k×m: build the transpose of `a` explicitly.
        let mut at = vec![0.0; k * m];
        for i in 0..m {
            for p in 0..k {
                at[i * k + p] = a[p * m + i];
            }
        }
        gemm_tn(m, n, k, &at, &b, 0.0, &mut c);
        for (x, y) in c.iter().zip(&want) {
            assert!((x - y).abs() < 1e-13);
        }
    }

    #[test]
    fn cholesky_solves_and_rejects_indefinite() {
        let n = 6;
        let r = pseudo(n * n, 3);
        let mut a = naive_mul(n, n, n, &r, &{
            let mut t = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..n {
                    t[j * n + i] = r[i * n + j];
                }
            }
            t
        });
        for i in 0..n {
            a[i * n + i] += 0.5;
        }
        let a0 = a.clone();
        let x_true = pseudo(n, 4);
        let mut b = vec![0.0; n];
        gemv_n(n, n, &a0, &x_true, 0.0, &mut b);
        potrf(n, &mut a).unwrap();
        trsv_lower(n, &a, &mut b);
        trsv_lower_t(n, &a, &mut b);
        for (x, y) in b.iter().zip(&x_true) {
            assert!((x - y).abs() < 1e-10, "{x} vs {y}");
        }
        let mut indefinite = vec![1.0, 2.0, 2.0, 1.0];
        assert_eq!(potrf(2, &mut indefinite), Err(1));
    }
}
