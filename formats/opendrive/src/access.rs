//! Who may use a lane, in OpenDRIVE's terms: the lane `type` (`driving`, `bus`, `taxi`,
//! `biking`, `walking`) and the `<access>` rule of the road users it names. A lane cars may use
//! is `driving`, with a `deny` rule for whom it closes; another gets the type of its main user
//! and an `allow` rule for whom it admits. One rule per lane: netconvert's reader discards a lane's
//! access when it finds both.

use roadgen_ir::{Mode, Modes};

/// The lane type for a lane admitting `modes`.
pub fn lane_type(modes: Modes) -> &'static str {
    let only = |set: &[Mode]| {
        !modes.is_empty()
            && modes
                .iter()
                .all(|m| set.contains(&m) || m == Mode::Emergency)
    };
    if modes.contains(Mode::Car) {
        "driving"
    } else if modes == Modes::TRAM {
        "tram"
    } else if modes.is_empty() {
        "restricted"
    } else if modes.contains(Mode::Bus) && only(&[Mode::Bus, Mode::Taxi, Mode::Bicycle]) {
        "bus"
    } else if only(&[Mode::Taxi]) {
        "taxi"
    } else if modes.contains(Mode::Bicycle) && only(&[Mode::Bicycle, Mode::Pedestrian]) {
        "biking"
    } else if only(&[Mode::Pedestrian]) {
        "walking"
    } else {
        "driving"
    }
}

/// OpenDRIVE's name of a road user (`e_accessRestrictionType`); none for trams, which the
/// list lacks (a lane's type `tram` says they use it).
fn restriction(m: Mode) -> Option<&'static str> {
    Some(match m {
        Mode::Car => "passengerCar",
        Mode::Taxi => "taxi",
        Mode::Bus => "bus",
        Mode::Hgv => "truck",
        Mode::Delivery => "delivery",
        Mode::Motorcycle => "motorcycle",
        Mode::Bicycle => "bicycle",
        Mode::Pedestrian => "pedestrian",
        Mode::Emergency => "emergency",
        Mode::Tram => return None,
    })
}

/// The lane's access rule (`allow` or `deny`) and the road users it names; `None` for a lane
/// anyone may use. A lane some may use only to reach a destination denies through traffic.
pub fn rule(modes: Modes, destination_only: Modes) -> Option<(&'static str, Vec<&'static str>)> {
    if modes.contains(Mode::Car) {
        let mut denied: Vec<_> = modes.complement().iter().filter_map(restriction).collect();
        if !destination_only.is_empty() {
            denied.push("throughTraffic");
        }
        (!denied.is_empty()).then_some(("deny", denied))
    } else if modes.is_empty() {
        Some(("allow", vec!["none"]))
    } else if modes == Modes::TRAM {
        // The lane type says it all.
        None
    } else {
        Some(("allow", modes.iter().filter_map(restriction).collect()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn types_and_rules() {
        let bus = Modes::of(Mode::Bus).with(Mode::Emergency, true);
        assert_eq!(lane_type(bus), "bus");
        assert_eq!(
            rule(bus, Modes::NONE),
            Some(("allow", vec!["bus", "emergency"]))
        );
        assert_eq!(lane_type(Modes::ALL), "driving");
        assert_eq!(rule(Modes::ALL, Modes::NONE), None);
        assert_eq!(
            rule(Modes::MOTOR, Modes::NONE),
            Some(("deny", vec!["bicycle", "pedestrian"]))
        );
        assert_eq!(
            rule(Modes::ALL, Modes::ALL),
            Some(("deny", vec!["throughTraffic"]))
        );
        assert_eq!(lane_type(Modes::of(Mode::Bicycle)), "biking");
        assert_eq!(lane_type(Modes::of(Mode::Pedestrian)), "walking");
        assert_eq!(lane_type(Modes::NONE), "restricted");
    }
}
