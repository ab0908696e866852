//! A picture of the semantic network, like the paper's Fig. 12: Intersections filled, Links
//! outlined, Seg_Axes, L_Lanes and I_Lanes drawn, north up. PNG, drawn with tiny-skia.

use roadgen_ir::{BBox, Network, Point2};
use tiny_skia::{
    Color, FillRule, LineCap, LineJoin, Paint, PathBuilder, Pixmap, Stroke, Transform,
};

/// What to draw and how big.
#[derive(Clone, Copy, Debug)]
pub struct View {
    /// Local coordinates to show; `None`: the whole network.
    pub bbox: Option<BBox>,
    /// Width or height of the picture, whichever is larger, in pixels.
    pub size: u32,
}

impl Default for View {
    fn default() -> Self {
        Self {
            bbox: None,
            size: 2048,
        }
    }
}

struct Canvas {
    pixmap: Pixmap,
    bbox: BBox,
    scale: f64,
}

impl Canvas {
    fn px(&self, p: Point2) -> (f32, f32) {
        (
            ((p.x - self.bbox.min_x) * self.scale) as f32,
            ((self.bbox.max_y - p.y) * self.scale) as f32,
        )
    }

    fn path(&self, points: &[Point2], close: bool) -> Option<tiny_skia::Path> {
        let mut pb = PathBuilder::new();
        let (x, y) = self.px(*points.first()?);
        pb.move_to(x, y);
        for p in &points[1..] {
            let (x, y) = self.px(*p);
            pb.line_to(x, y);
        }
        if close {
            pb.close();
        }
        pb.finish()
    }

    fn fill(&mut self, ring: &[Point2], rgba: [u8; 4]) {
        if let Some(path) = self.path(ring, true) {
            let mut paint = Paint::default();
            paint.set_color_rgba8(rgba[0], rgba[1], rgba[2], rgba[3]);
            paint.anti_alias = true;
            self.pixmap.fill_path(
                &path,
                &paint,
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }

    /// A line `metres` wide on the ground, but never thinner than `min_px`.
    fn line(&mut self, points: &[Point2], close: bool, rgba: [u8; 4], metres: f64, min_px: f32) {
        if let Some(path) = self.path(points, close) {
            let mut paint = Paint::default();
            paint.set_color_rgba8(rgba[0], rgba[1], rgba[2], rgba[3]);
            paint.anti_alias = true;
            let stroke = Stroke {
                width: ((metres * self.scale) as f32).max(min_px),
                line_cap: LineCap::Round,
                line_join: LineJoin::Round,
                ..Stroke::default()
            };
            self.pixmap
                .stroke_path(&path, &paint, &stroke, Transform::identity(), None);
        }
    }
}

const BACKGROUND: [u8; 4] = [38, 40, 44, 255];
const LINK: [u8; 4] = [120, 124, 130, 255];
const LINK_EDGE: [u8; 4] = [200, 204, 210, 255];
const INTERSECTION: [u8; 4] = [142, 68, 173, 230];
const AXIS: [u8; 4] = [241, 196, 15, 255];
const LANE: [u8; 4] = [52, 152, 219, 255];
const ILANE: [u8; 4] = [255, 255, 255, 220];
/// Sidewalks: a light paving band over the Link.
const SIDEWALK: [u8; 4] = [190, 180, 160, 255];

/// The picture as PNG bytes.
pub fn render_png(net: &Network, view: View) -> Result<Vec<u8>, String> {
    let mut bbox = view.bbox.unwrap_or_else(|| {
        net.links
            .iter()
            .flat_map(|l| l.polygon.iter().copied())
            .chain(
                net.intersections
                    .iter()
                    .flat_map(|i| i.polygon.iter().copied()),
            )
            .collect()
    });
    if bbox.is_empty() {
        bbox = BBox {
            min_x: 0.0,
            min_y: 0.0,
            max_x: 1.0,
            max_y: 1.0,
        };
    }
    let margin = 0.02
        * (bbox.max_x - bbox.min_x)
            .max(bbox.max_y - bbox.min_y)
            .max(1.0);
    let bbox = BBox {
        min_x: bbox.min_x - margin,
        min_y: bbox.min_y - margin,
        max_x: bbox.max_x + margin,
        max_y: bbox.max_y + margin,
    };
    let (w, h) = (bbox.max_x - bbox.min_x, bbox.max_y - bbox.min_y);
    let scale = f64::from(view.size.clamp(16, 16384)) / w.max(h);
    let (pw, ph) = (
        ((w * scale).ceil() as u32).max(1),
        ((h * scale).ceil() as u32).max(1),
    );
    let pixmap = Pixmap::new(pw, ph).ok_or_else(|| format!("cannot make a {pw} x {ph} picture"))?;
    let mut c = Canvas {
        pixmap,
        bbox,
        scale,
    };
    c.pixmap.fill(Color::from_rgba8(
        BACKGROUND[0],
        BACKGROUND[1],
        BACKGROUND[2],
        BACKGROUND[3],
    ));
    for l in &net.links {
        c.fill(&l.polygon, LINK);
    }
    for l in &net.links {
        c.line(&l.boundary, false, LINK_EDGE, 0.15, 0.6);
    }
    for i in &net.intersections {
        c.fill(&i.polygon, INTERSECTION);
    }
    for l in net.lanes.iter().filter(|l| l.kind.is_walkway()) {
        c.line(&l.centre, false, SIDEWALK, l.width, 1.0);
    }
    for r in &net.roads {
        c.line(&r.seg_axis, false, AXIS, 0.2, 0.6);
    }
    for l in net
        .lanes
        .iter()
        .filter(|l| l.kind == roadgen_ir::LaneKind::Traffic)
    {
        c.line(&l.centre, false, LANE, 0.15, 0.5);
    }
    for il in &net.ilanes {
        c.line(&il.centre, false, ILANE, 0.12, 0.5);
    }
    c.pixmap.encode_png().map_err(|e| e.to_string())
}

/// Longitudinal profiles like the paper's Fig. 5, one panel per road, stacked: the ground under
/// the road (the DEM draped, grey) and the road's profile (orange), each panel scaled to its own
/// range; bridge and tunnel stretches show as the orange line leaving the grey one.
pub fn render_profiles_png(
    profiles: &[&roadgen_ir::Profile],
    width: u32,
) -> Result<Vec<u8>, String> {
    let panel_h = (width / 4).max(60);
    let height = panel_h * profiles.len().max(1) as u32;
    let mut pixmap = Pixmap::new(width, height).ok_or("picture too large")?;
    pixmap.fill(Color::from_rgba8(250, 250, 250, 255));
    for (i, p) in profiles.iter().enumerate() {
        let top = (i as u32 * panel_h) as f32;
        let n = p.heights.len();
        let lo = p
            .heights
            .iter()
            .chain(&p.ground_heights)
            .copied()
            .fold(f64::INFINITY, f64::min);
        let hi = p
            .heights
            .iter()
            .chain(&p.ground_heights)
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let span = (hi - lo).max(1.0);
        let margin = 8.0f32;
        let (w, h) = (width as f32 - 2.0 * margin, panel_h as f32 - 2.0 * margin);
        let xy = |k: usize, v: f64| {
            (
                margin + w * k as f32 / (n.max(2) - 1) as f32,
                top + margin + h * (1.0 - ((v - lo) / span) as f32),
            )
        };
        for (values, rgba, px) in [
            (&p.ground_heights, [150u8, 150, 150, 255], 1.5f32),
            (&p.heights, [230, 120, 20, 255], 2.5),
        ] {
            let mut pb = PathBuilder::new();
            for (k, v) in values.iter().enumerate() {
                let (x, y) = xy(k, *v);
                if k == 0 {
                    pb.move_to(x, y);
                } else {
                    pb.line_to(x, y);
                }
            }
            if let Some(path) = pb.finish() {
                let mut paint = Paint::default();
                paint.set_color_rgba8(rgba[0], rgba[1], rgba[2], rgba[3]);
                paint.anti_alias = true;
                let stroke = Stroke {
                    width: px,
                    line_cap: LineCap::Round,
                    line_join: LineJoin::Round,
                    ..Stroke::default()
                };
                pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
            }
        }
        // A thin separator between panels.
        if let Some(rect) = tiny_skia::Rect::from_xywh(0.0, top, width as f32, 1.0) {
            let mut paint = Paint::default();
            paint.set_color_rgba8(200, 200, 200, 255);
            pixmap.fill_rect(rect, &paint, Transform::identity(), None);
        }
    }
    pixmap.encode_png().map_err(|e| e.to_string())
}
