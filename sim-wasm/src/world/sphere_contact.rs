//! Sphere–primitive proximity: the closest points between a sphere and each `Shape` (plane,
//! capsule, upright cylinder, sphere), for the ball's contacts. The same primitives the
//! retina ray-traces, so what the ball bounces off is what is seen.

use super::geometry::Shape;
use crate::spatial::Vec3;

/// The closest approach of a sphere to a primitive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphereContact {
    /// Unit normal of the primitive's surface at `point`, pointing toward the sphere's centre.
    pub normal: Vec3,
    /// Distance between the two surfaces (m); negative when they overlap (penetration depth).
    pub gap: f64,
    /// Closest point on the primitive's surface (world, m).
    pub point: Vec3,
}

/// Some unit vector perpendicular to `axis` (for a sphere centred exactly on a capsule's axis).
fn perpendicular(axis: &Vec3) -> Vec3 {
    let trial = if axis.x.abs() < 0.9 { Vec3::new(1.0, 0.0, 0.0) } else { Vec3::new(0.0, 1.0, 0.0) };
    let p = axis.cross(&trial);
    let len = p.norm();
    if len > 0.0 {
        p / len
    } else {
        Vec3::new(0.0, 1.0, 0.0)
    }
}

/// The closest approach of the sphere (`center`, `radius` m) to `shape`.
pub fn sphere_contact(shape: &Shape, center: &Vec3, radius: f64) -> SphereContact {
    match *shape {
        Shape::Plane { normal, offset } => {
            let height = normal.dot(center) - offset;
            SphereContact { normal, gap: height - radius, point: center - normal * height }
        }
        Shape::Sphere { center: c, radius: r } => around_point(&c, r, center, radius, &Vec3::new(0.0, 1.0, 0.0)),
        Shape::Capsule { a, b, radius: r } => {
            let ab = b - a;
            let s = ((center - a).dot(&ab) / ab.dot(&ab).max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
            around_point(&(a + ab * s), r, center, radius, &perpendicular(&ab))
        }
        Shape::Cylinder { cx, cz, y0, y1, radius: r } => {
            let (dx, dz) = (center.x - cx, center.z - cz);
            let rho = (dx * dx + dz * dz).sqrt();
            let inside = center.y >= y0 && center.y <= y1 && rho <= r;
            if inside {
                // Leave through the nearest face.
                let (top, bottom, side) = (y1 - center.y, center.y - y0, r - rho);
                let (normal, depth) = if side <= top && side <= bottom && rho > 0.0 {
                    (Vec3::new(dx / rho, 0.0, dz / rho), side)
                } else if top <= bottom {
                    (Vec3::new(0.0, 1.0, 0.0), top)
                } else {
                    (Vec3::new(0.0, -1.0, 0.0), bottom)
                };
                SphereContact { normal, gap: -depth - radius, point: center + normal * depth }
            } else {
                let scale = if rho > r { r / rho } else { 1.0 };
                let q = Vec3::new(cx + dx * scale, center.y.clamp(y0, y1), cz + dz * scale);
                around_point(&q, 0.0, center, radius, &Vec3::new(0.0, 1.0, 0.0))
            }
        }
    }
}

/// Sphere (`center`, `radius`) against the ball of radius `r` about `q`; `fallback` is the
/// normal when the centres coincide.
#[inline]
fn around_point(q: &Vec3, r: f64, center: &Vec3, radius: f64, fallback: &Vec3) -> SphereContact {
    let d = center - q;
    let dist = d.norm();
    let normal = if dist > 1e-12 { d / dist } else { *fallback };
    SphereContact { normal, gap: dist - r - radius, point: q + normal * r }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_answers() {
        let floor = Shape::Plane { normal: Vec3::new(0.0, 1.0, 0.0), offset: 0.0 };
        let c = sphere_contact(&floor, &Vec3::new(1.0, 0.05, 2.0), 0.1);
        assert!((c.gap + 0.05).abs() < 1e-15 && c.point == Vec3::new(1.0, 0.0, 2.0));
        let capsule = Shape::Capsule { a: Vec3::zeros(), b: Vec3::new(0.0, 1.0, 0.0), radius: 0.1 };
        let c = sphere_contact(&capsule, &Vec3::new(0.5, 0.5, 0.0), 0.2);
        assert!((c.gap - 0.2).abs() < 1e-15 && (c.normal - Vec3::new(1.0, 0.0, 0.0)).norm() < 1e-15);
        let c = sphere_contact(&capsule, &Vec3::new(0.0, 1.5, 0.0), 0.2);
        assert!((c.gap - 0.2).abs() < 1e-15 && (c.point - Vec3::new(0.0, 1.1, 0.0)).norm() < 1e-15);
        let seat = Shape::Cylinder { cx: 0.0, cz: 0.0, y0: 0.0, y1: 0.1, radius: 0.5 };
        let c = sphere_contact(&seat, &Vec3::new(0.2, 0.15, 0.0), 0.1);
        assert!((c.gap + 0.05).abs() < 1e-15 && c.normal == Vec3::new(0.0, 1.0, 0.0));
        let c = sphere_contact(&seat, &Vec3::new(0.2, 0.09, 0.0), 0.1);
        assert!((c.gap + 0.11).abs() < 1e-15 && c.normal == Vec3::new(0.0, 1.0, 0.0));
        let c = sphere_contact(&seat, &Vec3::new(0.8, 0.05, 0.0), 0.1);
        assert!((c.gap - 0.2).abs() < 1e-15 && c.normal == Vec3::new(1.0, 0.0, 0.0));
    }
}
