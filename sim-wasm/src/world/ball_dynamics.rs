//! The ball's dynamics, stepped after the body in every physics step: free flight under
//! gravity, impulsive contacts with the room (floor, stool, slopes), the cannon and the body's
//! capsules (the ones the retina ray-traces, so what deflects the ball is what is seen), and
//! the event queue (`contact`, `miss`).
//!
//! **Contact model: impulses, not penalty springs.** A 15 m/s ball stopped by a penalty spring
//! stiff enough to keep penetration to a few mm rings at ≈ 1 kHz, the step rate itself; it would
//! need sub-stepping of the whole body and would feed that stiffness into the implicit step.
//! An impact is instead resolved as one impulse p (N·s) with restitution e and Coulomb friction
//! μ: with the ball's inverse mass 1/m and the body's inverse inertia at the contact point
//! W = J M⁻¹ Jᵀ (`dynamics::point_impulse`), p solves (I/m + W) p = Δv_rel for the target
//! relative velocity (normal component −e·v_n, tangential 0), clamped to the friction cone
//! (sliding along the slip direction when |p_t| > μ p_n). The ball gains p, the body gets −p at
//! the contact point as Δq̇ = −M⁻¹Jᵀp — exactly the time integral of Jᵀf, so the generalised
//! momentum the body gains equals the momentum the ball loses, to rounding. Static surfaces
//! have W = 0. Below `BOUNCE_THRESHOLD` e = 0, so a resting ball sits still (its weight reaches
//! a supporting thigh as one small impulse per step). Overlap left after a step is removed by
//! moving the ball alone along the normal, which changes no momentum.
//!
//! **No tunnelling.** Contacts are found by overlap (closest points, `sphere_contact`) after
//! each ball sub-step; the ball travels at most `MAX_SUBSTEP_TRAVEL` (and ¼ of its radius)
//! per sub-step, the body is held at its end-of-step pose. To pass through a segment the
//! ball's centre would have to cross the capsule's axis within one sub-step, a relative
//! travel of 2(r_ball + r_capsule) ≥ 0.216 m for the default ball: at 15 m/s and dt = 1 ms
//! the ball moves 15 mm per step (two 7.5 mm sub-steps), a punching hand ≲ 10 mm.
//!
//! **Miss rule.** A shot opens with `fire_cannon` or `set_ball` with a non-zero velocity and
//! closes at the first step the ball touches a limb segment (arm or leg: a hit, no event beyond
//! the contact) or with one `miss` event when, before that, (a) its centre is behind the
//! human's coronal plane, z < `MISS_PLANE_Z` (behind the back of the trunk), reason "behind";
//! (b) it leaves the region |x| ≤ `BOUND_HALF_WIDTH`, y ≤ `BOUND_HEIGHT`, z ≤ `BOUND_FAR_Z`,
//! reason "out_of_bounds"; (c) it is touching something while slower than `REST_SPEED`,
//! reason "rest" (e.g. fell on the floor, or on the lap after striking the chest or head); or
//! (d) `MAX_SHOT_TIME` has passed since the shot, reason "timeout" (e.g. still bouncing on
//! the floor after striking the chest). Every shot thus resolves within `MAX_SHOT_TIME`.

use super::ball::{Ball, BALL_FRICTION, BALL_MASS, BODY_RESTITUTION, BOUNCE_THRESHOLD, HARD_RESTITUTION};
use super::ball_event::{BallEvent, BallEventKind, Collider, MissReason};
use super::cannon::CANNON_SHAPE_COUNT;
use super::geometry::Shape;
use super::room::{floor, stool};
use super::sphere_contact::sphere_contact;
use crate::dynamics::kinematics::forward_kinematics;
use crate::sim::Simulation;
use crate::spatial::{Mat3, Vec3};

/// Surfaces closer than this (m) count as touching (a resting ball stays in contact).
pub const CONTACT_MARGIN: f64 = 1e-3;
/// Longest ball travel in one sub-step (m); also at most ¼ of the ball's radius.
pub const MAX_SUBSTEP_TRAVEL: f64 = 0.01;
/// Most ball sub-steps per physics step.
pub const MAX_SUBSTEPS: usize = 64;
/// The miss plane: a ball centre at z below this (m) has passed behind the human.
pub const MISS_PLANE_Z: f64 = -0.25;
/// Bounding region of a shot: |x| ≤ this (m) ...
pub const BOUND_HALF_WIDTH: f64 = 5.0;
/// ... y ≤ this (m) ...
pub const BOUND_HEIGHT: f64 = 10.0;
/// ... z ≤ this (m).
pub const BOUND_FAR_Z: f64 = 8.0;
/// A touching ball slower than this (m/s) is at rest.
pub const REST_SPEED: f64 = 0.05;
/// A shot not resolved this long (s) after it was fired is a miss ("timeout").
pub const MAX_SHOT_TIME: f64 = 3.0;
/// Impulse (N·s) on the ball at a static surface of normal `n` for the ball velocity `v`.
fn static_impulse(v: &Vec3, n: &Vec3, restitution: f64) -> Vec3 {
    let vn = v.dot(n);
    if vn >= 0.0 {
        return Vec3::zeros();
    }
    let e = if -vn > BOUNCE_THRESHOLD { restitution } else { 0.0 };
    let dvn = -(1.0 + e) * vn;
    let vt = v - n * vn;
    let slip = vt.norm();
    let dvt = if slip > 0.0 { vt * -(BALL_FRICTION * dvn / slip).min(1.0) } else { Vec3::zeros() };
    (n * dvn + dvt) * BALL_MASS
}

/// Impulse (N·s) on the ball against a body of inverse inertia `w` (1/kg) at the contact, for
/// the relative velocity `v_rel` and the normal `n`: sticking if the friction cone allows.
fn body_impulse(v_rel: &Vec3, n: &Vec3, w: &Mat3) -> Vec3 {
    let vn = v_rel.dot(n);
    if vn >= 0.0 {
        return Vec3::zeros();
    }
    let e = if -vn > BOUNCE_THRESHOLD { BODY_RESTITUTION } else { 0.0 };
    let dvn = -(1.0 + e) * vn;
    let vt = v_rel - n * vn;
    let k = Mat3::identity() / BALL_MASS + w;
    let Some(k_chol) = k.cholesky() else { return static_impulse(v_rel, n, BODY_RESTITUTION) };
    let stick = k_chol.solve(&(n * dvn - vt));
    let pn = stick.dot(n);
    let pt = stick - n * pn;
    if pt.norm() <= BALL_FRICTION * pn {
        return stick;
    }
    let slip = vt.norm();
    let t = if slip > 1e-12 { vt / slip } else { -pt / pt.norm() };
    let dir = n - t * BALL_FRICTION;
    let denom = n.dot(&(k * dir));
    if denom > 0.0 {
        dir * (dvn / denom)
    } else {
        n * (dvn / n.dot(&(k * n)))
    }
}

impl Simulation {
    /// One physics step of the ball (after the body's): sub-steps of free flight, contacts,
    /// impulses into q̇, events and the miss rule. Allocates nothing.
    pub(crate) fn step_ball(&mut self) {
        let bd = &mut self.ball_dynamics;
        std::mem::swap(&mut bd.touching, &mut bd.touched_before);
        bd.touching.clear();
        let mut ball = self.vision.world.ball;
        if !(ball.radius > 0.0) {
            return;
        }
        let (g, dt, r) = (self.model.gravity, self.dt, ball.radius);
        let travel = ball.velocity.norm() * dt + 0.5 * g.norm() * dt * dt;
        let substeps = ((travel / MAX_SUBSTEP_TRAVEL.min(0.25 * r)).ceil() as usize).clamp(1, MAX_SUBSTEPS);
        let h = dt / substeps as f64;
        let near = self.ball_dynamics.chains.iter().any(|(o, reach)| (ball.position - o).norm() < reach + r + travel + CONTACT_MARGIN);
        if near {
            forward_kinematics(&self.model, &mut self.data, &self.q);
        }
        let mut factorised = None;
        for _ in 0..substeps {
            ball.fly(h, &g);
            self.touch_static(&mut ball, Collider::Floor, &floor(), HARD_RESTITUTION);
            for (k, shape) in stool().iter().enumerate() {
                self.touch_static(&mut ball, Collider::Stool(k), shape, HARD_RESTITUTION);
            }
            for k in 0..self.vision.world.slopes.len() {
                let slope = self.vision.world.slopes[k];
                self.touch_static(&mut ball, Collider::Slope(k), &slope, HARD_RESTITUTION);
            }
            if self.vision.world.cannon.present {
                let shapes: [Shape; CANNON_SHAPE_COUNT] = self.vision.world.cannon.shapes();
                for (k, shape) in shapes.iter().enumerate() {
                    self.touch_static(&mut ball, Collider::Cannon(k), shape, HARD_RESTITUTION);
                }
            }
            for k in 0..self.model.fixed_shapes.len() {
                let c = self.model.fixed_shapes[k];
                self.touch_static(&mut ball, Collider::Torso(k), &Shape::Capsule { a: c.a, b: c.b, radius: c.radius }, BODY_RESTITUTION);
            }
            if near {
                for i in 0..self.model.nv() {
                    let Some(c) = self.model.bodies[i].shape else { continue };
                    let x = &self.data.x_world[i];
                    let shape = Shape::Capsule { a: x.inv_apply_point(&c.a), b: x.inv_apply_point(&c.b), radius: c.radius };
                    self.touch_body(&mut ball, i, &shape, &mut factorised);
                }
            }
        }
        if !(ball.position.iter().chain(ball.velocity.iter()).all(|x| x.is_finite())) {
            self.warnings.push(format!("ball state became non-finite at t = {:.4} s; the ball was reset to rest", self.time));
            ball = Ball { color: ball.color, radius: ball.radius, ..Ball::default() };
        }
        self.vision.world.ball = ball;
        self.close_shot(&ball);
    }

    /// Contact of the ball with a static `shape`: push-out, impulse, touch record.
    fn touch_static(&mut self, ball: &mut Ball, collider: Collider, shape: &Shape, restitution: f64) {
        if let Some((centre, bound)) = shape.bounds() {
            let reach = bound + ball.radius + CONTACT_MARGIN;
            if (ball.position - centre).norm_squared() > reach * reach {
                return;
            }
        }
        let c = sphere_contact(shape, &ball.position, ball.radius);
        if c.gap >= CONTACT_MARGIN {
            return;
        }
        if c.gap < 0.0 {
            ball.position += c.normal * -c.gap;
        }
        let speed = -ball.velocity.dot(&c.normal);
        let p = static_impulse(&ball.velocity, &c.normal, restitution);
        ball.velocity += p / BALL_MASS;
        self.ball_dynamics.touch(collider, c.point, speed, p, self.time);
    }

    /// Contact of the ball with body `i`'s capsule `shape` (world): the impulse enters q̇.
    /// `factorised` is M(q)'s factorisation status, computed at the first body contact of the step.
    fn touch_body(&mut self, ball: &mut Ball, i: usize, shape: &Shape, factorised: &mut Option<bool>) {
        let c = sphere_contact(shape, &ball.position, ball.radius);
        if c.gap >= CONTACT_MARGIN {
            return;
        }
        if c.gap < 0.0 {
            ball.position += c.normal * -c.gap;
        }
        let ok = *factorised.get_or_insert_with(|| self.ball_dynamics.impulse.factorise(&self.model, &mut self.data, &self.q).is_ok());
        // A body whose mass matrix cannot be factorised (never for a valid state) acts as a wall.
        let (v_body, w) = if ok { self.ball_dynamics.impulse.at_point(&self.model, &self.data, i, &c.point, &self.qd) } else { (Vec3::zeros(), Mat3::zeros()) };
        let v_rel = ball.velocity - v_body;
        let p = body_impulse(&v_rel, &c.normal, &w);
        ball.velocity += p / BALL_MASS;
        if ok {
            self.ball_dynamics.impulse.apply(&-p, &mut self.qd);
        }
        self.ball_dynamics.touch(Collider::Body(i), c.point, -v_rel.dot(&c.normal), p, self.time);
    }

    /// The miss rule (module docs) at the end of a ball step.
    fn close_shot(&mut self, ball: &Ball) {
        let bd = &mut self.ball_dynamics;
        if !bd.open_shot {
            return;
        }
        if bd.touching.iter().any(|c| bd.is_limb(c)) {
            bd.open_shot = false;
            return;
        }
        let p = ball.position;
        let speed = ball.velocity.norm();
        let reason = if p.z < MISS_PLANE_Z {
            Some(MissReason::Behind)
        } else if p.x.abs() > BOUND_HALF_WIDTH || p.y > BOUND_HEIGHT || p.z > BOUND_FAR_Z {
            Some(MissReason::OutOfBounds)
        } else if speed < REST_SPEED && !bd.touching.is_empty() {
            Some(MissReason::Rest)
        } else if self.time - bd.shot_time > MAX_SHOT_TIME {
            Some(MissReason::Timeout)
        } else {
            None
        };
        if let Some(reason) = reason {
            bd.open_shot = false;
            let event = BallEvent { kind: BallEventKind::Miss(reason), time: self.time, point: p, speed, impulse: Vec3::zeros(), shot: bd.shots };
            bd.push(event);
        }
    }
}
