//! Arrivals: when vessels enter the world, where, what ship and where they are bound.
//!
//! Each stream of arrivals (an entrance, or a berth for departures) has a process, Poisson at
//! a rate or a schedule of times, a fleet mix (ship entries with weights) and destinations
//! with weights. The draws come from ChaCha12 (rand_chacha): one generator per stream, seeded
//! with the run's master seed and set to the stream's index with `set_stream`, so a stream's
//! arrivals do not change when another stream is added or edited, and the same seed gives the
//! same traffic on every machine. Uniform numbers are the top 53 bits of a 64-bit draw over
//! 2^53 (exact, and independent of the `rand` crate's distribution code).
//!
//! A Poisson stream's gaps are exponential, -ln(1 - U) / lambda; each arrival then draws its
//! ship and its destination, in that order.

use rand_chacha::ChaCha12Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

/// How a stream's vessels arrive.
#[derive(Debug, Clone, PartialEq)]
pub enum Process {
    /// At random, at a mean rate, per hour.
    Poisson { per_hour: f64 },
    /// At the times given, s from the start.
    Schedule { times_s: Vec<f64> },
}

/// A stream of arrivals, with indices into the run's fleet and the fairway's nodes.
#[derive(Debug, Clone, PartialEq)]
pub struct Stream {
    pub process: Process,
    /// (fleet entry, weight).
    pub fleet: Vec<(usize, f64)>,
    /// (destination node, weight).
    pub destinations: Vec<(usize, f64)>,
}

/// One vessel due to enter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arrival {
    pub time_s: f64,
    pub stream: usize,
    /// Its place in its stream (0, 1, ...).
    pub seq: usize,
    pub fleet: usize,
    pub destination: usize,
}

/// A uniform number in [0, 1).
pub fn uniform(rng: &mut ChaCha12Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Pick an item by weight with a uniform `u` in [0, 1).
pub fn pick(items: &[(usize, f64)], u: f64) -> usize {
    let total: f64 = items.iter().map(|(_, w)| w).sum();
    let mut acc = 0.0;
    for &(item, w) in items {
        acc += w / total;
        if u < acc {
            return item;
        }
    }
    items.last().map_or(0, |&(item, _)| item)
}

/// The generator of stream `stream` for master seed `seed`.
pub fn stream_rng(seed: u64, stream: usize) -> ChaCha12Rng {
    let mut rng = ChaCha12Rng::seed_from_u64(seed);
    rng.set_stream(stream as u64);
    rng
}

/// Every arrival of the streams within `duration_s`, in time order (ties by stream, then
/// place in stream).
pub fn generate(streams: &[Stream], seed: u64, duration_s: f64) -> Vec<Arrival> {
    let mut out = Vec::new();
    for (k, s) in streams.iter().enumerate() {
        let mut rng = stream_rng(seed, k);
        let draw = |time_s: f64, seq: usize, rng: &mut ChaCha12Rng| Arrival {
            time_s,
            stream: k,
            seq,
            fleet: pick(&s.fleet, uniform(rng)),
            destination: pick(&s.destinations, uniform(rng)),
        };
        match &s.process {
            Process::Poisson { per_hour } => {
                let rate = per_hour / 3600.0;
                let mut t = 0.0;
                let mut seq = 0;
                loop {
                    let next = t + -(1.0 - uniform(&mut rng)).ln() / rate;
                    // A gap below the time's resolution would never end the loop.
                    if next > duration_s || next <= t {
                        break;
                    }
                    t = next;
                    out.push(draw(t, seq, &mut rng));
                    seq += 1;
                }
            }
            Process::Schedule { times_s } => {
                for (seq, &t) in times_s.iter().enumerate() {
                    if t <= duration_s {
                        out.push(draw(t, seq, &mut rng));
                    }
                }
            }
        }
    }
    out.sort_by(|a, b| {
        a.time_s
            .total_cmp(&b.time_s)
            .then(a.stream.cmp(&b.stream))
            .then(a.seq.cmp(&b.seq))
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poisson(per_hour: f64) -> Stream {
        Stream {
            process: Process::Poisson { per_hour },
            fleet: vec![(0, 3.0), (1, 1.0)],
            destinations: vec![(5, 1.0), (6, 1.0)],
        }
    }

    #[test]
    fn poisson_counts_and_gaps_match_the_rate() {
        // 10 per hour over 1000 hours: 10,000 +- 100 (one standard deviation, sqrt(N)).
        let a = generate(&[poisson(10.0)], 7, 3.6e6);
        let n = a.len() as f64;
        assert!((n - 10_000.0).abs() < 400.0, "{n}");
        // Exponential gaps: mean 360 s, and P(gap > mean) = 1/e.
        let gaps: Vec<f64> = a.windows(2).map(|w| w[1].time_s - w[0].time_s).collect();
        let mean = gaps.iter().sum::<f64>() / gaps.len() as f64;
        assert!((mean - 360.0).abs() < 15.0, "{mean}");
        let over = gaps.iter().filter(|g| **g > 360.0).count() as f64 / gaps.len() as f64;
        assert!((over - (-1.0f64).exp()).abs() < 0.02, "{over}");
        // The fleet mix 3:1 and the destinations 1:1.
        let first = a.iter().filter(|x| x.fleet == 0).count() as f64 / n;
        assert!((first - 0.75).abs() < 0.02, "{first}");
        let five = a.iter().filter(|x| x.destination == 5).count() as f64 / n;
        assert!((five - 0.5).abs() < 0.02, "{five}");
    }

    #[test]
    fn same_seed_same_traffic_and_streams_are_independent() {
        let s = [poisson(6.0), poisson(2.0)];
        assert_eq!(generate(&s, 1, 36_000.0), generate(&s, 1, 36_000.0));
        assert_ne!(generate(&s, 1, 36_000.0), generate(&s, 2, 36_000.0));
        // Adding a stream leaves the first stream's arrivals as they were.
        let only = generate(&s[..1], 1, 36_000.0);
        let both: Vec<_> = generate(&s, 1, 36_000.0)
            .into_iter()
            .filter(|a| a.stream == 0)
            .collect();
        assert_eq!(only, both);
    }

    #[test]
    fn a_schedule_is_kept_within_the_duration() {
        let s = Stream {
            process: Process::Schedule {
                times_s: vec![10.0, 5.0, 4000.0],
            },
            fleet: vec![(0, 1.0)],
            destinations: vec![(2, 1.0)],
        };
        let a = generate(&[s], 0, 3600.0);
        assert_eq!(a.iter().map(|x| x.time_s).collect::<Vec<_>>(), [5.0, 10.0]);
        assert_eq!(pick(&[(4, 1.0), (9, 1.0)], 0.49), 4);
        assert_eq!(pick(&[(4, 1.0), (9, 1.0)], 0.51), 9);
    }
}
