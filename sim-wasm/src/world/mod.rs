//! The world around the human: the ball and its dynamics, the cannon and its shots, the room (floor, stool,
//! optional slopes), the ray–primitive geometry and the sphere–primitive contacts.

pub mod ball;
pub mod ball_dynamics;
pub mod ball_event;
pub mod cannon;
pub mod geometry;
pub mod room;
pub mod shot;
pub mod sphere_contact;

pub use ball::Ball;
pub use ball_dynamics::BallDynamics;
pub use ball_event::{BallEvent, BallEventRecord};
pub use cannon::Cannon;
pub use geometry::{Hit, Ray, Shape};
pub use room::World;
