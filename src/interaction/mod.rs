//! Empirical forces and sinkage from the surroundings. Each model is one file with its source,
//! equations, validity box and tests (design.md, "Shape of an empirical model's file").

pub mod squat;
