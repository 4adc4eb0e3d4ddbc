//! SI units for variable declarations, with the display units engineers read.
//!
//! Each unit carries its SI base-unit exponents so that `modelDescription.xml` gets a complete
//! `<UnitDefinitions>` entry (`<BaseUnit kg=.. m=.. s=.. .../>`), and a list of display units
//! (`bar`, `mm`, `deg`, `L/min`, ...) with the factor and offset the FMI standard defines:
//! `value_in_display_unit = factor * value_in_unit + offset`.

/// One display unit of a [`Unit`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    /// Name of the display unit, e.g. `mm`.
    pub name: &'static str,
    /// Display value = `factor` × value in the unit + `offset`.
    pub factor: f64,
    /// See `factor`.
    pub offset: f64,
}

/// A unit: name, SI base-unit exponents and display units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    /// Name of the unit in `modelDescription.xml`, e.g. `m/s`.
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub base: [i8; 8],
    /// Display units offered to the host.
    pub display: &'static [DisplayUnit],
}

const fn du(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit {
        name,
        factor,
        offset: 0.0,
    }
}

const fn unit(name: &'static str, base: [i8; 8], display: &'static [DisplayUnit]) -> Unit {
    Unit {
        name,
        base,
        display,
    }
}

//                                   kg  m   s  A  K mol cd rad
/// Dimensionless (display: %).
pub const ONE: Unit = unit("1", [0, 0, 0, 0, 0, 0, 0, 0], &[du("%", 100.0)]);
/// Second (display: ms).
pub const S: Unit = unit("s", [0, 0, 1, 0, 0, 0, 0, 0], &[du("ms", 1e3)]);
/// Hertz.
pub const HZ: Unit = unit("Hz", [0, 0, -1, 0, 0, 0, 0, 0], &[]);
/// Per second (a rate).
pub const PER_S: Unit = unit("1/s", [0, 0, -1, 0, 0, 0, 0, 0], &[]);
/// Per second squared.
pub const PER_S2: Unit = unit("1/s2", [0, 0, -2, 0, 0, 0, 0, 0], &[]);
/// Kilogram (display: t).
pub const KG: Unit = unit("kg", [1, 0, 0, 0, 0, 0, 0, 0], &[du("t", 1e-3)]);
/// Metre (display: mm).
pub const M: Unit = unit("m", [0, 1, 0, 0, 0, 0, 0, 0], &[du("mm", 1e3)]);
/// Metre per second (display: mm/s).
pub const M_PER_S: Unit = unit("m/s", [0, 1, -1, 0, 0, 0, 0, 0], &[du("mm/s", 1e3)]);
/// Metre per second squared (display: mm/s2).
pub const M_PER_S2: Unit = unit("m/s2", [0, 1, -2, 0, 0, 0, 0, 0], &[du("mm/s2", 1e3)]);
/// Metre per second cubed (jerk).
pub const M_PER_S3: Unit = unit("m/s3", [0, 1, -3, 0, 0, 0, 0, 0], &[]);
/// Square metre (display: cm2).
pub const M2: Unit = unit("m2", [0, 2, 0, 0, 0, 0, 0, 0], &[du("cm2", 1e4)]);
/// Cubic metre.
pub const M3: Unit = unit(
    "m3",
    [0, 3, 0, 0, 0, 0, 0, 0],
    &[du("L", 1e3), du("cm3", 1e6)],
);
/// Cubic metre per second (display: L/min).
pub const M3_PER_S: Unit = unit("m3/s", [0, 3, -1, 0, 0, 0, 0, 0], &[du("L/min", 6e4)]);
/// Pascal.
pub const PA: Unit = unit(
    "Pa",
    [1, -1, -2, 0, 0, 0, 0, 0],
    &[du("bar", 1e-5), du("MPa", 1e-6)],
);
/// Pascal per second (display: MPa/s).
pub const PA_PER_S: Unit = unit("Pa/s", [1, -1, -3, 0, 0, 0, 0, 0], &[du("MPa/s", 1e-6)]);
/// Newton (display: kN).
pub const N: Unit = unit("N", [1, 1, -2, 0, 0, 0, 0, 0], &[du("kN", 1e-3)]);
/// Newton per metre, a stiffness (display: kN/m).
pub const N_PER_M: Unit = unit("N/m", [1, 0, -2, 0, 0, 0, 0, 0], &[du("kN/m", 1e-3)]);
/// Newton second per metre, a linear damping.
pub const N_S_PER_M: Unit = unit("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0], &[]);
/// Newton metre, a torque (display: kN.m).
pub const N_M: Unit = unit("N.m", [1, 2, -2, 0, 0, 0, 0, 0], &[du("kN.m", 1e-3)]);
/// Newton metre second per radian, a rotary damping.
pub const N_M_S_PER_RAD: Unit = unit("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1], &[]);
/// Kilogram square metre, a moment of inertia.
pub const KG_M2: Unit = unit("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0], &[]);
/// Kilogram per cubic metre, a density.
pub const KG_PER_M3: Unit = unit("kg/m3", [1, -3, 0, 0, 0, 0, 0, 0], &[]);
/// Radian.
pub const RAD: Unit = unit(
    "rad",
    [0, 0, 0, 0, 0, 0, 0, 1],
    &[du("deg", 180.0 / core::f64::consts::PI)],
);
/// Radian per second.
pub const RAD_PER_S: Unit = unit(
    "rad/s",
    [0, 0, -1, 0, 0, 0, 0, 1],
    &[du("deg/s", 180.0 / core::f64::consts::PI)],
);
/// Radian per second squared.
pub const RAD_PER_S2: Unit = unit(
    "rad/s2",
    [0, 0, -2, 0, 0, 0, 0, 1],
    &[du("deg/s2", 180.0 / core::f64::consts::PI)],
);
/// Radian per second cubed.
pub const RAD_PER_S3: Unit = unit(
    "rad/s3",
    [0, 0, -3, 0, 0, 0, 0, 1],
    &[du("deg/s3", 180.0 / core::f64::consts::PI)],
);
/// Volt (a valve command).
pub const V: Unit = unit("V", [1, 2, -3, -1, 0, 0, 0, 0], &[]);
/// Ampere (display: mA).
pub const A: Unit = unit("A", [0, 0, 0, 1, 0, 0, 0, 0], &[du("mA", 1e3)]);
/// Kelvin (display: degC).
pub const K: Unit = unit(
    "K",
    [0, 0, 0, 0, 1, 0, 0, 0],
    &[DisplayUnit {
        name: "degC",
        factor: 1.0,
        offset: -273.15,
    }],
);
/// Leakage coefficient, volume flow per pressure.
pub const M3_PER_S_PA: Unit = unit("m3/(s.Pa)", [-1, 4, 1, 0, 0, 0, 0, 0], &[]);
/// Orifice gain `Q = k u sqrt(dp)` with `u` in volts: m3/(s.V.sqrt(Pa)).
/// sqrt(Pa) has non-integer base exponents, so no BaseUnit is given (exponents all zero would
/// be wrong); the unit is declared by name only.
pub const ORIFICE_GAIN_PER_V: Unit = unit("m3/(s.V.Pa0.5)", [0; 8], &[]);
/// Orifice gain `Q = k u sqrt(dp)` with `u` normalised (dimensionless).
pub const ORIFICE_GAIN: Unit = unit("m3/(s.Pa0.5)", [0; 8], &[]);

impl Unit {
    /// True when the base-unit exponents are meaningful (units involving sqrt(Pa) are not).
    pub fn has_base_unit(&self) -> bool {
        self.base.iter().any(|&e| e != 0) || self.name == "1"
    }
}
