//! Polynomial (Abkowitz/Taylor) hull: any set of named cubic coefficients, thesis eqs 2.3-2.7
//! with the errata of README "Models and their sources"-3.
//!
//!   X'q = sum_i X'_i u'^a v'^b r'^c dR^e,  likewise Y'q and N'q         (eq 2.5, generalised)
//!   Xq = X'q (rho/2) V^2 A,  Yq = Y'q (rho/2) V^2 A,  Nq = N'q (rho/2) V^2 A L          (eq 2.3)
//!   A = L T (the thesis's prime system) or L^2 (Chislett & Strom-Tejsen / Fossen)
//!   u' = u/V (absolute) or (u - U0)/V (perturbation, Fossen's Mariner); v' = v/V; r' = r L/V
//!
//! Coefficient construction (eq 2.6, README "Models and their sources"), applied in this order:
//! - on loading: the published rudder sign on every term odd in dR, the kappa adjustment factors,
//!   and K_R on every rudder term;
//! - once per step: the trim corrections (1 + b tau') of Inoue et al. (1981) on Y'v, Y'r, N'v,
//!   N'r, and the Kijima shallow-water factor chosen by the term's (v, r) exponents. Terms with a
//!   rudder angle are not corrected by Kijima (it corrects hull derivatives), and u exponents are
//!   ignored in the choice, so the Mariner's Yvu shares Yv's factor.
//! - `coriolis = "in_coefficients"` hulls (Fossen's Mariner) carry the rigid-body Coriolis
//!   terms inside their totals: X'vr = m', X'rr = m' x'G, Y'r and Y'ur contain -m', N'r and N'ur
//!   contain -m' x'G (u/U = U0/U + u' ~ 1 + u' in the perturbation form; only the `ur` terms in
//!   the absolute form). Kappa, trim and depth corrections act on the hydrodynamic part only,
//!   coef = rigid + correction * (total - rigid): the Kijima factors are for hydrodynamic
//!   derivatives, and a depth must not rescale the centripetal force m u r.
//! - The surge resistance is explicit: X_R = -k u|u|, with k from C_TL (X'uu = -C_TL m') or
//!   calibrated to self-propulsion at the design point, times the shallow-water surge factor.
//!
//! Perturbation form: U0 is the nominal speed of a run, as MSS `mariner.m` takes it as an
//! argument (non-dimensional coefficients hold at any U0); the ship file's `reference_speed_kn`
//! is the default and the design point. The coefficients were measured about U0, and its speed terms are a
//! linearisation there (Fossen's Yv v' + Yvu v' u' = Yv v'(1 + u'), whose damping vanishes at
//! u' = -1 and reverses below). Validity box (our choice; the PMM speed range is not published
//! in README "Models and their sources"): u' = (u - U0)/V in [-0.5, 0.5], speeds straight ahead from 2/3 U0 to 2 U0.
//! Under `Clamp` u' is held in the box, so a slowing ship keeps half its damping instead of
//! losing it; under `Extrapolate` it is not. The use outside is counted per step.
//!
//! Zero speed: with V = 0 every prime is undefined and the hull force is taken as zero (it tends
//! to zero for every term of order <= 2 and is bounded by the ones of order 3 in v).

use super::shallow::kijima::Factors;
use super::spec::{
    CoriolisForm, Exponents, PolynomialSpec, ResistanceSpec, TrimCorrection, VelocityForm,
    parse_monomial,
};

/// The fitted range of u' = (u - U0)/V for perturbation-form hulls (module header).
pub const PERTURBATION_BOX: crate::validity::Range =
    crate::validity::Range::new("u_prime", -0.5, 0.5);

/// One term c u'^a v'^b r'^c dR^e of a force polynomial.
#[derive(Debug, Clone, PartialEq)]
pub struct Term {
    /// The key as written in the ship file.
    pub key: String,
    /// Coefficient after rudder sign, kappa and K_R (before trim and depth corrections).
    pub coef: f64,
    pub e: Exponents,
    /// Trim-correction slope b of (1 + b tau'), or 0.
    pub trim_b: f64,
    /// The rigid-body part inside a total coefficient (`in_coefficients` hulls), else 0.
    pub rigid: f64,
    /// The hydrodynamic part, coef - rigid: what trim and depth corrections scale.
    pub hydro: f64,
    /// Index of its (u, v, r) monomial in [`PolynomialHull::monomials`].
    pub monomial: usize,
    /// Slot of its Kijima factor in [`Factors::slots`] (`Factors::NONE` if uncorrected).
    pub kijima: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct PolynomialHull {
    pub x: Vec<Term>,
    pub y: Vec<Term>,
    pub n: Vec<Term>,
    /// The distinct (u, v, r) exponents of every term of X, Y and N. The rudder angle is held
    /// through a step, so its powers are folded into one coefficient triple per monomial once
    /// per step, and the RK4 stages evaluate each monomial once for all three forces.
    /// Each is [a, b, c, a + b + c].
    pub monomials: Vec<[usize; 4]>,
    pub velocity: VelocityForm,
    /// U0, m/s (perturbation form only).
    pub reference_speed: f64,
    /// Resistance X_R = -k u|u| in deep water, N/(m/s)^2. Set by calibration when not known.
    pub resistance_k: f64,
}

/// Per-step coefficients of one vessel (trim- and depth-corrected), in the order of the terms.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StepCoefficients {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub n: Vec<f64>,
    /// Resistance factor k in X_R = -k u|u| (polynomial) or R'0 (MMG), depth-corrected.
    pub resistance: f64,
    /// Polynomial hulls: per monomial, the (X, Y, N) coefficients with this step's rudder angle
    /// folded in (see [`PolynomialHull::fold_rudder`]); MMG: empty.
    pub folded: Vec<[f64; 3]>,
    /// sin and cos of this step's rudder angle (MMG).
    pub rudder_sin_cos: (f64, f64),
    /// Incremented by every update of the coefficients.
    pub generation: u64,
    /// (rudder angle bits, generation) of the last fold.
    pub folded_for: Option<(u64, u64)>,
    /// Range u' is held in (perturbation form): the box under `Clamp`, unbounded under
    /// `Extrapolate`.
    pub u_prime_range: (f64, f64),
    /// U0 of the perturbation form for this vessel, m/s: the nominal speed of its run (see
    /// [`crate::ship::Vessel::set_reference_speed`]); the ship file's value by default.
    pub reference_speed: f64,
}

impl PolynomialHull {
    /// Build from the ship file; `mass_kg` and `lpp_m` dimension the C_TL resistance, and
    /// `m_prime`, `xg_prime` (mass and CG in the hull's prime system) locate the rigid-body
    /// parts of total coefficients.
    pub fn from_spec(
        spec: &PolynomialSpec,
        mass_kg: f64,
        lpp_m: f64,
        m_prime: f64,
        xg_prime: f64,
    ) -> Self {
        let sign = spec.published_rudder_sign as f64;
        let totals = spec.coriolis == CoriolisForm::InCoefficients;
        let perturbation = spec.velocity == VelocityForm::Perturbation;
        // The rigid-body Coriolis terms as they appear in total coefficients (module header).
        let rigid_of = |force: char, e: Exponents| -> f64 {
            if !totals {
                return 0.0;
            }
            match (force, e) {
                ('X', (0, 1, 1, 0)) => m_prime,
                ('X', (0, 0, 2, 0)) => m_prime * xg_prime,
                ('Y', (1, 0, 1, 0)) => -m_prime,
                ('Y', (0, 0, 1, 0)) if perturbation => -m_prime,
                ('N', (1, 0, 1, 0)) => -m_prime * xg_prime,
                ('N', (0, 0, 1, 0)) if perturbation => -m_prime * xg_prime,
                _ => 0.0,
            }
        };
        let b3 = {
            let yv = find(&spec.y, (0, 1, 0, 0)).unwrap_or(0.0);
            let nv = find(&spec.n, (0, 1, 0, 0)).unwrap_or(0.0);
            if nv != 0.0 { -0.27 * yv / nv } else { 0.0 }
        };
        let mut monomials: Vec<[usize; 4]> = Vec::new();
        let mut build = |force: char,
                         table: &std::collections::BTreeMap<String, f64>|
         -> Vec<Term> {
            table
                .iter()
                .map(|(k, v)| {
                    let e = parse_monomial(k).expect("validated");
                    let rigid = rigid_of(force, e);
                    let mut coef = *v;
                    if e.3 % 2 == 1 {
                        coef *= sign;
                    }
                    if e.3 > 0 {
                        coef *= spec.rudder_area_factor;
                    }
                    for (kk, kv) in &spec.kappa {
                        if kk.starts_with(force) && parse_monomial(&kk[1..]) == Some(e) {
                            coef = rigid + kv * (coef - rigid);
                        }
                    }
                    let trim_b = match (spec.trim_correction, force, e) {
                        (TrimCorrection::Inoue1981, 'Y', (0, 1, 0, 0)) => 2.0 / 3.0,
                        (TrimCorrection::Inoue1981, 'Y', (0, 0, 1, 0)) => 0.8,
                        (TrimCorrection::Inoue1981, 'N', (0, 1, 0, 0)) => b3,
                        (TrimCorrection::Inoue1981, 'N', (0, 0, 1, 0)) => 0.3,
                        _ => 0.0,
                    };
                    let m = [e.0, e.1, e.2, e.0 + e.1 + e.2].map(usize::from);
                    let monomial = monomials.iter().position(|x| *x == m).unwrap_or_else(|| {
                        monomials.push(m);
                        monomials.len() - 1
                    });
                    // Kijima corrects hull derivatives: rudder terms and surge are left alone.
                    let kijima = if e.3 == 0 && force != 'X' {
                        Factors::slot(force, e.1, e.2)
                    } else {
                        Factors::NONE
                    };
                    Term {
                        key: k.clone(),
                        coef,
                        e,
                        trim_b,
                        rigid,
                        hydro: coef - rigid,
                        monomial,
                        kijima,
                    }
                })
                .collect()
        };
        let (x, y, n) = (
            build('X', &spec.x),
            build('Y', &spec.y),
            build('N', &spec.n),
        );
        let resistance_k = match spec.resistance {
            // X'uu u'^2 (rho/2) V^2 L T with X'uu = -C_TL m' is R = C_TL m u^2 / L
            // (README "Models and their sources", note a).
            ResistanceSpec::CTl { c_tl } => c_tl * mass_kg / lpp_m,
            ResistanceSpec::Calibrated {} => 0.0,
        };
        Self {
            x,
            y,
            n,
            monomials,
            velocity: spec.velocity,
            reference_speed: spec.reference_speed_kn.map_or(0.0, crate::units::kn_to_ms),
            resistance_k,
        }
    }

    pub fn new_step_coefficients(&self) -> StepCoefficients {
        StepCoefficients {
            x: vec![0.0; self.x.len()],
            y: vec![0.0; self.y.len()],
            n: vec![0.0; self.n.len()],
            resistance: self.resistance_k,
            folded: vec![[0.0; 3]; self.monomials.len()],
            rudder_sin_cos: (0.0, 1.0),
            generation: 0,
            folded_for: None,
            u_prime_range: (PERTURBATION_BOX.lo, PERTURBATION_BOX.hi),
            reference_speed: self.reference_speed,
        }
    }

    /// Once per step: trim corrections and shallow-water factors. No allocation.
    pub fn update(&self, f: &Factors, tau: f64, surge_factor: f64, out: &mut StepCoefficients) {
        let slots = f.slots();
        for (terms, out) in [
            (&self.x, &mut out.x),
            (&self.y, &mut out.y),
            (&self.n, &mut out.n),
        ] {
            for (t, o) in terms.iter().zip(out.iter_mut()) {
                *o = t.rigid + t.hydro * (1.0 + t.trim_b * tau) * slots[t.kijima];
            }
        }
        out.resistance = self.resistance_k * surge_factor;
        out.generation += 1;
    }

    /// Once per step, after the actuator: fold the rudder angle's powers into the monomial
    /// coefficients. Skipped when neither the angle nor the coefficients changed since the
    /// last fold (a held rudder). No allocation.
    pub fn fold_rudder(&self, delta: f64, c: &mut StepCoefficients) {
        if c.folded_for == Some((delta.to_bits(), c.generation)) {
            return;
        }
        c.folded_for = Some((delta.to_bits(), c.generation));
        let pd = powers(delta);
        c.folded.iter_mut().for_each(|f| *f = [0.0; 3]);
        for (k, (terms, coefs)) in [(&self.x, &c.x), (&self.y, &c.y), (&self.n, &c.n)]
            .into_iter()
            .enumerate()
        {
            for (t, coef) in terms.iter().zip(coefs.iter()) {
                c.folded[t.monomial][k] += coef * pd[t.e.3 as usize];
            }
        }
    }

    /// Total hull force (rudder terms included, resistance included) from the folded
    /// coefficients: the RK4 path. Equals the sum of the two parts of [`Self::forces`].
    #[inline(always)]
    pub fn forces_folded(&self, c: &StepCoefficients, q: f64, l: f64, nu: [f64; 3]) -> [f64; 3] {
        let [u, v, r] = nu;
        let vv = u * u + v * v;
        let res = -c.resistance * u * u.abs();
        if vv <= 1e-12 {
            return [res, 0.0, 0.0];
        }
        // Each term is written dimensionally, c u'^a v'^b r'^c V^2 = c ud^a v^b (rL)^c V^(2-k)
        // with k = a + b + c, so that the powers of v and r L do not wait for the square root
        // and the division (the stages of a step are sequential: latency bounds this).
        let big_v = vv.sqrt();
        let inv = big_v * (1.0 / vv);
        let vpow = [vv, big_v, 1.0, inv, inv * inv, 0.0, 0.0, 0.0];
        let ud = match self.velocity {
            VelocityForm::Absolute => u,
            VelocityForm::Perturbation => {
                ((u - c.reference_speed) * inv).clamp(c.u_prime_range.0, c.u_prime_range.1) * big_v
            }
        };
        let (pu, pv, pr) = (powers(ud), powers(v), powers(r * l));
        let (mut x, mut y, mut n) = (0.0, 0.0, 0.0);
        for (m, k) in self.monomials.iter().zip(&c.folded) {
            // Exponents and orders are at most 4 (validated); the tables have 8 entries, so
            // masking with 7 lets the compiler drop the bounds checks.
            let val = pu[m[0] & 7] * pv[m[1] & 7] * pr[m[2] & 7] * vpow[m[3] & 7];
            x += k[0] * val;
            y += k[1] * val;
            n += k[2] * val;
        }
        [x * q + res, y * q, n * q * l]
    }

    /// Hull forces split into (without rudder terms, rudder terms), in N and N m, plus the
    /// resistance in the first. `q` = (rho/2) A, `l` = L, `nu` = (u, v, r).
    #[inline]
    pub fn forces(
        &self,
        c: &StepCoefficients,
        q: f64,
        l: f64,
        nu: [f64; 3],
        delta: f64,
    ) -> ([f64; 3], [f64; 3]) {
        let [u, v, r] = nu;
        let vv = u * u + v * v;
        let res = -c.resistance * u * u.abs();
        if vv <= 1e-12 {
            return ([res, 0.0, 0.0], [0.0; 3]);
        }
        let big_v = vv.sqrt();
        let inv = 1.0 / big_v;
        let up = match self.velocity {
            VelocityForm::Absolute => u * inv,
            VelocityForm::Perturbation => {
                ((u - c.reference_speed) * inv).clamp(c.u_prime_range.0, c.u_prime_range.1)
            }
        };
        let pu = powers(up);
        let pv = powers(v * inv);
        let pr = powers(r * l * inv);
        let pd = powers(delta);
        let sum = |terms: &[Term], coefs: &[f64]| -> (f64, f64) {
            let (mut hull, mut rudder) = (0.0, 0.0);
            for (t, k) in terms.iter().zip(coefs) {
                let val = k
                    * pu[t.e.0 as usize]
                    * pv[t.e.1 as usize]
                    * pr[t.e.2 as usize]
                    * pd[t.e.3 as usize];
                if t.e.3 == 0 {
                    hull += val;
                } else {
                    rudder += val;
                }
            }
            (hull, rudder)
        };
        let qf = q * vv;
        let (xh, xr) = sum(&self.x, &c.x);
        let (yh, yr) = sum(&self.y, &c.y);
        let (nh, nr) = sum(&self.n, &c.n);
        (
            [xh * qf + res, yh * qf, nh * qf * l],
            [xr * qf, yr * qf, nr * qf * l],
        )
    }

    /// Coefficient of a term as loaded (rudder sign, kappa and K_R applied).
    pub fn coefficient(&self, force: char, e: Exponents) -> Option<f64> {
        let terms = match force {
            'X' => &self.x,
            'Y' => &self.y,
            _ => &self.n,
        };
        terms.iter().find(|t| t.e == e).map(|t| t.coef)
    }
}

/// 1, x, ..., x^4, padded to 8 entries (see `forces_folded`).
#[inline]
fn powers(x: f64) -> [f64; 8] {
    let x2 = x * x;
    [1.0, x, x2, x2 * x, x2 * x2, 0.0, 0.0, 0.0]
}

fn find(table: &std::collections::BTreeMap<String, f64>, e: Exponents) -> Option<f64> {
    table
        .iter()
        .find(|(k, _)| parse_monomial(k) == Some(e))
        .map(|(_, v)| *v)
}
