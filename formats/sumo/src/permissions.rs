//! Which SUMO vehicle classes may use a lane, from the road users the IR says it admits. SUMO's
//! list of classes includes rail, water and air modes that no road carries; they are always
//! disallowed (trams only where the IR gives a lane rails). A lane cars may use is written with `disallow` (the classes it closes), another
//! with `allow`, as netconvert writes whichever is shorter.

use roadgen_ir::{Mode, Modes};

const NOT_ON_ROADS: &str = "rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone";

/// SUMO's road vehicle classes in SUMO's own order, each with the road user it belongs to.
const ROAD_CLASSES: &[(&str, Mode)] = &[
    ("private", Mode::Car),
    ("emergency", Mode::Emergency),
    ("authority", Mode::Emergency),
    ("army", Mode::Emergency),
    ("vip", Mode::Emergency),
    ("pedestrian", Mode::Pedestrian),
    ("passenger", Mode::Car),
    ("hov", Mode::Car),
    ("taxi", Mode::Taxi),
    ("bus", Mode::Bus),
    ("coach", Mode::Bus),
    ("delivery", Mode::Delivery),
    ("truck", Mode::Hgv),
    ("trailer", Mode::Hgv),
    ("motorcycle", Mode::Motorcycle),
    ("moped", Mode::Motorcycle),
    ("bicycle", Mode::Bicycle),
    ("evehicle", Mode::Car),
    ("tram", Mode::Tram),
    ("custom1", Mode::Car),
    ("custom2", Mode::Car),
];

/// The attribute (`allow` or `disallow`) and its value for a lane admitting `modes`.
pub fn permission(modes: Modes) -> (&'static str, String) {
    let classes = |admitted: bool| {
        ROAD_CLASSES
            .iter()
            .filter(|(_, m)| modes.contains(*m) == admitted)
            .map(|(c, _)| *c)
            .collect::<Vec<_>>()
    };
    if modes.is_empty() {
        ("disallow", "all".to_owned())
    } else if modes.contains(Mode::Car) {
        let mut closed = classes(false);
        closed.push(NOT_ON_ROADS);
        ("disallow", closed.join(" "))
    } else {
        ("allow", classes(true).join(" "))
    }
}

/// The SUMO classes of the modes, in SUMO's order (the value of a lane's `destination_only`
/// parameter).
pub fn classes(modes: Modes) -> String {
    ROAD_CLASSES
        .iter()
        .filter(|(_, m)| modes.contains(*m))
        .map(|(c, _)| *c)
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn written_as_netconvert_would() {
        assert_eq!(
            permission(Modes::ALL),
            ("disallow", format!("tram {NOT_ON_ROADS}"))
        );
        assert_eq!(
            permission(Modes::MOTOR).1,
            format!("pedestrian bicycle tram {NOT_ON_ROADS}")
        );
        // A street lane with rails in it admits trams too; a track only them.
        assert_eq!(
            permission(Modes::ALL.with(Mode::Tram, true)),
            ("disallow", NOT_ON_ROADS.to_owned())
        );
        assert_eq!(permission(Modes::TRAM), ("allow", "tram".to_owned()));
        let bus = Modes::of(Mode::Bus).with(Mode::Emergency, true);
        assert_eq!(
            permission(bus),
            ("allow", "emergency authority army vip bus coach".to_owned())
        );
        assert_eq!(permission(Modes::NONE), ("disallow", "all".to_owned()));
        assert_eq!(
            permission(Modes::of(Mode::Bicycle)),
            ("allow", "bicycle".to_owned())
        );
    }
}
