//! `BallDynamics`: the state and workspace of the ball's dynamics (`ball_dynamics.rs`), kept
//! in `Simulation` — which collider the ball touches, the event queue, the open shot, each
//! body's limb and chain reach, and the body-impulse workspace.

use super::ball_event::{BallEvent, BallEventKind, Collider};
use crate::control::LIMBS;
use crate::dynamics::point_impulse::PointImpulse;
use crate::dynamics::Model;
use crate::spatial::Vec3;

/// Events kept until taken; later ones are dropped and counted.
pub const EVENT_CAPACITY: usize = 256;
const TOUCH_CAPACITY: usize = 64;

/// The ball's contact state, its event queue and the body-impulse workspace, kept in `Simulation`.
#[derive(Clone, Debug)]
pub struct BallDynamics {
    pub(super) impulse: PointImpulse,
    /// Per chain root: its joint's world origin (m) and the farthest any capsule of the chain reaches from it (m).
    pub(super) chains: Vec<(Vec3, f64)>,
    /// Per body: "left_arm", "right_arm", "left_leg", "right_leg" or "head".
    pub(super) part: Vec<&'static str>,
    pub(super) touching: Vec<Collider>,
    pub(super) touched_before: Vec<Collider>,
    pub(super) events: Vec<BallEvent>,
    pub(super) dropped: u64,
    pub(super) shots: u64,
    pub(super) open_shot: bool,
    /// When the open shot was fired (s).
    pub(super) shot_time: f64,
}

impl BallDynamics {
    /// The state for `model`: reach bounds per chain, the limb of every body.
    pub fn new(model: &Model) -> Self {
        let n = model.nv();
        let (mut root, mut dist) = (vec![0usize; n], vec![0.0f64; n]);
        let mut chains: Vec<(usize, Vec3, f64)> = Vec::new();
        for (i, body) in model.bodies.iter().enumerate() {
            match body.parent {
                None => {
                    root[i] = i;
                    chains.push((i, body.placement.trans, 0.0));
                }
                Some(p) => {
                    root[i] = root[p];
                    dist[i] = dist[p] + body.placement.trans.norm();
                }
            }
            let extent = dist[i] + body.shape.map_or(0.0, |c| c.a.norm().max(c.b.norm()) + c.radius);
            if let Some(chain) = chains.iter_mut().find(|c| c.0 == root[i]) {
                chain.2 = chain.2.max(extent);
            }
        }
        let mut part = vec!["head"; n];
        for e in &model.end_effectors {
            let Some(limb) = LIMBS.iter().find(|l| **l == e.limb) else { continue };
            let mut j = Some(e.body);
            while let Some(jj) = j {
                part[jj] = limb;
                j = model.parent(jj);
            }
        }
        Self {
            impulse: PointImpulse::new(model),
            chains: chains.into_iter().map(|(_, o, r)| (o, r)).collect(),
            part,
            touching: Vec::with_capacity(TOUCH_CAPACITY),
            touched_before: Vec::with_capacity(TOUCH_CAPACITY),
            events: Vec::with_capacity(EVENT_CAPACITY),
            dropped: 0,
            shots: 0,
            open_shot: false,
            shot_time: 0.0,
        }
    }

    /// Forgets contacts, events and shots.
    pub fn reset(&mut self) {
        self.touching.clear();
        self.touched_before.clear();
        self.events.clear();
        self.shots = 0;
        self.open_shot = false;
    }

    /// The ball was placed at `time` (s): contacts start afresh; a moving ball opens a new shot.
    pub(crate) fn placed(&mut self, moving: bool, time: f64) {
        self.touching.clear();
        self.touched_before.clear();
        if moving {
            self.shots += 1;
            self.open_shot = true;
            self.shot_time = time;
        }
    }

    /// Queues `event`, or counts it as dropped when the queue is full.
    pub(super) fn push(&mut self, event: BallEvent) {
        if self.events.len() < EVENT_CAPACITY {
            self.events.push(event);
        } else {
            self.dropped += 1;
        }
    }

    /// Records that the ball touches `collider` this step; a contact new since the last step is queued.
    pub(super) fn touch(&mut self, collider: Collider, point: Vec3, speed: f64, impulse: Vec3, time: f64) {
        if self.touching.contains(&collider) {
            return;
        }
        if self.touching.len() < TOUCH_CAPACITY {
            self.touching.push(collider);
        }
        if !self.touched_before.contains(&collider) {
            self.push(BallEvent { kind: BallEventKind::Contact(collider), time, point, speed, impulse, shot: self.shots });
        }
    }

    /// Whether `c` is a segment of an arm or a leg.
    pub(super) fn is_limb(&self, c: &Collider) -> bool {
        matches!(c, Collider::Body(i) if self.part[*i] != "head")
    }
}
