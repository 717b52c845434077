//! The Optic Nerve Vector (thesis 4.2.3): the RGB responses of all photoreceptors of one eye,
//! f32, interleaved [r0, g0, b0, r1, …] (len 3·R·A = 10,800), photoreceptor k = ring·A + angle.
//! The retino-cortical map (5.4, after Schwartz 1977) is the same array read as an R × A × 3
//! image (rows = rings ρ, columns = angles θ): no resampling is needed.
//!
//! **Response.** Each photoreceptor casts its central ray through the pinhole. The ball is
//! integrated analytically over the photoreceptor's aperture (a cone of half-angle a around
//! the central ray): with β_b = asin(R/D) the ball's angular radius and δ the angle between
//! the central ray and the ball's centre, the covered fraction of the aperture is
//!
//!   w = lens(a, β_b, δ) / (π a²),
//!   lens = a² acos((δ² + a² − β_b²)/(2δa)) + β_b² acos((δ² + β_b² − a²)/(2δβ_b))
//!          − ½ √((−δ + a + β_b)(δ + a − β_b)(δ − a + β_b)(δ + a + β_b))
//!
//! (two discs on the small-angle tangent plane), and the response is
//! w·I(ray into the covered lens's middle) + (1 − w)·I(central ray, ball ignored). Both rays
//! see whatever occludes the ball. Photoreceptors the ball's cone does not reach (w = 0), the
//! vast majority, cast the central ray only. The result: a small ball anywhere in the field
//! stimulates at least one photoreceptor, and responses vary continuously as it moves.

use super::layout::RetinaLayout;
use super::raycast::{Scene, Viewpoint};
use crate::spatial::{Mat3, Vec3};
use crate::world::geometry::Shape;

/// Flat index of photoreceptor (`ring`, `angle`) in a retina with `angles` per ring.
#[inline]
pub fn photoreceptor_index(ring: usize, angle: usize, angles: usize) -> usize {
    ring * angles + angle
}

/// Fraction of a disc of radius `a` covered by a disc of radius `b` at centre distance `d`
/// (all in rad, small-angle plane geometry); a = 0 degenerates to a point sample.
pub fn covered_fraction(a: f64, b: f64, d: f64) -> f64 {
    if d >= a + b {
        return 0.0;
    }
    if d <= b - a {
        return 1.0;
    }
    if d <= a - b {
        return (b * b) / (a * a);
    }
    let c1 = ((d * d + a * a - b * b) / (2.0 * d * a)).clamp(-1.0, 1.0);
    let c2 = ((d * d + b * b - a * a) / (2.0 * d * b)).clamp(-1.0, 1.0);
    let k = ((-d + a + b) * (d + a - b) * (d - a + b) * (d + a + b)).max(0.0);
    let lens = a * a * libm::acos(c1) + b * b * libm::acos(c2) - 0.5 * k.sqrt();
    (lens / (std::f64::consts::PI * a * a)).clamp(0.0, 1.0)
}

/// The ball as seen from the pupil: scene index, unit direction to its centre, angular radius.
struct BallCone {
    index: usize,
    axis: Vec3,
    angular_radius: f64,
}

fn ball_cone(scene: &Scene, view: &Viewpoint, ball: Option<usize>) -> Option<BallCone> {
    let index = ball?;
    let Shape::Sphere { center, radius } = scene.objects[index].shape else { return None };
    let to = center - view.origin;
    let dist = to.norm();
    (radius > 0.0 && dist > radius).then(|| BallCone { index, axis: to / dist, angular_radius: libm::asin(radius / dist) })
}

/// Renders one eye's ONV into `out` (len 3·layout.len()): `eye_to_world` rotates eye-frame
/// directions into the world, `view` is the scene seen from the pupil, `ball` the scene index
/// of the ball (a `Shape::Sphere`) if there is one.
pub fn render_onv(scene: &Scene, view: &Viewpoint, eye_to_world: &Mat3, layout: &RetinaLayout, ball: Option<usize>, out: &mut [f32]) {
    assert_eq!(out.len(), 3 * layout.len(), "ONV buffer length");
    let ball = ball_cone(scene, view, ball);
    let angles = layout.params.angles;
    let mut cos_reach = f64::NAN;
    for (k, (dir_eye, &aperture)) in layout.directions.iter().zip(&layout.apertures).enumerate() {
        let dir = eye_to_world * dir_eye;
        let mut color = None;
        if let Some(b) = &ball {
            if k % angles == 0 {
                // Apertures are constant per ring: the ball's reach, once per ring.
                cos_reach = libm::cos((aperture + b.angular_radius).min(std::f64::consts::PI));
            }
            let cos_delta = dir.dot(&b.axis);
            if cos_delta > cos_reach {
                let delta = libm::acos(cos_delta.clamp(-1.0, 1.0));
                let w = if aperture > 0.0 { covered_fraction(aperture, b.angular_radius, delta) } else { f64::from(u8::from(delta < b.angular_radius)) };
                if w > 0.0 {
                    color = Some(blend_ball(scene, view, &dir, b, aperture, delta, cos_delta, w));
                }
            }
        }
        let color = color.unwrap_or_else(|| scene.trace_primary(view, &dir, None));
        for c in 0..3 {
            out[3 * k + c] = color[c].clamp(0.0, 1.0) as f32;
        }
    }
}

/// w·I(toward the middle of the covered lens) + (1 − w)·I(central ray without the ball).
#[allow(clippy::too_many_arguments)]
fn blend_ball(scene: &Scene, view: &Viewpoint, dir: &Vec3, b: &BallCone, aperture: f64, delta: f64, cos_delta: f64, w: f64) -> [f64; 3] {
    // Middle of the lens along the great circle from the central ray toward the ball.
    let gamma = 0.5 * ((delta - b.angular_radius).max(-aperture) + aperture.min(delta + b.angular_radius));
    let side = b.axis - dir * cos_delta;
    let side_len = side.norm();
    let toward = if side_len > 1e-12 { dir * libm::cos(gamma) + side * (libm::sin(gamma) / side_len) } else { *dir };
    let on_ball = scene.trace_primary(view, &toward, None);
    if w >= 1.0 {
        return on_ball;
    }
    let rest = scene.trace_primary(view, dir, Some(b.index));
    [0, 1, 2].map(|c| w * on_ball[c] + (1.0 - w) * rest[c])
}
