//! The thrusters' electrical power as an optimiser sees it: Eq. 34 per thruster,
//! P_j = C_p |f_j|^{3/2} / √C_f, with |f|^{3/2} smoothed at zero as (f² + ε²)^{3/4} − ε^{3/2}
//! so that it is twice differentiable. The smoothing is convex, exact at f = 0 and below the
//! true power by less than C_p ε^{3/2}/√C_f per thruster (0.14 W at ε = 1 N for RexROV 2);
//! energies are reported with the exact Eq. 34.

use uuv::power::PowerModel;

/// The smoothed Eq. 34.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrusterPower {
    /// C_p / √C_f (W / N^{3/2}).
    coefficient: f64,
    /// ε² (N²).
    eps2: f64,
    /// ε^{3/2}.
    eps_pow: f64,
}

impl ThrusterPower {
    /// Eq. 34 of `power` smoothed with ε = `eps_n` newtons.
    pub fn new(power: &PowerModel, eps_n: f64) -> ThrusterPower {
        ThrusterPower {
            coefficient: power.power_coefficient / power.thrust_coefficient.sqrt(),
            eps2: eps_n * eps_n,
            eps_pow: eps_n.powf(1.5),
        }
    }

    /// P̃(f) (W), dP̃/df, d²P̃/df².
    #[inline]
    pub fn eval(&self, f: f64) -> (f64, f64, f64) {
        let q = f * f + self.eps2;
        let q4 = q.sqrt().sqrt(); // q^{1/4}
        let value = self.coefficient * (q / q4 - self.eps_pow); // q^{3/4} − ε^{3/2}
        let d1 = self.coefficient * 1.5 * f / q4;
        let d2 = self.coefficient * 1.5 * (0.5 * f * f + self.eps2) / (q * q4);
        (value, d1, d2)
    }

    /// Σ_j P̃(f_j) (W).
    pub fn total(&self, thrust: &[f64]) -> f64 {
        thrust.iter().map(|f| self.eval(*f).0).sum()
    }
}
