//! The scene flattened for the GPU: the same `Scene`, `Viewpoint`, eye pose and retina the CPU
//! path renders, written as f32 words in the layouts `raycast.wgsl` declares.
//!
//! Positions are made relative to the pupil in f64 before rounding to f32, so that primary
//! rays start at the origin and coordinates near the eye keep f32's full relative precision.
//! The ball's direction is given in the eye frame, where the photoreceptor directions are
//! exact to f32 rounding: the ball's angle from a ray near the fovea then keeps ~1e-7
//! relative accuracy (in world coordinates its cosine would sit next to 1, where f32 has
//! only 6e-8 absolute resolution and acos loses half the digits).

use crate::retina::layout::RetinaLayout;
use crate::retina::raycast::{Scene, Viewpoint};
use crate::spatial::{Mat3, Vec3};
use crate::world::geometry::Shape;

/// f32 words per object (6 × vec4: g0, g1, bounds, colour, coefficients, info).
pub const OBJECT_WORDS: usize = 24;
/// f32 words of the uniform block (9 × vec4).
pub const PARAMS_WORDS: usize = 36;
/// f32 words per photoreceptor (eye-frame unit direction, aperture in rad).
pub const RECEPTOR_WORDS: usize = 4;
/// The "no ball" index.
pub const NO_INDEX: u32 = u32::MAX;

/// Everything one dispatch reads except the photoreceptors (which change only with the retina).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SceneUpload {
    /// The uniform block, `PARAMS_WORDS` words (u32 fields stored by their bits).
    pub params: Vec<f32>,
    /// `OBJECT_WORDS` per scene object, in scene order (len 24 · objects, at least 24).
    pub objects: Vec<f32>,
    /// Photoreceptors to render.
    pub count: usize,
}

fn vec4(out: &mut Vec<f32>, v: Vec3, w: f64) {
    out.extend([v.x as f32, v.y as f32, v.z as f32, w as f32]);
}

fn bits(out: &mut Vec<f32>, words: [u32; 4]) {
    out.extend(words.map(f32::from_bits));
}

/// The photoreceptor buffer of `layout`: per photoreceptor (x, y, z, aperture), eye frame.
pub fn receptor_words(layout: &RetinaLayout) -> Vec<f32> {
    let mut out = Vec::with_capacity(RECEPTOR_WORDS * layout.len());
    for (d, &a) in layout.directions.iter().zip(&layout.apertures) {
        vec4(&mut out, *d, a);
    }
    out
}

/// Flattens `scene` as seen from `view` (the pupil) by an eye turned `eye_to_world`, with the
/// ball at scene index `ball` (a `Shape::Sphere`), for a retina of `count` photoreceptors.
pub fn flatten_scene(scene: &Scene, view: &Viewpoint, eye_to_world: &Mat3, count: usize, ball: Option<usize>) -> SceneUpload {
    let o = view.origin;
    let mut objects = Vec::with_capacity(OBJECT_WORDS * scene.objects.len().max(1));
    for (index, object) in scene.objects.iter().enumerate() {
        let (kind, g0, g1) = match object.shape {
            Shape::Sphere { center, radius } => (0, (center - o, radius), (Vec3::zeros(), 0.0)),
            Shape::Capsule { a, b, radius } => (1, (a - o, radius), (b - o, 0.0)),
            Shape::Cylinder { cx, cz, y0, y1, radius } => (2, (Vec3::new(cx - o.x, y0 - o.y, cz - o.z), radius), (Vec3::new(y1 - o.y, 0.0, 0.0), 0.0)),
            Shape::Plane { normal, offset } => (3, (normal, offset - normal.dot(&o)), (Vec3::zeros(), 0.0)),
        };
        vec4(&mut objects, g0.0, g0.1);
        vec4(&mut objects, g1.0, g1.1);
        match object.bounds {
            Some((c, r)) => vec4(&mut objects, c - o, r),
            None => vec4(&mut objects, Vec3::zeros(), -1.0),
        }
        let m = &object.material;
        vec4(&mut objects, Vec3::from(m.color), m.reflectivity);
        objects.extend([m.ambient, m.diffuse, m.specular, m.shininess].map(|x| x as f32));
        bits(&mut objects, [kind, u32::from(Scene::primary_candidate(view, index)), 0, 0]);
    }
    if objects.is_empty() {
        objects.resize(OBJECT_WORDS, 0.0); // storage buffers may not be empty
    }
    let mut params = Vec::with_capacity(PARAMS_WORDS);
    for c in 0..3 {
        vec4(&mut params, eye_to_world.column(c).into_owned(), 0.0);
    }
    // The ball as seen from the pupil (`onv.rs::ball_cone`): eye-frame axis, angular radius.
    let ball = ball.and_then(|index| match scene.objects[index].shape {
        Shape::Sphere { center, radius } => {
            let to = center - o;
            let dist = to.norm();
            (radius > 0.0 && dist > radius).then(|| (index, eye_to_world.transpose() * (to / dist), libm::asin(radius / dist)))
        }
        _ => None,
    });
    let (ball_index, axis, angular_radius) = ball.map_or((NO_INDEX, Vec3::z(), 0.0), |(i, a, r)| (i as u32, a, r));
    vec4(&mut params, axis, angular_radius);
    let lights = &scene.lights;
    vec4(&mut params, lights.key_direction, 0.0);
    for rgb in [lights.key, lights.ambient, lights.background] {
        vec4(&mut params, Vec3::from(rgb), 0.0);
    }
    bits(&mut params, [count as u32, scene.objects.len() as u32, ball_index, scene.reflection_depth]);
    SceneUpload { params, objects, count }
}
