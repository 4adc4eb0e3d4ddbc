//! The papers' figures that the tests hold the scenario files (`scenarios/<seed>/<id>.toml`)
//! and the family files (`scenarios/<seed>/families/<id>.toml`) to; the files themselves
//! state the figures as printed.

use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;

/// Seed 000 (excavator000).
pub mod seed000 {
    /// End of the transient phase (s) for the paper's "error extremum in the transient and in the
    /// steady phase" (it gives no instant): two time constants of F1's 0.8 1/s decay, where F1 has
    /// fallen from 0.11 to 0.024 rad.
    pub const TRANSIENT_END: f64 = 2.5;
}

/// Seed 001 (manip001).
pub mod seed001 {
    /// Table 2 of seed 001: `(Me, μ, σ)` in deg, rows C1, C2, C3, columns boom, arm.
    pub const TABLE2: [[[f64; 3]; 2]; 3] = [
        [[1.6104, 0.6107, 0.5701], [1.6073, 0.6046, 0.5658]],
        [[0.7913, 0.2364, 0.2296], [0.7924, 0.2309, 0.2217]],
        [[0.7026, 0.2136, 0.2108], [0.7043, 0.2136, 0.2102]],
    ];

    /// The scenario id of controller `suffix` ("pi", "ppc", "ac", "ac_frozen"), noise-free
    /// (`manip001_sine_*`) or with the rig's sensor noise (`manip001_rig_*`).
    pub fn scenario_id(suffix: &str, noise: bool) -> String {
        format!("manip001_{}_{suffix}", if noise { "rig" } else { "sine" })
    }
}

/// Seed 003 (boom003).
pub mod seed003 {
    use super::DEG;

    /// The paper's peak error (rad).
    pub const PEAK_ERROR: f64 = 4.0 * DEG;
}

/// Seed 004 (cyl004).
pub mod seed004 {
    /// Table 7 (polynomial) and Table 8 (sine) of seed 004: per temperature 20, 30, 40 °C, per
    /// column (PID, PID+FF, Analytical, Neural Temp), (RMSE, highest error) in 1e-4 m.
    pub const TABLE7: [[(f64, f64); 4]; 3] = [
        [(11.0, 47.6), (3.61, 16.7), (2.47, 10.0), (1.37, 8.6)],
        [(7.05, 25.6), (2.53, 7.8), (1.45, 5.6), (1.17, 4.6)],
        [(5.77, 17.4), (2.81, 8.6), (1.30, 4.46), (1.1, 4.0)],
    ];
    pub const TABLE8: [[(f64, f64); 4]; 3] = [
        [(4.20, 9.4), (1.83, 4.2), (2.67, 6.7), (1.5, 4.3)],
        [(3.12, 5.4), (1.76, 4.5), (1.63, 5.4), (1.26, 2.8)],
        [(2.88, 5.1), (1.83, 4.5), (1.8, 4.5), (1.08, 2.4)],
    ];
}
