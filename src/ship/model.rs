//! A ship model built from a ship file: particulars, mass matrix, hull model, propeller and
//! actuators, with the design point calibrated to self-propulsion (see [`super::calibration`]).
//!
//! Equations of motion, with the body origin at midship and v the sway velocity there
//! (README "Models and their sources"):
//!
//! ```text
//! M [du/dt, dv/dt, dr/dt]^T = F_hull + F_rudder + F_propeller + F_coriolis + F_external
//! ```
//!
//! M is constant per ship and inverted once on loading. F_coriolis depends on the model's form:
//!
//! ```text
//! polynomial, rigid_body_on_left (the thesis, eq 2.1 with `+ m u r` restored):
//!     X += m v r + m xg r^2,  Y -= m u r,  N -= m xg u r
//! polynomial, in_coefficients (Fossen's Mariner): nothing; the coefficients are totals.
//! MMG (Yasukawa & Yoshimura 2015 eq 4):
//!     X += (m + my) v r + xG m r^2,  Y -= (m + mx) u r,  N -= xG m u r
//! ```

use nalgebra::Matrix3;

use super::four_quadrant::{Fit, effective_thrust};
use super::mmg;
use super::mmg::motion::Motion;
use super::polynomial::{PolynomialHull, StepCoefficients};
use super::rudder::Actuator;
use super::shallow::kijima::Factors;
use super::spec::{
    AddedMassSpec, CoriolisForm, HullSpec, MassSpec, PrimeSystem, PropellerModelSpec, ShipFile,
};
use crate::error::InputError;
use crate::units::{RHO_SEA, kn_to_ms, rpm_to_rps};

/// Forces and moment (X, Y, N) in N and N m, by source.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Forces {
    pub hull: [f64; 3],
    pub rudder: [f64; 3],
    pub propeller: [f64; 3],
    /// Coriolis and centripetal terms moved to the right-hand side.
    pub coriolis: [f64; 3],
}

impl Forces {
    pub fn total(&self) -> [f64; 3] {
        let mut t = [0.0; 3];
        for (i, ti) in t.iter_mut().enumerate() {
            *ti = self.hull[i] + self.rudder[i] + self.propeller[i] + self.coriolis[i];
        }
        t
    }
}

// One per ship, shared by reference between vessels: the size difference costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum HullModel {
    Polynomial {
        hull: PolynomialHull,
        propeller: FourQuadrantPropeller,
        coriolis: CoriolisForm,
    },
    Mmg {
        hull: mmg::hull::Hull,
        propeller: mmg::propeller::Propeller,
        rudder: mmg::rudder::Rudder,
    },
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FourQuadrantPropeller {
    pub fit: Fit,
    pub diameter: f64,
    pub wake_fraction: f64,
    pub thrust_deduction: f64,
}

/// The rigid-body Coriolis and centripetal terms moved to the right-hand side (thesis eq 2.1
/// with `+ m u r` restored): X += m v r + m xg r^2, Y -= m u r, N -= m xg u r.
#[inline(always)]
fn rigid_body_coriolis(m: f64, xg: f64, [u, v, r]: [f64; 3]) -> [f64; 3] {
    [m * v * r + m * xg * r * r, -m * u * r, -m * xg * u * r]
}

impl FourQuadrantPropeller {
    /// Effective thrust Xp at surge speed `u` and `n` rev/s, N (eqs 2.9-2.10).
    #[inline(always)]
    pub fn surge_force(&self, rho: f64, u: f64, n: f64) -> f64 {
        let ua = u * (1.0 - self.wake_fraction);
        effective_thrust(
            self.fit.thrust(rho, ua, n, self.diameter),
            self.thrust_deduction,
        )
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Ship {
    pub name: String,
    pub description: String,
    pub source: String,
    pub lpp: f64,
    pub beam: f64,
    pub draught: f64,
    /// Static trim T_aft - T_fwd, m.
    pub trim: f64,
    pub block_coefficient: f64,
    pub displacement: f64,
    pub mass: f64,
    /// CG forward of midship, m.
    pub xg: f64,
    /// Yaw inertia about midship, kg m^2.
    pub izz: f64,
    /// Added masses (mu11, mu22, mu26, mu62, mu66) in SI, as in M - M_RB.
    pub added: [f64; 5],
    pub mass_matrix: Matrix3<f64>,
    pub mass_inv: [[f64; 3]; 3],
    pub model: HullModel,
    pub rudder: Actuator,
    /// Design speed, m/s, and design propeller revolutions, rev/s (solved or given).
    pub design_speed: f64,
    pub design_rps: f64,
    pub max_rps: f64,
    pub rps_rate: f64,
    /// (rho/2) A with A = L T or L^2 (the force scale per V^2), and the density.
    pub q: f64,
    pub rho: f64,
    /// For a ship estimated from its particulars: the regressions used outside their fitted
    /// range (empty otherwise). Every step a vessel of this ship sails counts in its validity
    /// tally under `ship_estimate`.
    pub estimate_outside: Vec<super::estimate::Outside>,
    /// Their inputs as validity input ids, for the per-step tally (at most four are kept).
    pub estimate_outside_ids: Vec<u8>,
}

impl Ship {
    /// Build from a validated ship file. Calibrates the design point.
    pub fn from_file(file: ShipFile, source: &str) -> Result<Self, InputError> {
        let p = file.particulars;
        let rho = RHO_SEA;
        let (l, b, t) = (p.lpp_m, p.beam_m, p.draught_m);
        let prime = match &file.hull {
            HullSpec::Polynomial(h) => h.prime_system,
            HullSpec::Mmg(_) => PrimeSystem::Lt,
        };
        let area = match prime {
            PrimeSystem::Lt => l * t,
            PrimeSystem::L2 => l * l,
        };
        // Scales of the prime system: mass (rho/2) A L, coupling (rho/2) A L^2, inertia (rho/2) A L^3.
        let sm = 0.5 * rho * area * l;
        let (mass, xg, izz, displacement) = match file.mass {
            MassSpec::Particulars { xg_m, kzz_m } => {
                let disp = p.displacement_m3.unwrap_or(p.block_coefficient * l * b * t);
                let m = rho * disp;
                (m, xg_m, m * (kzz_m * kzz_m + xg_m * xg_m), disp)
            }
            MassSpec::Prime { m, iz, xg } => {
                let mass = m * sm;
                (mass, xg * l, iz * sm * l * l, mass / rho)
            }
        };
        let (added, coriolis_kind) = match &file.hull {
            HullSpec::Polynomial(h) => {
                let a = match h.added_mass {
                    AddedMassSpec::ThesisEq28 {} => {
                        // Eq 2.8, multiplicative reading (README "Models and their sources").
                        let k11 = 0.5 * t / l;
                        let k22 = 2.0 * t / b * (1.0 - 0.5 * b / l);
                        let k66 = 2.0 * t / b * (1.0 - 1.6 * b / l);
                        let mu22 = k22 * mass;
                        [k11 * mass, mu22, mu22 * xg, mu22 * xg, k66 * izz]
                    }
                    AddedMassSpec::Prime {
                        xudot,
                        yvdot,
                        yrdot,
                        nvdot,
                        nrdot,
                    } => [
                        -xudot * sm,
                        -yvdot * sm,
                        -yrdot * sm * l,
                        -nvdot * sm * l,
                        -nrdot * sm * l * l,
                    ],
                };
                (a, Some(h.coriolis))
            }
            HullSpec::Mmg(h) => {
                let s = 0.5 * rho * l * t;
                (
                    [h.mx * s * l, h.my * s * l, 0.0, 0.0, h.jz * s * l.powi(3)],
                    None,
                )
            }
        };
        let mass_matrix = Matrix3::new(
            mass + added[0],
            0.0,
            0.0,
            0.0,
            mass + added[1],
            mass * xg + added[2],
            0.0,
            mass * xg + added[3],
            izz + added[4],
        );
        let inv = mass_matrix
            .try_inverse()
            .filter(|m| m.iter().all(|x| x.is_finite()))
            .ok_or_else(|| {
                InputError::new(
                    source,
                    "mass",
                    "the mass matrix (rigid body plus added mass) is singular",
                    "check the mass, inertia and added-mass values",
                )
            })?;
        if mass_matrix[(0, 0)] <= 0.0 || mass_matrix.determinant() <= 0.0 {
            return Err(InputError::new(
                source,
                "hull.added_mass",
                "the mass matrix (rigid body plus added mass) is not positive definite",
                "acceleration derivatives (xudot, yvdot, nrdot) are normally negative; check their signs",
            ));
        }
        let mut mass_inv = [[0.0; 3]; 3];
        for (i, row) in mass_inv.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = inv[(i, j)];
            }
        }
        let pr = file.propeller;
        let model = match (&file.hull, pr.model) {
            (HullSpec::Polynomial(h), PropellerModelSpec::FourQuadrant { wake_fraction, fit }) => {
                HullModel::Polynomial {
                    hull: PolynomialHull::from_spec(h, mass, l, mass / sm, xg / l),
                    propeller: FourQuadrantPropeller {
                        fit: fit.unwrap_or_default(),
                        diameter: pr.diameter_m,
                        wake_fraction,
                        thrust_deduction: pr.thrust_deduction,
                    },
                    coriolis: coriolis_kind.unwrap_or(CoriolisForm::RigidBodyOnLeft),
                }
            }
            (
                HullSpec::Mmg(h),
                PropellerModelSpec::Mmg {
                    wake_fraction_straight,
                    kt,
                    xp_prime,
                    c1,
                    c2_plus,
                    c2_minus,
                },
            ) => {
                let r = h.rudder;
                HullModel::Mmg {
                    hull: mmg::hull::Hull::new(*h),
                    propeller: mmg::propeller::Propeller {
                        diameter: pr.diameter_m,
                        thrust_deduction: pr.thrust_deduction,
                        wake_fraction_straight,
                        kt,
                        xp_prime,
                        c1,
                        c2_plus,
                        c2_minus,
                    },
                    rudder: mmg::rudder::Rudder {
                        area: r.area_m2,
                        // A propeller taller than its rudder (a twin-screw ship sailed as one
                        // propeller of their total disc) washes all of it: eta at most 1.
                        eta: (pr.diameter_m / r.height_m).min(1.0),
                        tr: r.tr,
                        ah: r.ah,
                        xh: r.xh_prime * l,
                        xr: r.xr_prime * l,
                        gamma_minus: r.gamma_minus,
                        gamma_plus: r.gamma_plus,
                        lr_prime: r.lr_prime,
                        epsilon: r.epsilon,
                        kappa: r.kappa,
                        f_alpha: r.f_alpha,
                    },
                }
            }
            _ => {
                return Err(InputError::new(
                    source,
                    "propeller.model.kind",
                    "a polynomial hull takes the four_quadrant propeller, an MMG hull the mmg one",
                    "match propeller.model.kind to hull.kind",
                ));
            }
        };
        let mut ship = Ship {
            name: file.name.clone(),
            description: file.description.clone(),
            source: file.source.clone(),
            lpp: l,
            beam: b,
            draught: t,
            trim: p.trim_m,
            block_coefficient: p.block_coefficient,
            displacement,
            mass,
            xg,
            izz,
            added,
            mass_matrix,
            mass_inv,
            model,
            rudder: Actuator::from(&file.rudder),
            design_speed: kn_to_ms(file.design.speed_kn),
            design_rps: file.design.rpm.map_or(0.0, rpm_to_rps),
            max_rps: rpm_to_rps(pr.max_rpm),
            rps_rate: rpm_to_rps(pr.rpm_rate_rpm_per_s),
            q: 0.5 * rho * area,
            rho,
            estimate_outside: Vec::new(),
            estimate_outside_ids: Vec::new(),
        };
        super::calibration::calibrate_design_point(&mut ship, source)?;
        Ok(ship)
    }

    /// Build from principal particulars (see [`super::estimate`]).
    pub fn from_particulars(
        p: &super::estimate::ParticularsSpec,
        source: &str,
    ) -> Result<Self, InputError> {
        let e = p.estimate(source)?;
        let mut ship = Ship::from_file(e.file, source)?;
        let mut ids: Vec<u8> = Vec::new();
        for o in &e.outside {
            let id = crate::validity::input_id(o.range.input);
            if !ids.contains(&id) {
                ids.push(id);
            }
        }
        ship.estimate_outside_ids = ids;
        ship.estimate_outside = e.outside;
        Ok(ship)
    }

    /// Fresh per-step coefficients for one vessel of this ship, at deep-water values.
    pub fn new_step_coefficients(&self) -> StepCoefficients {
        match &self.model {
            HullModel::Polynomial { hull, .. } => {
                let mut c = hull.new_step_coefficients();
                hull.update(&Factors::DEEP, self.trim / self.draught, 1.0, &mut c);
                c
            }
            HullModel::Mmg { hull, .. } => hull.new_step_coefficients(),
        }
    }

    /// Once per step: apply trim (tau' = trim / T) and depth corrections.
    pub fn update_coefficients(
        &self,
        f: &Factors,
        tau: f64,
        surge_factor: f64,
        out: &mut StepCoefficients,
    ) {
        match &self.model {
            HullModel::Polynomial { hull, .. } => hull.update(f, tau, surge_factor, out),
            HullModel::Mmg { hull, .. } => hull.update(f, surge_factor, out),
        }
    }

    /// Forces at a state, by source. `n` in rev/s, `delta` in rad. Also returns whether the
    /// propeller was evaluated outside its measured quadrant.
    pub fn forces(
        &self,
        c: &StepCoefficients,
        u: f64,
        v: f64,
        r: f64,
        delta: f64,
        n: f64,
    ) -> (Forces, bool) {
        self.forces_by_source(c, [u, v, r], delta, delta.sin_cos(), n)
    }

    #[inline(always)]
    fn forces_by_source(
        &self,
        c: &StepCoefficients,
        nu: [f64; 3],
        delta: f64,
        delta_sin_cos: (f64, f64),
        n: f64,
    ) -> (Forces, bool) {
        let [u, v, r] = nu;
        let coriolis = self.coriolis(nu);
        match &self.model {
            HullModel::Polynomial {
                hull, propeller, ..
            } => {
                let (h, rud) = hull.forces(c, self.q, self.lpp, nu, delta);
                let forces = Forces {
                    hull: h,
                    rudder: rud,
                    propeller: [propeller.surge_force(self.rho, u, n), 0.0, 0.0],
                    coriolis,
                };
                (forces, false)
            }
            HullModel::Mmg {
                hull,
                propeller,
                rudder,
            } => {
                // U, 1/U and r L once, for all three.
                let m = Motion::new(u, v, r, self.lpp);
                let h = hull.forces(c, self.q, self.lpp, &m);
                let w = propeller.working(self.rho, &m, n);
                let rud = rudder.forces(self.rho, propeller.diameter, &w, n, delta_sin_cos);
                let forces = Forces {
                    hull: h,
                    rudder: rud,
                    propeller: [w.x, 0.0, 0.0],
                    coriolis,
                };
                (forces, w.outside)
            }
        }
    }

    /// The Coriolis and centripetal terms of the model's form, moved to the right-hand side.
    #[inline(always)]
    fn coriolis(&self, [u, v, r]: [f64; 3]) -> [f64; 3] {
        let (m, xg) = (self.mass, self.xg);
        match &self.model {
            HullModel::Polynomial {
                coriolis: CoriolisForm::RigidBodyOnLeft,
                ..
            } => rigid_body_coriolis(m, xg, [u, v, r]),
            HullModel::Polynomial {
                coriolis: CoriolisForm::InCoefficients,
                ..
            } => [0.0; 3],
            HullModel::Mmg { .. } => {
                let (mx, my) = (self.added[0], self.added[1]);
                [
                    (m + my) * v * r + xg * m * r * r,
                    -(m + mx) * u * r,
                    -xg * m * u * r,
                ]
            }
        }
    }

    /// Once per step, after the actuators: fold the held rudder angle into the coefficients
    /// used by [`Self::total_force`].
    pub fn hold_rudder(&self, delta: f64, c: &mut StepCoefficients) {
        match &self.model {
            HullModel::Polynomial { hull, .. } => hull.fold_rudder(delta, c),
            HullModel::Mmg { .. } => {
                if c.folded_for != Some((delta.to_bits(), 0)) {
                    c.folded_for = Some((delta.to_bits(), 0));
                    c.rudder_sin_cos = delta.sin_cos();
                }
            }
        }
    }

    /// Total force of every source (Coriolis included) with the rudder angle held by
    /// [`Self::hold_rudder`]: the RK4 path. Equal to `forces(..).total()` (tested); `delta` is
    /// the held angle. Also returns whether the propeller was outside its measured quadrant.
    #[inline(always)]
    pub fn total_force(
        &self,
        c: &StepCoefficients,
        nu: [f64; 3],
        delta: f64,
        n: f64,
    ) -> ([f64; 3], bool) {
        match &self.model {
            HullModel::Polynomial {
                hull,
                propeller,
                coriolis,
            } => {
                let h = hull.forces_folded(c, self.q, self.lpp, nu);
                let xp = propeller.surge_force(self.rho, nu[0], n);
                match coriolis {
                    CoriolisForm::RigidBodyOnLeft => {
                        let cor = rigid_body_coriolis(self.mass, self.xg, nu);
                        ([h[0] + xp + cor[0], h[1] + cor[1], h[2] + cor[2]], false)
                    }
                    CoriolisForm::InCoefficients => ([h[0] + xp, h[1], h[2]], false),
                }
            }
            HullModel::Mmg { .. } => {
                let (f, out) = self.forces_by_source(c, nu, delta, c.rudder_sin_cos, n);
                (f.total(), out)
            }
        }
    }

    /// Accelerations (du/dt, dv/dt, dr/dt) from total forces.
    #[inline(always)]
    pub fn accelerations(&self, f: [f64; 3]) -> [f64; 3] {
        let mi = &self.mass_inv;
        [
            mi[0][0] * f[0] + mi[0][1] * f[1] + mi[0][2] * f[2],
            mi[1][0] * f[0] + mi[1][1] * f[1] + mi[1][2] * f[2],
            mi[2][0] * f[0] + mi[2][1] * f[1] + mi[2][2] * f[2],
        ]
    }

    /// Non-dimensional mass m' in the thesis's L T system.
    pub fn m_prime_lt(&self) -> f64 {
        self.mass / (0.5 * self.rho * self.lpp * self.lpp * self.draught)
    }

    /// Kind of hull model, for listings.
    pub fn model_kind(&self) -> &'static str {
        match self.model {
            HullModel::Polynomial { .. } => "polynomial",
            HullModel::Mmg { .. } => "mmg",
        }
    }
}
