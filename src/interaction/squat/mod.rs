//! Squat: the sinkage and trim of a hull moving in shallow water.

pub mod barrass;
