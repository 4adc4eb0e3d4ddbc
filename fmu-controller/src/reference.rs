//! A reusable reference generator: one channel `r(t)` with its first three time derivatives,
//! for controllers that need `x_d`, `ẋ_d`, `ẍ_d`, `x⃛_d` (backstepping designs use all four).
//!
//! Three modes (integer parameter `mode`); `offset` is added to the signal of every mode:
//!
//! ```text
//! 0  sum of sines     r = offset + Σ_{i=1..4} a_i sin(ω_i t + φ_i)
//! 1  point to point   r = p_start + (p_end − p_start) s((t − t_start)/T)  rising over T = duration,
//!                     held at p_end for `hold`, back to p_start over T, (repeat: held at p_start for
//!                     `hold`, and again), s(τ) = 35τ⁴ − 84τ⁵ + 70τ⁶ − 20τ⁷
//! 2  table            r = offset + table_scale · S(t), S the interpolant of one column of a CSV file
//!                     in the FMU's resources, held constant outside its time range
//! ```
//!
//! The outputs are the exact derivatives of `r` (analytic for modes 0 and 1, of the interpolant's
//! polynomial pieces for mode 2), never finite differences.
//!
//! Units. The generator itself is unit-agnostic, but FMI declares a unit per variable and the
//! scenario checker compares units along connections and axes, so the outputs are declared in
//! m, m/s, m/s2, m/s3: the unit of the servo controllers' `x_d` it feeds. Amplitudes, `offset`,
//! `p_start`, `p_end` are in that unit; a table column is converted with `table_scale` (e.g.
//! 0.001 for a column in mm).
//!
//! Timing. The generator is a source: its outputs after `step(t, h)` are those of the instant
//! `t + h`, and after initialisation those of the start time, so that a master reading them at
//! a communication point gets `r` of that point.

use fmu_core::{
    units, variables, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var,
};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// `mode`: sum of up to four sines.
pub const MODE_SINES: i32 = 0;
/// `mode`: smooth point-to-point motion (7th-order smooth step).
pub const MODE_POINT_TO_POINT: i32 = 1;
/// `mode`: interpolated table from a CSV file in the resources.
pub const MODE_TABLE: i32 = 2;

/// `interpolation`: piecewise linear (r_dot piecewise constant, r_ddot = r_dddot = 0).
pub const INTERP_LINEAR: i32 = 0;
/// `interpolation`: natural cubic spline (r, r_dot, r_ddot continuous; r_ddot = 0 at the ends).
pub const INTERP_NATURAL_SPLINE: i32 = 1;
/// `interpolation`: monotone cubic (Fritsch-Carlson, as scipy's PCHIP): no overshoot between the
/// points, r and r_dot continuous, r_ddot jumps at the points.
pub const INTERP_MONOTONE: i32 = 2;

variables! {
    /// Variables of the reference generator.
    pub enum V {
        // ----- outputs -------------------------------------------------------------------
        /// Reference r (m; the unit of the consumer's position input).
        r = Var::REAL.output().unit(&units::M).nominal(0.01),
        /// First derivative dr/dt (m/s).
        r_dot = Var::REAL.output().unit(&units::M_PER_S).nominal(0.1),
        /// Second derivative (m/s2).
        r_ddot = Var::REAL.output().unit(&units::M_PER_S2),
        /// Third derivative (m/s3).
        r_dddot = Var::REAL.output().unit(&units::M_PER_S3),

        // ----- parameters: all modes -----------------------------------------------------
        /// Signal mode: 0 = sum of sines, 1 = smooth point-to-point, 2 = table from a CSV file.
        mode = Var::integer(MODE_SINES).parameter().range(0.0, 2.0),
        /// Constant added to the signal of every mode (m).
        offset = Var::real(0.0).parameter().unit(&units::M),

        // ----- parameters: mode 0 --------------------------------------------------------
        // Defaults: sine 1 is seed 002's x_d = 60 sin(5 pi t) mm, the others are off, so the
        // FMU on its own (default experiment, any FMU checker) produces a moving, meaningful
        // signal. Scenarios still set what they use explicitly (servo_sine_pid sets mode,
        // amplitude1 and omega1), so a change of these defaults cannot change a scenario.
        /// Amplitude of sine 1 (m).
        amplitude1 = Var::real(0.06).parameter().unit(&units::M),
        /// Angular frequency of sine 1 (rad/s).
        omega1 = Var::real(5.0 * core::f64::consts::PI).parameter().unit(&units::RAD_PER_S),
        /// Phase of sine 1 (rad).
        phase1 = Var::real(0.0).parameter().unit(&units::RAD),
        /// Amplitude of sine 2 (m).
        amplitude2 = Var::real(0.0).parameter().unit(&units::M),
        /// Angular frequency of sine 2 (rad/s).
        omega2 = Var::real(0.0).parameter().unit(&units::RAD_PER_S),
        /// Phase of sine 2 (rad).
        phase2 = Var::real(0.0).parameter().unit(&units::RAD),
        /// Amplitude of sine 3 (m).
        amplitude3 = Var::real(0.0).parameter().unit(&units::M),
        /// Angular frequency of sine 3 (rad/s).
        omega3 = Var::real(0.0).parameter().unit(&units::RAD_PER_S),
        /// Phase of sine 3 (rad).
        phase3 = Var::real(0.0).parameter().unit(&units::RAD),
        /// Amplitude of sine 4 (m).
        amplitude4 = Var::real(0.0).parameter().unit(&units::M),
        /// Angular frequency of sine 4 (rad/s).
        omega4 = Var::real(0.0).parameter().unit(&units::RAD_PER_S),
        /// Phase of sine 4 (rad).
        phase4 = Var::real(0.0).parameter().unit(&units::RAD),

        // ----- parameters: mode 1 --------------------------------------------------------
        /// Point-to-point: start position, held before t_start (m).
        p_start = Var::real(0.0).parameter().unit(&units::M),
        /// Point-to-point: end position (m).
        p_end = Var::real(0.0).parameter().unit(&units::M),
        /// Point-to-point: time the first motion starts (s).
        t_start = Var::real(0.0).parameter().unit(&units::S),
        // The smooth step's peak velocity is 35/16 (p_end - p_start)/duration, its peak
        // acceleration 7.51, its peak jerk 52.5 times (p_end - p_start)/duration^2 resp. ^3.
        /// Point-to-point: duration of each motion (s).
        duration = Var::real(1.0).parameter().unit(&units::S).range(1e-6, 1e9),
        /// Point-to-point: time held at p_end before returning, and with repeat at p_start
        /// before the next motion (s). A one-way motion is a hold longer than the run.
        hold = Var::real(1.0).parameter().unit(&units::S).range(0.0, 1e12),
        /// Point-to-point: repeat the cycle (period 2*(duration + hold)); otherwise stay at
        /// p_start after the return.
        repeat = Var::boolean(false).parameter(),

        // ----- parameters: mode 2 --------------------------------------------------------
        /// Table: CSV file, relative to the FMU's resources folder (or absolute). Header row
        /// of column names, then rows of numbers separated by commas; first column time (s),
        /// strictly increasing; blank lines and lines starting with # are skipped.
        table_file = Var::string("table.csv").parameter(),
        /// Table: the data column, by header name, or by number (1 = the first column after
        /// time); empty = 1.
        table_column = Var::string("").parameter(),
        /// Table: interpolation, 0 = linear, 1 = natural cubic spline, 2 = monotone cubic.
        interpolation = Var::integer(INTERP_NATURAL_SPLINE).parameter().range(0.0, 2.0),
        /// Table: factor from the column's unit to the output unit (e.g. 0.001 for mm to m).
        table_scale = Var::real(1.0).parameter(),
    }
}

/// The time derivatives `[r, ṙ, r̈, r⃛]` of a signal at one instant.
pub type Signal = [f64; 4];

/// The parameters of modes 0 and 1, read once per call.
#[derive(Debug, Clone, Copy)]
struct Params {
    mode: i32,
    offset: f64,
    sines: [(f64, f64, f64); 4],
    p_start: f64,
    p_end: f64,
    t_start: f64,
    duration: f64,
    hold: f64,
    repeat: bool,
}

impl Params {
    fn read(v: &Values<V>) -> Params {
        let sine = |a, w, p| (v.real(a), v.real(w), v.real(p));
        Params {
            mode: v.integer(V::mode),
            offset: v.real(V::offset),
            sines: [
                sine(V::amplitude1, V::omega1, V::phase1),
                sine(V::amplitude2, V::omega2, V::phase2),
                sine(V::amplitude3, V::omega3, V::phase3),
                sine(V::amplitude4, V::omega4, V::phase4),
            ],
            p_start: v.real(V::p_start),
            p_end: v.real(V::p_end),
            t_start: v.real(V::t_start),
            duration: v.real(V::duration),
            hold: v.real(V::hold),
            repeat: v.boolean(V::repeat),
        }
    }

    /// Mode 0: `Σ a sin(ω t + φ)` and its derivatives.
    fn sines(&self, t: f64) -> Signal {
        let mut s = [0.0; 4];
        for &(a, w, phi) in &self.sines {
            if a == 0.0 {
                continue;
            }
            let (sin, cos) = (w * t + phi).sin_cos();
            s[0] += a * sin;
            s[1] += a * w * cos;
            s[2] -= a * w * w * sin;
            s[3] -= a * w * w * w * cos;
        }
        s
    }

    /// Mode 1: rise, hold, fall, (hold, repeat).
    fn point_to_point(&self, t: f64) -> Signal {
        let rest = |p: f64| [p, 0.0, 0.0, 0.0];
        let (d, hold) = (self.duration, self.hold);
        let mut tau = t - self.t_start;
        if tau < 0.0 {
            return rest(self.p_start);
        }
        let period = 2.0 * (d + hold);
        if self.repeat {
            tau = tau.rem_euclid(period);
        }
        let delta = self.p_end - self.p_start;
        if tau < d {
            smooth_step(self.p_start, delta, tau, d)
        } else if tau < d + hold {
            rest(self.p_end)
        } else if tau < 2.0 * d + hold {
            smooth_step(self.p_end, -delta, tau - d - hold, d)
        } else {
            rest(self.p_start)
        }
    }
}

/// `from + delta · s(tau/d)` with `s` the 7th-order smooth step: `s(0) = 0`, `s(1) = 1`, and the
/// first three derivatives zero at both ends, so that r, ṙ, r̈ and r⃛ are all continuous where
/// the motion meets a hold.
fn smooth_step(from: f64, delta: f64, tau: f64, d: f64) -> Signal {
    let x = (tau / d).clamp(0.0, 1.0);
    let (x2, x3) = (x * x, x * x * x);
    let s = x2 * x2 * (35.0 - 84.0 * x + 70.0 * x2 - 20.0 * x3);
    // s' = 140 x³ (1 − x)³, and its derivatives.
    let s1 = 140.0 * x3 * (1.0 - x).powi(3);
    let s2 = 420.0 * x2 * (1.0 - x).powi(2) * (1.0 - 2.0 * x);
    let s3 = 840.0 * x * (1.0 - x) * (1.0 - 5.0 * x + 5.0 * x2);
    [
        from + delta * s,
        delta * s1 / d,
        delta * s2 / (d * d),
        delta * s3 / (d * d * d),
    ]
}

/// An interpolated table: knots `t` and one cubic `a + b s + c s² + d s³` (with `s = t − t_i`)
/// per interval. Held at the first and last value outside `[t_0, t_n]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Table {
    t: Vec<f64>,
    y: Vec<f64>,
    coef: Vec<[f64; 4]>,
}

impl Table {
    /// Builds the interpolant of `(t, y)` (at least two points, `t` strictly increasing).
    pub fn new(t: Vec<f64>, y: Vec<f64>, interpolation: i32) -> Result<Table, String> {
        let n = t.len();
        if n < 2 || y.len() != n {
            return Err(format!(
                "a table needs at least two points of time and value, it has {} and {}",
                n,
                y.len()
            ));
        }
        if !t.iter().chain(&y).all(|x| x.is_finite()) {
            return Err("table times and values must be finite".to_owned());
        }
        if let Some(i) = (1..n).find(|&i| t[i] <= t[i - 1]) {
            return Err(format!(
                "table times must increase strictly: t[{i}] = {} after {}",
                t[i],
                t[i - 1]
            ));
        }
        let h: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
        let delta: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
        let coef = match interpolation {
            INTERP_LINEAR => (0..n - 1).map(|i| [y[i], delta[i], 0.0, 0.0]).collect(),
            INTERP_NATURAL_SPLINE => natural_spline(&y, &h, &delta),
            INTERP_MONOTONE => {
                let m = pchip_slopes(&h, &delta);
                (0..n - 1)
                    .map(|i| hermite(y[i], m[i], m[i + 1], delta[i], h[i]))
                    .collect()
            }
            other => {
                return Err(format!(
                    "interpolation = {other} is not one of 0 (linear), 1 (natural cubic \
                     spline), 2 (monotone cubic)"
                ))
            }
        };
        Ok(Table { t, y, coef })
    }

    /// The interpolant and its derivatives at `x`.
    pub fn eval(&self, x: f64) -> Signal {
        let n = self.t.len();
        if x < self.t[0] {
            return [self.y[0], 0.0, 0.0, 0.0];
        }
        if x >= self.t[n - 1] {
            return [self.y[n - 1], 0.0, 0.0, 0.0];
        }
        // t[i] <= x < t[i + 1].
        let i = self.t.partition_point(|&ti| ti <= x) - 1;
        let [a, b, c, d] = self.coef[i];
        let s = x - self.t[i];
        [
            a + s * (b + s * (c + s * d)),
            b + s * (2.0 * c + 3.0 * d * s),
            2.0 * c + 6.0 * d * s,
            6.0 * d,
        ]
    }

    /// The knot times (s).
    pub fn times(&self) -> &[f64] {
        &self.t
    }
}

/// The cubic on one interval from its end values and slopes (Hermite form), as
/// `[a, b, c, d]`; `delta` is the secant slope, `h` the interval.
fn hermite(y0: f64, m0: f64, m1: f64, delta: f64, h: f64) -> [f64; 4] {
    [
        y0,
        m0,
        (3.0 * delta - 2.0 * m0 - m1) / h,
        (m0 + m1 - 2.0 * delta) / (h * h),
    ]
}

/// Natural cubic spline (second derivative zero at both ends): solves the tridiagonal system
/// for the knot second derivatives `M_i` (Thomas algorithm; diagonally dominant, so stable).
fn natural_spline(y: &[f64], h: &[f64], delta: &[f64]) -> Vec<[f64; 4]> {
    let n = y.len();
    let mut m = vec![0.0; n];
    if n > 2 {
        // Rows i = 1..n-2: h[i-1] M[i-1] + 2 (h[i-1] + h[i]) M[i] + h[i] M[i+1] = 6 (δ[i] − δ[i-1]).
        let k = n - 2;
        let mut diag = vec![0.0; k];
        let mut rhs = vec![0.0; k];
        for j in 0..k {
            let i = j + 1;
            diag[j] = 2.0 * (h[i - 1] + h[i]);
            rhs[j] = 6.0 * (delta[i] - delta[i - 1]);
            if j > 0 {
                // Eliminate the sub-diagonal h[i-1] with the previous row (super-diagonal h[i-1]).
                let w = h[i - 1] / diag[j - 1];
                diag[j] -= w * h[i - 1];
                rhs[j] -= w * rhs[j - 1];
            }
        }
        for j in (0..k).rev() {
            let i = j + 1;
            let upper = if j + 1 < k { h[i] * m[i + 1] } else { 0.0 };
            m[i] = (rhs[j] - upper) / diag[j];
        }
    }
    (0..n - 1)
        .map(|i| {
            [
                y[i],
                delta[i] - h[i] * (2.0 * m[i] + m[i + 1]) / 6.0,
                m[i] / 2.0,
                (m[i + 1] - m[i]) / (6.0 * h[i]),
            ]
        })
        .collect()
}

/// Knot slopes of the monotone piecewise-cubic interpolant (Fritsch-Carlson with the
/// Fritsch-Butland weighted harmonic mean and the three-point end formula, as scipy's
/// `PchipInterpolator`): zero at local extrema, so each piece stays within its end values.
fn pchip_slopes(h: &[f64], delta: &[f64]) -> Vec<f64> {
    let n = h.len() + 1;
    if n == 2 {
        return vec![delta[0]; 2];
    }
    let mut m = vec![0.0; n];
    for i in 1..n - 1 {
        let (d0, d1) = (delta[i - 1], delta[i]);
        if d0 * d1 > 0.0 {
            let w1 = 2.0 * h[i] + h[i - 1];
            let w2 = h[i] + 2.0 * h[i - 1];
            m[i] = (w1 + w2) / (w1 / d0 + w2 / d1);
        }
    }
    let end = |h0: f64, h1: f64, d0: f64, d1: f64| {
        let m = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if m * d0 <= 0.0 {
            0.0
        } else if d0 * d1 <= 0.0 && m.abs() > 3.0 * d0.abs() {
            3.0 * d0
        } else {
            m
        }
    };
    m[0] = end(h[0], h[1], delta[0], delta[1]);
    m[n - 1] = end(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
    m
}

/// Splits a CSV row into trimmed fields, dropping surrounding double quotes.
fn fields(line: &str) -> Vec<&str> {
    line.split(',')
        .map(|f| {
            let f = f.trim();
            f.strip_prefix('"')
                .and_then(|g| g.strip_suffix('"'))
                .unwrap_or(f)
                .trim()
        })
        .collect()
}

/// Reads the time column and one data column from CSV text; `source` names the file in the
/// messages, and every message about a row names its line (1-based).
pub fn parse_table(text: &str, column: &str, source: &str) -> Result<(Vec<f64>, Vec<f64>), String> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut rows = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let Some((header_line, header)) = rows.next() else {
        return Err(format!("{source}: no header row (the file has no data)"));
    };
    let names = fields(header);
    if names.iter().all(|f| f.parse::<f64>().is_ok()) {
        return Err(format!(
            "{source} line {header_line}: the first row must be a header of column names, \
             found numbers"
        ));
    }
    if names.len() < 2 {
        return Err(format!(
            "{source} line {header_line}: the header has {} column; the table needs time and \
             at least one data column",
            names.len()
        ));
    }
    let data_names = names[1..].join(", ");
    let col = if column.trim().is_empty() {
        1
    } else if let Some(k) = names[1..].iter().position(|n| *n == column.trim()) {
        k + 1
    } else {
        match column.trim().parse::<usize>() {
            Ok(k) if (1..names.len()).contains(&k) => k,
            _ => {
                return Err(format!(
                    "{source}: table_column '{column}' is neither a column of the header on line \
                     {header_line} ({data_names}) nor a data-column number 1..{}",
                    names.len() - 1
                ))
            }
        }
    };
    let number = |s: &str, line: usize, what: &str| -> Result<f64, String> {
        match s.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(format!(
                "{source} line {line}: '{s}' in column '{what}' is not a finite number"
            )),
        }
    };
    let (mut ts, mut ys) = (Vec::new(), Vec::new());
    for (line, row) in rows {
        let f = fields(row);
        if f.len() != names.len() {
            return Err(format!(
                "{source} line {line}: {} fields, the header on line {header_line} has {}",
                f.len(),
                names.len()
            ));
        }
        let t = number(f[0], line, names[0])?;
        let y = number(f[col], line, names[col])?;
        if let Some(&prev) = ts.last() {
            if t <= prev {
                return Err(format!(
                    "{source} line {line}: time {t} s is not after {prev} s on the row before \
                     (times must increase strictly)"
                ));
            }
        }
        ts.push(t);
        ys.push(y);
    }
    if ts.len() < 2 {
        return Err(format!(
            "{source}: {} data row(s); the table needs at least two",
            ts.len()
        ));
    }
    Ok((ts, ys))
}

/// Reads and interpolates the table the parameters name.
fn load_table(values: &Values<V>, resources: Option<&Path>) -> Result<Table, String> {
    let fmu_core::resource::ResourceText { text, source } =
        fmu_core::resource::read_resource("table_file", values.string(V::table_file), resources)?;
    let (t, y) = parse_table(&text, values.string(V::table_column), &source)?;
    let scale = values.real(V::table_scale);
    let y = y.into_iter().map(|v| scale * v).collect();
    Table::new(t, y, values.integer(V::interpolation)).map_err(|e| format!("{source}: {e}"))
}

/// The reference generator. Its only state is the table of mode 2 (read at initialisation and
/// kept, so that a saved state does not depend on the file afterwards).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reference {
    table: Option<Table>,
}

impl Reference {
    /// The signal `[r, ṙ, r̈, r⃛]` at `t`.
    pub fn signal(&self, values: &Values<V>, t: f64) -> Result<Signal, String> {
        let p = Params::read(values);
        let mut s = match p.mode {
            MODE_SINES => p.sines(t),
            MODE_POINT_TO_POINT => p.point_to_point(t),
            MODE_TABLE => match &self.table {
                Some(table) => table.eval(t),
                None => return Err("mode 2: no table loaded (initialise first)".to_owned()),
            },
            other => {
                return Err(format!(
                    "mode = {other} is not one of 0 (sines), 1 (point to point), 2 (table)"
                ))
            }
        };
        s[0] += p.offset;
        Ok(s)
    }

    /// The loaded table of mode 2.
    pub fn table(&self) -> Option<&Table> {
        self.table.as_ref()
    }

    fn write_outputs(values: &mut Values<V>, s: Signal) {
        values.set_real(V::r, s[0]);
        values.set_real(V::r_dot, s[1]);
        values.set_real(V::r_ddot, s[2]);
        values.set_real(V::r_dddot, s[3]);
    }
}

impl Model for Reference {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "reference",
        name: "Reference signal generator",
        description: "Reference r(t) with its first three derivatives: sum of sines, smooth \
                      point-to-point motion, or an interpolated CSV table",
        seed: "",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 2.0,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 1,
        documentation: "One reference channel r with its exact derivatives r_dot, r_ddot, \
            r_dddot; offset is added in every mode. mode = 0: r = offset + sum of a_i sin(omega_i \
            t + phi_i), i = 1..4 (default: sine 1 is seed 002's 0.06 sin(5 pi t), the others \
            are off). mode = 1: a 7th-order smooth \
            step s = 35x^4 - 84x^5 + 70x^6 - 20x^7 from p_start to p_end starting at t_start over \
            duration, held for hold, back over duration, and with repeat = true held at p_start \
            for hold and again (period 2 (duration + hold)); all four outputs are continuous. \
            mode = 2: column table_column of the CSV file table_file in the resources folder \
            (header row, first column time in s, strictly increasing; # lines are comments), \
            times table_scale, interpolated linearly, by a natural cubic spline or by a monotone \
            cubic, with derivatives of the interpolant, and held with zero derivatives outside \
            the table's time range. A missing or malformed file fails the initialisation with a \
            message naming the line.\n\n\
            The outputs are declared in m, m/s, m/s2, m/s3, the unit of the servo controllers' \
            reference input; the generator computes in whatever unit its parameters are given. \
            After a step to t + h the outputs are those of t + h.",
    };

    fn instantiate(_values: &Values<V>, _ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(Reference { table: None })
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        // The file is read only in mode 2, so the other modes need no resources.
        self.table = if values.integer(V::mode) == MODE_TABLE {
            Some(load_table(values, ctx.resources)?)
        } else {
            None
        };
        let s = self.signal(values, ctx.start_time)?;
        Self::write_outputs(values, s);
        Ok(())
    }

    fn step(
        &mut self,
        values: &mut Values<V>,
        t: f64,
        h: f64,
        _ctx: &mut Ctx<'_>,
    ) -> Result<(), StepError> {
        let s = self
            .signal(values, t + h)
            .map_err(|e| StepError::Error(format!("reference: {e}")))?;
        if !s.iter().all(|x| x.is_finite()) {
            return Err(StepError::Error(format!(
                "reference: non-finite signal at t = {} s: {s:?}",
                t + h
            )));
        }
        Self::write_outputs(values, s);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;
    use std::path::PathBuf;

    fn init(
        set: impl FnOnce(&mut Values<V>),
        resources: Option<&Path>,
    ) -> Result<(Reference, Values<V>), String> {
        let mut values = Values::<V>::start();
        set(&mut values);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(resources, 0.0, &mut events);
        let mut model = Reference::instantiate(&values, &mut ctx)?;
        model.initialize(&mut values, &mut ctx)?;
        Ok((model, values))
    }

    /// Each derivative against the central difference of the one below it, at `ts`, to `rel`
    /// of that derivative's largest magnitude over `ts` (a difference near a zero of the
    /// derivative has only round-off left).
    fn check_derivatives(f: impl Fn(f64) -> Signal, ts: &[f64], dt: f64, rel: f64) {
        let mut scale = [0.0f64; 3];
        for &t in ts {
            let b = f(t);
            for (k, s) in scale.iter_mut().enumerate() {
                *s = s.max(b[k + 1].abs());
            }
        }
        for &t in ts {
            let (a, b, c) = (f(t - dt), f(t), f(t + dt));
            for k in 0..3 {
                let fd = (c[k] - a[k]) / (2.0 * dt);
                assert!(
                    (fd - b[k + 1]).abs() <= rel * scale[k],
                    "t = {t}, derivative {}: analytic {} vs difference {fd}",
                    k + 1,
                    b[k + 1]
                );
            }
        }
    }

    /// A fresh directory under the system temp dir, removed on drop.
    struct TempDir(PathBuf);

    impl TempDir {
        fn new(name: &str) -> TempDir {
            let dir = std::env::temp_dir().join(format!(
                "fmu-controller-reference-{}-{name}",
                std::process::id()
            ));
            let _ = std::fs::remove_dir_all(&dir);
            std::fs::create_dir_all(&dir).unwrap();
            TempDir(dir)
        }
        fn write(&self, file: &str, text: &str) {
            std::fs::write(self.0.join(file), text).unwrap();
        }
    }

    impl Drop for TempDir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<Reference>().unwrap();
    }

    /// The names and kinds the scenarios set and connect.
    #[test]
    fn scenario_interface() {
        use fmu_core::{Causality, Kind, VariableSet};
        let decl = |n: &str| V::DECLS.iter().find(|d| d.name == n).unwrap();
        for (n, unit) in [
            ("r", "m"),
            ("r_dot", "m/s"),
            ("r_ddot", "m/s2"),
            ("r_dddot", "m/s3"),
        ] {
            assert_eq!(decl(n).causality, Causality::Output);
            assert_eq!(decl(n).unit.unwrap().name, unit);
        }
        assert_eq!(decl("mode").kind, Kind::Integer);
        assert_eq!(decl("amplitude1").kind, Kind::Real);
        assert_eq!(decl("omega1").kind, Kind::Real);
        assert_eq!(decl("table_file").kind, Kind::String);
    }

    /// Unconfigured, the generator gives seed 002's sine x_d = 60 sin(5 pi t) mm.
    #[test]
    fn default_is_the_002_sine() {
        let (mut m, mut v) = init(|_| {}, None).unwrap();
        assert_eq!(v.real(V::r), 0.0);
        assert!((v.real(V::r_dot) - 0.06 * 5.0 * PI).abs() < 1e-15);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        m.step(&mut v, 0.0, 0.1, &mut ctx).unwrap();
        // 5 pi * 0.1 = pi / 2: the crest.
        assert!((v.real(V::r) - 0.06).abs() < 1e-15);
        assert!(v.real(V::r_dot).abs() < 1e-15);
    }

    /// Seed 002's sine and a multi-sine: values, derivatives, offset; outputs of t + h after a
    /// step and of the start time after initialisation.
    #[test]
    fn sines() {
        let set = |v: &mut Values<V>| {
            v.set_real(V::amplitude1, 0.06);
            v.set_real(V::omega1, 5.0 * PI);
        };
        let mut values = Values::<V>::start();
        set(&mut values);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.05, &mut events);
        let mut m = Reference::instantiate(&values, &mut ctx).unwrap();
        m.initialize(&mut values, &mut ctx).unwrap();
        let expect = 0.06 * (5.0 * PI * 0.05f64).sin();
        assert!((values.real(V::r) - expect).abs() < 1e-15);
        m.step(&mut values, 0.05, 0.01, &mut ctx).unwrap();
        let w = 5.0 * PI;
        let (s, c) = (w * 0.06f64).sin_cos();
        assert!((values.real(V::r) - 0.06 * s).abs() < 1e-15);
        assert!((values.real(V::r_dot) - 0.06 * w * c).abs() < 1e-13);
        assert!((values.real(V::r_ddot) + 0.06 * w * w * s).abs() < 1e-12);
        assert!((values.real(V::r_dddot) + 0.06 * w * w * w * c).abs() < 1e-10);
        // The seed-002 multi-sine (50, 40, 20 mm at 5, 10, 25 pi rad/s), with an offset.
        let (m, v) = init(
            |v| {
                v.set_real(V::offset, 0.01);
                for (a, w, p, x) in [
                    (V::amplitude1, V::omega1, V::phase1, (0.05, 5.0 * PI, 0.0)),
                    (V::amplitude2, V::omega2, V::phase2, (0.04, 10.0 * PI, 0.3)),
                    (V::amplitude3, V::omega3, V::phase3, (0.02, 25.0 * PI, -1.0)),
                    (V::amplitude4, V::omega4, V::phase4, (0.001, 1.0, 2.0)),
                ] {
                    v.set_real(a, x.0);
                    v.set_real(w, x.1);
                    v.set_real(p, x.2);
                }
            },
            None,
        )
        .unwrap();
        let r0 = 0.01 + 0.04 * 0.3f64.sin() + 0.02 * (-1.0f64).sin() + 0.001 * 2.0f64.sin();
        assert!((v.real(V::r) - r0).abs() < 1e-15);
        let f = |t| m.signal(&v, t).unwrap();
        check_derivatives(f, &[0.0, 0.013, 0.31, 1.7], 1e-5, 1e-6);
    }

    fn p2p(v: &mut Values<V>, repeat: bool) {
        v.set_integer(V::mode, MODE_POINT_TO_POINT);
        v.set_real(V::p_start, -0.02);
        v.set_real(V::p_end, 0.08);
        v.set_real(V::t_start, 0.5);
        v.set_real(V::duration, 0.4);
        v.set_real(V::hold, 0.3);
        v.set_boolean(V::repeat, repeat);
    }

    /// The smooth step: end values, peak velocity, derivatives, continuity of all four outputs
    /// where the motions meet the holds, one-way and repeating.
    #[test]
    fn point_to_point() {
        let (m, v) = init(|v| p2p(v, false), None).unwrap();
        let f = |t| m.signal(&v, t).unwrap();
        assert_eq!(f(0.0), [-0.02, 0.0, 0.0, 0.0]);
        assert_eq!(f(0.5)[0], -0.02);
        // Mid-motion: half-way, at the peak velocity 35/16 * 0.1 m / 0.4 s, no acceleration.
        let mid = f(0.7);
        assert!((mid[0] - 0.03).abs() < 1e-15);
        assert!((mid[1] - 35.0 / 16.0 * 0.1 / 0.4).abs() < 1e-13);
        assert!(mid[2].abs() < 1e-12);
        assert!((f(0.9)[0] - 0.08).abs() < 1e-15);
        assert_eq!(f(1.0), [0.08, 0.0, 0.0, 0.0]);
        // Return: 1.2 .. 1.6 s, then at rest at p_start for good.
        assert!((f(1.4)[0] - 0.03).abs() < 1e-15);
        assert!((f(1.4)[1] + 35.0 / 16.0 * 0.1 / 0.4).abs() < 1e-13);
        assert_eq!(f(2.5), [-0.02, 0.0, 0.0, 0.0]);
        assert_eq!(f(100.0), [-0.02, 0.0, 0.0, 0.0]);
        check_derivatives(f, &[0.55, 0.62, 0.7, 0.85, 1.25, 1.4, 1.55], 1e-6, 1e-5);
        // Continuity at the joints: each output's jump across a joint is of the order of its
        // derivative times the gap, i.e. none.
        let eps = 1e-9;
        for joint in [0.5, 0.9, 1.2, 1.6] {
            let (a, b) = (f(joint - eps), f(joint + eps));
            for k in 0..4 {
                assert!(
                    (a[k] - b[k]).abs() < 1e-5,
                    "t = {joint}, output {k}: {a:?} {b:?}"
                );
            }
        }
        // The peak jerk 52.5 * 0.1 / 0.4^3 at the start is reached smoothly from zero.
        assert!(f(0.5 + 1e-4)[3].abs() < 1e-2 * 52.5 * 0.1 / 0.064);
        // Repeating: period 2 (0.4 + 0.3) = 1.4 s.
        let (m, v) = init(|v| p2p(v, true), None).unwrap();
        let g = |t| m.signal(&v, t).unwrap();
        for t in [0.55, 0.7, 1.0, 1.3, 1.65, 1.8] {
            let (a, b) = (g(t), g(t + 1.4 * 3.0));
            for k in 0..4 {
                assert!(
                    (a[k] - b[k]).abs() < 1e-9 * (1.0 + a[k].abs()),
                    "t = {t}: {a:?} {b:?}"
                );
            }
        }
        assert!((g(1.9 + 0.2)[0] - 0.03).abs() < 1e-12);
        let eps = 1e-9;
        for joint in [1.9, 2.3] {
            let (a, b) = (g(joint - eps), g(joint + eps));
            for k in 0..4 {
                assert!((a[k] - b[k]).abs() < 1e-5, "t = {joint}, output {k}");
            }
        }
    }

    const CSV: &str = "# a comment\n\
                       time, lift ,\"tilt\"\n\
                       \n\
                       0.0, 0.0, 1\n\
                       0.5, 0.1, 2\n\
                       1.0, 0.4, 2\n\
                       2.0, 0.2, 0\n\
                       2.5, 0.2, 5\r\n";

    #[test]
    fn csv_parsing() {
        let (t, y) = parse_table(CSV, "", "x.csv").unwrap();
        assert_eq!(t, [0.0, 0.5, 1.0, 2.0, 2.5]);
        assert_eq!(y, [0.0, 0.1, 0.4, 0.2, 0.2]);
        assert_eq!(
            parse_table(CSV, "tilt", "x.csv").unwrap().1,
            [1.0, 2.0, 2.0, 0.0, 5.0]
        );
        assert_eq!(
            parse_table(CSV, "2", "x.csv").unwrap().1,
            [1.0, 2.0, 2.0, 0.0, 5.0]
        );
        assert_eq!(parse_table(CSV, "lift", "x.csv").unwrap().1[2], 0.4);
    }

    #[test]
    fn csv_errors_name_the_line() {
        let err = |text: &str, column: &str| parse_table(text, column, "t.csv").unwrap_err();
        let e = err("time,x\n0,1\n1,abc\n", "");
        assert!(e.contains("t.csv line 3") && e.contains("'abc'"), "{e}");
        let e = err("time,x\n0,1\n1,nan\n", "");
        assert!(
            e.contains("line 3") && e.contains("not a finite number"),
            "{e}"
        );
        let e = err("time,x\n0,1\n1,2\n1,3\n", "");
        assert!(
            e.contains("line 4") && e.contains("increase strictly"),
            "{e}"
        );
        let e = err("time,x\n0,1\n2,2\n1,3\n", "");
        assert!(e.contains("line 4"), "{e}");
        let e = err("time,x\n0,1\n1,2\n", "y");
        assert!(e.contains("table_column 'y'") && e.contains("(x)"), "{e}");
        let e = err("time,x\n0,1\n1,2\n", "2");
        assert!(e.contains("table_column '2'"), "{e}");
        let e = err("time,x\n0,1\n1\n", "");
        assert!(
            e.contains("line 3: 1 fields") && e.contains("header on line 1 has 2"),
            "{e}"
        );
        let e = err("0,1\n1,2\n", "");
        assert!(e.contains("line 1") && e.contains("header"), "{e}");
        let e = err("time\n0\n1\n", "");
        assert!(e.contains("line 1") && e.contains("data column"), "{e}");
        let e = err("# only a comment\n", "");
        assert!(e.contains("no header"), "{e}");
        let e = err("time,x\n0,1\n", "");
        assert!(e.contains("1 data row"), "{e}");
    }

    #[test]
    fn linear_table() {
        let (t, y) = parse_table(CSV, "lift", "x").unwrap();
        let table = Table::new(t, y, INTERP_LINEAR).unwrap();
        assert_eq!(table.eval(0.25), [0.05, 0.2, 0.0, 0.0]);
        assert!((table.eval(0.75)[0] - 0.25).abs() < 1e-15);
        assert!((table.eval(0.75)[1] - 0.6).abs() < 1e-14);
        // Knots take the interval on their right.
        assert!((table.eval(1.0)[1] + 0.2).abs() < 1e-14);
        // Held outside.
        assert_eq!(table.eval(-1.0), [0.0, 0.0, 0.0, 0.0]);
        assert_eq!(table.eval(2.5), [0.2, 0.0, 0.0, 0.0]);
        assert_eq!(table.eval(9.0), [0.2, 0.0, 0.0, 0.0]);
    }

    /// The natural spline passes through the points with r, r_dot, r_ddot continuous at the
    /// knots, r_ddot = 0 at both ends, and derivatives that match finite differences.
    #[test]
    fn natural_spline_table() {
        let t = vec![0.0, 0.3, 1.0, 1.2, 2.0, 3.5];
        let y = vec![0.0, 0.1, -0.05, 0.0, 0.3, 0.25];
        let table = Table::new(t.clone(), y.clone(), INTERP_NATURAL_SPLINE).unwrap();
        for (ti, yi) in t.iter().zip(&y) {
            if *ti < 3.5 {
                assert!((table.eval(*ti)[0] - yi).abs() < 1e-15);
            }
        }
        let eps = 1e-10;
        for &ti in &t[1..t.len() - 1] {
            let (a, b) = (table.eval(ti - eps), table.eval(ti));
            for k in 0..3 {
                assert!(
                    (a[k] - b[k]).abs() < 1e-7,
                    "t = {ti}, derivative {k}: {a:?} {b:?}"
                );
            }
        }
        assert!(table.eval(0.0)[2].abs() < 1e-12);
        assert!(table.eval(3.5 - 1e-12)[2].abs() < 1e-9);
        check_derivatives(|x| table.eval(x), &[0.1, 0.5, 1.1, 1.5, 3.0], 1e-6, 1e-5);
        // It reproduces a straight line exactly, and two points give the line.
        let line = Table::new(t.clone(), t.iter().map(|x| 2.0 * x - 1.0).collect(), 1).unwrap();
        assert!((line.eval(1.7)[0] - 2.4).abs() < 1e-14);
        assert!((line.eval(1.7)[1] - 2.0).abs() < 1e-13);
        let two = Table::new(vec![0.0, 2.0], vec![1.0, 2.0], 1).unwrap();
        assert_eq!(two.eval(1.0), [1.5, 0.5, 0.0, 0.0]);
    }

    /// The monotone cubic stays within each interval's end values (no overshoot at a step-like
    /// table, where the natural spline rings), keeps flat parts flat, and r_dot is continuous.
    #[test]
    fn monotone_table() {
        let t = vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
        let y = vec![0.0, 0.0, 0.0, 1.0, 1.0, 1.0];
        let mono = Table::new(t.clone(), y.clone(), INTERP_MONOTONE).unwrap();
        let natural = Table::new(t.clone(), y.clone(), INTERP_NATURAL_SPLINE).unwrap();
        let mut overshoot = 0.0f64;
        for k in 0..=500 {
            let x = k as f64 * 0.01;
            let v = mono.eval(x)[0];
            assert!((-1e-15..=1.0 + 1e-15).contains(&v), "x = {x}: {v}");
            overshoot = overshoot.max(natural.eval(x)[0] - 1.0);
        }
        assert!(
            overshoot > 0.05,
            "the natural spline overshoots: {overshoot}"
        );
        assert_eq!(mono.eval(1.5), [0.0, 0.0, 0.0, 0.0]);
        for &ti in &t[1..5] {
            let (a, b) = (mono.eval(ti - 1e-10), mono.eval(ti));
            assert!((a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-8);
        }
        check_derivatives(|x| mono.eval(x), &[2.2, 2.5, 2.9], 1e-6, 1e-5);
        // Against scipy.interpolate.PchipInterpolator on an uneven grid: secants 1, 0.25, 1.5
        // over intervals 1, 2, 1; interior slopes 9 / (5/1 + 4/0.25) and 9 / (4/0.25 + 5/1.5),
        // end slopes (4 * 1 - 0.25) / 3 and (4 * 1.5 - 0.25) / 3.
        let p = Table::new(
            vec![0.0, 1.0, 3.0, 4.0],
            vec![0.0, 1.0, 1.5, 3.0],
            INTERP_MONOTONE,
        )
        .unwrap();
        assert!((p.eval(0.0)[1] - 1.25).abs() < 1e-14);
        assert!((p.eval(1.0)[1] - 3.0 / 7.0).abs() < 1e-14);
        assert!((p.eval(3.0)[1] - 27.0 / 58.0).abs() < 1e-14);
        assert!((p.eval(4.0 - 1e-12)[1] - 5.75 / 3.0).abs() < 1e-9);
    }

    #[test]
    fn table_from_resources() {
        let dir = TempDir::new("ok");
        dir.write("motion.csv", "t,boom_mm\n0,0\n1,10\n2,40\n3,40\n");
        let set = |v: &mut Values<V>| {
            v.set_integer(V::mode, MODE_TABLE);
            v.set_string(V::table_file, "motion.csv");
            v.set_string(V::table_column, "boom_mm");
            v.set_integer(V::interpolation, INTERP_LINEAR);
            v.set_real(V::table_scale, 1e-3);
            v.set_real(V::offset, 0.5);
        };
        let (mut m, mut v) = init(set, Some(&dir.0)).unwrap();
        assert_eq!(v.real(V::r), 0.5);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(Some(&dir.0), 0.0, &mut events);
        m.step(&mut v, 0.0, 1.5, &mut ctx).unwrap();
        assert!((v.real(V::r) - (0.5 + 0.025)).abs() < 1e-15);
        assert!((v.real(V::r_dot) - 0.03).abs() < 1e-15);
        // The state carries the table: a restored copy needs no file.
        let bytes = serde_json::to_string(&m).unwrap();
        drop(dir);
        let mut s: Reference = serde_json::from_str(&bytes).unwrap();
        assert_eq!(s, m);
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        s.step(&mut v, 1.5, 0.5, &mut ctx).unwrap();
        assert!((v.real(V::r) - 0.54).abs() < 1e-15);
        assert_eq!(v.real(V::r_dot), 0.0);
    }

    #[test]
    fn table_load_errors() {
        let dir = TempDir::new("bad");
        fn table(file: &str) -> impl FnOnce(&mut Values<V>) + '_ {
            move |v: &mut Values<V>| {
                v.set_integer(V::mode, MODE_TABLE);
                v.set_string(V::table_file, file);
            }
        }
        // Missing file.
        let e = init(table("none.csv"), Some(&dir.0)).unwrap_err();
        assert!(e.contains("cannot read table_file 'none.csv'"), "{e}");
        // Malformed file: the message names the file and the line.
        dir.write("bad.csv", "time,x\n0,1\n0.5,1,2\n");
        let e = init(table("bad.csv"), Some(&dir.0)).unwrap_err();
        assert!(e.contains("bad.csv") && e.contains("line 3"), "{e}");
        // No resources folder for a relative name.
        let e = init(table("table.csv"), None).unwrap_err();
        assert!(e.contains("no resource location"), "{e}");
        // An absolute name needs none.
        dir.write("abs.csv", "time,x\n0,1\n1,2\n");
        let abs = dir.0.join("abs.csv");
        let abs = abs.to_str().unwrap();
        let (m, v) = init(table(abs), None).unwrap();
        assert!((m.signal(&v, 0.5).unwrap()[0] - 1.5).abs() < 1e-15);
        // Other modes never touch the file.
        assert!(init(|v| v.set_string(V::table_file, "none.csv"), None).is_ok());
    }

    /// The table shipped in resources/reference/ loads with the defaults (table.csv, first
    /// column, natural spline), starts and ends at rest, and is smooth.
    #[test]
    fn shipped_table() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/reference");
        let (m, v) = init(|v| v.set_integer(V::mode, MODE_TABLE), Some(&dir)).unwrap();
        let table = m.table().unwrap();
        let (t0, t1) = (table.times()[0], *table.times().last().unwrap());
        assert!(t1 - t0 >= 5.0);
        let f = |t| m.signal(&v, t).unwrap();
        assert!(f(t0)[1].abs() < 1e-3 && f(t1 - 1e-9)[1].abs() < 1e-3);
        let mut peak = 0.0f64;
        for k in 0..=1000 {
            let t = t0 + (t1 - t0) * k as f64 / 1000.0;
            peak = peak.max(f(t)[1].abs());
        }
        assert!(peak > 0.01 && peak < 1.0, "peak velocity {peak} m/s");
        // The other column by name.
        let (m2, v2) = init(
            |v| {
                v.set_integer(V::mode, MODE_TABLE);
                v.set_string(V::table_column, "stick");
            },
            Some(&dir),
        )
        .unwrap();
        assert_ne!(m2.signal(&v2, 3.0).unwrap()[0], f(3.0)[0]);
    }

    #[test]
    fn bad_modes_are_errors() {
        assert!(Table::new(vec![0.0, 1.0], vec![0.0, 1.0], 7).is_err());
        assert!(Table::new(vec![0.0], vec![0.0], 0).is_err());
        assert!(Table::new(vec![0.0, 0.0], vec![0.0, 1.0], 0).is_err());
        let mut v = Values::<V>::start();
        v.set_integer(V::mode, 5);
        let m = Reference { table: None };
        assert!(m.signal(&v, 0.0).unwrap_err().contains("mode = 5"));
    }
}
