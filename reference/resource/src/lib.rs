//! A value from the FMU's own files (the Reference FMUs' `Resource`): the
//! output `y` is the first byte of `resources/y.txt` — the letter `a`, 97 —
//! read from the resource folder the importer names at instantiation (FMI
//! 2.0 `fmuResourceLocation`, a `file:` URI; FMI 3.0 `resourcePath`; fmukit
//! passes it as [`Context::resources`]). The file travels in the `.fmu`
//! ([`ModelInfo::with_resources`]).
//!
//! The file is read once, when `y` is first needed: at the end of
//! initialization, or when `y` is read before (as the Reference FMU does);
//! without a resource location, or without the file, that call fails and says
//! why. Unlike the Reference FMU v0.0.39, whose `y` is a C `char` (signed on
//! x86-64, so a first byte above 127 would be negative there), `y` is the
//! byte's value, 0 to 255, and an empty file is an error (not `EOF`, −1).
//!
//! Model Exchange (no states, no events), Co-Simulation by fmukit's solver
//! (steps of 1 s), FMU states.
use std::path::PathBuf;

use fmukit::prelude::*;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum V {
    Time,
    Y,
}

/// The file whose first byte is `y`, in the FMU's `resources/` folder.
const FILE: &str = "y.txt";

static INFO: ModelInfo<V> = ModelInfo::new("Resource", "This model loads data from a resource file", |t| {
    t.time(V::Time);
    t.discrete_output("y", V::Y).with_description("Value of the first character in resources/y.txt");
})
.with_default_start_and_stop(0.0, 1.0)
.with_resources(&[(FILE, include_bytes!("../resources/y.txt"))]);

#[derive(Clone, Debug, Default)]
pub struct Resource {
    /// Where the importer unpacked the FMU's resources.
    folder: Option<PathBuf>,
    /// The first byte of the file, once read.
    y: Option<i32>,
}

impl Resource {
    fn y(&mut self) -> ModelResult<i32> {
        if let Some(y) = self.y {
            return Ok(y);
        }
        let Some(folder) = &self.folder else {
            return Err(format!("no resource location was given at instantiation: cannot read resources/{FILE}"));
        };
        let path = folder.join(FILE);
        let bytes = std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let first = *bytes.first().ok_or_else(|| format!("{} is empty", path.display()))?;
        self.y = Some(i32::from(first));
        Ok(i32::from(first))
    }
}

impl Model for Resource {
    type Binding = V;
    const INFO: &'static ModelInfo<V> = &INFO;
    fn instantiated(&mut self, context: &Context<'_>) -> ModelResult {
        self.folder = context.resources.map(PathBuf::from);
        Ok(())
    }
    fn get(&mut self, v: &Variable<V>, _: usize) -> ModelResult<Value<'_>> {
        match v.binding {
            V::Y => Ok(Value::Integer(self.y()?)),
            V::Time => unreachable!("fmukit answers the time"),
        }
    }
    fn set(&mut self, v: &Variable<V>, _: usize, _: Value<'_>) -> ModelResult {
        Err(format!("{} cannot be set", v.name))
    }
    fn exit_initialization_mode(&mut self) -> ModelResult {
        self.y().map(|_| ())
    }
}

impl ModelExchange for Resource {}

/// An FMU state is `y` as far as it was read; the resource folder stays the instance's own.
impl Snapshot for Resource {
    type Saved = Option<i32>;
    fn save(&self) -> Option<i32> {
        self.y
    }
    fn restore(&mut self, saved: &Option<i32>, _initialized: bool) -> ModelResult {
        self.y = *saved;
        Ok(())
    }
    fn encode(saved: &Option<i32>, w: &mut Writer) {
        w.bool(saved.is_some());
        w.i32(saved.unwrap_or(0));
    }
    fn decode(r: &mut Reader<'_>) -> ModelResult<Option<i32>> {
        let read = r.bool("whether y was read")?;
        let y = r.i32()?;
        if !(0..=255).contains(&y) {
            return Err(format!("serialized state has y = {y}, not a byte"));
        }
        Ok(read.then_some(y))
    }
}

fmukit::export_fmus!(fmu::<Resource>().model_exchange().co_simulation_by_solver(1.0).fmu_states().build());
