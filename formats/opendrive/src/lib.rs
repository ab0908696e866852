//! ASAM OpenDRIVE 1.8 writer for roadgen. [`geometry`] turns our reference lines (smoothed
//! Seg_Axes, Bezier I_Lanes) into `paramPoly3` records, [`plan`] evaluates them as readers do,
//! [`profile`] turns longitudinal profiles into `elevation` records, [`model`] is OpenDRIVE's view
//! of the network (roads, connecting roads, junctions, [`signals`]), and [`write_xodr`] writes it.

pub mod borders;
pub mod geometry;
pub mod junction;
pub mod model;
pub mod plan;
pub mod profile;
pub mod read;
pub mod signals;
mod write;

pub use write::write_xodr;
