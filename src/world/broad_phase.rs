//! Broad phase (README "Models and their sources", World): each hull's bounding box, inflated by its interaction
//! range, goes into a parry2d bounding-volume hierarchy; the overlapping boxes are the
//! candidate pairs, in a fixed order (i < j, sorted), so that every vessel sums its pair
//! contributions in the same order on any machine.
//!
//! The hierarchy is kept between steps: each step updates every leaf's box, refits the tree
//! and lets parry2d re-optimise a part of it (`optimize_incremental`: plain refitting degrades
//! as vessels move), then traverses the tree against itself for the overlapping leaves, each
//! pair once. The workspace is reused, so a step allocates nothing once the first has sized
//! the buffers. The pairs do not depend on the tree's shape, only on the boxes.
//!
//! Choice: a hull's box is inflated by [`INTERACTION_RANGE_L`] of its own length on every
//! side. Two boxes then overlap whenever the hulls are within 2 (L1 + L2) of each other, which
//! covers Varyani's stagger range (|xi'| <= 4, README "Models and their sources") and separations up to 4 L for
//! equal ships, and the passing-ship blockage of the squat.

use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::math::Vector;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy, BvhWorkspace};

/// A hull's box is inflated by this many of its lengths on every side.
pub const INTERACTION_RANGE_L: f64 = 2.0;

/// A hull's box also reaches this many of its lengths further ahead, for the helmsmen's
/// perception. Choice: 3 L. Two equal ships meeting end on then see each other at
/// 11 L (1.3 km for the 120 m thesis ship; 130 s closing at 5 m/s each), enough to alter to
/// starboard by two beams (4 L: 1.6 km, 6 % more time per step at 10,000 vessels); the
/// ship-to-ship forces and the blockage reach no further than before (their models cut off at
/// their own ranges).
pub const PERCEPTION_AHEAD_L: f64 = 3.0;

/// The axis-aligned box of a hull of length `lpp` and beam `beam` at [north, east] `p` with
/// heading sine and cosine `(s, c)`, inflated by `margin` on every side.
pub fn hull_box(p: [f64; 2], (s, c): (f64, f64), lpp: f64, beam: f64, margin: f64) -> Aabb {
    // Half extents of the rotated rectangle along north and east.
    let hn = 0.5 * (lpp * c.abs() + beam * s.abs()) + margin;
    let he = 0.5 * (lpp * s.abs() + beam * c.abs()) + margin;
    Aabb::new(
        Vector::new(p[0] - hn, p[1] - he),
        Vector::new(p[0] + hn, p[1] + he),
    )
}

/// The box of [`hull_box`] reaching `ahead` further along the heading: the hull rectangle
/// stretched forward, inflated by `margin` on every side.
pub fn hull_box_ahead(
    p: [f64; 2],
    (s, c): (f64, f64),
    lpp: f64,
    beam: f64,
    margin: f64,
    ahead: f64,
) -> Aabb {
    // The stretched rectangle's centre moves ahead by half the stretch.
    let centre = [p[0] + 0.5 * ahead * c, p[1] + 0.5 * ahead * s];
    hull_box(centre, (s, c), lpp + ahead, beam, margin)
}

/// The candidate pairs of a world, kept from step to step.
#[derive(Clone, Default)]
pub struct BroadPhase {
    bvh: Bvh,
    workspace: BvhWorkspace,
    boxes: Vec<Aabb>,
    /// The pairs as found, packed, and a buffer for sorting them (workspace).
    packed: Vec<u64>,
    scratch: Vec<u64>,
    /// Candidate pairs (i, j), i < j, sorted.
    pub pairs: Vec<(usize, usize)>,
}

impl std::fmt::Debug for BroadPhase {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "BroadPhase({} boxes, {} pairs)",
            self.boxes.len(),
            self.pairs.len()
        )
    }
}

impl BroadPhase {
    /// Heap memory held, bytes: the tree, its boxes and the pairs, and the workspace's copy of
    /// the tree's nodes that refitting keeps (estimated as one wide node per leaf).
    pub fn heap_bytes(&self) -> usize {
        self.bvh.heap_memory_size()
            + self.bvh.leaf_count() as usize
                * std::mem::size_of::<parry2d_f64::partitioning::BvhNodeWide>()
            + self.boxes.capacity() * std::mem::size_of::<Aabb>()
            + self.pairs.capacity() * std::mem::size_of::<(usize, usize)>()
            + (self.packed.capacity() + self.scratch.capacity()) * std::mem::size_of::<u64>()
    }

    /// Update with this step's boxes (one per vessel, in vessel order) and find the pairs.
    pub fn update(&mut self, boxes: impl Iterator<Item = Aabb>) {
        self.boxes.clear();
        self.boxes.extend(boxes);
        self.find_pairs();
    }

    /// The boxes, to be filled with this step's (one per vessel, in vessel order) before
    /// [`Self::find_pairs`], and the pairs of the last [`Self::find_pairs`].
    pub fn boxes_and_pairs(&mut self) -> (&mut Vec<Aabb>, &Vec<(usize, usize)>) {
        (&mut self.boxes, &self.pairs)
    }

    /// The pairs of the boxes as they are.
    pub fn find_pairs(&mut self) {
        let n = self.boxes.len();
        self.pairs.clear();
        if n < 2 {
            return;
        }
        let old = self.bvh.leaf_count() as usize;
        if old == 0 {
            // The first step: build from scratch.
            self.bvh = Bvh::from_iter(
                BvhBuildStrategy::default(),
                self.boxes.iter().copied().enumerate(),
            );
        } else {
            // One leaf per world index: when vessels have left, the surplus leaves (the last
            // indices) go; when vessels have entered, the missing ones are inserted; every
            // leaf then gets the box of the vessel now at its index.
            for i in n..old {
                self.bvh.remove(i as u32);
            }
            for (i, b) in self.boxes.iter().enumerate() {
                self.bvh.insert_or_update_partially(*b, i as u32, 0.0);
            }
            self.bvh.refit(&mut self.workspace);
            self.bvh.optimize_incremental(&mut self.workspace);
        }
        // The tree against itself: every overlapping pair of leaves once, packed as
        // (low << 32 | high) so that sorting compares one integer.
        let packed = &mut self.packed;
        packed.clear();
        self.bvh
            .traverse_bvtt_single_tree::<false>(&mut self.workspace, &mut |a, b| {
                packed.push((u64::from(a.min(b)) << 32) | u64::from(a.max(b)));
            });
        sort_keys(packed, &mut self.scratch, n);
        self.pairs.extend(
            packed
                .iter()
                .map(|k| ((k >> 32) as usize, (k & 0xffff_ffff) as usize)),
        );
    }
}

/// Sort pair keys (low << 32 | high, both below `n`): a least-significant-digit radix sort in
/// 8-bit digits over the bytes the indices use (two for a world under 65,536 vessels, so four
/// passes), through `scratch`; the same order as a comparison sort, in linear time.
fn sort_keys(keys: &mut Vec<u64>, scratch: &mut Vec<u64>, n: usize) {
    let bytes = (usize::BITS - n.max(1).leading_zeros()).div_ceil(8) as usize;
    if bytes > 2 || keys.len() < 64 {
        keys.sort_unstable();
        return;
    }
    scratch.clear();
    scratch.resize(keys.len(), 0);
    // Digits, least significant first: the high index's bytes, then the low index's.
    let shifts: &[u32] = if bytes == 1 {
        &[0, 32]
    } else {
        &[0, 8, 32, 40]
    };
    let (mut from, mut to) = (keys, scratch);
    for &shift in shifts {
        let mut count = [0usize; 257];
        for k in from.iter() {
            count[((k >> shift) & 0xff) as usize + 1] += 1;
        }
        for d in 0..256 {
            count[d + 1] += count[d];
        }
        for &k in from.iter() {
            let d = ((k >> shift) & 0xff) as usize;
            to[count[d]] = k;
            count[d] += 1;
        }
        std::mem::swap(&mut from, &mut to);
    }
    // An even number of passes leaves the sorted keys back in `keys`.
    debug_assert!(shifts.len().is_multiple_of(2));
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator for the property test.
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn brute(boxes: &[Aabb]) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        for i in 0..boxes.len() {
            for j in i + 1..boxes.len() {
                let (a, b) = (&boxes[i], &boxes[j]);
                let overlap = a.mins.x <= b.maxs.x
                    && b.mins.x <= a.maxs.x
                    && a.mins.y <= b.maxs.y
                    && b.mins.y <= a.maxs.y;
                if overlap {
                    out.push((i, j));
                }
            }
        }
        out
    }

    /// The broad phase returns exactly the pairs a brute-force O(N^2) check returns, over
    /// random configurations that move from step to step.
    #[test]
    fn radix_sort_sorts() {
        let mut rng = Lcg(9);
        for (n, len) in [
            (10usize, 100usize),
            (300, 5000),
            (60_000, 20_000),
            (70_000, 3000),
        ] {
            let mut keys: Vec<u64> = (0..len)
                .map(|_| {
                    let a = (rng.next() * n as f64) as u64;
                    let b = (rng.next() * n as f64) as u64;
                    (a.min(b) << 32) | a.max(b)
                })
                .collect();
            let mut want = keys.clone();
            want.sort_unstable();
            sort_keys(&mut keys, &mut Vec::new(), n);
            assert_eq!(keys, want, "{n}");
        }
    }

    #[test]
    fn same_pairs_as_brute_force() {
        for (seed, n, extent) in [
            (1, 0, 1e3),
            (2, 1, 1e3),
            (3, 2, 50.0),
            (4, 40, 2e3),
            (5, 300, 2e4),
        ] {
            let mut rng = Lcg(seed);
            let mut ships: Vec<([f64; 2], f64, f64)> = (0..n)
                .map(|_| {
                    (
                        [rng.next() * extent, rng.next() * extent],
                        rng.next() * 6.3,
                        60.0 + 240.0 * rng.next(),
                    )
                })
                .collect();
            let mut bp = BroadPhase::default();
            for step in 0..30 {
                // Vessels leave and enter now and then.
                if step % 10 == 9 {
                    ships.pop();
                }
                if step % 7 == 6 {
                    let l = 60.0 + 240.0 * rng.next();
                    ships.push((
                        [rng.next() * extent, rng.next() * extent],
                        rng.next() * 6.3,
                        l,
                    ));
                }
                let boxes: Vec<Aabb> = ships
                    .iter()
                    .map(|(p, psi, l)| {
                        hull_box(*p, psi.sin_cos(), *l, 0.16 * l, INTERACTION_RANGE_L * l)
                    })
                    .collect();
                bp.update(boxes.iter().copied());
                assert_eq!(bp.pairs, brute(&boxes), "seed {seed}, n {n}");
                for s in &mut ships {
                    s.0[0] += 400.0 * (rng.next() - 0.5);
                    s.0[1] += 400.0 * (rng.next() - 0.5);
                    s.1 += rng.next() - 0.5;
                }
            }
        }
    }

    /// The stretched box holds the hull and the water ahead of it, and no more astern.
    #[test]
    fn the_box_ahead_reaches_forward_only() {
        for psi in [0.0, 0.4, 2.0, -1.2] {
            let sc = f64::sin_cos(psi);
            let (s, c) = sc;
            let b = hull_box_ahead([5.0, 7.0], sc, 100.0, 20.0, 10.0, 400.0);
            let plain = hull_box([5.0, 7.0], sc, 100.0, 20.0, 10.0);
            let inside = |n: f64, e: f64| {
                n >= b.mins.x - 1e-9
                    && n <= b.maxs.x + 1e-9
                    && e >= b.mins.y - 1e-9
                    && e <= b.maxs.y + 1e-9
            };
            // The bow 400 m further on, and the stern, are inside; the plain box is inside.
            for along in [-50.0, 50.0, 450.0] {
                assert!(inside(5.0 + along * c, 7.0 + along * s), "{psi} {along}");
            }
            assert!(inside(plain.mins.x, plain.mins.y) || inside(plain.maxs.x, plain.maxs.y));
            // Nothing reaches beyond the margin astern.
            assert!(!inside(5.0 - 200.0 * c, 7.0 - 200.0 * s), "{psi}");
        }
    }

    /// The box holds the rotated hull.
    #[test]
    fn hull_box_holds_the_hull() {
        for psi in [0.0, 0.3, 1.0, 2.5, -0.7] {
            let b = hull_box([10.0, -20.0], f64::sin_cos(psi), 100.0, 20.0, 0.0);
            let (s, c) = f64::sin_cos(psi);
            for (along, across) in [(50.0, 10.0), (50.0, -10.0), (-50.0, 10.0), (-50.0, -10.0)] {
                let n = 10.0 + along * c - across * s;
                let e = -20.0 + along * s + across * c;
                assert!(n >= b.mins.x - 1e-9 && n <= b.maxs.x + 1e-9);
                assert!(e >= b.mins.y - 1e-9 && e <= b.maxs.y + 1e-9);
            }
        }
    }
}
