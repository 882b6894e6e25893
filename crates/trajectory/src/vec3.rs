//! Three-vector arithmetic on plain `[f64; 3]` arrays (no linear-algebra dependency).

/// A point or direction in the world frame, metres (z up).
pub type Vec3 = [f64; 3];

/// `a + b`.
pub fn add(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `a − b`.
pub fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `k · a`.
pub fn scale(k: f64, a: Vec3) -> Vec3 {
    [k * a[0], k * a[1], k * a[2]]
}

/// `a + k · b`.
pub fn add_scaled(a: Vec3, k: f64, b: Vec3) -> Vec3 {
    [a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]]
}

/// Dot product.
pub fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Euclidean norm.
pub fn norm(a: Vec3) -> f64 {
    dot(a, a).sqrt()
}

/// Norm of the horizontal (x, y) part.
pub fn horizontal_norm(a: Vec3) -> f64 {
    a[0].hypot(a[1])
}

/// Distance between two points.
pub fn distance(a: Vec3, b: Vec3) -> f64 {
    norm(sub(a, b))
}

/// `(1 − u) a + u b`.
pub fn lerp(a: Vec3, b: Vec3, u: f64) -> Vec3 {
    [
        (1.0 - u) * a[0] + u * b[0],
        (1.0 - u) * a[1] + u * b[1],
        (1.0 - u) * a[2] + u * b[2],
    ]
}
