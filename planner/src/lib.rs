//! Trajectory planning of seed 000 (Sec. III of the paper): the Table-2 trenching key points
//! (boom, stick, bucket angles) joined by a quintic non-uniform B-spline with zero velocity and
//! acceleration at both ends; the time intervals `h_i` between key points are the decision
//! variables, chosen by the standard sparrow search algorithm (SSA), by the paper's improved one
//! (ISSA), or left uniform (the unoptimised case).
//!
//! * [`bspline`]: knot vector, interpolation, exact derivatives, peaks and integrals.
//! * [`problem`]: key points, limits (eq. (14)), objectives (eq. (13)), the combined fitness
//!   (weighted sum of normalised objectives + penalty) and why.
//! * [`sparrow`]: SSA and ISSA (eqs. (5)–(12), Sec. V-A settings).
//! * [`plan`]: one trajectory, its 1 ms CSV for the reference FMU and its JSON summary.
//! * [`compare`]: the ISSA-vs-SSA study over seeds, with the paper's claims as bands.
//! * [`reference`]: the reference optima (multi-start Nelder–Mead in the scale-optimal form).
//! * [`study`]: convergence curves, budget sweep, operator readings and ablation against the
//!   reference optima.
//! * [`stats`]: medians, quantiles, Mann–Whitney U.
//!
//! # Determinism
//!
//! A seed gives the same bits on every machine: the random numbers come from ChaCha8 through
//! our own conversions ([`rng`]); `exp`, `log`, `cos`, `tan`, `cbrt`, `erfc` come from the
//! pure-Rust `libm` crate rather than the platform's C library; everything else is `+ − × ÷`,
//! `sqrt`, `floor` (correctly rounded in IEEE 754); Rust does not fuse multiply-adds on its own,
//! and the code calls no `mul_add` nor `powi`/`powf`. Sorting breaks ties by index. Each run
//! is sequential; the studies ([`study`]) spread independent runs over threads and collect
//! them by index, so the thread count changes no result. Release and debug builds give the same results (a test checks the
//! committed, release-made data from a debug build).

pub mod bspline;
pub mod compare;
pub mod plan;
pub mod problem;
pub mod reference;
pub mod rng;
pub mod sparrow;
pub mod stats;
pub mod study;
