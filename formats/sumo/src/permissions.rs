//! Which SUMO vehicle classes may use a road, from its class. SUMO's list of classes includes rail,
//! water and air modes that no road carries; they are always disallowed. Motorways and trunk roads
//! (and their links) are closed to pedestrians and bicycles, as in netconvert's OSM type map.
//! Access tags (`access=private`, `psv=yes`, ...) are not carried by the network model yet.

const NOT_ON_ROADS: &str = "tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone";

pub fn disallow(class: &str) -> String {
    let motor_road = matches!(class, "motorway" | "motorway_link" | "trunk" | "trunk_link");
    if motor_road {
        format!("pedestrian bicycle {NOT_ON_ROADS}")
    } else {
        NOT_ON_ROADS.to_owned()
    }
}
