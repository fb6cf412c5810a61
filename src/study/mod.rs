//! Studies over many runs (issues 8 and 9; studies.md sections 1, 3 and 4): the statistics
//! their summaries report ([`stats`]), and the sampled parameters of a Monte Carlo study
//! ([`sampling`]), sharded over a cluster ([`shard`]).

pub mod sampling;
pub mod shard;
pub mod stats;
