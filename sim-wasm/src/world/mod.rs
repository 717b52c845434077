//! The world around the human: the ball and its dynamics, the cannon and its shots, the room, and the geometry they share.

pub mod ball;
pub mod ball_data;
pub mod ball_dynamics;
pub mod ball_event;
pub mod cannon;
pub mod geometry;
pub mod room;
pub mod shot;
pub mod sphere_contact;

pub use ball::Ball;
pub use ball_data::BallDynamics;
pub use ball_event::{BallEvent, BallEventRecord};
pub use cannon::Cannon;
pub use geometry::{Hit, Ray, Shape};
pub use room::World;
