//! What touches what: the horizontal supports (floor, stool seat) and the body points that can
//! rest on them. Part of the model's description; `contact.rs` turns them into forces.

use crate::spatial::Vec3;

/// A body point that can touch the supports: a sphere of `radius` (m) around `point`
/// (body frame, m) standing for the flesh around the bone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactPoint {
    /// Body index.
    pub body: usize,
    /// Point in the body frame (m).
    pub point: Vec3,
    /// Radius of the contact sphere (m).
    pub radius: f64,
}

/// A horizontal support: the plane y = `height` (m), limited to the disc of `extent` (m) about
/// (`center_x`, `center_z`) when `extent` is finite (a stool seat), infinite for the floor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Support {
    /// Height of the surface (m).
    pub height: f64,
    /// Disc centre, x (m).
    pub center_x: f64,
    /// Disc centre, z (m).
    pub center_z: f64,
    /// Disc radius (m); `f64::INFINITY` for the floor.
    pub extent: f64,
}

impl Support {
    /// Whether world point `p` (m) lies over the support: its (x, z) inside the disc (always, for the floor).
    pub fn covers(&self, p: &Vec3) -> bool {
        let (dx, dz) = (p.x - self.center_x, p.z - self.center_z);
        dx * dx + dz * dz <= self.extent * self.extent
    }
}
