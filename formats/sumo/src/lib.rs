//! SUMO writers. [`write_net`] writes a `.net.xml` whose junction shapes, lane shapes and internal
//! lanes are roadgen's own (Intersections, L_Lanes, I_Lanes), with right of way from the I_Lane
//! conflicts; [`write_plain`] writes the plain XML files (`.nod.xml`, `.edg.xml`, `.con.xml`,
//! `.tll.xml`) for users who want netconvert to rebuild the network from our shapes;
//! [`write_additional`] the bus stops (`.add.xml`).
//!
//! Both write one [`SumoNet`]: SUMO's view of the network (edges per direction, junctions, links
//! in SUMO's index order), built once per run, so the five files cannot disagree.

mod model;
mod net;
mod permissions;
mod plain;
mod stops;
mod tls;
mod xml;

pub use model::SumoNet;
pub use net::write_net;
pub use plain::{PlainFile, write_plain};
pub use stops::write_additional;
