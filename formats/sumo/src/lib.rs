//! SUMO writers. [`write_net`] writes a `.net.xml` whose junction shapes, lane shapes and internal
//! lanes are roadgen's own (Intersections, L_Lanes, I_Lanes), with right of way from the I_Lane
//! conflicts; [`write_plain`] writes the plain XML files (`.nod.xml`, `.edg.xml`, `.con.xml`,
//! `.tll.xml`) for users who want netconvert to rebuild the network from our shapes.
//!
//! Both start from one [`model::SumoNet`]: SUMO's view of the network (edges per direction,
//! junctions, links in SUMO's index order), so the two writers cannot disagree.

pub mod model;
mod net;
mod permissions;
mod plain;
mod tls;
mod xml;

pub use net::write_net;
pub use plain::{PlainFile, write_plain};
