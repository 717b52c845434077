//! Muscle paths: polylines through origin, via points and insertion, fixed in bone frames.
//! Length l = Σ|p_{k+1} − p_k| and moment arms P = −∂l/∂q, analytically (virtual work):
//! for a segment with unit direction u from p_k (body A) to p_{k+1} (body B),
//!   ∂|p_{k+1} − p_k|/∂q_j = u·(∂p_{k+1}/∂q_j − ∂p_k/∂q_j),  ∂p/∂q_j = â_j × (p − o_j),
//! and only joints that move exactly one of the two ends contribute (for a joint moving
//! both, â_j × (p_{k+1} − p_k) ⟂ u).

use super::set::{MuscleDef, PathPoint};
use crate::dynamics::jacobian::joint_axis_world;
use crate::dynamics::{Data, Model};
use crate::error::SimError;
use crate::spatial::Vec3;

/// One term of a segment's length derivative: joint, which end it moves, slot in the muscle's
/// joint list.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Term {
    joint: usize,
    /// True if the joint moves the segment's far end p_{k+1}, false for the near end p_k.
    far_end: bool,
    slot: usize,
}

/// The precomputed topology of one muscle path.
#[derive(Clone, Debug, PartialEq)]
pub struct MusclePath {
    /// The path points, in order.
    pub points: Vec<PathPoint>,
    /// The joints the muscle spans, root first (all on one chain).
    pub joints: Vec<usize>,
    terms: Vec<Vec<Term>>, // per segment
}

fn chain(model: &Model, body: Option<usize>) -> Vec<usize> {
    let mut out = Vec::new();
    let mut j = body;
    while let Some(jj) = j {
        out.push(jj);
        j = model.parent(jj);
    }
    out
}

impl MusclePath {
    /// The topology of `def`'s path. Fails if the path spans joints of two chains (which
    /// would couple independent limbs and break the tree-sparse solve).
    pub fn new(model: &Model, def: &MuscleDef) -> Result<Self, SimError> {
        let mut joints: Vec<usize> = Vec::new();
        let mut raw: Vec<Vec<(usize, bool)>> = Vec::new();
        for w in def.path.windows(2) {
            let (near, far) = (chain(model, w[0].body), chain(model, w[1].body));
            let mut seg = Vec::new();
            for &j in far.iter().filter(|j| !near.contains(j)) {
                seg.push((j, true));
            }
            for &j in near.iter().filter(|j| !far.contains(j)) {
                seg.push((j, false));
            }
            for &(j, _) in &seg {
                if !joints.contains(&j) {
                    joints.push(j);
                }
            }
            raw.push(seg);
        }
        joints.sort_unstable();
        for pair in joints.windows(2) {
            if !chain(model, Some(pair[1])).contains(&pair[0]) {
                return Err(SimError {
                    message: format!(
                        "muscle file: muscle '{}': path spans joints of two chains ({} and {}); a muscle may cross only the joints of one limb or of the neck",
                        def.name, model.bodies[pair[0]].joint_name, model.bodies[pair[1]].joint_name
                    ),
                });
            }
        }
        if joints.is_empty() {
            return Err(SimError { message: format!("muscle file: muscle '{}': path crosses no joint (both ends on one bone)", def.name) });
        }
        let terms = raw
            .into_iter()
            .map(|seg| seg.into_iter().map(|(joint, far_end)| Term { joint, far_end, slot: joints.iter().position(|&j| j == joint).unwrap() }).collect())
            .collect();
        Ok(Self { points: def.path.clone(), joints, terms })
    }

    /// World position of path point `k` (needs `forward_kinematics`).
    #[inline]
    pub fn world_point(&self, data: &Data, k: usize) -> Vec3 {
        let p = &self.points[k];
        match p.body {
            Some(b) => data.x_world[b].inv_apply_point(&p.point),
            None => p.point,
        }
    }

    /// Length (m) at the current placements; writes the moment arms P_j = −∂l/∂q_j (m) for
    /// `self.joints` into `moment_arms` (same length). Needs `forward_kinematics` first.
    pub fn length_and_moment_arms(&self, model: &Model, data: &Data, moment_arms: &mut [f64]) -> f64 {
        moment_arms.iter_mut().for_each(|m| *m = 0.0);
        let mut length = 0.0;
        let mut near = self.world_point(data, 0);
        for (k, terms) in self.terms.iter().enumerate() {
            let far = self.world_point(data, k + 1);
            let d = far - near;
            let len = d.norm();
            length += len;
            if len > 1e-12 {
                let u = d / len;
                for t in terms {
                    let (axis, origin) = joint_axis_world(model, data, t.joint);
                    let (p, sign) = if t.far_end { (far, 1.0) } else { (near, -1.0) };
                    moment_arms[t.slot] -= sign * u.dot(&axis.cross(&(p - origin)));
                }
            }
            near = far;
        }
        length
    }

    /// Lengthening speed l̇ = −Σ_j P_j q̇_j (m/s), from the moment arms `length_and_moment_arms`
    /// wrote and the joint speeds `qd`.
    pub fn speed(&self, moment_arms: &[f64], qd: &[f64]) -> f64 {
        -self.joints.iter().zip(moment_arms).map(|(&j, p)| p * qd[j]).sum::<f64>()
    }

    /// Path length (m) only (needs `forward_kinematics`).
    pub fn length(&self, data: &Data) -> f64 {
        (0..self.points.len() - 1).map(|k| (self.world_point(data, k + 1) - self.world_point(data, k)).norm()).sum()
    }
}
