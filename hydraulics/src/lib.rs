//! Shared physics for the hydraulic plants: a fixed-step integrator, orifice flow, and the small
//! signal elements (first-order lag, saturation, dead zone) that valve and cylinder models use.
//! For the multi-joint plants: planar n-link Lagrange mechanics ([`arm`]), cylinder hinge
//! geometry with four-bar linkages ([`hinge`]), differential-cylinder chambers and end stops
//! ([`cylinder`]), and independent-metering valves with pressure limits ([`valve`]). The
//! nominal models that a plant and its controllers share: the seed-001 manipulator
//! ([`manipulator`]) and the seed-003 boom linkage ([`boom003`]).
//!
//! Everything here is a pure function of its arguments: no allocation, no hidden state, no
//! panics. A plant keeps its own state array and passes it in, so the plant struct stays the
//! whole state of the FMU (see `fmu_core::Model`).

pub mod adaptive;
pub mod arm;
pub mod boom003;
pub mod cylinder;
pub mod friction;
pub mod hinge;
pub mod integrate;
pub mod ludv;
pub mod manipulator;
pub mod oil;
pub mod orifice;
pub mod signal;
pub mod valve;

pub use adaptive::{advance, StepMemory, Substeps, Work};
pub use integrate::{integrate, rk4_step, SubSteps, MAX_SUBSTEPS};
pub use orifice::{orifice_flow, orifice_line_flow, reg_sqrt};
pub use signal::{dead_zone, lag_rate, lag_step, saturate, sign, uniform_noise};
