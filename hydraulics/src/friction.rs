//! Cylinder seal friction: Coulomb friction with a Stribeck breakaway peak, regularised at zero
//! speed so that an explicit integrator can step through it.
//!
//! ```text
//! F(v) = F_C (1 + (k_brk − 1) exp(−(v / v_s)²)) tanh(v / v_reg)       (N, v in m/s)
//! ```
//!
//! `F_C` the Coulomb force, `k_brk` the breakaway-to-Coulomb ratio, `v_s` the Stribeck velocity
//! of the peak, `v_reg` the velocity of the tanh regularisation (well below `v_s`). The viscous
//! part is the plant's own (each plant already has a viscous B). The shape and the figures
//! `k_brk` = 1.2, `v_s` = 0.01 m/s are those of a cylinder friction model in common use for
//! excavator cylinders (docs/modeling.md, "Rig effects: friction, leakage, valve lag").

use serde::{Deserialize, Serialize};

/// The Stribeck seal friction of one cylinder.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Stribeck {
    /// Coulomb force F_C (N); 0 switches the friction off.
    pub f_coulomb: f64,
    /// Breakaway-to-Coulomb ratio k_brk (1), at least 1.
    pub k_breakaway: f64,
    /// Stribeck velocity v_s of the breakaway peak (m/s).
    pub v_stribeck: f64,
    /// Regularisation velocity v_reg at zero speed (m/s).
    pub v_reg: f64,
}

impl Stribeck {
    /// The friction force (N) at piston velocity `v` (m/s), of the sign of `v` (it opposes the
    /// motion when subtracted from the driving force); exactly 0 when `f_coulomb` is 0.
    pub fn force(&self, v: f64) -> f64 {
        if self.f_coulomb == 0.0 {
            return 0.0;
        }
        let peak = 1.0 + (self.k_breakaway - 1.0) * (-(v / self.v_stribeck).powi(2)).exp();
        self.f_coulomb * peak * (v / self.v_reg).tanh()
    }

    /// The steepest slope |dF/dv| (N·s/m), at zero speed: `F_C k_brk / v_reg`, for the
    /// integrators' stiffness estimates. 0 when off.
    pub fn max_slope(&self) -> f64 {
        if self.f_coulomb == 0.0 {
            0.0
        } else {
            (self.f_coulomb * self.k_breakaway / self.v_reg).abs()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const F: Stribeck = Stribeck {
        f_coulomb: 25.0,
        k_breakaway: 1.2,
        v_stribeck: 0.01,
        v_reg: 1e-3,
    };

    /// Odd in v, zero at rest, the breakaway peak of about k_brk F_C a few v_reg from zero,
    /// falling monotonically to F_C well beyond v_s (the negative-slope Stribeck branch).
    #[test]
    fn sign_peak_and_stribeck_fall() {
        assert_eq!(F.force(0.0), 0.0);
        for v in [1e-4, 1e-3, 5e-3, 0.02, 0.1] {
            assert!(F.force(v) > 0.0);
            assert_eq!(F.force(-v), -F.force(v));
        }
        let peak = F.force(3e-3);
        assert!(peak > 28.5 && peak < 30.0, "{peak}");
        assert!((F.force(0.1) - 25.0).abs() < 1e-6);
        let mut last = peak;
        for k in 1..20 {
            let f = F.force(3e-3 + 1.5e-3 * k as f64);
            assert!(f < last + 1e-12, "{k}: {f} > {last}");
            last = f;
        }
        // The slope at zero is the bound the stiffness estimates use.
        let slope = (F.force(1e-9) - F.force(-1e-9)) / 2e-9;
        assert!((slope - F.f_coulomb * F.k_breakaway / F.v_reg).abs() < 1e-3 * slope);
        assert!(slope <= F.max_slope() * (1.0 + 1e-9));
    }

    #[test]
    fn off_is_exactly_zero() {
        let off = Stribeck {
            f_coulomb: 0.0,
            ..F
        };
        assert_eq!((off.force(0.03), off.max_slope()), (0.0, 0.0));
    }
}
