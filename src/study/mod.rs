//! Studies over many runs (README "Harbour throughput and risk studies" and "Monte Carlo
//! encounter studies").
//!
//! A Monte Carlo encounter study ([`file`]: the study file) samples two-ship encounters
//! ([`sampling`]: the distributions; [`encounter`]: one run; [`outcome`]: what it measures), runs them
//! in shards over a cluster ([`shard`], [`runner`]), keeps one row a run ([`rows`], written
//! by [`table`] to Parquet and CSV), and summarises the rows ([`summary`], with [`stats`]).

pub mod encounter;
pub mod file;
pub mod outcome;
pub mod rows;
pub mod runner;
pub mod sampling;
pub mod shard;
pub mod stats;
pub mod summary;
pub mod table;
