//! Sight, as `Simulation` methods the bindings wrap: the eyes' angles and saccade targets, the
//! ball, the retinas and lighting, and each eye's ONV rendered from the current pose.
//!
//! Rendering never touches the dynamics: it only reads the pose (forward kinematics into the
//! state's workspace, which every step recomputes anyway), so the physics digest is the same
//! with or without it.

use super::layout::{eye_seed, RetinaLayout, RetinaParams};
use super::onv::render_onv;
use super::raycast::{Scene, Viewpoint};
use super::render_path::RenderPath;
use super::saccade::EyeMotion;
use super::shading::{Lights, Material};
use crate::dynamics::kinematics::forward_kinematics;
use crate::error::{SimError, SimResult};
use crate::sim::Simulation;
use crate::spatial::{Mat3, Vec3};
use crate::world::ball::Ball;
use crate::world::geometry::Shape;
use crate::world::room::{floor, stool, World};

/// One eye's view of the scene at the current pose: what both raycasters render.
pub(crate) struct EyeView<'a> {
    /// The scene (world, m).
    pub scene: &'a Scene,
    /// The scene seen from the pupil.
    pub view: &'a Viewpoint,
    /// Eye → world rotation (columns: left, up, gaze).
    pub eye_to_world: Mat3,
    /// The ball's scene index, if there is a ball.
    pub ball: Option<usize>,
    /// The eye's retina.
    pub layout: &'a RetinaLayout,
}

impl Simulation {
    /// Index of the eye called `name` ("left" or "right").
    pub fn eye_index(&self, name: &str) -> SimResult<usize> {
        self.model.eyes.iter().position(|e| e.name == name).ok_or_else(|| {
            let names: Vec<&str> = self.model.eyes.iter().map(|e| e.name.as_str()).collect();
            SimError::invalid("eye", format!("'{name}'"), &format!("one of {}", names.join(", ")))
        })
    }

    /// The ball.
    pub fn ball(&self) -> &Ball {
        &self.vision.world.ball
    }
    /// Places the ball: position (m), velocity (m/s), radius (m, ≥ 0; 0 = no ball). From
    /// there it flies under gravity and bounces (`world::ball_dynamics`); a non-zero velocity
    /// opens a new shot for the miss rule. The colour is kept.
    pub fn set_ball(&mut self, position: [f64; 3], velocity: [f64; 3], radius: f64) -> SimResult<()> {
        let color = self.vision.world.ball.color;
        self.vision.world.ball = Ball { color, ..Ball::new(position, velocity, radius)? };
        self.ball_dynamics.placed(velocity.iter().any(|v| *v != 0.0), self.time);
        Ok(())
    }
    /// Sets the ball's colour (RGB, each in [0, 1]; default `DEFAULT_BALL_COLOR`, red).
    pub fn set_ball_color(&mut self, color: [f64; 3]) -> SimResult<()> {
        Ball::check_color(color)?;
        self.vision.world.ball.color = color;
        Ok(())
    }
    /// The world (ball, slopes), mutable: e.g. `world_mut().add_slope(..)`.
    pub fn world_mut(&mut self) -> &mut World {
        &mut self.vision.world
    }

    /// (θ, φ) of eye `name` (rad; θ toward the human's left, φ up).
    pub fn eye_angles(&self, name: &str) -> SimResult<(f64, f64)> {
        let e = &self.vision.eyes[self.eye_index(name)?];
        Ok((e.theta, e.phi))
    }
    /// Turns eye `name` to (θ, φ) (rad, finite, within ±π/2) at once (a saccade in flight is dropped).
    pub fn set_eye_angles(&mut self, name: &str, theta: f64, phi: f64) -> SimResult<()> {
        let i = self.eye_index(name)?;
        self.vision.eyes[i].set_angles(theta, phi)?;
        self.vision.saccades[i] = None;
        Ok(())
    }
    /// Sets eye `name`'s saccade target (rad); the steps move it there by the eye motion
    /// (`set_eye_motion`: at ≤ 900°/s by default).
    pub fn set_eye_target(&mut self, name: &str, theta: f64, phi: f64) -> SimResult<()> {
        let i = self.eye_index(name)?;
        self.vision.eyes[i].set_target(theta, phi)
    }
    /// How both eyes move to their targets (retina/saccade.rs): the thesis's constant speed
    /// (the default) or main-sequence saccades. Kept by `reset`.
    pub fn eye_motion(&self) -> EyeMotion {
        self.vision.eye_motion
    }
    /// Sets the eye motion; a saccade in flight is dropped, the eyes stay where they are.
    pub fn set_eye_motion(&mut self, motion: EyeMotion) {
        self.vision.set_eye_motion(motion);
    }

    /// The retina of eye `name`.
    pub fn retina_layout(&self, name: &str) -> SimResult<&RetinaLayout> {
        Ok(&self.vision.layouts[self.eye_index(name)?])
    }
    /// Redraws both retinas with `params` from `seed` (eye e gets `eye_seed(seed, e)`).
    pub fn set_retina(&mut self, params: RetinaParams, seed: u64) -> SimResult<()> {
        params.validate()?;
        self.vision.seed = seed;
        self.vision.layouts = (0..self.model.eyes.len()).map(|e| RetinaLayout::generate(&params, eye_seed(seed, e))).collect();
        Ok(())
    }
    /// Sets the lights and background and the reflection depth (0 = none, at most 4).
    pub fn set_lighting(&mut self, lights: Lights, reflection_depth: u32) -> SimResult<()> {
        if reflection_depth > 4 {
            return Err(SimError::invalid("reflection depth", reflection_depth, "an integer in 0..=4"));
        }
        self.vision.scene.lights = lights;
        self.vision.scene.reflection_depth = reflection_depth;
        Ok(())
    }

    /// World pupil position (m) and eye → world rotation (columns: left, up, gaze) of eye `i`;
    /// needs `forward_kinematics` for the current q.
    fn eye_pose(&self, i: usize) -> (Vec3, Mat3) {
        let mount = &self.model.eyes[i];
        let x = &self.data.x_world[mount.body];
        let rotation = x.rot.transpose() * self.vision.eyes[i].rotation();
        let center = x.inv_apply_point(&mount.center);
        (center + rotation.column(2) * mount.radius, rotation)
    }

    /// Pupil (pinhole) of eye `name` in the world (m).
    pub fn pupil(&mut self, name: &str) -> SimResult<[f64; 3]> {
        let i = self.eye_index(name)?;
        forward_kinematics(&self.model, &mut self.data, &self.q);
        Ok(self.eye_pose(i).0.into())
    }

    /// Gaze direction (world unit vector, the optical axis) of eye `name`.
    pub fn gaze(&mut self, name: &str) -> SimResult<[f64; 3]> {
        let i = self.eye_index(name)?;
        forward_kinematics(&self.model, &mut self.data, &self.q);
        Ok(self.eye_pose(i).1.column(2).into_owned().into())
    }

    /// World unit ray directions of every `stride`-th photoreceptor of eye `name` (stride ≥ 1),
    /// 3 per photoreceptor: for drawing the rays.
    pub fn photoreceptor_directions(&mut self, name: &str, stride: usize) -> SimResult<Vec<f64>> {
        let i = self.eye_index(name)?;
        if stride == 0 {
            return Err(SimError::invalid("stride", stride, "an integer ≥ 1"));
        }
        forward_kinematics(&self.model, &mut self.data, &self.q);
        let (_, rotation) = self.eye_pose(i);
        Ok(self.vision.layouts[i].directions.iter().step_by(stride).flat_map(|d| <[f64; 3]>::from(rotation * d)).collect())
    }

    /// Rebuilds the ray-traced scene for the current pose: body capsules, fixed capsules,
    /// stool, floor, slopes, cannon, ball.
    fn build_scene(&mut self) {
        forward_kinematics(&self.model, &mut self.data, &self.q);
        let scene = &mut self.vision.scene;
        scene.clear();
        for (body, x) in self.model.bodies.iter().zip(&self.data.x_world) {
            if let Some(c) = body.shape {
                scene.push(Shape::Capsule { a: x.inv_apply_point(&c.a), b: x.inv_apply_point(&c.b), radius: c.radius }, Material::BODY);
            }
        }
        for c in &self.model.fixed_shapes {
            scene.push(Shape::Capsule { a: c.a, b: c.b, radius: c.radius }, Material::BODY);
        }
        for shape in stool() {
            scene.push(shape, Material::WOOD);
        }
        scene.push(floor(), Material::FLOOR);
        for slope in &self.vision.world.slopes {
            scene.push(*slope, Material::SLOPE);
        }
        if self.vision.world.cannon.present {
            for shape in self.vision.world.cannon.shapes() {
                scene.push(shape, Material::CANNON);
            }
        }
        let ball = &self.vision.world.ball;
        self.vision.ball_index = (ball.radius > 0.0).then(|| scene.push(Shape::Sphere { center: ball.position, radius: ball.radius }, Material { color: ball.color, ..Material::BALL }));
    }

    /// Builds the scene for the current pose and eye `i`'s viewpoint: the inputs of both raycasters.
    pub(crate) fn prepare_view(&mut self, i: usize) -> EyeView<'_> {
        self.build_scene();
        let (pupil, rotation) = self.eye_pose(i);
        let vision = &mut self.vision;
        let layout = &vision.layouts[i];
        let widest = layout.apertures.last().copied().unwrap_or(0.0);
        vision.scene.viewpoint_within(pupil, rotation.column(2).into_owned(), 0.5 * layout.params.field_of_view + widest, &mut vision.view);
        EyeView { scene: &vision.scene, view: &vision.view, eye_to_world: rotation, ball: vision.ball_index, layout: &vision.layouts[i] }
    }

    /// Renders eye `name`'s Optic Nerve Vector (RGB interleaved, len 3 × photoreceptors) into
    /// `out` at the current pose, ball and eye angles, on the path `render_path` picks.
    pub fn render_onv(&mut self, name: &str, out: &mut [f32]) -> SimResult<()> {
        let i = self.eye_index(name)?;
        let n = 3 * self.vision.layouts[i].len();
        if out.len() != n {
            return Err(SimError::invalid("onv buffer length", out.len(), &format!("{n}")));
        }
        if self.render_onv_gpu(i, out)? {
            return Ok(());
        }
        let v = self.prepare_view(i);
        render_onv(v.scene, v.view, &v.eye_to_world, v.layout, v.ball, out);
        Ok(())
    }

    /// Chooses the raycaster (default `Auto`: the GPU for large retinas where there is one).
    pub fn set_render_path(&mut self, path: RenderPath) {
        self.vision.render_path = path;
    }

    /// The raycaster choice.
    pub fn render_path(&self) -> RenderPath {
        self.vision.render_path
    }

    /// Eye `name`'s Optic Nerve Vector, freshly allocated (len 10,800 for the default retina).
    pub fn onv(&mut self, name: &str) -> SimResult<Vec<f32>> {
        let i = self.eye_index(name)?;
        let mut out = vec![0.0; 3 * self.vision.layouts[i].len()];
        self.render_onv(name, &mut out)?;
        Ok(out)
    }

    /// FNV-1a digest of the exact bits of both eyes' ONVs (left then right): native and wasm
    /// must agree (`tests/golden_onv_digest.txt`).
    pub fn onv_digest(&mut self) -> SimResult<u64> {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let names: Vec<String> = self.model.eyes.iter().map(|e| e.name.clone()).collect();
        for name in names {
            for x in self.onv(&name)? {
                for byte in x.to_bits().to_le_bytes() {
                    h ^= byte as u64;
                    h = h.wrapping_mul(0x0000_0100_0000_01b3);
                }
            }
        }
        Ok(h)
    }
}

#[cfg(not(feature = "gpu"))]
impl Simulation {
    /// Built without the `gpu` feature: the CPU renders, and forcing the GPU is an error.
    pub(crate) fn render_onv_gpu(&mut self, _i: usize, _out: &mut [f32]) -> SimResult<bool> {
        match self.vision.render_path {
            RenderPath::Gpu => Err(SimError::invalid("render path", "Gpu", "Auto or Cpu (built without the `gpu` feature)")),
            _ => Ok(false),
        }
    }
}
