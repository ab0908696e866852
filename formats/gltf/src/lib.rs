//! glTF 2.0 binary (`.glb`) writer for roadgen: the terrain with the roads cut into it (from the
//! network's ground mesh, textured), bridge decks and tunnel portals, and road markings.

mod markings;
pub mod mesh;
mod structures;
mod write;

pub use write::write_glb;

use roadgen_ir::Point2;

fn unit(a: Point2) -> Point2 {
    let n = a.x.hypot(a.y);
    if n > 0.0 {
        Point2::new(a.x / n, a.y / n)
    } else {
        Point2::new(0.0, 0.0)
    }
}

fn lerp(a: Point2, b: Point2, t: f64) -> Point2 {
    Point2::new(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y))
}
