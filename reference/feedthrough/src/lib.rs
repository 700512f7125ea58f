//! The Reference FMUs' `Feedthrough`: a variable of every type of both
//! editions, each output equal to its input (`y = u`), and two parameters
//! (fixed and tunable) that nothing reads. Model Exchange (no continuous
//! states), Co-Simulation by fmukit's solver (0.1 s steps, as upstream) and
//! FMU states.
//!
//! - FMI 2.0: Real (continuous and discrete), Integer, Boolean, String and
//!   Enumeration at upstream's value references 0, 5–10, 19, 20, 27–30, 33, 34;
//! - FMI 3.0: also Float32, Int8 … UInt64 and Binary: value references 0–34.
//!
//! An input and its output share one binding: the output *is* the input.
//!
//! **Beyond the Reference FMU**: `Float64_array_input` (value reference 35), a
//! fixed 2 × 3 Float64 array of FMI 3.0 only, and `Float64_array_output` (36)
//! that follows it element by element (the "arrays in 3.0" of the issue).
//! Upstream v0.0.39 has no array in Feedthrough, so no reference CSV covers
//! them: `tests/arrays.rs` checks them through the in-process FMI 3.0 API, and
//! `tests/python/test_feedthrough_arrays.py` that fmpy reads them; the
//! reference comparison leaves their two columns aside.
//!
//! Upstream's FMI 3.0 Co-Simulation also declares `providesIntermediateUpdate`
//! and `canReturnEarlyAfterIntermediateUpdate`; fmukit offers no intermediate
//! update, so this port declares both false.
//!
//! Where this port differs from upstream on purpose (no reference case
//! exercises any of it): an output cannot be set (upstream's `setBoolean`
//! accepts `Boolean_output`, which FMI 2.0 §2.2.7 and FMI 3.0 §2.4.7.4 forbid);
//! strings and binaries have no 128-byte limit; `fmi3GetContinuousStates`
//! with no states answers OK (upstream answers fmi3Error, so fmpy's FMI 3.0
//! Euler cannot run it: those cases are not in the reference data).
use fmukit::prelude::*;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum V {
    Time,
    FixedParameter,
    TunableParameter,
    Float32Continuous,
    Float32Discrete,
    Float64Continuous,
    Float64Discrete,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Boolean,
    String,
    Binary,
    Enumeration,
    Float64Array,
}

static OPTION: EnumerationType = EnumerationType {
    name: "Option",
    description: "Two options",
    items: &[item("Option 1", 1, "First option"), item("Option 2", 2, "Second option")],
};

/// The extents of the array pair beyond the Reference FMU, and its start (row-major).
const ARRAY: [Dimension; 2] = [Dimension::Fixed(2), Dimension::Fixed(3)];
const ARRAY_START: [Start; 6] =
    [Start::Real(1.0), Start::Real(2.0), Start::Real(3.0), Start::Real(4.0), Start::Real(5.0), Start::Real(6.0)];

/// `<prefix>_input` and `<prefix>_output` at the next two value references;
/// a type FMI 2.0 lacks makes both FMI 3.0 only.
fn pair(t: &mut Table<V>, prefix: &str, ty: ValueType, variability: Variability, start: Start, binding: V) {
    let fmi3_only = ty.fmi2_name().is_none();
    let input = t.typed_input(format!("{prefix}_input"), ty, variability, start, binding);
    if fmi3_only {
        input.only_fmi3();
    }
    let output = t.typed_output(format!("{prefix}_output"), ty, variability, binding);
    if fmi3_only {
        output.only_fmi3();
    }
}

fn build(t: &mut Table<V>) {
    use ValueType as T;
    use Variability::{Continuous, Discrete};
    t.time(V::Time);
    pair(t, "Float32_continuous", T::Float32, Continuous, Start::Float32(0.0), V::Float32Continuous);
    pair(t, "Float32_discrete", T::Float32, Discrete, Start::Float32(0.0), V::Float32Discrete);
    t.parameter("Float64_fixed_parameter", T::Real, Start::Real(0.0), V::FixedParameter);
    t.tunable_parameter("Float64_tunable_parameter", T::Real, Start::Real(0.0), V::TunableParameter);
    pair(t, "Float64_continuous", T::Real, Continuous, Start::Real(0.0), V::Float64Continuous);
    pair(t, "Float64_discrete", T::Real, Discrete, Start::Real(0.0), V::Float64Discrete);
    let integers = [
        ("Int8", T::Int8, V::Int8),
        ("UInt8", T::UInt8, V::UInt8),
        ("Int16", T::Int16, V::Int16),
        ("UInt16", T::UInt16, V::UInt16),
        ("Int32", T::Integer, V::Int32),
        ("UInt32", T::UInt32, V::UInt32),
        ("Int64", T::Int64, V::Int64),
        ("UInt64", T::UInt64, V::UInt64),
    ];
    for (prefix, ty, binding) in integers {
        pair(t, prefix, ty, Discrete, Start::Integer(0), binding);
    }
    pair(t, "Boolean", T::Boolean, Discrete, Start::Boolean(false), V::Boolean);
    pair(t, "String", T::String, Discrete, Start::String("Set me!"), V::String);
    pair(t, "Binary", T::Binary, Discrete, Start::Binary(b"foo"), V::Binary);
    pair(t, "Enumeration", T::Enumeration(&OPTION), Discrete, Start::Integer(1), V::Enumeration);
    t.typed_input("Float64_array_input", T::Real, Continuous, Start::Real(0.0), V::Float64Array)
        .with_dimensions(&ARRAY, &ARRAY_START)
        .with_description("A 2 x 3 array input (beyond the Reference FMU)");
    t.typed_output("Float64_array_output", T::Real, Continuous, V::Float64Array)
        .with_dimensions(&ARRAY, &[])
        .with_description("Equals Float64_array_input, element by element (beyond the Reference FMU)");
}

/// Each output depends on its input only, at initialization too.
fn structure(table: &[Variable<V>], v: &Variable<V>) -> Structure {
    if v.causality != Causality::Output {
        return Structure::default();
    }
    let input = table.iter().filter(|u| u.binding == v.binding && u.causality == Causality::Input);
    let dependencies = Dependencies::Only(input.map(|u| u.value_reference).collect());
    Structure { output: Some(dependencies.clone()), derivative: None, initial: Some(dependencies) }
}

static INFO: ModelInfo<V> =
    ModelInfo::new("Feedthrough", "A model to test different variable types, causalities, and variabilities", build)
        .with_structure(structure)
        // Upstream declares no stepSize; this is its fixed internal step.
        .with_default_experiment(0.0, 2.0, 0.1);

#[derive(Clone, Debug, Default)]
pub struct Feedthrough {
    fixed: f64,
    tunable: f64,
    float32_continuous: f32,
    float32_discrete: f32,
    float64_continuous: f64,
    float64_discrete: f64,
    int8: i8,
    uint8: u8,
    int16: i16,
    uint16: u16,
    int32: i32,
    uint32: u32,
    int64: i64,
    uint64: u64,
    boolean: bool,
    string: String,
    binary: Vec<u8>,
    enumeration: i32,
    array: [f64; 6],
}

impl Model for Feedthrough {
    type Binding = V;
    const INFO: &'static ModelInfo<V> = &INFO;

    fn get(&mut self, v: &Variable<V>, element: usize) -> ModelResult<Value<'_>> {
        Ok(match v.binding {
            V::FixedParameter => Value::Real(self.fixed),
            V::TunableParameter => Value::Real(self.tunable),
            V::Float32Continuous => Value::Float32(self.float32_continuous),
            V::Float32Discrete => Value::Float32(self.float32_discrete),
            V::Float64Continuous => Value::Real(self.float64_continuous),
            V::Float64Discrete => Value::Real(self.float64_discrete),
            V::Int8 => Value::Int8(self.int8),
            V::UInt8 => Value::UInt8(self.uint8),
            V::Int16 => Value::Int16(self.int16),
            V::UInt16 => Value::UInt16(self.uint16),
            V::Int32 => Value::Integer(self.int32),
            V::UInt32 => Value::UInt32(self.uint32),
            V::Int64 => Value::Int64(self.int64),
            V::UInt64 => Value::UInt64(self.uint64),
            V::Boolean => Value::Boolean(self.boolean),
            V::String => Value::String(&self.string),
            V::Binary => Value::Binary(&self.binary),
            V::Enumeration => Value::Integer(self.enumeration),
            V::Float64Array => Value::Real(*self.array.get(element).ok_or("no such element")?),
            V::Time => return Err("fmukit answers the time".into()),
        })
    }

    fn set(&mut self, v: &Variable<V>, element: usize, value: Value<'_>) -> ModelResult {
        match (v.binding, value) {
            (V::FixedParameter, Value::Real(x)) => self.fixed = x,
            (V::TunableParameter, Value::Real(x)) => self.tunable = x,
            (V::Float32Continuous, Value::Float32(x)) => self.float32_continuous = x,
            (V::Float32Discrete, Value::Float32(x)) => self.float32_discrete = x,
            (V::Float64Continuous, Value::Real(x)) => self.float64_continuous = x,
            (V::Float64Discrete, Value::Real(x)) => self.float64_discrete = x,
            (V::Int8, Value::Int8(n)) => self.int8 = n,
            (V::UInt8, Value::UInt8(n)) => self.uint8 = n,
            (V::Int16, Value::Int16(n)) => self.int16 = n,
            (V::UInt16, Value::UInt16(n)) => self.uint16 = n,
            (V::Int32, Value::Integer(n)) => self.int32 = n,
            (V::UInt32, Value::UInt32(n)) => self.uint32 = n,
            (V::Int64, Value::Int64(n)) => self.int64 = n,
            (V::UInt64, Value::UInt64(n)) => self.uint64 = n,
            (V::Boolean, Value::Boolean(b)) => self.boolean = b,
            (V::String, Value::String(s)) => self.string = s.to_string(),
            (V::Binary, Value::Binary(b)) => self.binary = b.to_vec(),
            (V::Enumeration, Value::Integer(n)) => self.enumeration = n,
            (V::Float64Array, Value::Real(x)) => *self.array.get_mut(element).ok_or("no such element")? = x,
            _ => return Err(format!("{} cannot be set to {value:?}", v.name)),
        }
        Ok(())
    }
}

impl ModelExchange for Feedthrough {}

fmukit::snapshot_fields!(Feedthrough {
    fixed,
    tunable,
    float32_continuous,
    float32_discrete,
    float64_continuous,
    float64_discrete,
    int8,
    uint8,
    int16,
    uint16,
    int32,
    uint32,
    int64,
    uint64,
    boolean,
    string,
    binary,
    enumeration,
    array,
});

fmukit::export_fmus!(fmu::<Feedthrough>().model_exchange().co_simulation_by_solver(0.1).fmu_states().build());
