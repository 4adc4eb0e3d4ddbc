//! The named functions a scenario file may write in place of a number:
//! `{ fn = "deg", args = [25.0] }`.
//!
//! A value the papers give in other units, or that follows from other values of the scenario
//! (the plant's start state on its reference, a Jacobi master's loop delay), is written as the
//! computation, not as the number it comes to, so that the file says where it comes from and
//! cannot drift from what it derives from. Each function is computed exactly as the Rust
//! builders computed it before the scenarios became files (same operations in the same order),
//! so the generated SSPs and sidecars are bit-for-bit the same.
//!
//! An argument is a number or the name of a component of the same scenario; a function that
//! reads a component uses the component's values in the file (plain numbers or functions of
//! numbers only), and the model's declared start value for a parameter the file leaves out.

use crate::registry::{self, Entry};
use crate::scenario::{Component, Param};
use fmu_core::Start;
use std::f64::consts::PI;

/// An argument of a named function.
#[derive(Debug, Clone, PartialEq)]
pub enum Arg {
    Number(f64),
    /// A name: a component of the same scenario, a model, a variable.
    Text(String),
}

/// What a function can see besides its arguments.
pub struct Context<'a> {
    /// The models (for declared start values).
    pub models: &'a [Entry],
    /// The scenario's components with their plain (and number-only function) values.
    pub components: &'a [Component],
    /// The component the value belongs to.
    pub own: &'a str,
    /// The scenario's communication step (s).
    pub step: f64,
    /// `(component, parameter)` values that are themselves functions of components: not
    /// readable by another such function.
    pub pending: &'a [(String, String)],
}

/// One named function: name, argument synopsis, what it computes.
pub struct Function {
    pub name: &'static str,
    pub args: &'static str,
    pub doc: &'static str,
    eval: fn(&[Arg], &Context) -> Result<f64, String>,
}

impl Function {
    /// Evaluates the function on `args`.
    pub fn eval(&self, args: &[Arg], ctx: &Context) -> Result<f64, String> {
        (self.eval)(args, ctx)
    }
}

const DEG: f64 = PI / 180.0;

fn numbers<const N: usize>(name: &str, args: &[Arg]) -> Result<[f64; N], String> {
    let mut out = [0.0; N];
    if args.len() != N {
        return Err(format!(
            "fn {name:?} takes {N} number argument(s), got {}",
            args.len()
        ));
    }
    for (o, a) in out.iter_mut().zip(args) {
        match a {
            Arg::Number(x) => *o = *x,
            Arg::Text(c) => return Err(format!("fn {name:?} takes numbers, got the string {c:?}")),
        }
    }
    Ok(out)
}

fn one_component<'a>(name: &str, args: &'a [Arg]) -> Result<&'a str, String> {
    match args {
        [Arg::Text(c)] => Ok(c),
        _ => Err(format!(
            "fn {name:?} takes one argument, the name of a component (a string)"
        )),
    }
}

/// A Real parameter of component `comp`: its value in the file, else its model's declared
/// start.
fn real_of(ctx: &Context, comp: &str, var: &str) -> Result<f64, String> {
    let c = ctx
        .components
        .iter()
        .find(|c| c.name == comp)
        .ok_or_else(|| format!("no component named {comp:?}"))?;
    if ctx.pending.iter().any(|(c, v)| c == comp && v == var) {
        return Err(format!(
            "{comp}.{var} is itself a function of a component; write it as a number"
        ));
    }
    if let Some((_, v)) = c.parameters.iter().find(|(n, _)| n == var) {
        return match v {
            Param::Real(x) => Ok(*x),
            other => Err(format!("{comp}.{var} is {other:?}, not a Real")),
        };
    }
    let model = registry::find(ctx.models, &c.model)
        .ok_or_else(|| format!("component {comp:?}: model {:?} is not registered", c.model))?;
    match model.var(var).and_then(|d| d.start.as_ref()) {
        Some(Start::Real(x)) => Ok(*x),
        _ => Err(format!(
            "model {:?} has no Real variable {var:?} with a start value",
            c.model
        )),
    }
}

/// `offset + sum_i a_i sin(phi_i)` and `sum_i a_i w_i cos(phi_i)` of a sum-of-sines reference
/// at t = 0 (the `reference` model's mode 0), from its four channels.
fn sines_at_zero(ctx: &Context, comp: &str) -> Result<(f64, f64), String> {
    let mut r = real_of(ctx, comp, "offset")?;
    let mut v = 0.0;
    for i in 1..=4 {
        let a = real_of(ctx, comp, &format!("amplitude{i}"))?;
        let w = real_of(ctx, comp, &format!("omega{i}"))?;
        let p = real_of(ctx, comp, &format!("phase{i}"))?;
        if a != 0.0 {
            r += a * p.sin();
            v += a * w * p.cos();
        }
    }
    Ok((r, v))
}

/// Every named function.
pub const FUNCTIONS: &[Function] = &[
    Function {
        name: "deg",
        args: "x",
        doc: "x degrees in radians: x * (pi / 180)",
        eval: |a, _| numbers::<1>("deg", a).map(|[x]| x * DEG),
    },
    Function {
        name: "pi_times",
        args: "x",
        doc: "x * pi (an angular frequency such as 5 pi rad/s, a phase such as -pi/2)",
        eval: |a, _| numbers::<1>("pi_times", a).map(|[x]| x * PI),
    },
    Function {
        name: "angular_frequency",
        args: "period",
        doc: "the angular frequency of a period (s): 2 pi / period",
        eval: |a, _| numbers::<1>("angular_frequency", a).map(|[t]| 2.0 * PI / t),
    },
    Function {
        name: "corner_frequency",
        args: "tau",
        doc: "the corner frequency (Hz) of a first-order lag of time constant tau (s): \
              1 / (2 pi tau)",
        eval: |a, _| numbers::<1>("corner_frequency", a).map(|[t]| 1.0 / (2.0 * PI * t)),
    },
    Function {
        name: "ratio",
        args: "x, y",
        doc: "x / y (e.g. an area ratio A2 / A1 from the two areas)",
        eval: |a, _| numbers::<2>("ratio", a).map(|[x, y]| x / y),
    },
    Function {
        name: "times",
        args: "x, y",
        doc: "x * y (e.g. a table's figure in units of 1e-4 m: times(11.0, 1e-4))",
        eval: |a, _| numbers::<2>("times", a).map(|[x, y]| x * y),
    },
    Function {
        name: "reflect_deg",
        args: "centre, x",
        doc: "2 centre - x * (pi / 180): the angle x degrees mirrored about centre (rad), e.g. \
              a start pose with every offset from a trajectory's first row turned",
        eval: |a, _| numbers::<2>("reflect_deg", a).map(|[c, x]| 2.0 * c - x * DEG),
    },
    Function {
        name: "sum",
        args: "x, y",
        doc: "x + y (e.g. a total volume from two chamber volumes)",
        eval: |a, _| numbers::<2>("sum", a).map(|[x, y]| x + y),
    },
    Function {
        name: "deg_sine_start",
        args: "offset, amplitude, phase",
        doc: "(offset + amplitude sin(phase)) * (pi / 180): the value at t = 0 of a sine \
              reference given in degrees (phase in rad), in radians",
        eval: |a, _| numbers::<3>("deg_sine_start", a).map(|[o, amp, p]| (o + amp * p.sin()) * DEG),
    },
    Function {
        name: "reference_start",
        args: "component",
        doc: "the value at t = 0 of the sum-of-sines reference `component`: offset + sum of \
              amplitude_i sin(phase_i)",
        eval: |a, ctx| sines_at_zero(ctx, one_component("reference_start", a)?).map(|(r, _)| r),
    },
    Function {
        name: "reference_rate_start",
        args: "component",
        doc: "the rate at t = 0 of the sum-of-sines reference `component`: sum of amplitude_i \
              omega_i cos(phase_i)",
        eval: |a, ctx| {
            sines_at_zero(ctx, one_component("reference_rate_start", a)?).map(|(_, v)| v)
        },
    },
    Function {
        name: "viscous_load_pressure",
        args: "component",
        doc: "the load pressure that carries the viscous force at the start rate of the \
              sum-of-sines reference `component` with zero acceleration: b_visc * rate / area, \
              with the plant's own b_visc and area (set in the file, else declared)",
        eval: |a, ctx| {
            let (_, v) = sines_at_zero(ctx, one_component("viscous_load_pressure", a)?)?;
            let b = real_of(ctx, ctx.own, "b_visc")?;
            let area = real_of(ctx, ctx.own, "area")?;
            Ok(b * v / area)
        },
    },
    Function {
        name: "declared",
        args: "model, variable",
        doc: "the declared start value of a Real variable of a registered model (e.g. a plant's \
              nominal mass, given to a model-based controller fitted to that plant)",
        eval: |a, ctx| match a {
            [Arg::Text(model), Arg::Text(var)] => {
                let m = registry::find(ctx.models, model)
                    .ok_or_else(|| format!("model {model:?} is not registered"))?;
                match m.var(var).and_then(|d| d.start.as_ref()) {
                    Some(Start::Real(x)) => Ok(*x),
                    _ => Err(format!(
                        "model {model:?} has no Real variable {var:?} with a start value"
                    )),
                }
            }
            _ => Err("fn \"declared\" takes two strings, a model and a variable".to_owned()),
        },
    },
    Function {
        name: "step",
        args: "",
        doc: "the scenario's communication step (s), e.g. a Jacobi master's extra loop delay",
        eval: |a, ctx| numbers::<0>("step", a).map(|[]| ctx.step),
    },
];

/// The function named `name`.
pub fn find(name: &str) -> Option<&'static Function> {
    FUNCTIONS.iter().find(|f| f.name == name)
}

/// The functions as a Markdown table, as `docs/scenarios.md` lists them (a test holds the doc to
/// it; `fmu-pack functions` prints it).
pub fn markdown_table() -> String {
    let mut out = String::from("| function | arguments | value |\n|---|---|---|\n");
    for f in FUNCTIONS {
        out.push_str(&format!("| `{}` | {} | {} |\n", f.name, f.args, f.doc));
    }
    out
}

/// The names, for error messages.
pub fn names() -> String {
    FUNCTIONS
        .iter()
        .map(|f| f.name)
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ctx<'a>(models: &'a [Entry], components: &'a [Component]) -> Context<'a> {
        Context {
            models,
            components,
            own: "plant",
            step: 0.001,
            pending: &[],
        }
    }

    #[test]
    fn docs_list_every_function() {
        let path = crate::default_root().join("docs/scenarios.md");
        let doc = std::fs::read_to_string(&path).unwrap();
        assert!(
            doc.contains(&markdown_table()),
            "{} lacks the current table of functions; paste `cargo run -p fmu-pack -- functions`",
            path.display()
        );
    }

    #[test]
    fn functions_compute_what_they_say_and_reject_wrong_arguments() {
        let models = registry::models();
        let c = ctx(&models, &[]);
        let call = |name: &str, args: &[Arg]| find(name).unwrap().eval(args, &c);
        assert_eq!(call("deg", &[Arg::Number(180.0)]), Ok(PI));
        assert_eq!(
            call("ratio", &[Arg::Number(3.0), Arg::Number(4.0)]),
            Ok(0.75)
        );
        assert_eq!(call("step", &[]), Ok(0.001));
        assert!(call("deg", &[]).is_err());
        assert!(call("deg", &[Arg::Text("x".into())]).is_err());
        let mass = call(
            "declared",
            &[Arg::Text("servo002".into()), Arg::Text("m".into())],
        );
        assert_eq!(mass, Ok(200.0));
        assert!(call(
            "declared",
            &[Arg::Text("servo002".into()), Arg::Text("no_such".into())]
        )
        .is_err());
        assert!(find("no_such").is_none());
    }
}
