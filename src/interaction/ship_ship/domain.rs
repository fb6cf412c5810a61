//! Ship domains: the water around a ship that its navigator wants kept clear. Another ship's
//! midship inside it is a near miss (a domain violation, README "Harbour throughput and risk studies").
//!
//! Fujii & Tanaka (1971), from observed traffic in Japanese waters: an ellipse centred on the
//! ship, its major axis along the heading. Full axes 8 L x 3.2 L at sea and 6 L x 1.6 L in
//! harbours and narrow channels (README "Harbour throughput and risk studies").
//!
//! Choice: the harbour ellipse is the default, since narrows sails confined water; the sea
//! ellipse is the other option. Domains are tested on the broad phase's candidate pairs, whose
//! boxes reach 2.5 L ahead of each midship (half the hull and the 2 L range): a midship 3 L
//! ahead of a ship (the harbour ellipse's tip) is a candidate when the other ship is at least
//! 0.2 of its length, and 4 L ahead (the sea ellipse's) when at least 0.6; a smaller ship far
//! out at the tip of a much longer ship's sea domain is not seen.

use serde::{Deserialize, Serialize};

use super::Hull;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum Domain {
    /// Fujii's harbour ellipse, 6 L x 1.6 L.
    #[default]
    FujiiHarbour,
    /// Fujii's open-sea ellipse, 8 L x 3.2 L.
    FujiiSea,
    /// No domain: near misses are not detected.
    None,
}

impl Domain {
    /// Semi-axes (along, across), in ship lengths.
    pub fn semi_axes_l(self) -> Option<(f64, f64)> {
        match self {
            Domain::FujiiHarbour => Some((3.0, 0.8)),
            Domain::FujiiSea => Some((4.0, 1.6)),
            Domain::None => None,
        }
    }

    /// Whether `other`'s midship is inside `own`'s domain.
    pub fn violated(self, own: &Hull, other: &Hull) -> bool {
        let Some((a, b)) = self.semi_axes_l() else {
            return false;
        };
        let (s, c) = (own.sin_psi, own.cos_psi);
        let (dx, dy) = (other.x - own.x, other.y - own.y);
        let along = (dx * c + dy * s) / (a * own.lpp);
        let across = (-dx * s + dy * c) / (b * own.lpp);
        along * along + across * across <= 1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hull(x: f64, y: f64, psi_deg: f64, lpp: f64) -> Hull {
        Hull::new(x, y, psi_deg.to_radians(), 1.0, lpp, 20.0, 8.0, 10.0)
    }

    #[test]
    fn the_ellipse_has_its_axes_along_and_across_the_heading() {
        let d = Domain::FujiiHarbour;
        let own = hull(0.0, 0.0, 0.0, 100.0);
        // 3 L ahead and astern, 0.8 L abeam.
        assert!(d.violated(&own, &hull(299.0, 0.0, 0.0, 50.0)));
        assert!(!d.violated(&own, &hull(301.0, 0.0, 0.0, 50.0)));
        assert!(d.violated(&own, &hull(-299.0, 0.0, 0.0, 50.0)));
        assert!(d.violated(&own, &hull(0.0, 79.0, 0.0, 50.0)));
        assert!(!d.violated(&own, &hull(0.0, -81.0, 0.0, 50.0)));
        // Turned east, the long axis turns with it.
        let east = hull(0.0, 0.0, 90.0, 100.0);
        assert!(d.violated(&east, &hull(0.0, 299.0, 0.0, 50.0)));
        assert!(!d.violated(&east, &hull(81.0, 0.0, 0.0, 50.0)));
        // The domain is the owner's: the shorter ship's is smaller.
        let small = hull(0.0, 79.0, 0.0, 50.0);
        assert!(!d.violated(&small, &own));
        assert!(Domain::FujiiSea.violated(&own, &hull(0.0, 159.0, 0.0, 50.0)));
        assert!(!Domain::None.violated(&own, &hull(1.0, 0.0, 0.0, 50.0)));
    }
}
