//! ASAM OpenDRIVE 1.8 writer for roadgen. `geometry` turns our reference lines (smoothed
//! Seg_Axes, Bezier I_Lanes) into `paramPoly3` records, `plan` evaluates them as readers do,
//! `profile` turns longitudinal profiles into `elevation` records, `borders` fits lane widths,
//! `model` is OpenDRIVE's view of the network (the `types` of its roads, connecting roads and
//! `junction`s, and `signals`), and [`write_xodr`] writes it. The modules are private: the crate's
//! interface is the writer.
//!
//! With the feature `read-back`, `read_back` reads what the writer wrote, and exposes the
//! reference-line fit, for tests that measure the files (the OpenDRIVE reader of networks is a
//! different thing, still to come).

mod access;
mod borders;
mod geometry;
mod junction;
mod model;
mod plan;
mod profile;
#[cfg(feature = "read-back")]
mod read;
mod signals;
mod types;
mod write;

pub use write::write_xodr;

/// Reading back what [`write_xodr`] wrote, for measuring it: roads with their records, lanes
/// and signals as readers evaluate them, and the reference-line fit itself.
#[cfg(feature = "read-back")]
pub mod read_back {
    pub use crate::geometry::{ParamPoly3, deviation, fit};
    pub use crate::profile::Poly3;
    pub use crate::read::{ReadRoad, ReadSignal, roads};
}
