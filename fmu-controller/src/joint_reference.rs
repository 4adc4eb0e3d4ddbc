//! Seed 000: the three joint references of a planned excavator motion as one FMU
//! (`joint_reference`): the boom, stick and bucket angles of a CSV table (by default the
//! ISSA trench of planner/data, shipped at 10 ms in this FMU's resources by
//! scripts/trench-tables), interpolated, with their first three time derivatives, declared in
//! rad, rad/s, rad/s2 and rad/s3 and named like the seed-000 controllers' reference inputs
//! (`x_d_<joint>`, `x_d_dot_<joint>`, `x_d_ddot_<joint>`, `x_d_dddot_<joint>`), so that a tool
//! that connects by name connects it.
//!
//! The interpolation is the `reference` FMU's ([`crate::reference::Table`]), with the same file
//! rules (header row, first column time in s, `#` comments, path relative to the resources
//! folder or absolute); outside the table's time range the angles are held with zero
//! derivatives.

use crate::reference::{parse_table, Signal, Table, INTERP_NATURAL_SPLINE};
use fmu_core::{
    units, variables, Ctx, DefaultExperiment, Model, ModelInfo, StepError, Values, Var,
};
use serde::{Deserialize, Serialize};
use std::path::Path;

variables! {
    /// Variables of the joint-reference generator.
    pub enum V {
        /// Boom reference angle (rad).
        x_d_boom = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// Boom reference rate (rad/s).
        x_d_dot_boom = Var::REAL.output().unit(&units::RAD_PER_S).nominal(0.1),
        /// Boom reference acceleration (rad/s2).
        x_d_ddot_boom = Var::REAL.output().unit(&units::RAD_PER_S2).nominal(0.1),
        /// Boom reference jerk (rad/s3).
        x_d_dddot_boom = Var::REAL.output().unit(&units::RAD_PER_S3).nominal(1.0),
        /// Stick reference angle (rad).
        x_d_stick = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// Stick reference rate (rad/s).
        x_d_dot_stick = Var::REAL.output().unit(&units::RAD_PER_S).nominal(0.1),
        /// Stick reference acceleration (rad/s2).
        x_d_ddot_stick = Var::REAL.output().unit(&units::RAD_PER_S2).nominal(0.1),
        /// Stick reference jerk (rad/s3).
        x_d_dddot_stick = Var::REAL.output().unit(&units::RAD_PER_S3).nominal(1.0),
        /// Bucket reference angle (rad).
        x_d_bucket = Var::REAL.output().unit(&units::RAD).nominal(1.0),
        /// Bucket reference rate (rad/s).
        x_d_dot_bucket = Var::REAL.output().unit(&units::RAD_PER_S).nominal(0.1),
        /// Bucket reference acceleration (rad/s2).
        x_d_ddot_bucket = Var::REAL.output().unit(&units::RAD_PER_S2).nominal(0.1),
        /// Bucket reference jerk (rad/s3).
        x_d_dddot_bucket = Var::REAL.output().unit(&units::RAD_PER_S3).nominal(1.0),

        /// CSV file of the motion, relative to the FMU's resources folder (trench_issa.csv,
        /// trench_ssa.csv are shipped) or absolute; angles in rad.
        table_file = Var::string("trench_issa.csv").parameter(),
        /// Column of the boom angle, by header name or number (1 = first after time).
        column_boom = Var::string("boom").parameter(),
        /// Column of the stick angle.
        column_stick = Var::string("stick").parameter(),
        /// Column of the bucket angle.
        column_bucket = Var::string("bucket").parameter(),
        /// Interpolation: 0 = linear, 1 = natural cubic spline, 2 = monotone cubic.
        interpolation = Var::integer(INTERP_NATURAL_SPLINE).parameter().range(0.0, 2.0),
        /// Time scale of the motion: the table's instant t_table is t / time_scale, so 2 plays
        /// the planned motion at half speed (1).
        time_scale = Var::real(1.0).parameter().unit(&units::ONE).range(0.01, 100.0),
    }
}

const OUT: [[V; 4]; 3] = [
    [
        V::x_d_boom,
        V::x_d_dot_boom,
        V::x_d_ddot_boom,
        V::x_d_dddot_boom,
    ],
    [
        V::x_d_stick,
        V::x_d_dot_stick,
        V::x_d_ddot_stick,
        V::x_d_dddot_stick,
    ],
    [
        V::x_d_bucket,
        V::x_d_dot_bucket,
        V::x_d_ddot_bucket,
        V::x_d_dddot_bucket,
    ],
];
const COLUMNS: [V; 3] = [V::column_boom, V::column_stick, V::column_bucket];

/// The generator. Its state is the three tables, read at initialisation (so that a saved state
/// does not depend on the file afterwards).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JointReference {
    tables: Option<[Table; 3]>,
    /// `time_scale`, read at initialisation.
    time_scale: f64,
}

impl JointReference {
    fn load(values: &Values<V>, resources: Option<&Path>) -> Result<[Table; 3], String> {
        let fmu_core::resource::ResourceText { text, source } = fmu_core::resource::read_resource(
            "table_file",
            values.string(V::table_file),
            resources,
        )?;
        let mut tables = Vec::with_capacity(3);
        for column in COLUMNS {
            let (t, y) = parse_table(&text, values.string(column), &source)?;
            tables.push(
                Table::new(t, y, values.integer(V::interpolation))
                    .map_err(|e| format!("{source}: {e}"))?,
            );
        }
        tables
            .try_into()
            .map_err(|_| "three tables expected".to_owned())
    }

    /// `[x_d, ẋ_d, ẍ_d, x⃛_d]` of each joint at `t`: the table's at `t / time_scale`, the k-th
    /// derivative divided by `time_scale^k`.
    pub fn signals(&self, t: f64) -> Result<[Signal; 3], String> {
        let tables = self
            .tables
            .as_ref()
            .ok_or_else(|| "no table loaded (initialise first)".to_owned())?;
        let c = self.time_scale;
        let scaled = |s: Signal| [s[0], s[1] / c, s[2] / (c * c), s[3] / (c * c * c)];
        let tt = t / c;
        let s = [tables[0].eval(tt), tables[1].eval(tt), tables[2].eval(tt)].map(scaled);
        if s.iter().flatten().all(|x| x.is_finite()) {
            Ok(s)
        } else {
            Err(format!("non-finite reference at t = {t} s"))
        }
    }

    fn write_outputs(values: &mut Values<V>, s: &[Signal; 3]) {
        for (vars, sig) in OUT.iter().zip(s) {
            for (var, x) in vars.iter().zip(sig) {
                values.set_real(*var, *x);
            }
        }
    }
}

impl Model for JointReference {
    type Var = V;
    const INFO: ModelInfo = ModelInfo {
        identifier: "joint_reference",
        name: "Joint reference of a planned excavator motion",
        description: "Boom, stick and bucket reference angles from a CSV table (default: the \
                      planned ISSA trench of seed 000) with their first three derivatives, in rad",
        seed: "000",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 6.253,
            step_size: 1e-3,
            tolerance: 1e-6,
        },
        state_version: 1,
        documentation: "Three reference channels x_d_<joint> (boom, stick, bucket) with their \
            exact derivatives x_d_dot, x_d_ddot, x_d_dddot, interpolated from the columns \
            column_<joint> of the CSV file table_file (header row, first column time in s, \
            strictly increasing; # lines are comments; relative to the resources folder, which \
            holds trench_issa.csv and trench_ssa.csv, the planner's seed-000 trenches at 10 ms). \
            Linear, natural cubic spline (default) or monotone cubic; time_scale stretches the \
            motion in time (2: half speed); held with zero derivatives outside the table's time \
            range. A missing or malformed file fails the \
            initialisation with a message naming the line. After a step to t + h the outputs \
            are those of t + h.",
    };

    fn instantiate(_values: &Values<V>, _ctx: &mut Ctx<'_>) -> Result<Self, String> {
        Ok(JointReference {
            tables: None,
            time_scale: 1.0,
        })
    }

    fn initialize(&mut self, values: &mut Values<V>, ctx: &mut Ctx<'_>) -> Result<(), String> {
        self.tables = Some(Self::load(values, ctx.resources)?);
        self.time_scale = values.real(V::time_scale);
        let s = self.signals(ctx.start_time)?;
        Self::write_outputs(values, &s);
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
            .signals(t + h)
            .map_err(|e| StepError::Error(format!("joint_reference: {e}")))?;
        Self::write_outputs(values, &s);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn resources() -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/joint_reference")
    }

    #[test]
    fn declarations_are_valid() {
        fmu_core::describe::check_declarations::<JointReference>().unwrap();
    }

    /// The shipped trench tables (scripts/trench-tables: the planner's 1 ms references at
    /// 10 ms) reproduce the planner's angles and rates at every 1 ms row, through the FMU.
    #[test]
    fn shipped_trench_tables_match_the_planner() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        for opt in ["issa", "ssa"] {
            let full =
                std::fs::read_to_string(root.join(format!("../planner/data/trench_{opt}.csv")))
                    .unwrap();
            let mut values = Values::<V>::start();
            values.set_string(V::table_file, &format!("trench_{opt}.csv"));
            let mut events = Vec::new();
            let res = resources();
            let mut ctx = Ctx::new(Some(&res), 0.0, &mut events);
            let mut m = JointReference::instantiate(&values, &mut ctx).unwrap();
            m.initialize(&mut values, &mut ctx).unwrap();
            for (k, joint) in ["boom", "stick", "bucket"].iter().enumerate() {
                let (tf, yf) = parse_table(&full, joint, "full").unwrap();
                let (_, yd) = parse_table(&full, &format!("{joint}_dot"), "full").unwrap();
                let (mut de, mut dr) = (0.0f64, 0.0f64);
                for ((t, y), yd) in tf.iter().zip(&yf).zip(&yd) {
                    let s = m.signals(*t).unwrap()[k];
                    de = de.max((s[0] - y).abs());
                    dr = dr.max((s[1] - yd).abs());
                }
                // Natural end conditions bend the first and last interval a little.
                assert!(de < 1e-6, "{opt} {joint}: angle off by {de:e} rad");
                assert!(dr < 1e-3, "{opt} {joint}: rate off by {dr:e} rad/s");
            }
        }
    }

    /// A step writes the signals of its end; a missing file or column fails the
    /// initialisation with a message, and nothing panics.
    #[test]
    fn steps_and_errors() {
        let res = resources();
        let mut values = Values::<V>::start();
        let mut events = Vec::new();
        let mut ctx = Ctx::new(Some(&res), 0.0, &mut events);
        let mut m = JointReference::instantiate(&values, &mut ctx).unwrap();
        m.initialize(&mut values, &mut ctx).unwrap();
        m.step(&mut values, 1.0, 0.5, &mut ctx).unwrap();
        let s = m.signals(1.5).unwrap();
        assert_eq!(values.real(V::x_d_stick), s[1][0]);
        assert_eq!(values.real(V::x_d_dddot_bucket), s[2][3]);

        // Half speed: the same angle at twice the time, the rate halved, the jerk / 8.
        let mut slow = Values::<V>::start();
        slow.set_real(V::time_scale, 2.0);
        let mut h = JointReference::instantiate(&slow, &mut ctx).unwrap();
        h.initialize(&mut slow, &mut ctx).unwrap();
        let (a, b) = (m.signals(1.5).unwrap()[0], h.signals(3.0).unwrap()[0]);
        assert_eq!(b[0], a[0]);
        assert!((b[1] - a[1] / 2.0).abs() < 1e-15 && (b[3] - a[3] / 8.0).abs() < 1e-12);

        let mut bad = Values::<V>::start();
        bad.set_string(V::column_stick, "arm");
        let mut m = JointReference::instantiate(&bad, &mut ctx).unwrap();
        let e = m.initialize(&mut bad, &mut ctx).unwrap_err();
        assert!(e.contains("arm"), "{e}");
        bad.set_string(V::table_file, "missing.csv");
        let e = m.initialize(&mut bad, &mut ctx).unwrap_err();
        assert!(e.contains("missing.csv"), "{e}");
    }
}
