//! Optional Gaussian sensor noise on the state the controller sees, from a seeded PRNG; the
//! same generator draws every random fault, each from its own seed ([`derive_seed`]).

/// Standard deviations of the measurement noise, and the seed of its generator.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorNoise {
    /// Seed of the generator (same seed, same noise).
    pub seed: u64,
    /// Position [m].
    pub position: f64,
    /// Euler angles [rad].
    pub angle: f64,
    /// Linear velocity [m/s].
    pub linear_velocity: f64,
    /// Angular velocity [rad/s].
    pub angular_velocity: f64,
}

impl SensorNoise {
    /// Check every standard deviation: finite, ≥ 0 and at most what the campaign spec allows
    /// (100 m, 10 rad, 100 m/s, 100 rad/s); the error names the field.
    pub fn validate(&self) -> Result<(), (String, String)> {
        use crate::faults::check_range;
        check_range("position", self.position, 0.0, 100.0)?;
        check_range("angle", self.angle, 0.0, 10.0)?;
        check_range("linear_velocity", self.linear_velocity, 0.0, 100.0)?;
        check_range("angular_velocity", self.angular_velocity, 0.0, 100.0)
    }

    /// The standard deviation of state component `i`.
    pub fn std_dev(&self, i: usize) -> f64 {
        match i {
            0..=2 => self.position,
            3..=5 => self.angle,
            6..=8 => self.linear_velocity,
            _ => self.angular_velocity,
        }
    }
}

/// SplitMix64's increment (2⁶⁴/φ).
const GOLDEN_GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// SplitMix64's output function: a bijection of 64-bit words that scrambles every bit.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of the generator named by `keys` under `seed` (a run index, a fault's number):
/// a hash of them alone, so that one stream never depends on how many numbers another drew.
pub fn derive_seed(seed: u64, keys: &[u64]) -> u64 {
    keys.iter().fold(
        mix(seed),
        |h, &k| mix(h ^ mix(k.wrapping_add(GOLDEN_GAMMA))),
    )
}

/// SplitMix64 with Box–Muller normals: small, deterministic, good enough for sensor noise.
#[derive(Debug, Clone)]
pub struct NoiseSource {
    state: u64,
    spare: Option<f64>,
}

impl NoiseSource {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        NoiseSource {
            state: seed,
            spare: None,
        }
    }

    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(GOLDEN_GAMMA);
        mix(self.state)
    }

    /// Uniform in (0, 1].
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 1.0) / (1u64 << 53) as f64
    }

    /// A standard normal sample.
    pub fn normal(&mut self) -> f64 {
        if let Some(s) = self.spare.take() {
            return s;
        }
        let r = (-2.0 * self.uniform().ln()).sqrt();
        let (s, c) = (2.0 * std::f64::consts::PI * self.uniform()).sin_cos();
        self.spare = Some(r * s);
        r * c
    }
}
