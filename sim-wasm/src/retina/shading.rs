//! Phong local illumination (Phong 1975) with one directional key light and an ambient term.
//!
//! For a surface of colour C (RGB in [0, 1]) with normal n, seen along the unit ray direction d
//! (v = −d toward the eye), lit from the unit direction l (toward the light):
//!
//!   I = k_a·A∘C + s·L∘( k_d·max(0, n·l)·C + k_s·max(0, r·v)^α )      r = 2(n·l)n − l
//!
//! where A and L are the ambient and key-light RGB intensities, and s ∈ {0, 1} is the shadow
//! ray's verdict (0 when anything lies between the point and the light). The specular
//! highlight is white. `libm::pow` keeps the bits identical natively and in wasm.

use crate::spatial::Vec3;

/// An RGB triple (linear, nominally in [0, 1]).
pub type Rgb = [f64; 3];

/// Surface reflectance of one primitive.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Colour C (RGB in [0, 1]).
    pub color: Rgb,
    /// Ambient coefficient k_a.
    pub ambient: f64,
    /// Diffuse coefficient k_d.
    pub diffuse: f64,
    /// Specular coefficient k_s.
    pub specular: f64,
    /// Phong exponent α.
    pub shininess: f64,
    /// Mirror reflectance k_r in [0, 1] (used when the reflection depth is > 0).
    pub reflectivity: f64,
}

impl Material {
    /// The ball's surface: bright, slightly glossy; white here, the scene uses the ball's own colour.
    pub const BALL: Material = Material { color: [1.0, 1.0, 1.0], ambient: 1.0, diffuse: 1.0, specular: 0.3, shininess: 20.0, reflectivity: 0.0 };
    /// The body's bone-white capsules (the page's 0xeee6d6).
    pub const BODY: Material = Material { color: [0.933, 0.902, 0.839], ambient: 1.0, diffuse: 1.0, specular: 0.1, shininess: 10.0, reflectivity: 0.0 };
    /// The wooden stool (the page's 0x8a5a34).
    pub const WOOD: Material = Material { color: [0.541, 0.353, 0.204], ambient: 1.0, diffuse: 1.0, specular: 0.05, shininess: 8.0, reflectivity: 0.0 };
    /// The matte grey floor (the page's 0xc9ccd1), faintly reflective at depth > 0.
    pub const FLOOR: Material = Material { color: [0.788, 0.8, 0.82], ambient: 1.0, diffuse: 1.0, specular: 0.0, shininess: 1.0, reflectivity: 0.15 };
    /// Sloped planes: a darker grey.
    pub const SLOPE: Material = Material { color: [0.55, 0.57, 0.6], ambient: 1.0, diffuse: 1.0, specular: 0.0, shininess: 1.0, reflectivity: 0.0 };
    /// The ball cannon: dark gunmetal, glossy (the page's 0x3a3f47).
    pub const CANNON: Material = Material { color: [0.227, 0.247, 0.278], ambient: 1.0, diffuse: 1.0, specular: 0.4, shininess: 30.0, reflectivity: 0.0 };
}

/// The scene's lights and the background.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lights {
    /// Unit direction toward the directional key light (world).
    pub key_direction: Vec3,
    /// Key-light RGB intensity L.
    pub key: Rgb,
    /// Ambient RGB intensity A.
    pub ambient: Rgb,
    /// Colour of rays that hit nothing.
    pub background: Rgb,
}

impl Default for Lights {
    /// Key light from above, behind the human and to its left (toward the light:
    /// (0.4, 0.8, −0.8)/1.2), so that what the human looks at is lit from the eyes' side;
    /// key 0.7, ambient 0.3, and a dim neutral grey background (R = G = B). Neutral, so a
    /// photoreceptor that the ball covers even in part answers more red than green or blue:
    /// against the former blue-grey (0.25, 0.28, 0.33) a far ball covering under about a
    /// quarter of a peripheral aperture answered bluer than red, and the foveation nets,
    /// which read the red response, did not see it (22 of 100 seed-1 eval misses; the same
    /// nets foveate 81 % of the placements against this background, 68 % against that).
    fn default() -> Self {
        Self {
            key_direction: Vec3::new(0.4, 0.8, -0.8).normalize(),
            key: [0.7; 3],
            ambient: [0.3; 3],
            background: [0.28, 0.28, 0.28],
        }
    }
}

/// Phong radiance (RGB) of a point with `normal` and `material`, seen along the unit ray
/// direction `dir`, with the key light visible (`lit`) or shadowed.
#[inline]
pub fn phong(material: &Material, normal: &Vec3, dir: &Vec3, lights: &Lights, lit: bool) -> Rgb {
    let c = material.color;
    let mut out = [0.0; 3];
    for k in 0..3 {
        out[k] = material.ambient * lights.ambient[k] * c[k];
    }
    let n_dot_l = normal.dot(&lights.key_direction);
    if lit && n_dot_l > 0.0 {
        let r = normal * (2.0 * n_dot_l) - lights.key_direction;
        let r_dot_v = -r.dot(dir);
        let spec = if r_dot_v > 0.0 && material.specular > 0.0 { material.specular * libm::pow(r_dot_v, material.shininess) } else { 0.0 };
        for k in 0..3 {
            out[k] += lights.key[k] * (material.diffuse * n_dot_l * c[k] + spec);
        }
    }
    out
}
