//! Who may use a lane: the road users ([`Mode`]) a lane admits, as a small set ([`Modes`]), and
//! the lane's use as the tags give it ([`LaneUse`]). The `lanes` stage gives every L_Lane its
//! set, an I_Lane admits what both its lanes admit, and the writers map the sets to their own
//! vocabulary (SUMO's vehicle classes, OpenDRIVE's lane types and `<access>` rules).

use serde::{Serialize, Serializer};

/// A kind of road user, as OSM's access keys distinguish them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(u8)]
pub enum Mode {
    /// Private cars (`motorcar`).
    Car,
    Taxi,
    Bus,
    /// Heavy goods vehicles (`hgv`).
    Hgv,
    /// Light goods vehicles (`goods`).
    Delivery,
    /// Motorcycles and mopeds.
    Motorcycle,
    Bicycle,
    /// Pedestrians (`foot`).
    Pedestrian,
    Emergency,
    /// Trams, on rails: only lanes with tracks admit them (`railway=tram`), never a road's
    /// lanes by default.
    Tram,
}

impl Mode {
    /// Every mode, in the order the sets list them.
    pub const ALL: [Mode; 10] = [
        Mode::Car,
        Mode::Taxi,
        Mode::Bus,
        Mode::Hgv,
        Mode::Delivery,
        Mode::Motorcycle,
        Mode::Bicycle,
        Mode::Pedestrian,
        Mode::Emergency,
        Mode::Tram,
    ];

    /// The name the IR's serialisation, the GeoJSON and CityJSON attributes and the typemap use.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Car => "car",
            Mode::Taxi => "taxi",
            Mode::Bus => "bus",
            Mode::Hgv => "hgv",
            Mode::Delivery => "delivery",
            Mode::Motorcycle => "motorcycle",
            Mode::Bicycle => "bicycle",
            Mode::Pedestrian => "pedestrian",
            Mode::Emergency => "emergency",
            Mode::Tram => "tram",
        }
    }

    pub fn from_name(name: &str) -> Option<Mode> {
        Mode::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// A set of [`Mode`]s. Serialised as the list of their names.
#[derive(Clone, Copy, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Modes(u16);

impl Modes {
    pub const NONE: Modes = Modes(0);
    /// Every road user: every mode but trams, which need rails.
    pub const ALL: Modes = Modes(((1 << Mode::ALL.len()) - 1) & !(1 << Mode::Tram as u8));
    /// Trams alone: what a tram track admits.
    pub const TRAM: Modes = Modes::of(Mode::Tram);
    /// Motor vehicles only: what motorways admit.
    pub const MOTOR: Modes =
        Modes(Self::ALL.0 & !(1 << Mode::Bicycle as u8) & !(1 << Mode::Pedestrian as u8));

    pub const fn of(mode: Mode) -> Modes {
        Modes(1 << mode as u8)
    }

    pub fn contains(self, mode: Mode) -> bool {
        self.0 & (1 << mode as u8) != 0
    }

    pub fn with(self, mode: Mode, allowed: bool) -> Modes {
        if allowed {
            Modes(self.0 | Self::of(mode).0)
        } else {
            Modes(self.0 & !Self::of(mode).0)
        }
    }

    pub fn union(self, other: Modes) -> Modes {
        Modes(self.0 | other.0)
    }

    pub fn intersection(self, other: Modes) -> Modes {
        Modes(self.0 & other.0)
    }

    /// The modes of `self` not in `other`.
    pub fn without(self, other: Modes) -> Modes {
        Modes(self.0 & !other.0)
    }

    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The modes in the set, in [`Mode::ALL`]'s order.
    pub fn iter(self) -> impl Iterator<Item = Mode> {
        Mode::ALL.into_iter().filter(move |m| self.contains(*m))
    }

    /// The road users not in the set (trams are never in it).
    pub fn complement(self) -> Modes {
        Modes(Self::ALL.0 & !self.0)
    }

    /// Names separated by spaces (`car taxi bus`), as the text attributes give them.
    pub fn names(self) -> String {
        self.iter().map(Mode::name).collect::<Vec<_>>().join(" ")
    }
}

impl FromIterator<Mode> for Modes {
    fn from_iter<I: IntoIterator<Item = Mode>>(iter: I) -> Self {
        iter.into_iter().fold(Modes::NONE, |s, m| s.with(m, true))
    }
}

impl std::fmt::Debug for Modes {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.iter().map(Mode::name)).finish()
    }
}

impl Serialize for Modes {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.iter().map(Mode::name))
    }
}

/// What one lane of a road admits, from its tags: the modes that may use it, and those of them
/// that may only to reach somewhere on it (`destination`, `private`, `delivery`, `customers`: no
/// through traffic).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct LaneUse {
    pub allowed: Modes,
    pub destination_only: Modes,
}

impl LaneUse {
    /// A lane anyone may use.
    pub const OPEN: LaneUse = LaneUse {
        allowed: Modes::ALL,
        destination_only: Modes::NONE,
    };

    /// A lane reserved for buses (and emergency vehicles): a bus lane.
    pub fn is_bus_lane(&self) -> bool {
        self.allowed.contains(Mode::Bus) && !self.allowed.contains(Mode::Car)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sets() {
        let bus = Modes::of(Mode::Bus).with(Mode::Emergency, true);
        assert_eq!(bus.names(), "bus emergency");
        assert!(Modes::MOTOR.contains(Mode::Hgv) && !Modes::MOTOR.contains(Mode::Bicycle));
        assert_eq!(Modes::MOTOR.complement().names(), "bicycle pedestrian");
        assert_eq!(
            serde_json::to_string(&bus).unwrap(),
            r#"["bus","emergency"]"#
        );
        assert_eq!(Mode::from_name("hgv"), Some(Mode::Hgv));
        // Trams are a mode, but no road user: a road admits them only where it has rails.
        assert_eq!(Modes::ALL.iter().count(), Mode::ALL.len() - 1);
        assert!(!Modes::ALL.contains(Mode::Tram) && Modes::TRAM.contains(Mode::Tram));
        assert!(!Modes::TRAM.complement().contains(Mode::Tram));
    }
}
