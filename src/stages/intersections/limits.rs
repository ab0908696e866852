//! How far an Intersection reaches along its legs.

/// The paper's L_dis: the size an Intersection may reach from its junction (metres).
pub const MAX_CUT: f64 = 30.0;
/// Where two boundaries only part farther out than `MAX_CUT` (very acute forks), the legs are cut
/// where they part, up to this far: the gore between them belongs to the Intersection. Beyond it
/// the two are roads side by side, and `clearance` cuts one back where they still overlap. (At
/// 80 m, a parking aisle drawn twice between two junctions 50 m apart was one Intersection over
/// its whole length, and the 95th percentile of whole Andorra's Intersection areas was 281 m²
/// against 255 m² at 50 m; at 40 m, a service road forking off at 3° overlapped the other road's
/// Link by 24 m², which no cut can take back without losing the road's axis.)
pub const GORE_MAX: f64 = 50.0;
/// Between two roads of at least `FAST_SPEED` km/h (a slip road joining a trunk road or a
/// motorway), the legs may be cut where they part up to this far: such a merge's taper is over a
/// hundred metres long (at 70 mph, the slip road of the A1 at Rutland's node 4034531594 runs
/// within its carriageway's width for 124 m), and a shorter cut leaves the two Links overlapping
/// where no cut of either can part them (the slip road's axis lies under the carriageway).
pub const FAST_GORE_MAX: f64 = 150.0;
pub const FAST_SPEED: f64 = 80.0;
/// Every leg is cut at least this far from its node, so an Intersection always has an area.
pub const MIN_CUT: f64 = 1.0;
/// A leg with a crossing mapped on or beside it is cut at least this far out, so the crossing
/// (just inside the Intersection's mouth) fits inside it with room to spare.
pub const CROSSING_ROOM: f64 = crate::stages::walking::CROSSING_WIDTH + 1.0;
