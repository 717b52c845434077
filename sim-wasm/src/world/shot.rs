//! Shots and their outcome, as `Simulation` methods: firing and aiming the cannon
//! (`world::cannon`), its pose and capsules for drawing, and taking the ball's queued events
//! (`world::ball_event`) with their names resolved.

use super::ball::DEFAULT_BALL_RADIUS;
use super::ball_data::EVENT_CAPACITY;
use super::ball_event::{BallEvent, BallEventKind, BallEventRecord, Collider};
use super::cannon::{check_shot, direction, Cannon};
use super::geometry::Shape;
use crate::error::SimResult;
use crate::sim::Simulation;

impl Simulation {
    /// Fires the cannon: turns the barrel to (`yaw`, `pitch`) (rad, see `world::cannon`) and
    /// launches the ball (its current radius, or the default if there is none) from the muzzle
    /// at `speed` (m/s, in (0, 30]). Opens a new shot. Errors name the bad value; state kept.
    pub fn fire_cannon(&mut self, speed: f64, yaw: f64, pitch: f64) -> SimResult<()> {
        check_shot(speed, yaw, pitch)?;
        let world = &mut self.vision.world;
        world.cannon.yaw = yaw;
        world.cannon.pitch = pitch;
        let radius = if world.ball.radius > 0.0 { world.ball.radius } else { DEFAULT_BALL_RADIUS };
        world.ball.position = world.cannon.launch_point(radius);
        world.ball.velocity = direction(yaw, pitch) * speed;
        world.ball.radius = radius;
        self.ball_dynamics.placed(true, self.time);
        Ok(())
    }

    /// The (yaw, pitch) (rad) that sends a ball of the current radius, fired at `speed` (m/s),
    /// through `point` (world, m) in free flight (the flatter trajectory); turns the barrel
    /// there without firing. Errors name an unreachable or non-finite point or a bad speed.
    pub fn aim_cannon_at(&mut self, point: [f64; 3], speed: f64) -> SimResult<(f64, f64)> {
        let radius = if self.ball().radius > 0.0 { self.ball().radius } else { DEFAULT_BALL_RADIUS };
        let (yaw, pitch) = self.vision.world.cannon.aim_at(point, speed, radius, -self.model.gravity.y)?;
        self.vision.world.cannon.yaw = yaw;
        self.vision.world.cannon.pitch = pitch;
        Ok((yaw, pitch))
    }

    /// The cannon's pose.
    pub fn cannon(&self) -> &Cannon {
        &self.vision.world.cannon
    }

    /// Puts the cannon in the scene or takes it out (it is then neither seen nor collided with;
    /// `fire_cannon` still launches from where its muzzle would be).
    pub fn set_cannon_present(&mut self, present: bool) {
        self.vision.world.cannon.present = present;
    }

    /// The cannon's capsules in world coordinates, 7 numbers each: ax, ay, az, bx, by, bz,
    /// radius (m): two crossed feet, the post, the barrel (last; it turns with the aim).
    pub fn cannon_capsules(&self) -> Vec<[f64; 7]> {
        self.vision
            .world
            .cannon
            .shapes()
            .iter()
            .filter_map(|s| match *s {
                Shape::Capsule { a, b, radius } => Some([a.x, a.y, a.z, b.x, b.y, b.z, radius]),
                _ => None,
            })
            .collect()
    }

    /// Removes and returns the queued ball events, oldest first, with names resolved.
    pub fn take_ball_events(&mut self) -> Vec<BallEventRecord> {
        let events = std::mem::replace(&mut self.ball_dynamics.events, Vec::with_capacity(EVENT_CAPACITY));
        events.iter().map(|e| self.ball_event_record(e)).collect()
    }

    /// `take_ball_events` as a JSON array of objects (see `BallEventRecord::to_json`).
    pub fn take_ball_events_json(&mut self) -> String {
        let records: Vec<serde_json::Value> = self.take_ball_events().iter().map(|r| r.to_json()).collect();
        serde_json::Value::Array(records).to_string()
    }

    /// Events dropped because the queue held `EVENT_CAPACITY` untaken ones.
    pub fn ball_events_dropped(&self) -> u64 {
        self.ball_dynamics.dropped
    }

    /// Number of surfaces and segments the ball touched in the last step.
    pub fn ball_touching(&self) -> usize {
        self.ball_dynamics.touching.len()
    }

    fn ball_event_record(&self, e: &BallEvent) -> BallEventRecord {
        let (kind, segment, part, reason) = match e.kind {
            BallEventKind::Contact(c) => {
                let (segment, part) = match c {
                    Collider::Body(i) => (self.model.bodies[i].name.clone(), self.ball_dynamics.part[i]),
                    Collider::Torso(_) => ("torso".to_string(), "torso"),
                    Collider::Stool(0) => ("stool_seat".to_string(), "stool"),
                    Collider::Stool(_) => ("stool_leg".to_string(), "stool"),
                    Collider::Floor => ("floor".to_string(), "floor"),
                    Collider::Slope(_) => ("slope".to_string(), "slope"),
                    Collider::Cannon(_) => ("cannon".to_string(), "cannon"),
                };
                ("contact", segment, part, "")
            }
            BallEventKind::Miss(reason) => ("miss", String::new(), "", reason.as_str()),
        };
        BallEventRecord { kind, time: e.time, segment, part, reason, point: e.point.into(), speed: e.speed, impulse: e.impulse.into(), shot: e.shot }
    }
}
