//! Ray–primitive intersection for the ray-traced scene: spheres, capsules, vertical
//! cylinders and one-sided planes, all in world coordinates (m).
//!
//! Every test reports only the *entry* of a ray into a primitive (front faces): a ray that
//! starts inside a primitive does not see it. The eyes sit inside the skull's capsule, and
//! this is what lets them look out through it. Only IEEE-exact operations (+ − × ÷ √) are
//! used, so the bits are the same natively and in wasm.

use crate::spatial::Vec3;

/// A half-line origin + t·dir, t > 0; `dir` is a unit vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Origin (m).
    pub origin: Vec3,
    /// Unit direction.
    pub dir: Vec3,
}

/// Where a ray enters a primitive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Distance along the ray (m).
    pub t: f64,
    /// Outward unit normal at the hit point.
    pub normal: Vec3,
}

/// A primitive of the scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// Sphere of `radius` (m) about `center`.
    Sphere {
        /// Centre (m).
        center: Vec3,
        /// Radius (m).
        radius: f64,
    },
    /// The points within `radius` (m) of the segment a–b.
    Capsule {
        /// First end (m).
        a: Vec3,
        /// Second end (m).
        b: Vec3,
        /// Radius (m).
        radius: f64,
    },
    /// A solid upright (Y-axis) cylinder: |(x, z) − (cx, cz)| ≤ radius, y0 ≤ y ≤ y1 (m).
    Cylinder {
        /// Axis x (m).
        cx: f64,
        /// Axis z (m).
        cz: f64,
        /// Bottom (m).
        y0: f64,
        /// Top (m).
        y1: f64,
        /// Radius (m).
        radius: f64,
    },
    /// The half-space n·x ≤ offset seen from its front side (n·x > offset); `normal` unit.
    Plane {
        /// Unit normal, pointing out of the solid.
        normal: Vec3,
        /// n·x on the plane (m).
        offset: f64,
    },
}

/// Entry distance of a ray into the sphere (c, r), if the origin is outside and the ray enters.
#[inline]
fn sphere_entry(ray: &Ray, c: &Vec3, r: f64) -> Option<f64> {
    let oc = ray.origin - c;
    let b = oc.dot(&ray.dir);
    let cc = oc.dot(&oc) - r * r;
    if cc <= 0.0 || b >= 0.0 {
        return None; // inside, or moving away
    }
    let h = b * b - cc;
    if h < 0.0 {
        return None;
    }
    Some(-b - h.sqrt())
}

impl Shape {
    /// A bounding sphere (centre, radius in m), or `None` for unbounded planes.
    pub fn bounds(&self) -> Option<(Vec3, f64)> {
        match *self {
            Shape::Sphere { center, radius } => Some((center, radius)),
            Shape::Capsule { a, b, radius } => Some(((a + b) * 0.5, 0.5 * (b - a).norm() + radius)),
            Shape::Cylinder { cx, cz, y0, y1, radius } => {
                let h = 0.5 * (y1 - y0);
                Some((Vec3::new(cx, 0.5 * (y0 + y1), cz), (h * h + radius * radius).sqrt()))
            }
            Shape::Plane { .. } => None,
        }
    }

    /// Whether `p` (m) lies inside (or on) the primitive.
    pub fn contains(&self, p: &Vec3) -> bool {
        match *self {
            Shape::Sphere { center, radius } => (p - center).norm_squared() <= radius * radius,
            Shape::Capsule { a, b, radius } => {
                let ab = b - a;
                let s = ((p - a).dot(&ab) / ab.dot(&ab).max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
                (p - (a + ab * s)).norm_squared() <= radius * radius
            }
            Shape::Cylinder { cx, cz, y0, y1, radius } => {
                let (dx, dz) = (p.x - cx, p.z - cz);
                p.y >= y0 && p.y <= y1 && dx * dx + dz * dz <= radius * radius
            }
            Shape::Plane { normal, offset } => normal.dot(p) <= offset,
        }
    }

    /// The entry of `ray` into the primitive closer than `t_max` (m), if any.
    pub fn hit(&self, ray: &Ray, t_max: f64) -> Option<Hit> {
        let hit = match *self {
            Shape::Sphere { center, radius } => {
                sphere_entry(ray, &center, radius).map(|t| Hit { t, normal: (ray.origin + ray.dir * t - center) / radius })
            }
            Shape::Capsule { a, b, radius } => capsule_entry(ray, &a, &b, radius),
            Shape::Cylinder { cx, cz, y0, y1, radius } => cylinder_entry(ray, cx, cz, y0, y1, radius),
            Shape::Plane { normal, offset } => {
                let denom = normal.dot(&ray.dir);
                let height = normal.dot(&ray.origin) - offset;
                if denom < 0.0 && height > 0.0 {
                    Some(Hit { t: -height / denom, normal })
                } else {
                    None
                }
            }
        }?;
        (hit.t > 0.0 && hit.t < t_max).then_some(hit)
    }
}

/// Capsule entry: the first entry into the union of its side (finite infinite-cylinder piece)
/// and its two end spheres, each end sphere only on its outer half (Quílez's capsule test).
fn capsule_entry(ray: &Ray, a: &Vec3, b: &Vec3, r: f64) -> Option<Hit> {
    let ba = b - a;
    let oa = ray.origin - a;
    let baba = ba.dot(&ba);
    let bard = ba.dot(&ray.dir);
    let baoa = ba.dot(&oa);
    let mut best: Option<Hit> = None;
    // Side: |(o + t d − a) × ba|² = r²|ba|², with 0 < (o + t d − a)·ba < |ba|².
    let k2 = baba - bard * bard;
    if k2 > 1e-300 * baba {
        let k1 = baba * oa.dot(&ray.dir) - baoa * bard;
        let k0 = baba * oa.dot(&oa) - baoa * baoa - r * r * baba;
        let h = k1 * k1 - k2 * k0;
        if k0 > 0.0 && h >= 0.0 {
            let t = (-k1 - h.sqrt()) / k2;
            let y = baoa + t * bard;
            if t > 0.0 && y > 0.0 && y < baba {
                let p = oa + ray.dir * t;
                best = Some(Hit { t, normal: (p - ba * (y / baba)) / r });
            }
        }
    }
    if best.is_some() {
        return best;
    }
    for (end, outward) in [(a, -1.0), (b, 1.0)] {
        if let Some(t) = sphere_entry(ray, end, r) {
            let n = (ray.origin + ray.dir * t - end) / r;
            if n.dot(&ba) * outward >= 0.0 && best.is_none_or(|h| t < h.t) {
                best = Some(Hit { t, normal: n });
            }
        }
    }
    best
}

/// Entry into an upright solid cylinder through its side or its flat top/bottom.
fn cylinder_entry(ray: &Ray, cx: f64, cz: f64, y0: f64, y1: f64, r: f64) -> Option<Hit> {
    let (o, d) = (&ray.origin, &ray.dir);
    let (ox, oz) = (o.x - cx, o.z - cz);
    let radial = ox * ox + oz * oz - r * r;
    let mut best: Option<Hit> = None;
    let a = d.x * d.x + d.z * d.z;
    if radial > 0.0 && a > 0.0 {
        let b = ox * d.x + oz * d.z;
        let h = b * b - a * radial;
        if b < 0.0 && h >= 0.0 {
            let t = (-b - h.sqrt()) / a;
            let y = o.y + t * d.y;
            if y >= y0 && y <= y1 {
                best = Some(Hit { t, normal: Vec3::new((ox + t * d.x) / r, 0.0, (oz + t * d.z) / r) });
            }
        }
    }
    if best.is_some() {
        return best;
    }
    let (plane_y, ny) = if o.y > y1 && d.y < 0.0 {
        (y1, 1.0)
    } else if o.y < y0 && d.y > 0.0 {
        (y0, -1.0)
    } else {
        return None;
    };
    let t = (plane_y - o.y) / d.y;
    let (px, pz) = (ox + t * d.x, oz + t * d.z);
    (px * px + pz * pz <= r * r).then_some(Hit { t, normal: Vec3::new(0.0, ny, 0.0) })
}
