//! glTF 2.0 binary (`.glb`) writer for roadgen: the terrain with the roads cut into it (from the
//! network's ground mesh, textured), and the `surfaces` stage's bridge decks, tunnel portals and road
//! markings.

mod mesh;
mod write;

pub use write::write_glb;
