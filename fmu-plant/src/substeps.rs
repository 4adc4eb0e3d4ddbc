//! How every plant splits a communication step, from its three numerics parameters.
//!
//! - `adaptive = true`: Bogacki–Shampine 3(2) sub-steps under error control
//!   ([`hydraulics::adaptive`]), each state weighed against `rel_tol · (scale + |x|)` with the
//!   plant's stated scale of that state (default `rel_tol` [`REL_TOL`]).
//! - `adaptive = false`, the default: equal RK4 sub-steps no longer than `max_substep` nor
//!   `1/λ_max`, the plant's estimate of its stiffest mode, as the plants had before error
//!   control.
//!
//! Why fixed is still the default: on every scenario the adaptive mode at [`REL_TOL`] agrees
//! with the fixed reference within the rule of `tests/test_substeps.py`, except for the
//! loops that follow the plant's last digits. These are the paper-condition barrier-law
//! trenches, which chatter at their 0.1 ms sample, and seed 004's network-compensated feedback
//! linearisation. At a tolerance tight enough for those, the adaptive mode costs what the
//! fixed one does. Every committed result is a fixed-mode result; the measurements are in
//! docs/numerics.md.

use fmu_core::{Values, VariableSet};
use hydraulics::{StepMemory, Substeps};

/// The default relative tolerance of the adaptive sub-steps. Chosen by accuracy, before any
/// ranking was looked at: at 1e-6 the seed-002 AC and BLBAC leave the rule of
/// docs/numerics.md, at 1e-7 they are inside it.
pub const REL_TOL: f64 = 1e-7;

/// A plant's numerics parameters, read once per call.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Numerics {
    /// Error-controlled sub-steps (true) or fixed RK4 sub-steps.
    pub adaptive: bool,
    /// The relative tolerance of the adaptive mode.
    pub rel_tol: f64,
    /// The longest fixed sub-step (s).
    pub max_substep: f64,
}

impl Numerics {
    /// The plant's three parameters `adaptive`, `rel_tol` and `max_substep` (s).
    pub fn read<V: VariableSet>(
        values: &Values<V>,
        adaptive: V,
        rel_tol: V,
        max_substep: V,
    ) -> Numerics {
        Numerics {
            adaptive: values.boolean(adaptive),
            rel_tol: values.real(rel_tol),
            max_substep: values.real(max_substep),
        }
    }

    /// Fixed RK4 sub-steps of at most `max_substep` (s).
    pub fn fixed(max_substep: f64) -> Numerics {
        Numerics {
            adaptive: false,
            rel_tol: 0.0,
            max_substep,
        }
    }

    /// The sub-step rule of one call, from the plant's estimate of its stiffest mode (1/s) and
    /// its states' scales (each in its state's unit). The estimate is evaluated only where it
    /// is used: always in fixed mode, and in adaptive mode only for the first trial sub-step,
    /// when `memory` holds no proposal yet.
    ///
    /// # Errors
    /// The estimate's error (a state the plant cannot evaluate).
    pub fn rule<const N: usize>(
        &self,
        memory: StepMemory,
        stiff_rate: impl FnOnce() -> Result<f64, String>,
        scale: [f64; N],
    ) -> Result<Substeps<N>, String> {
        let fixed = || stiff_rate().map(|rate| self.max_substep.min(1.0 / rate));
        Ok(if !self.adaptive {
            Substeps::Fixed {
                max_substep: fixed()?,
            }
        } else {
            let first = if memory.next > 0.0 {
                memory.next
            } else {
                fixed()?
            };
            Substeps::Adaptive {
                rel: self.rel_tol,
                scale,
                first,
            }
        })
    }
}
