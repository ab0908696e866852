//! How far an Intersection reaches along its legs.

/// The paper's L_dis: the size an Intersection may reach from its junction (metres).
pub const MAX_CUT: f64 = 30.0;
/// Where two boundaries only part farther out than `MAX_CUT` (very acute forks), the legs are cut
/// where they part, up to this far: the gore between them belongs to the Intersection.
pub const GORE_MAX: f64 = 80.0;
/// Every leg is cut at least this far from its node, so an Intersection always has an area.
pub const MIN_CUT: f64 = 1.0;
