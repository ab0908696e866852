//! Reads back the part of OpenDRIVE that roadgen writes (roads with `paramPoly3` plan views,
//! elevation, lane offsets, one lane section of constant-structure lanes), to measure what a file
//! holds against the network it came from. Not a general OpenDRIVE reader: other geometry kinds and
//! several lane sections are reported as unsupported.

use crate::borders::at;
use crate::geometry::ParamPoly3;
use crate::plan;
use crate::profile::Poly3;
use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};
use roadgen_ir::Point2;
use std::collections::BTreeMap;

#[derive(Clone, Debug, Default)]
pub struct ReadRoad {
    pub id: String,
    pub junction: String,
    pub length: f64,
    pub records: Vec<ParamPoly3>,
    pub elevation: Vec<Poly3>,
    pub lane_offset: Vec<Poly3>,
    /// Lane id → width records, for the one lane section.
    pub widths: BTreeMap<i32, Vec<Poly3>>,
    pub signals: Vec<ReadSignal>,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReadSignal {
    pub id: String,
    pub s: f64,
    pub t: f64,
    pub orientation: String,
    pub dynamic: bool,
    /// `validity` fromLane, toLane.
    pub lanes: Option<(i32, i32)>,
}

impl ReadRoad {
    pub fn pose(&self, s: f64) -> (Point2, f64) {
        plan::pose(&self.records, s)
    }

    pub fn z(&self, s: f64) -> f64 {
        at(&self.elevation, s)
    }

    /// t of the outer border of the outermost lane on one side (`right`: negative ids).
    pub fn border_t(&self, s: f64, right: bool) -> f64 {
        let total: f64 = self
            .widths
            .iter()
            .filter(|(id, _)| (**id < 0) == right)
            .map(|(_, w)| at(w, s))
            .sum();
        let base = at(&self.lane_offset, s);
        if right { base - total } else { base + total }
    }

    /// t of a lane's centre.
    pub fn lane_centre_t(&self, s: f64, lane: i32) -> f64 {
        let sign = if lane < 0 { -1.0 } else { 1.0 };
        let inner: f64 = (1..lane.abs())
            .map(|k| at(&self.widths[&(sign as i32 * k)], s))
            .sum();
        at(&self.lane_offset, s) + sign * (inner + at(&self.widths[&lane], s) / 2.0)
    }

    pub fn point(&self, s: f64, t: f64) -> Point2 {
        let (p, h) = self.pose(s);
        Point2::new(p.x - t * h.sin(), p.y + t * h.cos())
    }
}

fn attr(e: &BytesStart, name: &str) -> Result<String, String> {
    for a in e.attributes() {
        let a = a.map_err(|x| x.to_string())?;
        if a.key.0 == name {
            let v = a
                .normalized_value(XmlVersion::Implicit1_0)
                .map_err(|x| x.to_string())?;
            return Ok(v.into_owned());
        }
    }
    Err(format!("<{}> without {name}", e.name().0))
}

fn number(e: &BytesStart, name: &str) -> Result<f64, String> {
    let v = attr(e, name)?;
    v.parse()
        .map_err(|_| format!("{name}=\"{v}\" is not a number"))
}

fn poly(e: &BytesStart, s_name: &str) -> Result<Poly3, String> {
    Ok(Poly3 {
        s: number(e, s_name)?,
        a: number(e, "a")?,
        b: number(e, "b")?,
        c: number(e, "c")?,
        d: number(e, "d")?,
    })
}

/// The roads of an `.xodr` text.
pub fn roads(xml: &str) -> Result<Vec<ReadRoad>, String> {
    let mut reader = Reader::from_str(xml);
    let mut roads = Vec::new();
    let mut road: Option<ReadRoad> = None;
    let mut geometry: Option<(f64, f64, f64, f64, f64)> = None;
    let mut lane: Option<i32> = None;
    let mut sections = 0;
    loop {
        let ev = reader
            .read_event()
            .map_err(|e| format!("at byte {}: {e}", reader.buffer_position()))?;
        match ev {
            Event::Start(ref e) | Event::Empty(ref e) => {
                let empty = matches!(ev, Event::Empty(_));
                match e.name().0 {
                    "road" => {
                        sections = 0;
                        road = Some(ReadRoad {
                            id: attr(e, "id")?,
                            junction: attr(e, "junction")?,
                            length: number(e, "length")?,
                            ..ReadRoad::default()
                        });
                    }
                    "geometry" => {
                        geometry = Some((
                            number(e, "s")?,
                            number(e, "x")?,
                            number(e, "y")?,
                            number(e, "hdg")?,
                            number(e, "length")?,
                        ))
                    }
                    "paramPoly3" => {
                        let (s, x, y, hdg, length) =
                            geometry.ok_or("paramPoly3 outside geometry")?;
                        if attr(e, "pRange")? != "normalized" {
                            return Err("only pRange=normalized is read".into());
                        }
                        let c = |n: &str| number(e, n);
                        let r = road.as_mut().ok_or("geometry outside road")?;
                        r.records.push(ParamPoly3 {
                            s,
                            x,
                            y,
                            hdg,
                            length,
                            u: [c("aU")?, c("bU")?, c("cU")?, c("dU")?],
                            v: [c("aV")?, c("bV")?, c("cV")?, c("dV")?],
                        });
                    }
                    "line" | "arc" | "spiral" | "poly3" => {
                        return Err("only paramPoly3 geometry is read".into());
                    }
                    "elevation" => {
                        if let Some(r) = road.as_mut() {
                            r.elevation.push(poly(e, "s")?);
                        }
                    }
                    "laneOffset" => {
                        if let Some(r) = road.as_mut() {
                            r.lane_offset.push(poly(e, "s")?);
                        }
                    }
                    "laneSection" => {
                        sections += 1;
                        if sections > 1 {
                            return Err("only one lane section per road is read".into());
                        }
                    }
                    "lane" if road.is_some() => {
                        let id: i32 = attr(e, "id")?
                            .parse()
                            .map_err(|_| "lane id is not an integer")?;
                        lane = (id != 0 && !empty).then_some(id);
                    }
                    "signal" => {
                        let r = road.as_mut().ok_or("signal outside road")?;
                        r.signals.push(ReadSignal {
                            id: attr(e, "id")?,
                            s: number(e, "s")?,
                            t: number(e, "t")?,
                            orientation: attr(e, "orientation")?,
                            dynamic: attr(e, "dynamic")? == "yes",
                            lanes: None,
                        });
                    }
                    "validity" => {
                        let lane = |n: &str| -> Result<i32, String> {
                            attr(e, n)?
                                .parse()
                                .map_err(|_| format!("{n} is not an integer"))
                        };
                        let sig = road
                            .as_mut()
                            .and_then(|r| r.signals.last_mut())
                            .ok_or("validity outside signal")?;
                        sig.lanes = Some((lane("fromLane")?, lane("toLane")?));
                    }
                    "width" => {
                        if let (Some(r), Some(id)) = (road.as_mut(), lane) {
                            r.widths.entry(id).or_default().push(poly(e, "sOffset")?);
                        }
                    }
                    _ => {}
                }
            }
            Event::End(ref e) => match e.name().0 {
                "road" => roads.extend(road.take()),
                "lane" => lane = None,
                "geometry" => geometry = None,
                _ => {}
            },
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(roads)
}
