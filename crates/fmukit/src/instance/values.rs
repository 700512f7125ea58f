//! `fmi2Get*` / `fmi2Set*` and `fmi3Get*` / `fmi3Set*` of every type: from a
//! value reference through the model's one table to its elements, checked
//! (type, phase, causality, finiteness, range, enumeration item) before the
//! model sees them; a set changes nothing unless every value is accepted.

use super::{allowed, CallError, CallResult, Instance, Interface, Phase};
use crate::arrays::Shape;
use crate::checks::integer_range;
use crate::description::Description;
use crate::model::{Model, Value};
use crate::slots::Capabilities;
use crate::variables::{Causality, Dimension, Initial, ValueType, Variability, Variable};
use crate::Edition;

/// The type family of one get/set function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// `fmi2*Real`, `fmi3*Float64`.
    Real,
    Float32,
    Int8,
    UInt8,
    Int16,
    UInt16,
    /// `fmi2*Integer` (Integer and Enumeration), `fmi3*Int32`.
    Integer,
    UInt32,
    /// `fmi3*Int64` (Int64 and Enumeration).
    Int64,
    UInt64,
    Boolean,
    String,
    Binary,
}

impl Family {
    /// The name of the family in `edition`'s function names.
    pub fn name(self, edition: Edition) -> &'static str {
        match (self, edition) {
            (Family::Real, Edition::Fmi2) => "Real",
            (Family::Real, Edition::Fmi3) => "Float64",
            (Family::Integer, Edition::Fmi2) => "Integer",
            (Family::Integer, Edition::Fmi3) => "Int32",
            (Family::Float32, _) => "Float32",
            (Family::Int8, _) => "Int8",
            (Family::UInt8, _) => "UInt8",
            (Family::Int16, _) => "Int16",
            (Family::UInt16, _) => "UInt16",
            (Family::UInt32, _) => "UInt32",
            (Family::Int64, _) => "Int64",
            (Family::UInt64, _) => "UInt64",
            (Family::Boolean, _) => "Boolean",
            (Family::String, _) => "String",
            (Family::Binary, _) => "Binary",
        }
    }

    /// Whether a variable of `value_type` is accessed by this family in `edition`.
    pub fn serves(self, value_type: ValueType, edition: Edition) -> bool {
        match (self, value_type) {
            (Family::Integer, ValueType::Enumeration(_)) => edition == Edition::Fmi2,
            (Family::Int64, ValueType::Enumeration(_)) => edition == Edition::Fmi3,
            _ => Family::of(value_type) == Some(self),
        }
    }

    fn of(value_type: ValueType) -> Option<Family> {
        Some(match value_type {
            ValueType::Real => Family::Real,
            ValueType::Float32 => Family::Float32,
            ValueType::Int8 => Family::Int8,
            ValueType::UInt8 => Family::UInt8,
            ValueType::Int16 => Family::Int16,
            ValueType::UInt16 => Family::UInt16,
            ValueType::Integer => Family::Integer,
            ValueType::UInt32 => Family::UInt32,
            ValueType::Int64 => Family::Int64,
            ValueType::UInt64 => Family::UInt64,
            ValueType::Boolean => Family::Boolean,
            ValueType::String => Family::String,
            ValueType::Binary => Family::Binary,
            ValueType::Enumeration(_) | ValueType::Clock => return None,
        })
    }

    /// How a variable of `value_type` is declared, for messages.
    fn declared(value_type: ValueType, edition: Edition) -> &'static str {
        match (value_type, edition) {
            (ValueType::Enumeration(_), Edition::Fmi2) => "Integer",
            (ValueType::Enumeration(_), Edition::Fmi3) => "Enumeration (accessed as Int64)",
            (other, Edition::Fmi2) => other.fmi2_name().unwrap_or("?"),
            (other, Edition::Fmi3) => other.fmi3_name(),
        }
    }
}

/// A Rust value type of a get/set function and its conversions.
pub trait Scalar: Copy + Default + 'static {
    const FAMILY: Family;
    /// The value the model gave, if it is of this type (Enumerations come as Integer).
    fn from_value(value: Value<'_>) -> Option<Self>;
    /// The value to pass to the model for a variable of `value_type`.
    fn to_value(self, value_type: ValueType) -> Result<Value<'static>, String>;
}

macro_rules! scalar {
    ($ty:ty, $family:ident, $variant:ident) => {
        impl Scalar for $ty {
            const FAMILY: Family = Family::$family;
            #[inline]
            fn from_value(value: Value<'_>) -> Option<Self> {
                match value {
                    Value::$variant(v) => Some(v),
                    _ => None,
                }
            }
            #[inline]
            fn to_value(self, _: ValueType) -> Result<Value<'static>, String> {
                Ok(Value::$variant(self))
            }
        }
    };
}

scalar!(f64, Real, Real);
scalar!(f32, Float32, Float32);
scalar!(i8, Int8, Int8);
scalar!(u8, UInt8, UInt8);
scalar!(i16, Int16, Int16);
scalar!(u16, UInt16, UInt16);
scalar!(i32, Integer, Integer);
scalar!(u32, UInt32, UInt32);
scalar!(u64, UInt64, UInt64);
scalar!(bool, Boolean, Boolean);

impl Scalar for i64 {
    const FAMILY: Family = Family::Int64;
    #[inline]
    fn from_value(value: Value<'_>) -> Option<Self> {
        match value {
            Value::Int64(v) => Some(v),
            // FMI 3.0 reads Enumerations as Int64.
            Value::Integer(v) => Some(i64::from(v)),
            _ => None,
        }
    }
    #[inline]
    fn to_value(self, value_type: ValueType) -> Result<Value<'static>, String> {
        match value_type {
            ValueType::Enumeration(ty) => {
                i32::try_from(self).map(Value::Integer).map_err(|_| format!("{self} is not an item of {}", ty.name))
            }
            _ => Ok(Value::Int64(self)),
        }
    }
}

/// One element a value reference names: a table variable and the element's
/// index in it (0 for a scalar and for each scalar of a run).
pub type ElementRef<B> = (&'static Variable<B>, usize);

/// The number of elements of the FMI 3.0 array `variable` of the table, with
/// its extents from the current values of the structural parameters.
pub(crate) fn extent_of<M: Model>(
    model: &mut M,
    description: &Description<M::Binding>,
    variable: &Variable<M::Binding>,
) -> CallResult<usize> {
    let mut n = 1usize;
    for dimension in &variable.dimensions {
        let extent = match *dimension {
            Dimension::Fixed(extent) => extent,
            Dimension::Parameter(vr) => {
                let parameter = description
                    .variables
                    .by_value_reference(vr)
                    .ok_or_else(|| CallError::error(format!("internal error: no dimension {vr}")))?;
                let value = model.get(parameter, 0)?;
                value
                    .as_extent()
                    .ok_or_else(|| CallError::error(format!("{} = {value:?} is not a size", parameter.name)))?
            }
        };
        n = n.saturating_mul(extent);
    }
    Ok(n)
}

impl<M: Model, C: Capabilities<M>> Instance<M, C> {
    /// The elements behind FMI 2.0 value references of `family`.
    #[inline]
    fn fmi2_element(&self, vr: u32, family: Family) -> CallResult<&'static Variable<M::Binding>> {
        let description = self.description;
        let variable = description.fmi2_variable(vr).ok_or_else(|| unknown_fmi2(description, vr))?;
        if !family.serves(variable.value_type, Edition::Fmi2) {
            return Err(wrong_type(variable, vr, family, Edition::Fmi2));
        }
        Ok(variable)
    }

    /// The elements behind FMI 3.0 value references of `family`, checked to
    /// number `n_values` (an array counts all its elements).
    pub fn fmi3_elements(
        &mut self,
        vrs: &[u32],
        family: Option<Family>,
        n_values: Option<usize>,
    ) -> CallResult<Vec<ElementRef<M::Binding>>> {
        let description = self.description;
        let table = &description.variables;
        let mut all = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let variable = description.fmi3_variable(vr).ok_or_else(|| unknown_fmi3(description, vr))?;
            let head = table
                .by_value_reference(variable.elements[0])
                .ok_or_else(|| CallError::error(format!("internal error: no element for value reference {vr}")))?;
            if let Some(family) = family {
                if !family.serves(head.value_type, Edition::Fmi3) {
                    return Err(CallError::error(format!(
                        "value reference {vr} is {} variable \"{}\", not a {} variable",
                        Family::declared(head.value_type, Edition::Fmi3),
                        variable.name,
                        family.name(Edition::Fmi3)
                    )));
                }
            }
            match variable.shape {
                Shape::Scalar => all.push((head, 0)),
                Shape::Run => {
                    for &element in &variable.elements {
                        let v = table
                            .by_value_reference(element)
                            .ok_or_else(|| CallError::error(format!("internal error: no element {element}")))?;
                        all.push((v, 0));
                    }
                }
                Shape::Array => {
                    let n = extent_of(&mut self.model, description, head)?;
                    all.extend((0..n).map(|k| (head, k)));
                }
            }
        }
        if let Some(n_values) = n_values {
            if all.len() != n_values {
                return Err(CallError::error(format!(
                    "nValues = {n_values}, but the {} value references name {} values (arrays count all their elements)",
                    vrs.len(),
                    all.len()
                )));
            }
        }
        Ok(all)
    }

    /// Reads one element (after the phase check of the caller).
    #[inline]
    pub(crate) fn read(&mut self, variable: &Variable<M::Binding>, element: usize) -> CallResult<Value<'_>> {
        match variable.causality {
            // The independent variable is fmukit's own: no model is asked.
            Causality::Independent => Ok(Value::Real(self.time())),
            _ => Ok(self.model.get(variable, element)?),
        }
    }

    /// `fmi2Get{Real,Integer,Boolean}`: fills `out` with one value per `vrs` entry.
    #[inline]
    pub fn get_fmi2<T: Scalar>(&mut self, function: &str, vrs: &[u32], out: &mut [T]) -> CallResult {
        self.require(function, allowed::GET)?;
        // Every value reference first: a refused call must not have read (and
        // so perhaps built) anything.
        for &vr in vrs {
            self.fmi2_element(vr, T::FAMILY)?;
        }
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let variable = self.fmi2_element(vr, T::FAMILY)?;
            let value = self.read(variable, 0)?;
            *slot = T::from_value(value).ok_or_else(|| internal_type(variable))?;
        }
        Ok(())
    }

    /// `fmi3Get{Type}`: fills `out` with every element the value references name.
    pub fn get_fmi3<T: Scalar>(&mut self, function: &str, vrs: &[u32], out: &mut [T]) -> CallResult {
        self.require(function, allowed::GET)?;
        if self.all_scalars(vrs) {
            // The per-step case: scalars only, no list of elements to build.
            if vrs.len() != out.len() {
                return Err(CallError::error(format!(
                    "nValues = {}, but the {} value references name {} values (arrays count all their elements)",
                    out.len(),
                    vrs.len(),
                    vrs.len()
                )));
            }
            for &vr in vrs {
                self.fmi3_scalar(vr, T::FAMILY)?;
            }
            for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
                let variable = self.fmi3_scalar(vr, T::FAMILY)?;
                let value = self.read(variable, 0)?;
                *slot = T::from_value(value).ok_or_else(|| internal_type(variable))?;
            }
            return Ok(());
        }
        let elements = self.fmi3_elements(vrs, Some(T::FAMILY), Some(out.len()))?;
        for ((variable, element), slot) in elements.into_iter().zip(out.iter_mut()) {
            let value = self.read(variable, element)?;
            *slot = T::from_value(value).ok_or_else(|| internal_type(variable))?;
        }
        Ok(())
    }

    /// Whether every value reference names an FMI 3.0 scalar (O(log n) each).
    fn all_scalars(&self, vrs: &[u32]) -> bool {
        vrs.iter().all(|&vr| self.description.fmi3_variable(vr).is_some_and(|v| v.shape == Shape::Scalar))
    }

    fn fmi3_scalar(&self, vr: u32, family: Family) -> CallResult<&'static Variable<M::Binding>> {
        let description = self.description;
        let variable = description.variables.by_value_reference(vr).ok_or_else(|| unknown_fmi3(description, vr))?;
        if !family.serves(variable.value_type, Edition::Fmi3) {
            return Err(wrong_type(variable, vr, family, Edition::Fmi3));
        }
        Ok(variable)
    }

    /// `fmi2GetString` / `fmi3GetString`: the strings, copied into the
    /// instance (valid until its next string call).
    pub fn get_strings(
        &mut self,
        function: &str,
        vrs: &[u32],
        n_values: Option<usize>,
    ) -> CallResult<&[std::ffi::CString]> {
        self.require(function, allowed::GET)?;
        let elements: Vec<ElementRef<M::Binding>> = match self.options.edition {
            Edition::Fmi2 => {
                vrs.iter().map(|&vr| Ok((self.fmi2_element(vr, Family::String)?, 0))).collect::<CallResult<_>>()?
            }
            Edition::Fmi3 => self.fmi3_elements(vrs, Some(Family::String), n_values)?,
        };
        let mut strings = Vec::with_capacity(elements.len());
        for (variable, element) in elements {
            let value = self.read(variable, element)?;
            let Value::String(text) = value else { return Err(internal_type(variable)) };
            strings.push(std::ffi::CString::new(text.replace('\0', " ")).unwrap_or_default());
        }
        self.returned_strings = strings;
        Ok(&self.returned_strings)
    }

    /// `fmi3GetBinary`: the values, copied into the instance.
    pub fn get_binaries(&mut self, vrs: &[u32], n_values: usize) -> CallResult<&[Vec<u8>]> {
        self.require("GetBinary", allowed::GET)?;
        let elements = self.fmi3_elements(vrs, Some(Family::Binary), Some(n_values))?;
        let mut binaries = Vec::with_capacity(elements.len());
        for (variable, element) in elements {
            let value = self.read(variable, element)?;
            let Value::Binary(bytes) = value else { return Err(internal_type(variable)) };
            binaries.push(bytes.to_vec());
        }
        self.returned_binaries = binaries;
        Ok(&self.returned_binaries)
    }

    /// The phases in which a set of `family` may be called.
    fn set_phases(&self, family: Family) -> &'static [Phase] {
        match (self.options.edition, family) {
            (Edition::Fmi2, Family::Real) => allowed::SET_REAL,
            (Edition::Fmi2, _) => allowed::SET_DISCRETE,
            (Edition::Fmi3, _) => allowed::SET_FMI3,
        }
    }

    /// `fmi2Set*`: checks every value first, then applies them all, so a
    /// refused call changes nothing.
    #[inline]
    pub fn set_fmi2<T: Scalar>(&mut self, function: &str, vrs: &[u32], values: &[T]) -> CallResult {
        self.require(function, self.set_phases(T::FAMILY))?;
        self.refuse_in_step_failed()?;
        let mut batch = Vec::with_capacity(vrs.len());
        for (&vr, &value) in vrs.iter().zip(values) {
            let variable = self.fmi2_element(vr, T::FAMILY)?;
            let value = value.to_value(variable.value_type)?;
            self.check_settable(variable, T::FAMILY)?;
            check_value(variable, value)?;
            batch.push((variable, 0, value));
        }
        Ok(self.model.set_batch(&batch)?)
    }

    /// `fmi3Set{Type}`: as [`Instance::set_fmi2`], arrays element by element.
    pub fn set_fmi3<T: Scalar>(&mut self, function: &str, vrs: &[u32], values: &[T]) -> CallResult {
        self.require(function, self.set_phases(T::FAMILY))?;
        let elements = self.fmi3_elements(vrs, Some(T::FAMILY), Some(values.len()))?;
        self.check_settable_arrays(vrs, T::FAMILY)?;
        let mut batch = Vec::with_capacity(elements.len());
        for ((variable, element), &value) in elements.into_iter().zip(values) {
            let value = value.to_value(variable.value_type)?;
            self.check_settable(variable, T::FAMILY)?;
            check_value(variable, value)?;
            batch.push((variable, element, value));
        }
        Ok(self.model.set_batch(&batch)?)
    }

    /// `fmi2SetString` / `fmi3SetString` / `fmi3SetBinary`: as the numeric sets.
    pub fn set_texts(&mut self, function: &str, family: Family, vrs: &[u32], values: &[Value<'_>]) -> CallResult {
        self.require(function, self.set_phases(family))?;
        self.refuse_in_step_failed()?;
        let elements: Vec<ElementRef<M::Binding>> = match self.options.edition {
            Edition::Fmi2 => {
                vrs.iter().map(|&vr| Ok((self.fmi2_element(vr, family)?, 0))).collect::<CallResult<_>>()?
            }
            Edition::Fmi3 => {
                let elements = self.fmi3_elements(vrs, Some(family), Some(values.len()))?;
                self.check_settable_arrays(vrs, family)?;
                elements
            }
        };
        let mut batch = Vec::with_capacity(elements.len());
        for ((variable, element), &value) in elements.into_iter().zip(values) {
            self.check_settable(variable, family)?;
            batch.push((variable, element, value));
        }
        Ok(self.model.set_batch(&batch)?)
    }

    /// Whether `variable` may be set now (FMI 2.0 §3.2.3, §4.2.4; FMI 3.0
    /// §2.3): fixed parameters until the end of initialization, tunable ones
    /// also in Event Mode and between steps, inputs always (in Continuous-Time
    /// Mode the continuous ones only), `initial = exact` / `approx` outputs and
    /// locals before the end of initialization, structural parameters in the
    /// configuration modes.
    /// Whether each variable may be set now, arrays included whatever their
    /// size: an array a structural parameter sized to zero elements (FMI 3.0.2
    /// §2.4.7.2) is still a variable the state's list of settable variables
    /// names or not (§2.3.2-§2.3.7), though the elements checked one by one
    /// would not show it. `vrs` are known FMI 3.0 value references.
    fn check_settable_arrays(&self, vrs: &[u32], family: Family) -> CallResult {
        for &vr in vrs {
            if let Some(variable) = self.description.variables.by_value_reference(vr).filter(|v| v.is_array()) {
                self.check_settable(variable, family)?;
            }
        }
        Ok(())
    }

    fn check_settable(&self, variable: &Variable<M::Binding>, family: Family) -> CallResult {
        let phase = self.phase;
        let configuring = matches!(phase, Phase::ConfigurationMode | Phase::ReconfigurationMode);
        let before_running = matches!(phase, Phase::Instantiated | Phase::InitializationMode);
        let refuse = |why: String| Err(CallError::error(why));
        if variable.causality == Causality::StructuralParameter {
            return match phase {
                Phase::ConfigurationMode => Ok(()),
                Phase::ReconfigurationMode if variable.variability == Variability::Tunable => Ok(()),
                _ if before_running && phase == Phase::Instantiated => refuse(format!(
                    "{} is a structural parameter: it can be set only in Configuration Mode (fmi3EnterConfigurationMode)",
                    variable.name
                )),
                _ => refuse(format!(
                    "{} is a structural parameter: it can be set only in Configuration Mode{} (state is \"{}\")",
                    variable.name,
                    if variable.variability == Variability::Tunable { " or Reconfiguration Mode" } else { "" },
                    self.options.phase_name(phase)
                )),
            };
        }
        if configuring {
            return refuse(format!(
                "{} is not a structural parameter: in {} only structural parameters can be set",
                variable.name,
                self.options.phase_name(phase)
            ));
        }
        match variable.causality {
            Causality::Input => {
                if phase == Phase::ContinuousTimeMode
                    && (variable.variability != Variability::Continuous
                        || !matches!(family, Family::Real | Family::Float32))
                {
                    return refuse(format!(
                        "{} is discrete: in continuous-time mode only continuous inputs can be set",
                        variable.name
                    ));
                }
                Ok(())
            }
            Causality::Parameter if variable.variability == Variability::Constant => {
                refuse(format!("{} is a constant: it cannot be set", variable.name))
            }
            Causality::Parameter if before_running => Ok(()),
            Causality::Parameter
                if variable.variability == Variability::Tunable
                    && matches!(phase, Phase::EventMode | Phase::StepComplete) =>
            {
                Ok(())
            }
            Causality::Parameter => refuse(format!(
                "{} is a {} parameter: it can be set only before {}{} (state is \"{}\")",
                variable.name,
                if variable.variability == Variability::Tunable { "tunable" } else { "fixed" },
                self.options.edition.function("ExitInitializationMode"),
                if variable.variability == Variability::Tunable { " and in event mode or between steps" } else { "" },
                self.options.phase_name(phase)
            )),
            // A continuous state: in Continuous-Time Mode (FMI 2.0.5 §3.2.3 condition 5,
            // FMI 3.0.2 §3.2.1), and in FMI 3.0 Event Mode unless it has reinit (§2.3.5).
            Causality::Output | Causality::Local
                if matches!(family, Family::Real | Family::Float32)
                    && ((phase == Phase::ContinuousTimeMode && self.options.interface == Interface::ModelExchange)
                        || (phase == Phase::EventMode
                            && self.options.edition == Edition::Fmi3
                            && !variable.reinit))
                    && self
                        .description
                        .variables
                        .derivatives()
                        .any(|d| d.derivative_of == Some(variable.value_reference)) =>
            {
                Ok(())
            }
            Causality::Output | Causality::Local
                if matches!(variable.initial, Some(Initial::Exact | Initial::Approx))
                    && variable.variability != Variability::Constant
                    && before_running =>
            {
                Ok(())
            }
            other => refuse(format!(
                "{} is {}: it cannot be set{}",
                variable.name,
                match other {
                    Causality::CalculatedParameter => "a calculated parameter",
                    Causality::Output => "an output",
                    Causality::Local => "a local variable",
                    _ => "the independent variable",
                },
                if matches!(variable.initial, Some(Initial::Exact | Initial::Approx))
                    && variable.variability != Variability::Constant
                {
                    " after initialization"
                } else {
                    ""
                }
            )),
        }
    }
}

/// The checks every model shares before its own `set`: finite floats within
/// the table's `min`/`max`, integers within `min`/`max`, Enumeration values
/// that name an item.
fn check_value<B>(variable: &Variable<B>, value: Value<'_>) -> CallResult {
    let name = &variable.name;
    if let Value::Real(v) = value {
        if !v.is_finite() {
            return Err(CallError::error(format!("{name} = {v}: values must be finite")));
        }
    }
    if let Value::Float32(v) = value {
        if !v.is_finite() {
            return Err(CallError::error(format!("{name} = {v}: values must be finite")));
        }
    }
    let Some(number) = value.as_number() else { return Ok(()) };
    if let ValueType::Enumeration(ty) = variable.value_type {
        if ty.item(number as i32).is_none() {
            let legal: Vec<String> = ty.items.iter().map(|i| format!("{} = {}", i.value, i.name)).collect();
            return Err(CallError::error(format!(
                "{name} = {number} is not a legal {} ({})",
                ty.name,
                legal.join(", ")
            )));
        }
    }
    if let Some(min) = variable.min {
        if number < min {
            return Err(CallError::error(format!("{name} = {number} is below its minimum {min}")));
        }
    }
    if let Some(max) = variable.max {
        if number > max {
            return Err(CallError::error(format!("{name} = {number} is above its maximum {max}")));
        }
    }
    let _ = integer_range;
    Ok(())
}

#[cold]
fn internal_type<B>(variable: &Variable<B>) -> CallError {
    CallError::error(format!("internal error: {} has the wrong type", variable.name))
}

#[cold]
fn wrong_type<B>(variable: &Variable<B>, vr: u32, family: Family, edition: Edition) -> CallError {
    CallError::error(format!(
        "value reference {vr} is {} variable \"{}\", not a {} variable",
        Family::declared(variable.value_type, edition),
        variable.name,
        family.name(edition)
    ))
}

#[cold]
fn unknown_fmi2<B>(description: &Description<B>, vr: u32) -> CallError {
    let n = description.variables.fmi2().len();
    CallError::error(format!("unknown value reference {vr} (this FMU has {n} FMI 2.0 variables)"))
}

#[cold]
fn unknown_fmi3<B>(description: &Description<B>, vr: u32) -> CallError {
    let table = &description.variables;
    match table.by_value_reference(vr) {
        // The value reference of an element of a run (not the first).
        Some(element) if element.editions.has_fmi3() => {
            let array = description.fmi3_variables.iter().find(|v| v.elements.contains(&vr));
            CallError::error(format!(
                "unknown value reference {vr}: in FMI 3.0 \"{}\" is an element of the array \"{}\" (value reference {}); get or set the whole array",
                element.name,
                array.map_or("?", |a| a.name.as_str()),
                array.map_or(0, |a| a.value_reference)
            ))
        }
        _ => CallError::error(format!("unknown value reference {vr}")),
    }
}
