//! Muscle files derived from the shipped one (`DEFAULT_MUSCLES_JSON`, format
//! "homunculus-muscles" version 1) by one structural edit: a field removed, given a value of
//! the wrong type or range, a path shortened, a name repeated, a raw token JSON does not allow,
//! the text truncated or replaced by arbitrary bytes. Each file says what the loader must do
//! with it: refuse it with a message containing given words (the muscle and the field), or
//! accept it.

use std::fmt;
use std::sync::OnceLock;

use homunculus_sim::muscle::GROUPS;
use homunculus_sim::spatial::Vec3;
use proptest::prelude::*;
use serde_json::{json, Map, Value};

use crate::fixtures::{default_document, default_simulation};

/// What the loader must do with a file.
#[derive(Clone, Debug, PartialEq)]
pub enum Expect {
    /// Refuse it; the message contains every one of these words.
    Refused(Vec<String>),
    /// Accept it.
    Accepted,
    /// Either refuse it, naming the muscle file, or accept it (an edit that may or may not
    /// break the file, e.g. one character replaced).
    Either,
}

/// A muscle file and what the loader must do with it.
#[derive(Clone)]
pub struct EditedFile {
    /// The edit, for the failure report (the text itself is ~70 kB).
    pub edit: String,
    /// The file's text.
    pub text: String,
    /// What the loader must do.
    pub expect: Expect,
}

impl fmt::Debug for EditedFile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let head: String = self.text.chars().take(120).collect();
        write!(f, "EditedFile {{ edit: {}, expect: {:?}, {} bytes, starts {:?} }}", self.edit, self.expect, self.text.len(), head)
    }
}

fn muscles() -> &'static [Value] {
    default_document()["muscles"].as_array().expect("'muscles' is a list")
}

fn muscle_name(i: usize) -> String {
    muscles()[i]["name"].as_str().unwrap_or_default().to_string()
}

fn path_len(i: usize) -> usize {
    muscles()[i]["path"].as_array().map_or(0, Vec::len)
}

/// The document with `edit` applied, as compact text (so that every strict prefix is invalid).
fn edited(edit: impl FnOnce(&mut Value)) -> String {
    let mut doc = default_document().clone();
    edit(&mut doc);
    doc.to_string()
}

/// Any JSON value: null, booleans, numbers of every sign and size, strings (empty, arbitrary),
/// arrays and objects (empty or small).
pub fn any_json() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<i64>().prop_map(Value::from),
        prop::sample::select(vec![0.0, -0.0, 1.0, -1.0, 0.5, 1e-300, 1e300, -1e300, f64::MAX, f64::MIN, 5e-324]).prop_map(|x| json!(x)),
        proptest::num::f64::NORMAL.prop_map(|x| json!(x)),
        prop_oneof![Just(String::new()), any::<String>(), "[a-z_]{1,12}"].prop_map(Value::String),
    ];
    leaf.prop_recursive(2, 8, 3, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..4).prop_map(Value::Array),
            prop::collection::vec(("[a-z_]{1,8}", inner), 0..3).prop_map(|kv| Value::Object(kv.into_iter().collect::<Map<_, _>>())),
        ]
    })
}

/// Any JSON value for which `valid` is false.
fn invalid_json(valid: fn(&Value) -> bool) -> impl Strategy<Value = Value> {
    any_json().prop_filter("a value the field accepts", move |v| !valid(v))
}

fn is_positive_number(v: &Value) -> bool {
    v.as_f64().is_some_and(|x| x.is_finite() && x > 0.0)
}

fn words(ws: &[&str]) -> Vec<String> {
    ws.iter().map(|w| w.to_string()).collect()
}

/// One edit of the top level: `format`, `version` or `muscles` removed or wrong, or the
/// document not an object.
fn top_level_defect() -> impl Strategy<Value = EditedFile> {
    let field = prop::sample::select(vec!["format", "version", "muscles"]);
    prop_oneof![
        field.clone().prop_map(|k| EditedFile {
            edit: format!("'{k}' removed"),
            text: edited(|d| {
                d.as_object_mut().unwrap().remove(k);
            }),
            expect: Expect::Refused(words(&[if k == "muscles" { "'muscles' must be a list" } else { k }])),
        }),
        (field, any_json()).prop_filter_map("the field's valid value", |(k, v)| {
            let valid = match k {
                "format" => v.as_str() == Some("homunculus-muscles"),
                "version" => v.as_u64() == Some(1),
                _ => v.is_array(),
            };
            (!valid).then(|| EditedFile {
                edit: format!("'{k}' = {v}"),
                text: edited(|d| d[k] = v.clone()),
                expect: Expect::Refused(words(&[if k == "muscles" { "'muscles' must be a list" } else { k }])),
            })
        }),
        Just(()).prop_map(|_| EditedFile {
            edit: "'muscles' = []".into(),
            text: edited(|d| d["muscles"] = json!([])),
            expect: Expect::Refused(words(&["'muscles' is empty"])),
        }),
        any_json().prop_filter("an object", |v| !v.is_object()).prop_map(|v| EditedFile {
            edit: format!("document = {v}"),
            text: v.to_string(),
            expect: Expect::Refused(words(&["format"])),
        }),
    ]
}

/// One edit of muscle `i`'s own fields: name, group, strength, rest_length, the entry itself.
fn muscle_field_defect() -> impl Strategy<Value = EditedFile> {
    let n = muscles().len();
    let i = 0..n;
    prop_oneof![
        // A missing or non-string or empty name: the message names the muscle by index.
        (i.clone(), prop_oneof![Just(None), invalid_json(|v| v.as_str().is_some_and(|s| !s.is_empty())).prop_map(Some)]).prop_map(|(i, v)| EditedFile {
            edit: format!("muscles[{i}].name = {v:?}"),
            text: edited(|d| match &v {
                None => {
                    d["muscles"][i].as_object_mut().unwrap().remove("name");
                }
                Some(v) => d["muscles"][i]["name"] = v.clone(),
            }),
            expect: Expect::Refused(vec![format!("muscle {i} "), "name".into()]),
        }),
        // An entry that is not an object at all.
        (i.clone(), invalid_json(Value::is_object)).prop_map(|(i, v)| EditedFile {
            edit: format!("muscles[{i}] = {v}"),
            text: edited(|d| d["muscles"][i] = v.clone()),
            expect: Expect::Refused(vec![format!("muscle {i} "), "name".into()]),
        }),
        // The name of an earlier muscle.
        (1..n, any::<prop::sample::Index>()).prop_map(|(i, j)| {
            let j = j.index(i);
            EditedFile {
                edit: format!("muscles[{i}].name = muscles[{j}].name"),
                text: edited(|d| d["muscles"][i]["name"] = d["muscles"][j]["name"].clone()),
                expect: Expect::Refused(vec![format!("muscle {i} "), muscle_name(j), "earlier muscle".into()]),
            }
        }),
        (i.clone(), prop_oneof![Just(None), invalid_json(|v| v.as_str().is_some_and(|s| GROUPS.contains(&s))).prop_map(Some)]).prop_map(|(i, v)| field_edit(i, "group", v)),
        (i.clone(), prop_oneof![Just(None), invalid_json(is_positive_number).prop_map(Some), (-1e3..=0.0f64).prop_map(|x| Some(json!(x)))])
            .prop_map(|(i, v)| field_edit(i, "strength", v)),
        (i, prop_oneof![invalid_json(|v| v.is_null() || is_positive_number(v)), (-1.0..=0.0f64).prop_map(|x| json!(x))]).prop_map(|(i, v)| field_edit(i, "rest_length", Some(v))),
    ]
}

/// Muscle `i` with `field` removed (None) or set to `value`; the message must name the muscle
/// and the field.
fn field_edit(i: usize, field: &'static str, value: Option<Value>) -> EditedFile {
    EditedFile {
        edit: format!("muscles[{i}].{field} = {value:?}"),
        text: edited(|d| match &value {
            None => {
                d["muscles"][i].as_object_mut().unwrap().remove(field);
            }
            Some(v) => d["muscles"][i][field] = v.clone(),
        }),
        expect: Expect::Refused(vec![format!("'{}'", muscle_name(i)), field.into()]),
    }
}

/// Body names the file may use: the skeleton's and "torso".
fn body_names() -> &'static [String] {
    static NAMES: OnceLock<Vec<String>> = OnceLock::new();
    NAMES.get_or_init(|| default_simulation().model().bodies.iter().map(|b| b.name.clone()).chain(["torso".to_string()]).collect())
}

/// One edit of muscle `i`'s path: not a list, too short, a point's body or coordinates wrong,
/// a point repeated, two limbs spanned, or every point on one bone.
fn path_defect() -> impl Strategy<Value = EditedFile> {
    let n = muscles().len();
    let i = 0..n;
    let k = any::<prop::sample::Index>();
    let refused = |i: usize, ws: Vec<String>| Expect::Refused([vec![format!("'{}'", muscle_name(i))], ws].concat());
    prop_oneof![
        (i.clone(), prop_oneof![Just(None), invalid_json(Value::is_array).prop_map(Some)]).prop_map(|(i, v)| field_edit(i, "path", v)),
        (i.clone(), 0..2usize).prop_map(move |(i, keep)| EditedFile {
            edit: format!("muscles[{i}].path cut to {keep} points"),
            text: edited(|d| d["muscles"][i]["path"].as_array_mut().unwrap().truncate(keep)),
            expect: refused(i, vec!["path".into(), "at least 2 points".into(), format!("got {keep}")]),
        }),
        (i.clone(), k.clone(), prop_oneof![Just(None), invalid_json(|v| v.as_str().is_some_and(|s| body_names().iter().any(|b| b == s))).prop_map(Some)]).prop_map(
            move |(i, k, v)| {
                let k = k.index(path_len(i));
                EditedFile {
                    edit: format!("muscles[{i}].path[{k}].body = {v:?}"),
                    text: edited(|d| match &v {
                        None => {
                            d["muscles"][i]["path"][k].as_object_mut().unwrap().remove("body");
                        }
                        Some(v) => d["muscles"][i]["path"][k]["body"] = v.clone(),
                    }),
                    expect: refused(i, vec![format!("path[{k}].body")]),
                }
            }
        ),
        (i.clone(), k.clone(), prop_oneof![Just(None), invalid_json(|v| v.as_array().is_some_and(|a| a.len() == 3)).prop_map(Some)]).prop_map(move |(i, k, v)| {
            let k = k.index(path_len(i));
            EditedFile {
                edit: format!("muscles[{i}].path[{k}].point = {v:?}"),
                text: edited(|d| match &v {
                    None => {
                        d["muscles"][i]["path"][k].as_object_mut().unwrap().remove("point");
                    }
                    Some(v) => d["muscles"][i]["path"][k]["point"] = v.clone(),
                }),
                expect: refused(i, vec![format!("path[{k}].point")]),
            }
        }),
        (i.clone(), k.clone(), 0..3usize, invalid_json(Value::is_number)).prop_map(move |(i, k, c, v)| {
            let k = k.index(path_len(i));
            EditedFile {
                edit: format!("muscles[{i}].path[{k}].point[{c}] = {v}"),
                text: edited(|d| d["muscles"][i]["path"][k]["point"][c] = v.clone()),
                expect: refused(i, vec![format!("path[{k}].point[{c}]")]),
            }
        }),
        // A path from the left hand to the right hand: two chains.
        i.clone().prop_map(move |i| EditedFile {
            edit: format!("muscles[{i}].path from left_hand to right_hand"),
            text: edited(|d| d["muscles"][i]["path"] = json!([{"body": "left_hand", "point": [0.0, 0.0, 0.0]}, {"body": "right_hand", "point": [0.0, 0.0, 0.0]}])),
            expect: refused(i, vec!["two chains".into()]),
        }),
        // A point repeated: two consecutive points on one body coincide, a segment with no direction.
        (i.clone(), k.clone()).prop_map(move |(i, k)| {
            let k = k.index(path_len(i));
            EditedFile {
                edit: format!("muscles[{i}].path[{k}] repeated"),
                text: edited(|d| {
                    let path = d["muscles"][i]["path"].as_array_mut().unwrap();
                    path.insert(k, path[k].clone());
                }),
                expect: refused(i, vec![format!("points {k} and {} coincide", k + 1)]),
            }
        }),
        // Every point on one bone (distinct points): the muscle crosses no joint.
        (i, prop::sample::select(body_names().to_vec()), 2..5usize).prop_map(move |(i, body, points)| EditedFile {
            edit: format!("muscles[{i}].path = {points} points on {body}"),
            text: edited(|d| d["muscles"][i]["path"] = Value::Array((0..points).map(|j| json!({"body": body, "point": [0.01 * (j + 1) as f64, 0.02, 0.03]})).collect())),
            expect: refused(i, vec!["crosses no joint".into()]),
        }),
    ]
}

/// Text the JSON grammar refuses: a strict prefix, a raw token where a number belongs
/// (NaN, Infinity, out-of-range exponents, leading zeros), trailing garbage, arbitrary bytes.
fn text_defect() -> impl Strategy<Value = EditedFile> {
    const SENTINEL: &str = "\"__raw_token__\"";
    let tokens = vec!["NaN", "-NaN", "Infinity", "-Infinity", "1e999", "-1e999", "01", "1.", ".5", "+1", "0x10", "1e", "--1", "", "'0.1'", "undefined"];
    let full_len = default_document().to_string().len();
    prop_oneof![
        (0..full_len).prop_map(|cut| {
            let text = default_document().to_string();
            let mut cut = cut;
            while !text.is_char_boundary(cut) {
                cut -= 1;
            }
            EditedFile { edit: format!("text cut at byte {cut}"), text: text[..cut].to_string(), expect: Expect::Refused(words(&["muscle file", "JSON"])) }
        }),
        (0..muscles().len(), 0..3usize, prop::sample::select(tokens)).prop_map(|(i, c, token)| EditedFile {
            edit: format!("muscles[{i}].path[0].point[{c}] = raw {token:?}"),
            text: edited(|d| d["muscles"][i]["path"][0]["point"][c] = Value::String(SENTINEL.trim_matches('"').into())).replacen(SENTINEL, token, 1),
            expect: Expect::Refused(words(&["muscle file", "JSON"])),
        }),
        "[^ \t\r\n]{1,8}".prop_map(|tail| EditedFile {
            edit: format!("{tail:?} appended"),
            text: format!("{}{tail}", default_document()),
            expect: Expect::Refused(words(&["muscle file", "JSON"])),
        }),
        prop_oneof![any::<String>(), prop::collection::vec(any::<u8>(), 0..256).prop_map(|b| String::from_utf8_lossy(&b).into_owned())].prop_map(|text| EditedFile {
            edit: "arbitrary text".into(),
            text,
            expect: Expect::Refused(words(&["muscle file"])),
        }),
    ]
}

/// A file the loader must refuse, and the words its message must contain.
pub fn malformed_file() -> impl Strategy<Value = EditedFile> {
    prop_oneof![1 => top_level_defect(), 3 => muscle_field_defect(), 3 => path_defect(), 2 => text_defect()]
}

/// A point (in body `b`'s parent frame, or the world for a root joint) that stays at the
/// origin of `b`'s joint frame at every pose: both ends of a muscle there coincide always.
fn joint_origin_in_parent(b: usize) -> Vec3 {
    default_simulation().model().bodies[b].placement.inv_apply_point(&Vec3::zeros())
}

fn accepted(edit: String, text: String) -> EditedFile {
    EditedFile { edit, text, expect: Expect::Accepted }
}

/// A file the loader must accept (or, for `Expect::Either`, may refuse with a named error):
/// extra fields, optional fields removed or set, strengths and rest lengths in range, points
/// moved a little, muscles removed (one at least kept) or reordered, and a muscle whose two
/// ends coincide across a joint (length 0 at every pose).
pub fn accepted_variant() -> impl Strategy<Value = EditedFile> {
    let n = muscles().len();
    let i = 0..n;
    let k = any::<prop::sample::Index>();
    prop_oneof![
        ("[a-z_]{1,10}", any_json(), 0..3usize, i.clone()).prop_filter_map("a known field", move |(key, v, level, i)| {
            let known = ["format", "version", "muscles", "name", "group", "layer", "strength", "path", "rest_length", "body", "point"];
            (!known.contains(&key.as_str())).then(|| {
                let text = edited(|d| match level {
                    0 => d[key.as_str()] = v.clone(),
                    1 => d["muscles"][i][key.as_str()] = v.clone(),
                    _ => d["muscles"][i]["path"][0][key.as_str()] = v.clone(),
                });
                accepted(format!("extra field {key} = {v} at level {level}"), text)
            })
        }),
        (i.clone(), prop::sample::select(vec!["layer", "rest_length"])).prop_map(move |(i, f)| accepted(
            format!("muscles[{i}].{f} removed"),
            edited(|d| {
                d["muscles"][i].as_object_mut().unwrap().remove(f);
            })
        )),
        // Rest lengths and strengths within a factor of the shipped muscle's: a plausible set
        // that must step without the divergence guard stepping in.
        (i.clone(), prop_oneof![Just(None), (0.8..1.25f64).prop_map(Some)]).prop_map(move |(i, factor)| {
            let v = factor.map_or(Value::Null, |f| json!(f * default_simulation().muscles().params[i].rest_length));
            accepted(format!("muscles[{i}].rest_length = {v}"), edited(|d| d["muscles"][i]["rest_length"] = v.clone()))
        }),
        // Positive but far below any muscle's length: accepted by the format, so it must step.
        (i.clone(), prop_oneof![Just(5e-324), Just(1e-300), 1e-12..1e-6f64]).prop_map(move |(i, l0)| EditedFile {
            edit: format!("muscles[{i}].rest_length = {l0:e}"),
            text: edited(|d| d["muscles"][i]["rest_length"] = json!(l0)),
            expect: Expect::Either,
        }),
        (i.clone(), 0.2..5.0f64).prop_map(move |(i, factor)| {
            let s = factor * muscles()[i]["strength"].as_f64().unwrap();
            accepted(format!("muscles[{i}].strength = {s}"), edited(|d| d["muscles"][i]["strength"] = json!(s)))
        }),
        // Out of any plausible range but valid by the format: they may trip the divergence
        // guard, and must still give finite numbers.
        (i.clone(), prop_oneof![1e-3..0.5f64, 2.0..1e3f64]).prop_map(move |(i, factor)| EditedFile {
            edit: format!("muscles[{i}].rest_length = {factor} × the natural length"),
            text: edited(|d| d["muscles"][i]["rest_length"] = json!(factor * default_simulation().muscles().params[i].rest_length)),
            expect: Expect::Either,
        }),
        (i.clone(), prop_oneof![Just(f64::MIN_POSITIVE), 1e-9..1e-2f64, 1e2..1e6f64, Just(1e300)]).prop_map(move |(i, s)| EditedFile {
            edit: format!("muscles[{i}].strength = {s:e}"),
            text: edited(|d| d["muscles"][i]["strength"] = json!(s)),
            expect: Expect::Either,
        }),
        (i.clone(), k.clone(), 0..3usize, -0.03..0.03f64).prop_map(move |(i, k, c, dx)| {
            let k = k.index(path_len(i));
            accepted(
                format!("muscles[{i}].path[{k}].point[{c}] += {dx}"),
                edited(|d| {
                    let x = d["muscles"][i]["path"][k]["point"][c].as_f64().unwrap();
                    d["muscles"][i]["path"][k]["point"][c] = json!(x + dx);
                }),
            )
        }),
        prop::collection::vec(any::<bool>(), n).prop_filter("at least one muscle kept", |keep| keep.contains(&true)).prop_map(|keep| {
            let kept = keep.iter().filter(|k| **k).count();
            accepted(
                format!("{kept} of the muscles kept"),
                edited(|d| {
                    let list = d["muscles"].as_array_mut().unwrap();
                    let mut flags = keep.iter();
                    list.retain(|_| *flags.next().unwrap());
                }),
            )
        }),
        prop_oneof![Just(1usize), 1..n].prop_map(|kept| accepted(format!("the first {kept} muscles kept"), edited(|d| d["muscles"].as_array_mut().unwrap().truncate(kept)))),
        Just(()).prop_map(|_| accepted("muscles reversed".into(), edited(|d| d["muscles"].as_array_mut().unwrap().reverse()))),
        (i, 0..default_simulation().nv()).prop_map(|(i, b)| {
            let model = default_simulation().model();
            let parent = model.bodies[b].parent.map_or("torso".to_string(), |p| model.bodies[p].name.clone());
            let origin = joint_origin_in_parent(b);
            EditedFile {
                edit: format!("muscles[{i}].path from {parent} to {} through the joint centre (length 0)", model.bodies[b].name),
                text: edited(|d| {
                    d["muscles"][i]["path"] = json!([{"body": parent, "point": [origin.x, origin.y, origin.z]}, {"body": model.bodies[b].name, "point": [0.0, 0.0, 0.0]}]);
                    d["muscles"][i].as_object_mut().unwrap().remove("rest_length");
                }),
                expect: Expect::Either,
            }
        }),
    ]
}

/// The shipped file with one character replaced: mostly invalid, sometimes still a valid file.
pub fn one_character_replaced() -> impl Strategy<Value = EditedFile> {
    let len = default_document().to_string().len();
    (0..len, prop::char::any()).prop_map(|(at, c)| {
        let text = default_document().to_string();
        let mut at = at;
        while !text.is_char_boundary(at) {
            at -= 1;
        }
        let old = text[at..].chars().next().unwrap();
        let mut out = String::with_capacity(text.len() + 4);
        out.push_str(&text[..at]);
        out.push(c);
        out.push_str(&text[at + old.len_utf8()..]);
        EditedFile { edit: format!("byte {at}: {old:?} → {c:?}"), text: out, expect: Expect::Either }
    })
}
