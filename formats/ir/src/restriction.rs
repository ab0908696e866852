//! Turn restrictions as the generation applies them ([`TurnRestriction`], in the input's way and
//! node ids, on the [`crate::RoadGraph`]), from OSM's `type=restriction` relations as the
//! readers find them ([`crate::SourceRelation`]).

use crate::Modes;
use serde::Serialize;

/// Whether a restriction forbids its movement (`no_*`) or forbids every other movement from its
/// `from` way (`only_*`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RestrictionKind {
    No,
    Only,
}

/// Where a restriction's movement passes: one node, or one or more ways (a restriction across a
/// dual carriageway's two junctions).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub enum Via {
    Node(i64),
    Ways(Vec<i64>),
}

/// A turn restriction, in the input's ids: from way `from`, through `via`, onto way `to`, for
/// the road users `modes` (everyone but those `except=*` names, or the class of a
/// `restriction:<class>` tag). The `ilanes` stage gives the users it binds no I_Lane for a
/// movement it forbids, so no writer has one for them.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct TurnRestriction {
    /// The relation's id.
    pub id: i64,
    pub kind: RestrictionKind,
    pub modes: Modes,
    pub from: i64,
    pub via: Via,
    pub to: i64,
}
