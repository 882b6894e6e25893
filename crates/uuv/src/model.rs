//! The vehicle dynamics M ν̇ + C(ν)ν + D(ν)ν = τ + g(η), η̇ = J(η)ν (Eqs. 12–15), generic over
//! the scalar type, with the plant's extensions (current, full added mass, partial submersion).

use crate::error::ParamsError;
use crate::fast_model::{rates, FastModel};
use crate::kinematics::{rotate, Attitude};
use crate::power::PowerModel;
use crate::real::build;
use crate::{Real, VehicleParams};
use nalgebra::Matrix6;

/// Smoothing of |x| ≈ √(x² + ε) in the controller model (as the CasADi reference).
pub const CONTROLLER_ABS_EPS: f64 = 1e-6;

/// Which part of the added-mass matrix the model keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AddedMass {
    /// Only the diagonal of M_A (the controllers, paper §6.3).
    Diagonal,
    /// The full 6×6 M_A (the plant).
    Full,
}

/// How to build a [`Model`] from [`VehicleParams`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelOptions {
    /// Diagonal or full added mass.
    pub added_mass: AddedMass,
    /// ε of the smooth |x| ≈ √(x² + ε) in the quadratic damping; 0 gives the exact |x|.
    pub abs_eps: f64,
}

/// The vehicle model with every constant matrix precomputed (M, M⁻¹, M⁻¹B_T, …).
#[derive(Debug, Clone)]
pub struct Model {
    mass: f64,
    inertia: [[f64; 3]; 3],
    added_mass: [[f64; 6]; 6],
    mass_matrix: Matrix6<f64>,
    mass_inverse: [[f64; 6]; 6],
    thrust_acceleration: [[f64; 6]; 6],
    allocation: Matrix6<f64>,
    linear_damping: [f64; 6],
    quadratic_damping: [f64; 6],
    weight: f64,
    buoyancy: f64,
    center_of_gravity: [f64; 3],
    center_of_buoyancy: [f64; 3],
    abs_eps: f64,
    power: PowerModel,
    /// The analytic fast path's constants when this is a controllers' model.
    controller: Option<FastModel>,
}

fn to_rows(m: &Matrix6<f64>) -> [[f64; 6]; 6] {
    core::array::from_fn(|r| core::array::from_fn(|c| m[(r, c)]))
}

/// y = A x for a constant 6×6 `A`; for dual numbers zero entries cost nothing.
#[inline(always)]
pub(crate) fn mat6_vec<S: Real>(a: &[[f64; 6]; 6], x: &[S; 6]) -> [S; 6] {
    build(
        #[inline(always)]
        |r| {
            let row = &a[r];
            if !S::SKIP_ZERO_COEFFICIENTS {
                return x[0] * row[0]
                    + x[1] * row[1]
                    + x[2] * row[2]
                    + x[3] * row[3]
                    + x[4] * row[4]
                    + x[5] * row[5];
            }
            let mut acc: Option<S> = None;
            for c in 0..6 {
                if row[c] != 0.0 {
                    let term = x[c] * row[c];
                    acc = Some(match acc {
                        Some(sum) => sum + term,
                        None => term,
                    });
                }
            }
            acc.unwrap_or_else(S::zero)
        },
    )
}

#[inline(always)]
fn cross<S: Real>(a: &[S; 3], b: &[S; 3]) -> [S; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// a·x − b·y for constants a, b, skipping zero coefficients (lever arms are mostly zero).
#[inline(always)]
fn lever<S: Real>(x: S, a: f64, y: S, b: f64) -> Option<S> {
    match (a != 0.0, b != 0.0) {
        (true, true) => Some(x * a - y * b),
        (true, false) => Some(x * a),
        (false, true) => Some(-(y * b)),
        (false, false) => None,
    }
}

/// r × f for a constant lever arm r; `None` for a component that is exactly zero.
#[inline(always)]
fn moment<S: Real>(r: &[f64; 3], f: &[S; 3]) -> [Option<S>; 3] {
    [
        lever(f[2], r[1], f[1], r[2]),
        lever(f[0], r[2], f[2], r[0]),
        lever(f[1], r[0], f[0], r[1]),
    ]
}

#[inline(always)]
fn add_moments<S: Real>(a: Option<S>, b: Option<S>) -> S {
    match (a, b) {
        (Some(a), Some(b)) => a + b,
        (Some(m), None) | (None, Some(m)) => m,
        (None, None) => S::zero(),
    }
}

impl Model {
    /// The controllers' model (SPEC §5): diagonal M_A, smooth |x| with ε = 1e-6, no current.
    pub fn controller(params: &VehicleParams) -> Result<Model, ParamsError> {
        Self::new(
            params,
            ModelOptions {
                added_mass: AddedMass::Diagonal,
                abs_eps: CONTROLLER_ABS_EPS,
            },
        )
    }

    /// The plant's model (SPEC §3): full M_A, exact |x|.
    pub fn plant(params: &VehicleParams) -> Result<Model, ParamsError> {
        Self::new(
            params,
            ModelOptions {
                added_mass: AddedMass::Full,
                abs_eps: 0.0,
            },
        )
    }

    /// Build a model with explicit options; the parameters are validated again.
    pub fn new(params: &VehicleParams, options: ModelOptions) -> Result<Model, ParamsError> {
        params.validate()?;
        if !(options.abs_eps.is_finite() && options.abs_eps >= 0.0) {
            return Err(ParamsError::Invalid {
                source: "model options".into(),
                field: "abs_eps".into(),
                reason: format!(
                    "must be zero or positive and finite, got {}",
                    options.abs_eps
                ),
            });
        }
        let mut added = params.added_mass_matrix();
        if options.added_mass == AddedMass::Diagonal {
            added = Matrix6::from_diagonal(&added.diagonal()); // Eq. 3
        }
        let mass_matrix = params.rigid_body_mass_matrix() + added; // M = M_R + M_A (Eqs. 1, 3)
        let singular = || ParamsError::Invalid {
            source: params.name.clone(),
            field: "hydrodynamics.added_mass".into(),
            reason: "M_R + M_A is singular".into(),
        };
        let inverse = mass_matrix.try_inverse().ok_or_else(singular)?;
        let allocation = params.allocation_matrix();
        let mut model = Model {
            mass: params.rigid_body.mass,
            inertia: params.rigid_body.inertia,
            added_mass: to_rows(&added),
            mass_matrix,
            mass_inverse: to_rows(&inverse),
            thrust_acceleration: to_rows(&(inverse * allocation)),
            allocation,
            linear_damping: params.hydrodynamics.linear_damping,
            quadratic_damping: params.hydrodynamics.quadratic_damping,
            weight: params.hydrostatics.weight,
            buoyancy: params.hydrostatics.buoyancy,
            center_of_gravity: params.rigid_body.center_of_gravity,
            center_of_buoyancy: params.hydrostatics.center_of_buoyancy,
            abs_eps: options.abs_eps,
            power: PowerModel::from_params(params),
            controller: None,
        };
        model.controller = FastModel::new(&model);
        Ok(model)
    }

    /// True when this is a controllers' model (diagonal M_A, smooth |x| with ε > 0), whose
    /// shooting interval and its derivatives ([`crate::rk4`]) use the hand-derived `f64` code;
    /// false for any other model (full M_A, exact |x|), which uses the dual-number code.
    pub fn has_analytic_derivatives(&self) -> bool {
        self.controller.is_some()
    }

    pub(crate) fn controller_dynamics(&self) -> Option<&FastModel> {
        self.controller.as_ref()
    }

    /// (r_G, r_B).
    pub(crate) fn centers(&self) -> ([f64; 3], [f64; 3]) {
        (self.center_of_gravity, self.center_of_buoyancy)
    }

    /// h(ζ, f_T) in `f64`, no current, fully submerged: [`Model::state_derivative`] by the
    /// fast path for a controllers' model (equal to it to rounding), by it otherwise.
    pub fn state_derivative_fast(&self, zeta: &[f64; 12], thrust: &[f64; 6]) -> [f64; 12] {
        match &self.controller {
            Some(d) => rates(d, zeta, &d.thrust_acceleration(thrust)),
            None => self.state_derivative(zeta, thrust, &[0.0; 3]),
        }
    }

    /// ζ̇ = h(ζ, f_T, v_c) (Eq. 15): state derivative with the current `current_world`
    /// (a constant velocity in {I}; zero for the controllers) and the vehicle fully submerged.
    #[inline]
    pub fn state_derivative<S: Real>(
        &self,
        zeta: &[S; 12],
        thrust: &[S; 6],
        current_world: &[f64; 3],
    ) -> [S; 12] {
        self.state_derivative_submerged(zeta, thrust, current_world, 1.0)
    }

    /// As [`Model::state_derivative`], with only `submerged` (0…1) of the volume under water,
    /// which scales the buoyant force (the plant near the surface).
    #[inline]
    pub fn state_derivative_submerged<S: Real>(
        &self,
        zeta: &[S; 12],
        thrust: &[S; 6],
        current_world: &[f64; 3],
        submerged: f64,
    ) -> [S; 12] {
        let xdot = self.unforced_derivative(zeta, current_world, submerged);
        self.with_thrust(xdot, thrust)
    }

    /// h(ζ, 0) + [0; M⁻¹ B_T f_T] (Eqs. 11, 14).
    #[inline(always)]
    fn with_thrust<S: Real>(&self, mut xdot: [S; 12], thrust: &[S; 6]) -> [S; 12] {
        let acc = mat6_vec(&self.thrust_acceleration, thrust);
        for i in 0..6 {
            xdot[6 + i] += acc[i];
        }
        xdot
    }

    /// h(ζ, 0): the state derivative without thrust. h is affine in f_T with the
    /// constant slope [0; M⁻¹B_T], so the derivative code adds thrust separately.
    #[inline(always)]
    pub(crate) fn unforced_derivative<S: Real>(
        &self,
        zeta: &[S; 12],
        current_world: &[f64; 3],
        submerged: f64,
    ) -> [S; 12] {
        let att = Attitude::new(&[zeta[3], zeta[4], zeta[5]]);
        let rot = att.rotation();
        let current_body = (*current_world != [0.0; 3]).then(|| {
            let c = current_world;
            build(
                #[inline(always)]
                |i| rot[0][i] * c[0] + rot[1][i] * c[1] + rot[2][i] * c[2],
            )
        });
        self.unforced_with_current(zeta, &att, &rot, current_body, submerged)
    }

    /// ζ̇ = h(ζ, f_T, v_c) with the world-frame current itself a variable (so its derivatives
    /// can be taken, as the estimator's Jacobian needs), fully submerged.
    pub fn state_derivative_in_variable_current<S: Real>(
        &self,
        zeta: &[S; 12],
        thrust: &[S; 6],
        current_world: &[S; 3],
    ) -> [S; 12] {
        let att = Attitude::new(&[zeta[3], zeta[4], zeta[5]]);
        let rot = att.rotation();
        let c = current_world;
        let current_body = build(|i| rot[0][i] * c[0] + rot[1][i] * c[1] + rot[2][i] * c[2]);
        let xdot = self.unforced_with_current(zeta, &att, &rot, Some(current_body), 1.0);
        self.with_thrust(xdot, thrust)
    }

    /// h(ζ, 0) given the attitude, its rotation R_bᴵ and the current in the body frame
    /// R_Iᵇ v_c (none: still water).
    #[inline(always)]
    fn unforced_with_current<S: Real>(
        &self,
        zeta: &[S; 12],
        att: &Attitude<S>,
        rot: &[[S; 3]; 3],
        current_body: Option<[S; 3]>,
        submerged: f64,
    ) -> [S; 12] {
        let v = [zeta[6], zeta[7], zeta[8]];
        let omega = [zeta[9], zeta[10], zeta[11]];
        let nu = [zeta[6], zeta[7], zeta[8], zeta[9], zeta[10], zeta[11]];
        let position_rate = rotate(rot, &v); // Eq. 13, R_bᴵ v
        let angle_rate = att.euler_rates(&omega); // Eq. 13, T ω

        let mut wrench = self.restoring(att, submerged); // Eq. 8, acting on the vehicle
        let current = current_body.is_some();
        let current_body = current_body.unwrap_or([S::zero(); 3]);
        let nu_r = if current {
            [
                v[0] - current_body[0],
                v[1] - current_body[1],
                v[2] - current_body[2],
                omega[0],
                omega[1],
                omega[2],
            ]
        } else {
            nu
        };
        let coriolis = self.coriolis(&nu, &nu_r);
        let damping = self.damping(&nu_r);
        for i in 0..6 {
            wrench[i] = wrench[i] - coriolis[i] - damping[i];
        }
        if current {
            // M_A multiplies ν̇_r = ν̇ + [ω × v_c^b; 0], since d/dt (R_Iᵇ v_c) = −ω × v_c^b.
            let w = cross(&omega, &current_body);
            let z = S::zero();
            let extra = mat6_vec(&self.added_mass, &[w[0], w[1], w[2], z, z, z]);
            for i in 0..6 {
                wrench[i] -= extra[i];
            }
        }
        let nu_dot = mat6_vec(&self.mass_inverse, &wrench); // Eq. 14
        [
            position_rate[0],
            position_rate[1],
            position_rate[2],
            angle_rate[0],
            angle_rate[1],
            angle_rate[2],
            nu_dot[0],
            nu_dot[1],
            nu_dot[2],
            nu_dot[3],
            nu_dot[4],
            nu_dot[5],
        ]
    }

    /// C_RB(ν)ν + C_A(ν_r)ν_r (Eqs. 2, 4, 5): rigid-body Coriolis on the absolute twist,
    /// added-mass Coriolis on the twist relative to the water (ν_r = ν without current).
    #[inline(always)]
    pub fn coriolis<S: Real>(&self, nu: &[S; 6], nu_r: &[S; 6]) -> [S; 6] {
        let v = [nu[0], nu[1], nu[2]];
        let w = [nu[3], nu[4], nu[5]];
        let i = &self.inertia;
        let iw: [S; 3] = build(
            #[inline(always)]
            |r| w[0] * i[r][0] + w[1] * i[r][1] + w[2] * i[r][2],
        );
        let wv = cross(&w, &v);
        let iww = cross(&iw, &w);
        // Eq. 2: C_R ν = [m ω × v; −(I_G ω) × ω]
        let a = mat6_vec(&self.added_mass, nu_r);
        let a1 = [a[0], a[1], a[2]];
        let a2 = [a[3], a[4], a[5]];
        let vr = [nu_r[0], nu_r[1], nu_r[2]];
        let a1w = cross(&a1, &w);
        let a1v = cross(&a1, &vr);
        let a2w = cross(&a2, &w);
        // Eqs. 4–5: C_A ν_r = [−a1 × ω; −a1 × v_r − a2 × ω], a = M_A ν_r
        [
            wv[0] * self.mass - a1w[0],
            wv[1] * self.mass - a1w[1],
            wv[2] * self.mass - a1w[2],
            -iww[0] - a1v[0] - a2w[0],
            -iww[1] - a1v[1] - a2w[1],
            -iww[2] - a1v[2] - a2w[2],
        ]
    }

    /// D(ν_r)ν_r = (D_l + D_q |ν_r|) ν_r (Eqs. 6–7), |x| smoothed as √(x² + ε) when ε > 0.
    #[inline(always)]
    pub fn damping<S: Real>(&self, nu_r: &[S; 6]) -> [S; 6] {
        build(
            #[inline(always)]
            |i| {
                let x = nu_r[i];
                let abs = if self.abs_eps > 0.0 {
                    (x * x + self.abs_eps).sqrt()
                } else {
                    x.abs()
                };
                (abs * self.quadratic_damping[i] + self.linear_damping[i]) * x
            },
        )
    }

    /// The restoring wrench of Eq. 8 as it acts on the vehicle (SPEC §2 sign):
    /// f_G = −W R_Iᵇ e_z at r_G, f_B = +B·`submerged` R_Iᵇ e_z at r_B.
    #[inline(always)]
    pub fn restoring<S: Real>(&self, att: &Attitude<S>, submerged: f64) -> [S; 6] {
        let up = att.up_in_body();
        let b = self.buoyancy * submerged;
        let f_g = up.map(|e| e * -self.weight);
        let f_b = up.map(|e| e * b);
        let m_g = moment(&self.center_of_gravity, &f_g);
        let m_b = moment(&self.center_of_buoyancy, &f_b);
        [
            f_g[0] + f_b[0],
            f_g[1] + f_b[1],
            f_g[2] + f_b[2],
            add_moments(m_g[0], m_b[0]),
            add_moments(m_g[1], m_b[1]),
            add_moments(m_g[2], m_b[2]),
        ]
    }

    /// M⁻¹ B_T f_T: the acceleration the thrust alone gives.
    #[inline(always)]
    pub fn thrust_acceleration(&self, thrust: &[f64; 6]) -> [f64; 6] {
        mat6_vec(&self.thrust_acceleration, thrust)
    }

    /// M⁻¹ B_T, the constant ∂ν̇/∂f_T (row-major).
    pub fn thrust_acceleration_matrix(&self) -> &[[f64; 6]; 6] {
        &self.thrust_acceleration
    }

    /// B_T (rows X Y Z K M N, columns thrusters).
    pub fn allocation(&self) -> Matrix6<f64> {
        self.allocation
    }

    /// τ = B_T f_T (Eq. 11), the body wrench of the thrusters.
    pub fn thrust_wrench(&self, thrust: &[f64; 6]) -> [f64; 6] {
        let b = to_rows(&self.allocation);
        mat6_vec(&b, thrust)
    }

    /// M = M_R + M_A (the model's M_A: diagonal or full).
    pub fn mass_matrix(&self) -> Matrix6<f64> {
        self.mass_matrix
    }

    /// M⁻¹.
    pub fn mass_inverse(&self) -> Matrix6<f64> {
        Matrix6::from_fn(|r, c| self.mass_inverse[r][c])
    }

    /// The model's M_A in the FLU body frame.
    pub fn added_mass(&self) -> Matrix6<f64> {
        Matrix6::from_fn(|r, c| self.added_mass[r][c])
    }

    /// diag(D_l) and diag(D_q).
    pub fn damping_coefficients(&self) -> ([f64; 6], [f64; 6]) {
        (self.linear_damping, self.quadratic_damping)
    }

    /// (W, B) in newtons.
    pub fn weight_and_buoyancy(&self) -> (f64, f64) {
        (self.weight, self.buoyancy)
    }

    /// ε of the smooth |x| (0 = exact).
    pub fn abs_eps(&self) -> f64 {
        self.abs_eps
    }

    /// The thruster power model of Eq. 34.
    pub fn power(&self) -> &PowerModel {
        &self.power
    }

    /// The thrust that holds the vehicle still and level against its net buoyancy B − W: the
    /// unique allocation f = B_T⁻¹ [0, 0, −(B − W), 0, 0, 0] (B_T is square, Eq. 11; level, so
    /// the restoring moment of Eq. 8 vanishes). `None` if B_T is singular.
    pub fn hover_thrust(&self) -> Option<[f64; 6]> {
        let inverse = self.allocation.try_inverse()?;
        let tau = nalgebra::Vector6::new(0.0, 0.0, -(self.buoyancy - self.weight), 0.0, 0.0, 0.0);
        let f = inverse * tau;
        Some(core::array::from_fn(|i| f[i]))
    }

    /// ½ νᵀ M ν, the kinetic energy including added mass.
    pub fn kinetic_energy(&self, nu: &[f64; 6]) -> f64 {
        let n = nalgebra::Vector6::from_column_slice(nu);
        0.5 * n.dot(&(self.mass_matrix * n))
    }
}
