//! `Vision`: the eyes, their retinas and the world they look at, kept inside `Simulation`, with
//! the rendering workspace. The `Simulation` methods that use it are in `sight.rs`.

use super::eye::Eye;
use super::saccade::{main_sequence_step, EyeMotion, Saccade};
use super::layout::{eye_seed, RetinaLayout, RetinaParams};
use super::raycast::{Scene, Viewpoint};
use super::render_path::RenderPath;
use super::shading::Lights;
use crate::world::ball::Ball;
use crate::world::cannon::Cannon;
use crate::world::room::World;

/// Eyes, retinas, world, and the rendering workspace.
#[derive(Clone, Debug)]
pub struct Vision {
    /// The ball and the extra planes.
    pub world: World,
    /// One per `model.eyes` entry (left, right).
    pub eyes: Vec<Eye>,
    /// How the eyes move to their targets (saccade.rs); kept by `reset`.
    pub eye_motion: EyeMotion,
    /// Each eye's saccade in flight under `EyeMotion::MainSequence` (None between saccades).
    pub saccades: Vec<Option<Saccade>>,
    /// One retina per eye.
    pub layouts: Vec<RetinaLayout>,
    /// The seed the retinas were drawn from (`Human(seed)`).
    pub seed: u64,
    pub(crate) scene: Scene,
    pub(crate) view: Viewpoint,
    pub(crate) ball_index: Option<usize>,
    /// Which raycaster renders the ONVs.
    pub render_path: RenderPath,
    #[cfg(feature = "gpu")]
    pub(crate) gpu: super::gpu::slot::GpuSlot,
}

impl Vision {
    /// Vision for `eye_count` eyes with default retinas drawn from `seed`.
    pub fn new(eye_count: usize, seed: u64) -> Self {
        let params = RetinaParams::default();
        Self {
            world: World::default(),
            eyes: vec![Eye::default(); eye_count],
            eye_motion: EyeMotion::default(),
            saccades: vec![None; eye_count],
            layouts: (0..eye_count).map(|e| RetinaLayout::generate(&params, eye_seed(seed, e))).collect(),
            seed,
            scene: Scene::new(Lights::default(), 0),
            view: Viewpoint::default(),
            ball_index: None,
            render_path: RenderPath::Auto,
            #[cfg(feature = "gpu")]
            gpu: Default::default(),
        }
    }

    /// One physics step of `dt` s: the eyes saccade toward their targets by `eye_motion` (the
    /// ball is stepped by `world::ball_dynamics`).
    pub fn advance(&mut self, dt: f64) {
        match self.eye_motion {
            EyeMotion::Thesis => self.eyes.iter_mut().for_each(|e| e.advance(dt)),
            EyeMotion::MainSequence => {
                for (eye, flight) in self.eyes.iter_mut().zip(self.saccades.iter_mut()) {
                    main_sequence_step(eye, flight, dt);
                }
            }
        }
    }

    /// Sets how the eyes move (saccade.rs); a saccade in flight is dropped, the eyes stay where they are.
    pub fn set_eye_motion(&mut self, motion: EyeMotion) {
        self.eye_motion = motion;
        self.saccades.iter_mut().for_each(|s| *s = None);
    }

    /// Eyes straight ahead, the default ball, the cannon aimed level; retinas, slopes, the
    /// eye motion, the ball's colour and whether the cannon is present are kept.
    pub fn reset(&mut self) {
        self.eyes.iter_mut().for_each(|e| *e = Eye::default());
        self.saccades.iter_mut().for_each(|s| *s = None);
        self.world.ball = Ball { color: self.world.ball.color, ..Ball::default() };
        self.world.cannon = Cannon { present: self.world.cannon.present, ..Cannon::default() };
    }

    /// The scene being rendered (lights, reflection depth): read access.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }
}
