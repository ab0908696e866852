//! The road polygons the terrain is cut by: ground-level Links and Intersections (the road area the
//! terrain gives way to), and the outlines of bridges and other elevated roads (the terrain under
//! them is kept below the deck). Tunnels are not here: the terrain runs over them.

use crate::geometry::nearest::PolylineIndex;
use crate::geometry::polygon;
use roadgen_ir::{Network, Point2, Surface};
use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{AABB, RTree};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    Ground,
    Bridge,
}

pub struct Area {
    pub ring: Vec<Point2>,
    pub surface: Surface,
    pub level: Level,
    /// The part of a ground surface behind its kerb (its faces are raised after triangulation).
    pub raised: bool,
    height: Height,
}

#[derive(Clone, Copy)]
enum Height {
    /// Index into the network's roads: its profile across its Seg_Axis.
    Road(usize),
    Flat(f64),
}

pub struct Areas {
    pub list: Vec<Area>,
    tree: RTree<GeomWithData<Rectangle<[f64; 2]>, usize>>,
    axes: Vec<Option<PolylineIndex>>,
    /// Per road: (cut_start, cut_end) and its profile, for heights.
    roads: Vec<(f64, f64, Option<roadgen_ir::Profile>)>,
}

impl Areas {
    pub fn of(net: &Network) -> Self {
        let mut list = Vec::new();
        let mut axes: Vec<Option<PolylineIndex>> = Vec::with_capacity(net.roads.len());
        for r in &net.roads {
            let level = if r.attrs.tunnel {
                None
            } else if r.attrs.is_elevated() {
                Some(Level::Bridge)
            } else {
                Some(Level::Ground)
            };
            axes.push(level.map(|_| PolylineIndex::new(&r.seg_axis)));
            let Some(level) = level else { continue };
            for link in [r.left_link, r.right_link] {
                list.push(Area {
                    ring: net.links[link].polygon.clone(),
                    surface: Surface::Link(link),
                    level,
                    raised: false,
                    height: Height::Road(r.id.index()),
                });
            }
        }
        for i in &net.intersections {
            let roads = i
                .links
                .iter()
                .map(|(l, _)| &net.roads[net.links[*l].road.index()]);
            let (mut ground, mut bridge) = (false, false);
            for r in roads {
                ground |= !r.attrs.tunnel && !r.attrs.is_elevated();
                bridge |= r.attrs.is_elevated();
            }
            let level = match (ground, bridge) {
                (true, _) => Level::Ground,
                (false, true) => Level::Bridge,
                // Every leg in a tunnel: an Intersection under the mountain.
                (false, false) => continue,
            };
            list.push(Area {
                ring: i.polygon.clone(),
                surface: Surface::Intersection(i.id),
                level,
                raised: false,
                height: Height::Flat(i.height.unwrap_or(0.0)),
            });
        }
        // The raised parts of ground surfaces first, so their faces are theirs (a face inside two
        // areas goes to the first), at their surface's height (the kerbs lift them later).
        let mut raised: Vec<Area> = Vec::new();
        for a in list.iter().filter(|a| a.level == Level::Ground) {
            let rings = match a.surface {
                Surface::Link(l) => &net.links[l].raised,
                Surface::Intersection(i) => &net.intersections[i].raised,
                Surface::Terrain => continue,
            };
            raised.extend(rings.iter().map(|ring| Area {
                ring: ring.clone(),
                surface: a.surface,
                level: Level::Ground,
                raised: true,
                height: a.height,
            }));
        }
        raised.append(&mut list);
        let list = raised;
        let boxes = list
            .iter()
            .enumerate()
            .map(|(k, a)| {
                let e = crate::geometry::overlay::envelope(&a.ring);
                GeomWithData::new(Rectangle::from_aabb(e), k)
            })
            .collect();
        Self {
            list,
            tree: RTree::bulk_load(boxes),
            axes,
            roads: net
                .roads
                .iter()
                .map(|r| (r.cut_start, r.cut_end, r.profile.clone()))
                .collect(),
        }
    }

    /// The surface height of area `k` at `p` (which lies in or on it).
    pub fn height(&self, k: usize, p: Point2) -> f64 {
        match self.list[k].height {
            Height::Flat(h) => h,
            Height::Road(r) => {
                let (start, end, profile) = &self.roads[r];
                let axis = self.axes[r].as_ref().expect("indexed with its area");
                let (u, _) = axis.project(p);
                profile
                    .as_ref()
                    .map_or(0.0, |pr| pr.height_at((start + u).clamp(*start, *end)))
            }
        }
    }

    /// The first area on `level` that holds `p` inside or within `tolerance` of its outline.
    pub fn at(&self, p: Point2, level: Level, tolerance: f64) -> Option<usize> {
        let query = AABB::from_corners(
            [p.x - tolerance, p.y - tolerance],
            [p.x + tolerance, p.y + tolerance],
        );
        let mut found: Option<usize> = None;
        for c in self.tree.locate_in_envelope_intersecting(query) {
            let k = c.data;
            if self.list[k].level != level || found.is_some_and(|f| f <= k) {
                continue;
            }
            let ring = &self.list[k].ring;
            if polygon::contains(ring, p) || polygon::distance_to_boundary(ring, p) <= tolerance {
                found = Some(k);
            }
        }
        found
    }
}
