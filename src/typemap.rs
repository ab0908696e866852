//! The typemap: per road class defaults (lanes, widths, speeds, design parameters), zone speed codes,
//! and the attribute mapping for shapefile/GeoJSON input. A built-in TOML file, optionally merged with
//! the user's own.

use roadgen_ir::{AttributeMapping, Mode, Modes};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

const BUILT_IN: &str = include_str!("typemap.toml");

/// What a class means, resolved (no missing fields).
#[derive(Clone, Debug, PartialEq)]
pub struct ClassSpec {
    pub drivable: bool,
    pub priority: i32,
    pub lanes: u8,
    pub oneway: bool,
    pub lane_width: f64,
    pub speed: f64,
    pub design_speed: f64,
    pub side_friction: f64,
    pub superelevation: f64,
    /// Longitudinal design limits (fractions, metres); `None`: from the design-speed table of the
    /// elevation stage (JTG B01-2014) at the class's road speed.
    pub max_grade: Option<f64>,
    pub min_crest_radius: Option<f64>,
    pub min_sag_radius: Option<f64>,
    /// Who may use the class's roads where no access tag says otherwise.
    pub allow: Modes,
    /// Whether its roads have sidewalks on both sides where no `sidewalk` tag says (with
    /// `--sidewalks`, on roads of 50 km/h or less), and how wide a sidewalk is (metres).
    pub sidewalks: bool,
    pub sidewalk_width: f64,
    /// With `--sidewalks`, the width of the verges pedestrians walk on along its roads that have
    /// no sidewalk (metres; 0: they share the carriageway, as on service roads).
    pub verge_width: f64,
    /// Whether its roads get painted cycle lanes where no `cycleway` tag says (with
    /// `--cycleways guess`, on roads of more than 20 and up to 80 km/h that bicycles may use).
    pub cycle_lanes: bool,
}

#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct PartialClass {
    drivable: Option<bool>,
    priority: Option<i32>,
    lanes: Option<u8>,
    oneway: Option<bool>,
    lane_width: Option<f64>,
    speed: Option<f64>,
    design_speed: Option<f64>,
    side_friction: Option<f64>,
    superelevation: Option<f64>,
    max_grade: Option<f64>,
    min_crest_radius: Option<f64>,
    min_sag_radius: Option<f64>,
    allow: Option<Vec<String>>,
    sidewalks: Option<bool>,
    sidewalk_width: Option<f64>,
    verge_width: Option<f64>,
    cycle_lanes: Option<bool>,
}

impl PartialClass {
    /// Fields of `self` where set, else those of `base`.
    fn over(&self, base: &PartialClass) -> PartialClass {
        PartialClass {
            drivable: self.drivable.or(base.drivable),
            priority: self.priority.or(base.priority),
            lanes: self.lanes.or(base.lanes),
            oneway: self.oneway.or(base.oneway),
            lane_width: self.lane_width.or(base.lane_width),
            speed: self.speed.or(base.speed),
            design_speed: self.design_speed.or(base.design_speed),
            side_friction: self.side_friction.or(base.side_friction),
            superelevation: self.superelevation.or(base.superelevation),
            max_grade: self.max_grade.or(base.max_grade),
            min_crest_radius: self.min_crest_radius.or(base.min_crest_radius),
            min_sag_radius: self.min_sag_radius.or(base.min_sag_radius),
            allow: self.allow.clone().or_else(|| base.allow.clone()),
            sidewalks: self.sidewalks.or(base.sidewalks),
            sidewalk_width: self.sidewalk_width.or(base.sidewalk_width),
            verge_width: self.verge_width.or(base.verge_width),
            cycle_lanes: self.cycle_lanes.or(base.cycle_lanes),
        }
    }

    fn resolve(&self, class: &str) -> Result<ClassSpec, String> {
        let missing =
            |f: &str| format!("class '{class}': '{f}' is not set and [defaults] has none");
        let spec = ClassSpec {
            drivable: self.drivable.ok_or_else(|| missing("drivable"))?,
            priority: self.priority.ok_or_else(|| missing("priority"))?,
            lanes: self.lanes.ok_or_else(|| missing("lanes"))?,
            oneway: self.oneway.ok_or_else(|| missing("oneway"))?,
            lane_width: self.lane_width.ok_or_else(|| missing("lane_width"))?,
            speed: self.speed.ok_or_else(|| missing("speed"))?,
            design_speed: self.design_speed.ok_or_else(|| missing("design_speed"))?,
            side_friction: self.side_friction.ok_or_else(|| missing("side_friction"))?,
            superelevation: self
                .superelevation
                .ok_or_else(|| missing("superelevation"))?,
            max_grade: self.max_grade,
            min_crest_radius: self.min_crest_radius,
            min_sag_radius: self.min_sag_radius,
            sidewalks: self.sidewalks.ok_or_else(|| missing("sidewalks"))?,
            sidewalk_width: self
                .sidewalk_width
                .ok_or_else(|| missing("sidewalk_width"))?,
            verge_width: self.verge_width.ok_or_else(|| missing("verge_width"))?,
            cycle_lanes: self.cycle_lanes.ok_or_else(|| missing("cycle_lanes"))?,
            allow: match &self.allow {
                None => Modes::ALL,
                Some(names) => names
                    .iter()
                    .map(|n| {
                        Mode::from_name(n).ok_or_else(|| {
                            let known: Vec<_> = Mode::ALL.iter().map(|m| m.name()).collect();
                            format!(
                                "class '{class}': 'allow' names '{n}', not one of {}",
                                known.join(", ")
                            )
                        })
                    })
                    .collect::<Result<Modes, String>>()?,
            },
        };
        let optional = [
            ("max_grade", spec.max_grade),
            ("min_crest_radius", spec.min_crest_radius),
            ("min_sag_radius", spec.min_sag_radius),
        ];
        if let Some((f, Some(v))) = optional
            .iter()
            .find(|(_, v)| v.is_some_and(|v| !(v.is_finite() && v > 0.0)))
        {
            return Err(format!(
                "class '{class}': '{f}' must be a positive number, not {v}"
            ));
        }
        let positive = [
            ("lane_width", spec.lane_width),
            ("speed", spec.speed),
            ("design_speed", spec.design_speed),
            ("side_friction", spec.side_friction),
            ("sidewalk_width", spec.sidewalk_width),
        ];
        if let Some((f, v)) = positive.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
            return Err(format!(
                "class '{class}': '{f}' must be a positive number, not {v}"
            ));
        }
        if !(spec.verge_width.is_finite() && spec.verge_width >= 0.0) {
            return Err(format!(
                "class '{class}': 'verge_width' must be 0 or more, not {}",
                spec.verge_width
            ));
        }
        if spec.lanes == 0 {
            return Err(format!("class '{class}': 'lanes' must be at least 1"));
        }
        if !(0.0..0.5).contains(&spec.superelevation) {
            return Err(format!(
                "class '{class}': 'superelevation' is a fraction in [0, 0.5)"
            ));
        }
        Ok(spec)
    }
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    #[serde(default)]
    replace: bool,
    #[serde(default)]
    defaults: PartialClass,
    #[serde(default)]
    classes: BTreeMap<String, PartialClass>,
    #[serde(default)]
    maxspeed: BTreeMap<String, f64>,
    attributes: Option<AttributeMapping>,
}

#[derive(Clone, Debug)]
pub struct Typemap {
    pub classes: BTreeMap<String, ClassSpec>,
    /// Zone codes (`FR:urban`, `none`) to km/h.
    pub maxspeed: BTreeMap<String, f64>,
    pub attributes: AttributeMapping,
}

#[derive(Debug, thiserror::Error)]
#[error("{file}: {message}")]
pub struct TypemapError {
    pub file: String,
    pub message: String,
}

/// The largest typemap file read (the built-in one is 6 kB).
const MAX_TYPEMAP_BYTES: u64 = 1 << 20;

impl Typemap {
    /// The built-in typemap.
    pub fn built_in() -> Typemap {
        Self::merge(parse("<built-in typemap>", BUILT_IN).expect("valid"), None).expect("valid")
    }

    /// The built-in typemap with a user file merged over it.
    pub fn load(path: &Path) -> Result<Typemap, TypemapError> {
        use std::io::Read;
        let name = path.display().to_string();
        let fail = |message: String| TypemapError {
            file: name.clone(),
            message,
        };
        // A typemap is a page of settings: read no more than a bound, whatever the file is.
        let mut text = String::new();
        std::fs::File::open(path)
            .and_then(|f| f.take(MAX_TYPEMAP_BYTES + 1).read_to_string(&mut text))
            .map_err(|e| fail(format!("cannot read: {e}")))?;
        if text.len() as u64 > MAX_TYPEMAP_BYTES {
            return Err(fail(format!(
                "larger than {MAX_TYPEMAP_BYTES} bytes: not a typemap"
            )));
        }
        Self::from_user_str(&name, &text)
    }

    pub fn from_user_str(name: &str, text: &str) -> Result<Typemap, TypemapError> {
        let user = parse(name, text)?;
        let base = parse("<built-in typemap>", BUILT_IN).expect("valid");
        Self::merge(base, Some(user)).map_err(|message| TypemapError {
            file: name.into(),
            message,
        })
    }

    fn merge(base: File, user: Option<File>) -> Result<Typemap, String> {
        let user = user.unwrap_or_default();
        let defaults = user.defaults.over(&base.defaults);
        let mut classes = BTreeMap::new();
        let base_classes = if user.replace {
            BTreeMap::new()
        } else {
            base.classes
        };
        for (name, c) in &base_classes {
            let merged = user
                .classes
                .get(name)
                .map_or_else(|| c.clone(), |u| u.over(c));
            classes.insert(name.clone(), merged.over(&defaults).resolve(name)?);
        }
        for (name, c) in &user.classes {
            if !classes.contains_key(name) {
                classes.insert(name.clone(), c.over(&defaults).resolve(name)?);
            }
        }
        let mut maxspeed = base.maxspeed;
        maxspeed.extend(user.maxspeed);
        if let Some((code, v)) = maxspeed.iter().find(|(_, v)| !(v.is_finite() && **v > 0.0)) {
            return Err(format!(
                "maxspeed '{code}' must be a positive number of km/h, not {v}"
            ));
        }
        let attributes = user.attributes.or(base.attributes).unwrap_or_default();
        Ok(Typemap {
            classes,
            maxspeed,
            attributes,
        })
    }

    pub fn class(&self, name: &str) -> Option<&ClassSpec> {
        self.classes.get(name)
    }
}

fn parse(name: &str, text: &str) -> Result<File, TypemapError> {
    toml::from_str(text).map_err(|e| TypemapError {
        file: name.into(),
        message: e.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn built_in_has_the_usual_classes() {
        let t = Typemap::built_in();
        assert!(t.class("motorway").unwrap().oneway);
        assert!(t.class("residential").unwrap().drivable);
        assert!(!t.class("footway").unwrap().drivable);
        assert_eq!(t.class("unclassified").unwrap().lane_width, 3.0);
        assert_eq!(t.maxspeed["FR:urban"], 50.0);
    }

    #[test]
    fn user_file_merges_per_field() {
        let t = Typemap::from_user_str(
            "user.toml",
            "[classes.residential]\nlane_width = 2.5\n[classes.track]\ndrivable = true\n[classes.farm]\nspeed = 30.0\n[maxspeed]\n\"XX:urban\" = 40.0\n",
        )
        .unwrap();
        let r = t.class("residential").unwrap();
        assert_eq!((r.lane_width, r.speed), (2.5, 50.0));
        assert!(t.class("track").unwrap().drivable);
        assert_eq!(t.class("farm").unwrap().lanes, 1);
        assert_eq!(t.maxspeed["XX:urban"], 40.0);
        assert_eq!(t.maxspeed["FR:urban"], 50.0);
    }

    #[test]
    fn attribute_mapping_comes_from_the_typemap() {
        let t = Typemap::from_user_str(
            "u.toml",
            "[attributes]\nclass = [\"ROAD_TYPE\"]\nlanes = [\"NUM_LANES\"]\n",
        )
        .unwrap();
        let tags = t.attributes.to_tags(&[
            ("ROAD_TYPE".into(), "primary".into()),
            ("NUM_LANES".into(), "4".into()),
        ]);
        assert_eq!(
            (tags["highway"].as_str(), tags["lanes"].as_str()),
            ("primary", "4")
        );
        // Fields the file leaves out take their defaults.
        assert_eq!(t.attributes.oneway, AttributeMapping::default().oneway);
        assert!(Typemap::from_user_str("u.toml", "[attributes]\nlanez = [\"x\"]\n").is_err());
    }

    #[test]
    fn replace_starts_from_no_classes() {
        let t = Typemap::from_user_str("u.toml", "replace = true\n[classes.primary]\n").unwrap();
        assert_eq!(t.classes.keys().collect::<Vec<_>>(), vec!["primary"]);
    }

    #[test]
    fn bad_user_files_name_the_file_and_problem() {
        let e =
            Typemap::from_user_str("u.toml", "[classes.primary]\nlanes = \"two\"\n").unwrap_err();
        assert!(
            e.to_string().starts_with("u.toml:") && e.to_string().contains("lanes"),
            "{e}"
        );
        let e =
            Typemap::from_user_str("u.toml", "[classes.primary]\nlane_widht = 3.0\n").unwrap_err();
        assert!(e.to_string().contains("lane_widht"), "{e}");
        let e = Typemap::from_user_str("u.toml", "[classes.primary]\nspeed = -5.0\n").unwrap_err();
        assert!(e.to_string().contains("speed"), "{e}");
    }
}
