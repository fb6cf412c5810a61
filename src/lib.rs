//! narrows: ship traffic in shallow, confined water.
//!
//! Every vessel is a 3-degree-of-freedom manoeuvring model whose hull forces change with the
//! water depth. This crate is the library; the `narrows` binary is a thin command line over it.
//! Modules mirror the concepts of the README's "Models and their sources": [`ship`] (one vessel), [`interaction`] (empirical
//! forces and sinkage from the surroundings), [`manoeuvre`] (the IMO standard manoeuvres),
//! [`scenario`] (scenario files), [`record`] (tabular outputs).

pub mod error;
pub mod fairway;
pub mod helm;
pub mod interaction;
pub mod manoeuvre;
pub mod pianc;
pub mod record;
pub mod scenario;
pub mod ship;
pub mod study;
pub mod throughput;
pub mod traffic;
pub mod units;
pub mod validity;
pub mod water;
pub mod world;

pub use error::{Error, InputError, Result};
