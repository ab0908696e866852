//! CityJSON 2.0 writer for roadgen (`.city.json`).
//!
//! What the file holds:
//! - `terrain`: a `TINRelief` made of the ground mesh's terrain triangles, the same conforming
//!   triangulation the glTF writer draws, so the roads' seams close on it;
//! - a `Road` per OSM way (attributes only), whose children are its sections and the
//!   Intersections it meets: CityJSON 2.0 has no Section and Intersection objects and says to use
//!   `Road`s with the attribute `class` (`"section"` / `"intersection"`) instead;
//!   - a section (`road-N`) per road segment: one `TrafficArea` surface per Link, and the
//!     `TransportationMarking`s;
//!   - an Intersection (`intersection-N`), with every way that meets there as a parent;
//! - a `Bridge` per bridge section (its deck's underside and sides; the road on it stays in the
//!   section, with `bridge` and `layer` attributes), and a `Tunnel` per tunnel section that has
//!   portals (their head walls; the openings as `ClosureSurface`s).
//!
//! Vertices are integers in millimetres from the local origin (`transform`), one per position.

mod model;
mod objects;
mod vertices;

pub use objects::write_city_json;
