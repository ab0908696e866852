//! ASAM OpenDRIVE 1.8 writer for roadgen. In progress: [`geometry`] turns our reference lines
//! (smoothed Seg_Axes, Bezier I_Lanes) into `paramPoly3` plan-view records with their exact arc
//! lengths; the writer that uses them comes next.

pub mod geometry;
