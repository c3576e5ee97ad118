//! Scripts in Rhai: a student's control law, disturbance or reference (issue 32).
//!
//! A script is a set of functions; the simulation calls one of them, its [`Entry`], with a map
//! (or the time) and reads numbers back. The sandbox is the engine's: Rhai has no file,
//! network, clock or DOM access of its own, `import` and `eval` are left out, `print` and
//! `debug` go nowhere, and every call is bounded by [`Limits`] (operations, call depth,
//! expression depth, string, array and map sizes), so a script that loops forever stops with an
//! error after at most [`Limits::OPERATIONS`] operations.

use std::sync::Arc;

use rhai::{AST, Array, CallFnOptions, Dynamic, Engine, EvalAltResult, FLOAT, Map, Scope};
use web_time::{Duration, Instant};

/// Which function of a script the simulation calls, and with what.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Entry {
    /// `fn control(x)`: the scripted controller's torque.
    Control,
    /// `fn disturbance(x)`: an external torque on the plant, part of the true d.
    Disturbance,
    /// `fn reference(t)`: the desired joint trajectory.
    Reference,
}

impl Entry {
    pub const fn function(self) -> &'static str {
        match self {
            Entry::Control => "control",
            Entry::Disturbance => "disturbance",
            Entry::Reference => "reference",
        }
    }

    /// The function's signature as a script writes it.
    pub const fn signature(self) -> &'static str {
        match self {
            Entry::Control => "fn control(x)",
            Entry::Disturbance => "fn disturbance(x)",
            Entry::Reference => "fn reference(t)",
        }
    }
}

/// The sandbox's bounds on every call.
pub struct Limits;

impl Limits {
    /// Operations per call: the paper's L2 law on a 7-joint arm takes about 6,000, and the
    /// engine runs 10-50 million a second, so a runaway call stops within a few milliseconds,
    /// inside one frame.
    pub const OPERATIONS: u64 = 100_000;
    /// Wall time per call: an operation of the engine's own (a sort, a helper over a matrix)
    /// can take longer than most, so the clock bounds a call too. A law near it could not
    /// keep real time anyway (it is called up to 10,000 times a simulated second).
    pub const CALL_SECONDS: f64 = 0.010;
    /// Nested function calls (the page's stack is small).
    pub const CALL_LEVELS: usize = 16;
    /// Nesting of expressions, at the top level and inside functions.
    pub const EXPRESSION_DEPTH: usize = 48;
    pub const FUNCTION_EXPRESSION_DEPTH: usize = 24;
    /// Characters in a string, elements in an array, entries in a map.
    pub const STRING: usize = 1_000;
    pub const ARRAY: usize = 256;
    pub const MAP: usize = 100;
    /// Elements of a helper's vector, rows and columns of its matrix: the joints'.
    pub const HELPER: usize = crate::linalg::MAX_JOINTS;
    /// Characters of source.
    pub const SOURCE: usize = 100_000;
}

/// A fault in a script: where (1-based line and column, when the engine knows) and what.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub struct ScriptError {
    pub line: Option<usize>,
    pub column: Option<usize>,
    pub message: String,
}

impl std::fmt::Display for ScriptError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match (self.line, self.column) {
            (Some(line), Some(column)) => write!(f, "line {line}, column {column}: ")?,
            (Some(line), None) => write!(f, "line {line}: ")?,
            _ => {}
        }
        f.write_str(&self.message)
    }
}

impl ScriptError {
    /// A fault with no place in the source (a wrong return value, a missing function).
    pub fn general(message: impl Into<String>) -> Self {
        Self {
            line: None,
            column: None,
            message: message.into(),
        }
    }

    fn at(position: rhai::Position, message: String) -> Self {
        Self {
            line: position.line(),
            column: position.position(),
            message,
        }
    }

    /// The innermost fault of a call (a fault in a function the entry called is placed where
    /// it happened), with the function it was in.
    fn from_call(error: EvalAltResult) -> Self {
        let mut function = None;
        let mut inner = error;
        while let EvalAltResult::ErrorInFunctionCall(name, _, cause, _) = inner {
            function = Some(name);
            inner = *cause;
        }
        let position = inner.take_position();
        let mut message = match &inner {
            EvalAltResult::ErrorTerminated(..) => TOO_LONG.to_string(),
            _ => inner.to_string(),
        };
        if let Some(name) = function {
            message.push_str(&format!(" (in fn {name})"));
        }
        Self::at(position, message)
    }
}

/// The sandboxed engine every script runs in.
fn engine() -> Engine {
    let mut engine = Engine::new();
    engine
        .set_max_operations(Limits::OPERATIONS)
        .set_max_call_levels(Limits::CALL_LEVELS)
        .set_max_expr_depths(Limits::EXPRESSION_DEPTH, Limits::FUNCTION_EXPRESSION_DEPTH)
        .set_max_string_size(Limits::STRING)
        .set_max_array_size(Limits::ARRAY)
        .set_max_map_size(Limits::MAP)
        .set_strict_variables(true)
        .set_fail_on_invalid_map_property(true);
    engine.disable_symbol("eval");
    engine.on_print(|_| {});
    engine.on_debug(|_, _, _| {});
    // The clock is read from the 1,024th operation on, every 1,024: a law's usual call, a
    // few hundred operations, never reads it (in the page each read is a call into JavaScript).
    engine.on_progress(|operations| {
        if !operations.is_multiple_of(1024) {
            return None;
        }
        let now = Instant::now();
        let late = DEADLINE.with(|deadline| match deadline.get() {
            Deadline::Unset(limit) => {
                deadline.set(Deadline::At(now + limit));
                false
            }
            Deadline::At(at) => now > at,
            Deadline::None => false,
        });
        late.then(|| Dynamic::from(TOO_LONG))
    });
    register_vector_functions(&mut engine);
    engine
}

const TOO_LONG: &str = "the call took longer than its 10 ms";

/// When the call running on this thread must end ([`Limits::CALL_SECONDS`]).
#[derive(Clone, Copy)]
enum Deadline {
    /// No call runs.
    None,
    /// A call runs with this much time, counted from its first look at the clock.
    Unset(Duration),
    At(Instant),
}

thread_local! {
    static DEADLINE: std::cell::Cell<Deadline> = const { std::cell::Cell::new(Deadline::None) };
}

type Fallible<T> = Result<T, Box<EvalAltResult>>;

/// A joint vector a helper works on, on the stack, so that most helpers allocate only their
/// result.
struct Numbers {
    values: [f64; Limits::HELPER],
    len: usize,
}

impl Numbers {
    fn as_slice(&self) -> &[f64] {
        &self.values[..self.len]
    }
}

/// The elements of `values` as numbers, or which is not one; at most [`Limits::HELPER`] of
/// them, so a helper costs about what an operation does.
fn numbers(function: &str, values: &Array) -> Fallible<Numbers> {
    if values.len() > Limits::HELPER {
        return Err(format!(
            "{function}: {} elements; the helpers take joint vectors, at most {}",
            values.len(),
            Limits::HELPER
        )
        .into());
    }
    let mut out = Numbers {
        values: [0.0; Limits::HELPER],
        len: values.len(),
    };
    for (i, (slot, value)) in out.values.iter_mut().zip(values).enumerate() {
        *slot = number(value).ok_or_else(|| {
            format!(
                "{function}: element {i} is {}, not a number",
                value.type_name()
            )
        })?;
    }
    Ok(out)
}

/// Two arrays of numbers of one length.
fn pair(function: &str, a: &Array, b: &Array) -> Fallible<(Numbers, Numbers)> {
    if a.len() != b.len() {
        return Err(format!(
            "{function}: the arrays have {} and {} elements",
            a.len(),
            b.len()
        )
        .into());
    }
    Ok((numbers(function, a)?, numbers(function, b)?))
}

fn to_array(values: impl Iterator<Item = f64>) -> Array {
    values.map(Dynamic::from_float).collect()
}

/// `a op b` element by element.
fn elementwise(function: &str, a: &Array, b: &Array, op: fn(f64, f64) -> f64) -> Fallible<Array> {
    let (a, b) = pair(function, a, b)?;
    Ok(to_array(
        a.as_slice()
            .iter()
            .zip(b.as_slice())
            .map(|(&x, &y)| op(x, y)),
    ))
}

/// The rows of a helper's matrix, each checked to be an array of numbers.
fn matrix_rows<'a>(
    function: &'a str,
    m: &'a Array,
) -> Fallible<impl Iterator<Item = Fallible<Numbers>> + 'a> {
    if m.len() > Limits::HELPER {
        return Err(format!("{function}: {} rows, at most {}", m.len(), Limits::HELPER).into());
    }
    Ok(m.iter()
        .enumerate()
        .map(move |(i, row)| match row.read_lock::<Array>() {
            Some(row) => numbers(function, &row),
            None => Err(format!("{function}: row {i} is {}, not an array", row.type_name()).into()),
        }))
}

/// Vector helpers in Rust, so a law reads as its equation and runs at the speed of the
/// compiled laws' arithmetic (a loop over a matrix in the script costs about 2 us a term):
/// `add(a, b)`, `sub(a, b)`, `scale(k, a)`, `mul(M, v)` (a matrix of rows times a vector),
/// `dot(a, b)`, `norm(a)`, `zeros(n)` and `transpose(M)`. Each sums in the order the core does.
fn register_vector_functions(engine: &mut Engine) {
    engine.register_fn("add", |a: &mut Array, b: Array| {
        elementwise("add", a, &b, |x, y| x + y)
    });
    engine.register_fn("sub", |a: &mut Array, b: Array| {
        elementwise("sub", a, &b, |x, y| x - y)
    });
    engine.register_fn("scale", |k: FLOAT, a: Array| -> Fallible<Array> {
        Ok(to_array(
            numbers("scale", &a)?.as_slice().iter().map(|x| k * x),
        ))
    });
    engine.register_fn("scale", |k: rhai::INT, a: Array| -> Fallible<Array> {
        let k = k as FLOAT;
        Ok(to_array(
            numbers("scale", &a)?.as_slice().iter().map(|x| k * x),
        ))
    });
    engine.register_fn("dot", |a: &mut Array, b: Array| -> Fallible<FLOAT> {
        let (a, b) = pair("dot", a, &b)?;
        Ok(a.as_slice()
            .iter()
            .zip(b.as_slice())
            .map(|(x, y)| x * y)
            .sum())
    });
    engine.register_fn("norm", |a: &mut Array| -> Fallible<FLOAT> {
        Ok(numbers("norm", a)?
            .as_slice()
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt())
    });
    engine.register_fn("mul", |m: &mut Array, v: Array| -> Fallible<Array> {
        let v = numbers("mul", &v)?;
        let mut out = Array::with_capacity(m.len());
        for (i, row) in matrix_rows("mul", m)?.enumerate() {
            let row = row?;
            if row.len != v.len {
                return Err(format!(
                    "mul: row {i} has {} elements, the vector {}",
                    row.len, v.len
                )
                .into());
            }
            out.push(Dynamic::from_float(
                row.as_slice()
                    .iter()
                    .zip(v.as_slice())
                    .map(|(x, y)| x * y)
                    .sum(),
            ));
        }
        Ok(out)
    });
    engine.register_fn("zeros", |n: rhai::INT| -> Fallible<Array> {
        if !(0..=Limits::HELPER as rhai::INT).contains(&n) {
            return Err(format!("zeros: {n} is not a length from 0 to {}", Limits::HELPER).into());
        }
        Ok(to_array(std::iter::repeat_n(0.0, n as usize)))
    });
    engine.register_fn("transpose", |m: &mut Array| -> Fallible<Array> {
        let rows = matrix_rows("transpose", m)?.collect::<Fallible<Vec<Numbers>>>()?;
        let width = rows.first().map_or(0, |row| row.len);
        if rows.iter().any(|row| row.len != width) {
            return Err("transpose: the rows differ in length".into());
        }
        Ok((0..width)
            .map(|j| Dynamic::from_array(to_array(rows.iter().map(|row| row.values[j]))))
            .collect())
    });
}

/// A compiled script, ready to call its entry. Cloning shares the engine and the compiled
/// functions (a run's snapshot clones its law).
#[derive(Clone)]
pub struct Script {
    engine: Arc<Engine>,
    ast: Arc<AST>,
    entry: Entry,
    /// The source it was compiled from: two scripts are equal when their sources are.
    source: Arc<str>,
}

impl PartialEq for Script {
    fn eq(&self, other: &Self) -> bool {
        self.entry == other.entry && self.source == other.source
    }
}

impl std::fmt::Debug for Script {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Script({})", self.entry.signature())
    }
}

impl Script {
    /// Compiles `source` and checks that it defines `entry` with one parameter. Statements
    /// outside a function are not run: only the functions are.
    pub fn compile(source: &str, entry: Entry) -> Result<Self, ScriptError> {
        if source.chars().count() > Limits::SOURCE {
            return Err(ScriptError::general(format!(
                "the script is longer than {} characters",
                Limits::SOURCE
            )));
        }
        let engine = engine();
        let mut ast = engine
            .compile(source)
            .map_err(|error| ScriptError::at(error.1, error.0.to_string()))?;
        let arity = ast
            .iter_functions()
            .filter(|function| function.name == entry.function())
            .map(|function| function.params.len())
            .collect::<Vec<_>>();
        if !arity.contains(&1) {
            return Err(ScriptError::general(match arity.first() {
                Some(count) => format!(
                    "{} takes one parameter; this script's takes {count}",
                    entry.signature()
                ),
                None => format!("the script defines no {}", entry.signature()),
            }));
        }
        ast.clear_statements();
        Ok(Self {
            engine: Arc::new(engine),
            ast: Arc::new(ast),
            entry,
            source: source.into(),
        })
    }

    pub fn entry(&self) -> Entry {
        self.entry
    }

    /// Calls the entry with `argument`; every fault of the call, the sandbox's limits
    /// included, is an error.
    pub fn call(&self, argument: Dynamic) -> Result<Dynamic, ScriptError> {
        self.call_within(argument, Duration::from_secs_f64(Limits::CALL_SECONDS))
    }

    fn call_within(&self, argument: Dynamic, limit: Duration) -> Result<Dynamic, ScriptError> {
        let options = CallFnOptions::new().eval_ast(false).rewind_scope(true);
        DEADLINE.with(|deadline| deadline.set(Deadline::Unset(limit)));
        let outcome = self.engine.call_fn_with_options::<Dynamic>(
            options,
            &mut Scope::new(),
            &self.ast,
            self.entry.function(),
            (argument,),
        );
        DEADLINE.with(|deadline| deadline.set(Deadline::None));
        outcome.map_err(|error| ScriptError::from_call(*error))
    }
}

/// `values` as a script's array of floats.
pub fn array(values: &[f64]) -> Dynamic {
    Dynamic::from_array(values.iter().map(|&v| Dynamic::from_float(v)).collect())
}

/// The first `n` rows and columns of `rows` as a script's array of rows.
pub fn rows<const W: usize>(n: usize, rows: &[[f64; W]]) -> Dynamic {
    Dynamic::from_array(rows[..n].iter().map(|row| array(&row[..n])).collect())
}

/// `value` as a number, an integer or a float.
pub fn number(value: &Dynamic) -> Option<f64> {
    value
        .as_float()
        .ok()
        .or_else(|| value.as_int().ok().map(|i| i as FLOAT))
}

/// `value`, an array of `out.len()` finite numbers, into `out`; else what it is instead, for
/// an error that names `what`.
pub fn read_numbers(value: &Dynamic, what: &str, out: &mut [f64]) -> Result<(), String> {
    let n = out.len();
    let expected = || format!("{what} must be an array of {n} numbers");
    let Some(array) = value.read_lock::<Array>() else {
        return Err(format!("{}, not {}", expected(), value.type_name()));
    };
    if array.len() != n {
        return Err(format!("{}, not {}", expected(), array.len()));
    }
    for (j, (slot, element)) in out.iter_mut().zip(array.iter()).enumerate() {
        match number(element) {
            Some(v) if v.is_finite() => *slot = v,
            Some(v) => return Err(format!("{what}[{j}] is {v}, not a finite number")),
            None => {
                return Err(format!(
                    "{what}[{j}] is {}, not a number",
                    element.type_name()
                ));
            }
        }
    }
    Ok(())
}

/// A script's map, or what it is instead.
pub fn read_map(value: &Dynamic, what: &str) -> Result<Map, String> {
    value
        .read_lock::<Map>()
        .map(|map| map.clone())
        .ok_or_else(|| format!("{what} must be a map, not {}", value.type_name()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_syntax_error_is_placed_at_its_line_and_column() {
        let error = Script::compile("fn control(x) {\n  let a = ;\n}", Entry::Control)
            .expect_err("a syntax error");
        assert_eq!(error.line, Some(2));
        assert!(error.column.is_some(), "{error}");
        assert!(error.to_string().starts_with("line 2, column "), "{error}");
    }

    #[test]
    fn a_missing_entry_is_named() {
        let error = Script::compile("fn other(x) { 1 }", Entry::Control).expect_err("no control");
        assert_eq!(error.message, "the script defines no fn control(x)");
        let error = Script::compile("fn reference(a, b) { 1 }", Entry::Reference)
            .expect_err("two parameters");
        assert!(error.message.contains("takes one parameter"), "{error}");
    }

    #[test]
    fn a_runtime_fault_is_placed_in_the_function_it_happened_in() {
        let source = "fn helper(v) {\n  v[5]\n}\nfn control(x) {\n  helper(x.q)\n}";
        let script = Script::compile(source, Entry::Control).expect("compiles");
        let mut x = Map::new();
        x.insert("q".into(), array(&[1.0, 2.0]));
        let error = script
            .call(Dynamic::from_map(x))
            .expect_err("out of bounds");
        assert_eq!(error.line, Some(2), "{error}");
        assert!(error.message.contains("out of bounds"), "{error}");
        assert!(error.message.contains("fn helper"), "{error}");
    }

    #[test]
    fn a_loop_that_never_ends_stops_at_the_operation_limit() {
        let script = Script::compile("fn control(x) { loop { } }", Entry::Control).expect("ok");
        let error = script.call(Dynamic::UNIT).expect_err("stopped");
        assert!(error.message.contains("Too many operations"), "{error}");
        let script = Script::compile("fn control(x) { control(x) }", Entry::Control).expect("ok");
        let error = script.call(Dynamic::UNIT).expect_err("stopped");
        assert!(error.message.contains("Stack overflow"), "{error}");
    }

    #[test]
    fn a_call_past_its_time_limit_stops_and_helpers_take_joint_vectors() {
        // The clock is read every 1,024 operations: a loop of 5,000 meets a limit of zero at
        // its second look.
        let source = "fn control(x) { let k = 0; for i in 0..5000 { k += i } k }";
        let script = Script::compile(source, Entry::Control).expect("compiles");
        assert!(script.call(Dynamic::UNIT).is_ok(), "well inside 10 ms");
        let error = script
            .call_within(Dynamic::UNIT, Duration::ZERO)
            .expect_err("stopped");
        assert!(error.message.contains("longer than its 10 ms"), "{error}");
        assert!(
            script.call(Dynamic::UNIT).is_ok(),
            "the next call has its own limit"
        );
        let error = Script::compile(
            "fn control(x) { let a = [1, 2, 3, 4, 5, 6, 7, 8]; dot(a, a) }",
            Entry::Control,
        )
        .expect("compiles")
        .call(Dynamic::UNIT)
        .expect_err("too long");
        assert!(error.message.contains("at most 7"), "{error}");
    }

    #[test]
    fn the_sandbox_leaves_out_eval_import_and_large_values() {
        for source in [
            "fn control(x) { eval(\"1\") }",
            "import \"file\" as f; fn control(x) { 1 }",
        ] {
            let outcome = Script::compile(source, Entry::Control)
                .and_then(|script| script.call(Dynamic::UNIT).map(|_| ()));
            assert!(outcome.is_err(), "{source} ran");
        }
        let script = Script::compile(
            "fn control(x) { let a = []; for i in 0..100000 { a.push(i) } a }",
            Entry::Control,
        )
        .expect("ok");
        let error = script.call(Dynamic::UNIT).expect_err("too large");
        assert!(error.message.contains("too large"), "{error}");
    }

    #[test]
    fn numbers_are_read_as_floats_or_integers_and_checked() {
        let mut out = [0.0; 2];
        read_numbers(
            &Dynamic::from_array(vec![1.into(), 2.5.into()]),
            "tau",
            &mut out,
        )
        .expect("numbers");
        assert_eq!(out, [1.0, 2.5]);
        let error = read_numbers(&array(&[1.0]), "tau", &mut out).expect_err("short");
        assert_eq!(error, "tau must be an array of 2 numbers, not 1");
        let error = read_numbers(&array(&[1.0, f64::NAN]), "tau", &mut out).expect_err("NaN");
        assert_eq!(error, "tau[1] is NaN, not a finite number");
        let error = read_numbers(&Dynamic::from(3_i64), "tau", &mut out).expect_err("int");
        assert!(
            error.starts_with("tau must be an array of 2 numbers, not i64"),
            "{error}"
        );
    }
}
