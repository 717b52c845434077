//! The ray-traced scene and its rays: first hits with a bounding-sphere broad phase, shadow
//! rays toward the key light, and optional mirror reflections.
//!
//! Primary rays of one eye all leave the same pinhole, so each bounded object is reduced to
//! the cone of directions it subtends from there (`Viewpoint`): a primary ray tests an object
//! only when d·u ≥ cos α (u toward the bounding sphere's centre, sin α = R / distance), one dot
//! product instead of a sphere test. Objects that contain the pinhole are dropped for that eye
//! (front faces only: the eye looks out through its own skull), and so are objects whose
//! cone lies wholly outside the rays' reach (the field of view plus the widest aperture).
//!
//! Shadow rays all run along the one key-light direction l, so each bounded object is also
//! kept as its bounding circle in the plane ⊥ l (light space): a shadow ray from p tests an
//! object only when p's light-space position falls inside that circle and the object is not
//! behind p — two differences and a squared distance per object.

use super::shading::{phong, Lights, Material, Rgb};
use crate::spatial::Vec3;
use crate::world::geometry::{Hit, Ray, Shape};

/// Offset (m) along the normal for rays leaving a surface, against self-intersection.
pub const SURFACE_EPSILON: f64 = 1e-7;

/// A primitive with its material and cached bounding sphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Object {
    /// The primitive (world, m).
    pub shape: Shape,
    /// Its reflectance.
    pub material: Material,
    /// Bounding sphere (centre, radius in m); `None` for planes.
    pub bounds: Option<(Vec3, f64)>,
}

/// Everything a ray can hit, and how it is lit.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// Primitives, in the order they were pushed.
    pub objects: Vec<Object>,
    /// Key light, ambient light, background.
    pub lights: Lights,
    /// Mirror bounces after the first hit (0 = none).
    pub reflection_depth: u32,
    /// Bounded objects in light space (see the module doc), rebuilt by `push`.
    shadow_casters: Vec<LightSpaceBound>,
    /// Unbounded objects (planes), tested by every shadow ray.
    unbounded: Vec<usize>,
}

/// An object's bounding sphere in light space: (u, v) = centre·(e1, e2), w = centre·l.
#[derive(Clone, Copy, Debug, PartialEq)]
struct LightSpaceBound {
    index: usize,
    u: f64,
    v: f64,
    w: f64,
    radius: f64,
}

/// Two unit vectors completing the unit `l` to an orthonormal basis.
fn light_basis(l: &Vec3) -> (Vec3, Vec3) {
    let helper = if l.x.abs() < 0.9 { Vec3::x() } else { Vec3::y() };
    let e1 = l.cross(&helper).normalize();
    (e1, l.cross(&e1))
}

/// One bounded object as seen from a pinhole: object index, unit direction to its bounding
/// centre, cos of the cone half-angle (−1 when the pinhole is inside the bounding sphere).
#[derive(Clone, Copy, Debug, PartialEq)]
struct ConeBound {
    index: usize,
    axis: Vec3,
    cos_half_angle: f64,
}

/// The scene as seen from one pinhole (the pupil of an eye): the objects that can be hit by
/// rays leaving it, with their direction cones.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Viewpoint {
    /// The pinhole (m, world).
    pub origin: Vec3,
    cones: Vec<ConeBound>,
    planes: Vec<usize>,
}

impl Scene {
    /// An empty scene.
    pub fn new(lights: Lights, reflection_depth: u32) -> Self {
        Self { objects: Vec::new(), lights, reflection_depth, shadow_casters: Vec::new(), unbounded: Vec::new() }
    }

    /// Removes every object (lights and depth are kept).
    pub fn clear(&mut self) {
        self.objects.clear();
        self.shadow_casters.clear();
        self.unbounded.clear();
    }

    /// Adds a primitive and returns its index. Change `lights` only on an empty scene.
    pub fn push(&mut self, shape: Shape, material: Material) -> usize {
        let bounds = shape.bounds();
        let index = self.objects.len();
        self.objects.push(Object { shape, material, bounds });
        match bounds {
            Some((c, radius)) => {
                let l = self.lights.key_direction;
                let (e1, e2) = light_basis(&l);
                self.shadow_casters.push(LightSpaceBound { index, u: c.dot(&e1), v: c.dot(&e2), w: c.dot(&l), radius });
            }
            None => self.unbounded.push(index),
        }
        index
    }

    /// Fills `view` for rays leaving `origin` (m) in any direction.
    pub fn viewpoint(&self, origin: Vec3, view: &mut Viewpoint) {
        self.viewpoint_within(origin, Vec3::z(), std::f64::consts::PI, view);
    }

    /// Fills `view` for rays leaving `origin` (m) at most `reach` (rad) from the unit `axis`.
    pub fn viewpoint_within(&self, origin: Vec3, axis: Vec3, reach: f64, view: &mut Viewpoint) {
        view.origin = origin;
        view.cones.clear();
        view.planes.clear();
        for (index, object) in self.objects.iter().enumerate() {
            if object.shape.contains(&origin) {
                continue;
            }
            match object.bounds {
                None => view.planes.push(index),
                Some((center, radius)) => {
                    let to = center - origin;
                    let dist = to.norm();
                    if dist > radius {
                        let s = radius / dist;
                        let cone_axis = to / dist;
                        let half_angle = libm::asin(s);
                        // Wholly outside the reach: no ray of this eye can meet it.
                        if reach + half_angle < std::f64::consts::PI && libm::acos(cone_axis.dot(&axis).clamp(-1.0, 1.0)) > reach + half_angle {
                            continue;
                        }
                        view.cones.push(ConeBound { index, axis: cone_axis, cos_half_angle: (1.0 - s * s).sqrt() });
                    } else {
                        view.cones.push(ConeBound { index, axis: Vec3::z(), cos_half_angle: -1.0 });
                    }
                }
            }
        }
    }

    /// Whether primary rays from `view` test object `index` at all: it neither contains the
    /// pinhole nor lies wholly outside the rays' reach (the GPU path uploads this per object).
    pub fn primary_candidate(view: &Viewpoint, index: usize) -> bool {
        view.planes.contains(&index) || view.cones.iter().any(|c| c.index == index)
    }

    /// The nearest hit of a ray from `view.origin` along the unit `dir`, skipping object `skip`.
    pub fn primary_hit(&self, view: &Viewpoint, dir: &Vec3, skip: Option<usize>) -> Option<(usize, Hit)> {
        let ray = Ray { origin: view.origin, dir: *dir };
        let mut best: Option<(usize, Hit)> = None;
        let mut t_max = f64::INFINITY;
        for cone in &view.cones {
            if dir.dot(&cone.axis) < cone.cos_half_angle || Some(cone.index) == skip {
                continue;
            }
            if let Some(hit) = self.objects[cone.index].shape.hit(&ray, t_max) {
                t_max = hit.t;
                best = Some((cone.index, hit));
            }
        }
        for &index in &view.planes {
            if Some(index) == skip {
                continue;
            }
            if let Some(hit) = self.objects[index].shape.hit(&ray, t_max) {
                t_max = hit.t;
                best = Some((index, hit));
            }
        }
        best
    }

    /// The nearest hit of any ray (reflections), with the bounding-sphere test per object.
    pub fn first_hit(&self, ray: &Ray) -> Option<(usize, Hit)> {
        let mut best: Option<(usize, Hit)> = None;
        let mut t_max = f64::INFINITY;
        for (index, object) in self.objects.iter().enumerate() {
            if !ray_meets_bounds(ray, object.bounds, t_max) {
                continue;
            }
            if let Some(hit) = object.shape.hit(ray, t_max) {
                t_max = hit.t;
                best = Some((index, hit));
            }
        }
        best
    }

    /// Whether anything lies along the shadow ray from `origin` toward the key light.
    pub fn occluded(&self, origin: &Vec3) -> bool {
        let l = self.lights.key_direction;
        let ray = Ray { origin: *origin, dir: l };
        let (e1, e2) = light_basis(&l);
        let (pu, pv, pw) = (origin.dot(&e1), origin.dot(&e2), origin.dot(&l));
        let blocked = |index: usize| self.objects[index].shape.hit(&ray, f64::INFINITY).is_some();
        self.shadow_casters.iter().any(|b| {
            let (du, dv) = (b.u - pu, b.v - pv);
            du * du + dv * dv <= b.radius * b.radius && b.w - pw >= -b.radius && blocked(b.index)
        }) || self.unbounded.iter().any(|&index| blocked(index))
    }

    /// Radiance arriving along `ray` that hit object `index` at `hit`: Phong with a shadow ray,
    /// plus `depth` mirror bounces weighted by the material's reflectivity.
    pub fn shade(&self, ray: &Ray, index: usize, hit: &Hit, depth: u32) -> Rgb {
        let material = &self.objects[index].material;
        let point = ray.origin + ray.dir * hit.t + hit.normal * SURFACE_EPSILON;
        let l = self.lights.key_direction;
        let lit = hit.normal.dot(&l) > 0.0 && !self.occluded(&point);
        let mut color = phong(material, &hit.normal, &ray.dir, &self.lights, lit);
        if depth > 0 && material.reflectivity > 0.0 {
            let dir = ray.dir - hit.normal * (2.0 * ray.dir.dot(&hit.normal));
            let bounce = self.trace(&Ray { origin: point, dir }, depth - 1);
            let k = material.reflectivity;
            for c in 0..3 {
                color[c] = (1.0 - k) * color[c] + k * bounce[c];
            }
        }
        color
    }

    /// Radiance arriving along any ray, with `depth` further bounces.
    pub fn trace(&self, ray: &Ray, depth: u32) -> Rgb {
        match self.first_hit(ray) {
            Some((index, hit)) => self.shade(ray, index, &hit, depth),
            None => self.lights.background,
        }
    }

    /// Radiance arriving at `view.origin` from the unit direction −`dir`, ignoring object `skip`.
    pub fn trace_primary(&self, view: &Viewpoint, dir: &Vec3, skip: Option<usize>) -> Rgb {
        match self.primary_hit(view, dir, skip) {
            Some((index, hit)) => self.shade(&Ray { origin: view.origin, dir: *dir }, index, &hit, self.reflection_depth),
            None => self.lights.background,
        }
    }
}

/// Cheap rejection: can `ray` meet the bounding sphere closer than `t_max`?
#[inline]
fn ray_meets_bounds(ray: &Ray, bounds: Option<(Vec3, f64)>, t_max: f64) -> bool {
    let Some((center, radius)) = bounds else { return true };
    let oc = center - ray.origin;
    let along = oc.dot(&ray.dir);
    if along < -radius || along - radius > t_max {
        return false;
    }
    oc.dot(&oc) - along * along <= radius * radius
}
