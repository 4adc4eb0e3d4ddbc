//! A model driven directly in Rust, for the models' own unit tests: the calls a master makes
//! (instantiate, initialise, step, read), without the C ABI and without resources. Every
//! failure panics with the model's message, which is what a test wants.

use crate::{Ctx, Model, Value, Values, VariableSet};

/// One instance of `M` with its variable values, the events it logged and its time.
pub struct Run<M: Model> {
    /// The model.
    pub model: M,
    /// Its variable values (set parameters and inputs here).
    pub values: Values<M::Var>,
    /// The event messages it reported.
    pub events: Vec<String>,
    /// The time the next [`Run::step`] starts at (s).
    pub t: f64,
}

impl<M: Model> Run<M> {
    /// Instantiates and initialises at t = 0 with the start values changed by `set`.
    pub fn new(set: impl FnOnce(&mut Values<M::Var>)) -> Run<M> {
        let mut values = Values::<M::Var>::start();
        set(&mut values);
        let mut events = Vec::new();
        let mut ctx = Ctx::new(None, 0.0, &mut events);
        let mut model = M::instantiate(&values, &mut ctx).expect("instantiate");
        model.initialize(&mut values, &mut ctx).expect("initialize");
        Run {
            model,
            values,
            events,
            t: 0.0,
        }
    }

    /// One communication step of `h` seconds from [`Run::t`].
    pub fn step(&mut self, h: f64) {
        let mut ctx = Ctx::new(None, 0.0, &mut self.events);
        if let Err(e) = self.model.step(&mut self.values, self.t, h, &mut ctx) {
            panic!("step from t = {} s: {e:?}", self.t);
        }
        self.t += h;
    }

    /// A Real variable's value.
    pub fn get(&self, v: M::Var) -> f64 {
        self.values.real(v)
    }
}

/// Every Real variable of `v` that is not finite, as `name = value`.
pub fn non_finite<V: VariableSet>(v: &Values<V>) -> Vec<String> {
    V::DECLS
        .iter()
        .enumerate()
        .filter_map(|(vr, d)| match v.get(vr) {
            Some(Value::Real(x)) if !x.is_finite() => Some(format!("{} = {x}", d.name)),
            _ => None,
        })
        .collect()
}
