//! Units the plants need that `fmu_core::units` does not have (yet).
//!
//! Base-unit exponents (kg, m, s, A, K, mol, cd, rad).

use fmu_core::units::{DisplayUnit, Unit};

/// Linear line resistance, pressure drop per volume flow: Pa/(m3/s) = Pa.s/m3 = kg/(m4.s).
pub const PA_S_PER_M3: Unit = Unit {
    name: "Pa.s/m3",
    base: [1, -4, -1, 0, 0, 0, 0, 0],
    display: &[DisplayUnit {
        name: "bar/(L/min)",
        // 1 Pa.s/m3 = 1e-5 bar per (6e4 L/min) = 1e-5/6e4 bar/(L/min).
        factor: 1e-5 / 6e4,
        offset: 0.0,
    }],
};

/// Kinematic viscosity, m2/s (display mm2/s = cSt).
pub const M2_PER_S: Unit = Unit {
    name: "m2/s",
    base: [0, 2, -1, 0, 0, 0, 0, 0],
    display: &[DisplayUnit {
        name: "mm2/s",
        factor: 1e6,
        offset: 0.0,
    }],
};

/// Relative change per kelvin, 1/K.
pub const PER_K: Unit = Unit {
    name: "1/K",
    base: [0, 0, 0, 0, -1, 0, 0, 0],
    display: &[],
};

/// Relative change per volt of command, 1/V (V = kg.m2/(s3.A)).
pub const PER_V: Unit = Unit {
    name: "1/V",
    base: [-1, -2, 3, 1, 0, 0, 0, 0],
    display: &[],
};
