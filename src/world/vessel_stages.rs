//! The per-vessel stages (README "Models and their sources", World): squat, shallow-water factors and bank force;
//! the helmsman's orders; actuators and RK4. Each reads and writes only its own vessel, so
//! each runs on rayon's threads over the vessels, and outside profiling the three run as one
//! sweep ([`World::vessel_stages`]), each vessel going through all three in turn.

use rayon::prelude::*;

use super::{Felt, World, under_keel_clearance};
use crate::error::Divergence;
use crate::helm::Helm;
use crate::interaction::Models;
use crate::interaction::bank::{BankModel, norrbin};
use crate::ship::{Integrator, Vessel, Water};
use crate::validity::{Model, ValidityPolicy};

use super::{PARALLEL_CHUNK, PARALLEL_MIN_VESSELS};

/// What the per-vessel stages need of the world.
#[derive(Clone, Copy)]
struct Setting {
    models: Models,
    policy: ValidityPolicy,
    integrator: Integrator,
}

/// Stage 5 for one vessel: its squat and hull factors, then the bank force. `dt` is the time
/// counted outside validity boxes (0 while setting up).
fn forces(v: &mut Vessel, f: &mut Felt, stranded: bool, s: Setting, dt: f64) {
    v.set_water(Water {
        depth: f.local.depth_m,
        section: f.local.section,
        other_ships_area_m2: f.other_ships_area_m2,
    });
    v.sense(dt);
    f.ukc_m = under_keel_clearance(v);
    if s.models.bank == BankModel::Norrbin && !stranded {
        let ship = &v.ship;
        let speed = v.speed();
        let mut outside = false;
        for b in f.local.banks.into_iter().flatten() {
            let o = norrbin::force(
                &norrbin::Input::for_ship(
                    ship,
                    speed,
                    f.local.depth_m,
                    b.distance_to_toe_m,
                    b.slope,
                    b.side,
                ),
                s.models.sloped_bank_factors,
                s.policy,
            );
            f.bank[0] += o.y_n;
            f.bank[1] += o.n_nm;
            outside |= o.outside;
        }
        if outside && dt > 0.0 {
            v.validity.note(Model::NorrbinBank, &["eta0"], dt);
        }
    }
    v.external = [0.0, f.bank[0] + f.ships[0], f.bank[1] + f.ships[1]];
}

/// Stage 7 for one vessel: actuators and RK4, interaction forces held; a stranded vessel
/// stays where it is, and so does one whose helmsman holds its station
/// ([`crate::helm::route::HOLD_M_S`]), stopped, until it is ordered on. A ship holding its
/// station still works its engine and rudder to their orders: it has stopped its engine
/// when it is ordered on. Measured on the bundled harbour: held with the engine left at
/// the astern revolutions that stopped it, a feeder waiting at the basin went astern at
/// 1.5 kn when it was ordered on, into the ship stopped behind it.
fn advance(
    v: &mut Vessel,
    stranded: bool,
    holding: bool,
    s: Setting,
    dt: f64,
) -> Result<(), Divergence> {
    if stranded || holding {
        if !stranded {
            v.actuate(dt);
        }
        v.state[3..].fill(0.0);
        v.time += dt;
        Ok(())
    } else {
        v.advance(dt, s.integrator)
    }
}

/// The first error by vessel order, whatever order the threads found them in.
fn first_error(
    results: impl Iterator<Item = (usize, Result<(), Divergence>)>,
) -> Option<Divergence> {
    results
        .filter_map(|(i, r)| r.err().map(|e| (i, e)))
        .min_by_key(|(i, _)| *i)
        .map(|(_, e)| e)
}

/// f(a[k], b[k], c[k]) for every k, on rayon's threads for [`PARALLEL_MIN_VESSELS`] or more.
fn sweep<A: Send, B: Send, C: Sync>(
    a: &mut [A],
    b: &mut [B],
    c: &[C],
    f: impl Fn(&mut A, &mut B, &C) + Sync + Send,
) {
    if a.len() >= PARALLEL_MIN_VESSELS {
        a.par_iter_mut()
            .zip(b.par_iter_mut())
            .zip(c.par_iter())
            .with_min_len(PARALLEL_CHUNK)
            .for_each(|((a, b), c)| f(a, b, c));
    } else {
        a.iter_mut()
            .zip(b.iter_mut())
            .zip(c)
            .for_each(|((a, b), c)| f(a, b, c));
    }
}

impl World {
    fn setting(&self) -> Setting {
        Setting {
            models: self.models,
            policy: self.policy,
            integrator: self.integrator,
        }
    }

    /// Stage 5: each vessel's squat and hull factors, then the bank force. `dt` is the time
    /// counted outside validity boxes (0 while setting up).
    pub fn per_vessel(&mut self, dt: f64) {
        let s = self.setting();
        sweep(
            &mut self.vessels,
            &mut self.felt,
            &self.stranded,
            |v, f, st| forces(v, f, *st, s, dt),
        );
    }

    /// Stage 6: the helmsmen's orders.
    pub fn helm(&mut self) {
        let dt = self.dt;
        sweep(&mut self.helms, &mut self.vessels, &self.felt, |h, v, f| {
            h.orders(v, f, dt)
        });
    }

    /// Stage 7: actuators and RK4 for every vessel, interaction forces held. Every vessel
    /// steps; the first divergence by vessel order is reported.
    pub fn integrate(&mut self) -> Result<(), Divergence> {
        let (s, dt) = (self.setting(), self.dt);
        self.try_sweep(|v, _, h, st| advance(v, st, h.holding(), s, dt))
    }

    /// Stages 4, 5 and 6 in one sweep: each vessel's forces, its helmsman's orders and its
    /// step, in that order (the same results as the three stages one after the other, since
    /// each reads and writes only its own vessel).
    pub fn vessel_stages(&mut self) -> Result<(), Divergence> {
        let (s, dt) = (self.setting(), self.dt);
        self.try_sweep(|v, f, h, st| {
            forces(v, f, st, s, dt);
            h.orders(v, f, dt);
            advance(v, st, h.holding(), s, dt)
        })
    }

    /// `f` for every vessel (with what it felt, its helmsman and whether it is stranded), on
    /// rayon's threads for a large world; then the clock moves on by a step. The first
    /// divergence by vessel order is returned, whatever order the threads found them in.
    fn try_sweep(
        &mut self,
        f: impl Fn(&mut Vessel, &mut Felt, &mut Helm, bool) -> Result<(), Divergence> + Sync + Send,
    ) -> Result<(), Divergence> {
        let work =
            |(((v, fe), h), st): (((&mut Vessel, &mut Felt), &mut Helm), &bool)| f(v, fe, h, *st);
        let first = if self.vessels.len() >= PARALLEL_MIN_VESSELS {
            self.vessels
                .par_iter_mut()
                .zip(self.felt.par_iter_mut())
                .zip(self.helms.par_iter_mut())
                .zip(self.stranded.par_iter())
                .with_min_len(PARALLEL_CHUNK)
                .map(work)
                .enumerate()
                .filter_map(|(i, r)| r.err().map(|e| (i, e)))
                .min_by_key(|(i, _)| *i)
                .map(|(_, e)| e)
        } else {
            first_error(
                self.vessels
                    .iter_mut()
                    .zip(self.felt.iter_mut())
                    .zip(self.helms.iter_mut())
                    .zip(&self.stranded)
                    .map(work)
                    .enumerate(),
            )
        };
        self.time += self.dt;
        first.map_or(Ok(()), Err)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ship::{ModelOptions, library};

    /// A ship holding its station stays put, its engine going from the astern revolutions
    /// that stopped it toward its order (stop) at the engine's rate, and its rudder to its
    /// order; a stranded one is left as it lies.
    #[test]
    fn a_ship_holding_its_station_works_its_engine_and_rudder_to_their_orders() {
        let ship = library::load("thesis").unwrap();
        let mut v = Vessel::new("held", ship.clone(), 12.0, ModelOptions::default());
        let s = Setting {
            models: Models::default(),
            policy: ValidityPolicy::default(),
            integrator: Integrator::Rk4,
        };
        let start = |v: &mut Vessel| {
            v.state = [10.0, 20.0, 0.3, 0.2, 0.1, 0.01];
            v.rps = -0.5 * ship.max_rps;
            v.rps_order = 0.0;
            v.rudder = 0.0;
            v.rudder_order = 0.2;
        };
        start(&mut v);
        let (dt, steps) = (0.1, 600);
        for _ in 0..steps {
            advance(&mut v, false, true, s, dt).unwrap();
        }
        assert_eq!(v.state, [10.0, 20.0, 0.3, 0.0, 0.0, 0.0]);
        // 60 s at the engine's rate is enough to stop it from half astern.
        let left = (0.5 * ship.max_rps - ship.rps_rate * dt * steps as f64).max(0.0);
        assert!((v.rps + left).abs() < 1e-9, "{} rev/s", v.rps);
        assert!((v.rudder - 0.2).abs() < 1e-9, "{} rad", v.rudder);
        start(&mut v);
        advance(&mut v, true, false, s, dt).unwrap();
        assert_eq!((v.rps, v.rudder), (-0.5 * ship.max_rps, 0.0));
    }
}
