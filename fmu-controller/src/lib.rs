//! Controllers and signal sources as FMI 2.0 Co-Simulation models: one module per controller.
//! Each one's FMU library is an example target in `fmus/` that only calls
//! `fmu_core::export_fmu!`; files a model reads at initialisation ship in
//! `resources/<identifier>/`.
//!
//! The servo family (seed 002: PID, BLBAC, AC) shares one interface ([`servo`]): inputs
//! `x_d`, `x_d_dot`, `x_d_ddot`, `x_d_dddot` (reference and its derivatives), `y`, `y_dot`,
//! `p_load` (plant measurements); outputs `u` (valve command, V) and `e = y - x_d` (m). All three
//! sample with the same timing ([`sampling`]); the BLBAC and AC share their adaptive
//! backstepping ([`servo002_backstep`]).
//!
//! The seed-004 cylinder family (`cyl004`: FL-analytic, FL-neural, PID, PID+FF) shares the
//! interface of [`cyl004`]: inputs `x_d`, `x_d_dot`, `x_d_ddot`, `x_d_dddot` (m, m/s, m/s2, m/s3),
//! `y`, `y_dot` (m, m/s), `p1`, `p2` (chamber pressures, Pa) and `temperature` (oil, K); outputs
//! `u` (valve command, V, +/-10 V) and `e = y - x_d` (m). The two feedback-linearisation
//! controllers share their cascade ([`cyl004_fl`]), the PIDs wrap the seed-002 PID
//! ([`cyl004_pid`]); [`oil_temperature`] is the temperature source of their scenarios.

pub mod boom003_arc;
pub mod boom003_pid;
pub mod cyl004;
pub mod cyl004_fl;
pub mod cyl004_pid;
pub mod dual;
pub mod excavator000;
pub mod excavator000_tsblf;
pub mod joint_reference;
pub mod manip001;
pub mod manip001_ac;
pub mod manip001_pi;
pub mod manip001_ppc;
pub mod mlp;
pub mod oil_temperature;
pub mod pressure_adapter;
pub mod reference;
pub mod sampling;
pub mod servo;
pub mod servo002_ac;
pub mod servo002_backstep;
pub mod servo002_blbac;
pub mod servo002_pid;
pub mod units;
