//! glTF 2.0 binary (`.glb`) writer for roadgen. Work in progress (issue 7): road and Intersection
//! surfaces at their 3D heights so far; terrain, markings, materials from imagery to come.

pub mod mesh;
mod write;

pub use write::write_glb;
