//! The muscle set as data: parsing and validating the versioned JSON file
//! (`data/muscles.json`, format "homunculus-muscles" version 1; see `data/generate_muscles.py`).
//! A malformed file is rejected with the muscle and the field named.

use serde_json::Value;

use crate::dynamics::Model;
use crate::error::SimError;
use crate::spatial::Vec3;

/// The default muscle set shipped with the crate.
pub const DEFAULT_MUSCLES_JSON: &str = include_str!("../../data/muscles.json");
/// The file format this crate reads.
pub const FORMAT: &str = "homunculus-muscles";
/// The newest format version this crate reads.
pub const VERSION: u64 = 1;
/// Consecutive path points on one body closer than this (m) coincide: the segment between them
/// has no direction, so its moment arms are undefined.
const COINCIDENT_M: f64 = 1e-6;
/// Path points farther than this (m) from their body's origin (the world origin for the
/// torso) are refused: the body is about 1.8 m tall, and a point 1e243 m away makes the rest
/// length infinite.
pub const MAX_POINT_M: f64 = 10.0;
/// Rest lengths (given, or the path's length at the natural pose) below this (m) are refused:
/// a muscle of no length has no strain (a path through a joint centre is 0 long).
pub const MIN_REST_LENGTH: f64 = 1e-3;
/// A muscle whose path at the natural pose is more than this many rest lengths is refused:
/// its passive element, exp(kc·strain) (thesis eq. 3.6), is then beyond any muscle's range
/// (e^63 at 10) and past f64 at about 100, where every step diverges.
pub const MAX_NATURAL_STRETCH: f64 = 10.0;
/// The muscle groups, in the order of `muscle_groups()` (docs/api.md).
pub const GROUPS: [&str; 5] = ["neck", "left_arm", "right_arm", "left_leg", "right_leg"];

/// The index of muscle group `group` in GROUPS, or an error naming it.
pub fn group_index(group: &str) -> Result<usize, SimError> {
    GROUPS.iter().position(|g| *g == group).ok_or_else(|| SimError::invalid("muscle group", format!("'{group}'"), &format!("one of {GROUPS:?}")))
}

/// One attachment or via point: a body (None = the fixed torso, world coordinates) and a point
/// in its frame (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathPoint {
    /// Body index, or None for the fixed torso.
    pub body: Option<usize>,
    /// Point in the body frame (m).
    pub point: Vec3,
}

/// One muscle as described by the file.
#[derive(Clone, Debug, PartialEq)]
pub struct MuscleDef {
    /// Anatomical name, unique, with the side prefix (e.g. "left_biceps_long_head").
    pub name: String,
    /// Index into `GROUPS`.
    pub group: usize,
    /// Layer of a neck muscle ("deep", "intermediate", "superficial"), empty otherwise.
    pub layer: String,
    /// Strength weight: physiological cross-sectional area (cm²).
    pub strength: f64,
    /// Origin, via points and insertion, in order (≥ 2).
    pub path: Vec<PathPoint>,
    /// Rest length l0 (m), if the file gives one; otherwise the length at the natural pose.
    pub rest_length: Option<f64>,
}

fn bad(index: usize, name: &str, field: &str, problem: String) -> SimError {
    SimError { message: format!("muscle file: muscle {index} '{name}': {field} {problem}") }
}

/// Muscle `index`'s rest length: the one given, or `natural`, its path's length at the natural
/// pose (m); refused naming the muscle when it is under MIN_REST_LENGTH or the natural path is
/// more than MAX_NATURAL_STRETCH of them.
pub fn rest_length(index: usize, def: &MuscleDef, natural: f64) -> Result<f64, SimError> {
    let l0 = def.rest_length.unwrap_or(natural);
    let what = if def.rest_length.is_some() { "rest_length" } else { "path" };
    if !(l0 >= MIN_REST_LENGTH) {
        let problem = match def.rest_length {
            Some(l0) => format!("must be at least {MIN_REST_LENGTH} m, got {l0}"),
            None => format!("is {natural} m long at the natural pose, under {MIN_REST_LENGTH} m: give a rest_length"),
        };
        return Err(bad(index, &def.name, what, problem));
    }
    if !(natural <= MAX_NATURAL_STRETCH * l0) {
        return Err(bad(index, &def.name, what, format!("stretches the muscle to {:.3e} rest lengths at the natural pose (path {natural} m, rest length {l0} m); at most {MAX_NATURAL_STRETCH}", natural / l0)));
    }
    Ok(l0)
}

fn number(v: &Value, index: usize, name: &str, field: &str) -> Result<f64, SimError> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        _ => Err(bad(index, name, field, format!("must be a finite number, got {v}"))),
    }
}

/// Parses and validates a muscle file against `model` (body names must exist).
pub fn parse(text: &str, model: &Model) -> Result<Vec<MuscleDef>, SimError> {
    let doc: Value = serde_json::from_str(text).map_err(|e| SimError { message: format!("muscle file: not valid JSON ({e})") })?;
    match doc.get("format").and_then(Value::as_str) {
        Some(FORMAT) => {}
        other => return Err(SimError { message: format!("muscle file: format must be \"{FORMAT}\", got {other:?}") }),
    }
    match doc.get("version").and_then(Value::as_u64) {
        Some(v) if (1..=VERSION).contains(&v) => {}
        _ => return Err(SimError { message: format!("muscle file: version must be 1..={VERSION}, got {}", doc.get("version").unwrap_or(&Value::Null)) }),
    }
    let list = doc.get("muscles").and_then(Value::as_array).ok_or_else(|| SimError { message: "muscle file: 'muscles' must be a list".into() })?;
    if list.is_empty() {
        // The groups and the controllers need muscles; switching a group off is set_group_active's job.
        return Err(SimError { message: "muscle file: 'muscles' is empty; it needs at least one muscle (to switch muscles off, use set_group_active)".into() });
    }
    let mut defs: Vec<MuscleDef> = Vec::with_capacity(list.len());
    for (index, m) in list.iter().enumerate() {
        let name = m.get("name").and_then(Value::as_str).unwrap_or("").to_string();
        if name.is_empty() {
            return Err(bad(index, &name, "name", "must be a non-empty string".into()));
        }
        if defs.iter().any(|d| d.name == name) {
            return Err(bad(index, &name, "name", "is used by an earlier muscle".into()));
        }
        let group_name = m.get("group").and_then(Value::as_str).unwrap_or("");
        let group = GROUPS.iter().position(|g| *g == group_name).ok_or_else(|| bad(index, &name, "group", format!("must be one of {GROUPS:?}, got {:?}", m.get("group"))))?;
        let strength = number(m.get("strength").unwrap_or(&Value::Null), index, &name, "strength")?;
        if strength <= 0.0 {
            return Err(bad(index, &name, "strength", format!("must be positive, got {strength}")));
        }
        let layer = m.get("layer").and_then(Value::as_str).unwrap_or("").to_string();
        let points = m.get("path").and_then(Value::as_array).ok_or_else(|| bad(index, &name, "path", "must be a list of points".into()))?;
        if points.len() < 2 {
            return Err(bad(index, &name, "path", format!("needs at least 2 points, got {}", points.len())));
        }
        let mut path = Vec::with_capacity(points.len());
        for (k, p) in points.iter().enumerate() {
            let field = format!("path[{k}]");
            let body_name = p.get("body").and_then(Value::as_str).ok_or_else(|| bad(index, &name, &format!("{field}.body"), "must be a body name".into()))?;
            let body = if body_name == "torso" {
                None
            } else {
                Some(model.bodies.iter().position(|b| b.name == body_name).ok_or_else(|| bad(index, &name, &format!("{field}.body"), format!("'{body_name}' is not a body of the skeleton")))?)
            };
            let xyz = p.get("point").and_then(Value::as_array).filter(|a| a.len() == 3).ok_or_else(|| bad(index, &name, &format!("{field}.point"), "must be [x, y, z]".into()))?;
            let mut c = [0.0; 3];
            for (i, v) in xyz.iter().enumerate() {
                c[i] = number(v, index, &name, &format!("{field}.point[{i}]"))?;
                if c[i].abs() > MAX_POINT_M {
                    return Err(bad(index, &name, &format!("{field}.point[{i}]"), format!("must be within ±{MAX_POINT_M} m of the body's origin, got {}", c[i])));
                }
            }
            let point = PathPoint { body, point: Vec3::from(c) };
            if let Some(prev) = path.last().filter(|q: &&PathPoint| q.body == point.body && (q.point - point.point).norm() < COINCIDENT_M) {
                return Err(bad(index, &name, "path", format!("points {} and {k} coincide ({body_name} at {:?}); a segment needs two distinct points", k - 1, prev.point.as_slice())));
            }
            path.push(point);
        }
        let rest_length = match m.get("rest_length") {
            None | Some(Value::Null) => None,
            Some(v) => {
                let l0 = number(v, index, &name, "rest_length")?;
                if l0 <= 0.0 {
                    return Err(bad(index, &name, "rest_length", format!("must be positive, got {l0}")));
                }
                Some(l0)
            }
        };
        defs.push(MuscleDef { name, group, layer, strength, path, rest_length });
    }
    Ok(defs)
}
