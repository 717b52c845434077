//! The world around the human: the ball, the room (floor, stool, optional slopes) and the ray–primitive geometry.

pub mod ball;
pub mod geometry;
pub mod room;

pub use ball::Ball;
pub use geometry::{Hit, Ray, Shape};
pub use room::World;
