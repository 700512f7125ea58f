//! The checks a table and its interfaces pass before an FMU is registered:
//! what FMI 2.0 §2.2.7 and FMI 3.0 §2.4.7 require of each variable, and
//! what the interfaces require of the table (Model Exchange needs continuous
//! states with derivatives, Scheduled Execution input clocks, …). Each
//! failure names the variable and the rule.

use crate::description::Interfaces;
use crate::variables::{
    Causality, ClockAttributes, Dimension, Editions, Initial, IntervalVariability, Start, ValueType, Variability,
    Variable, Variables,
};

/// Checks `table` offering `interfaces`; the first inconsistency, as a message.
pub fn check<B: Copy + PartialEq>(table: &Variables<B>, interfaces: &Interfaces) -> Result<(), String> {
    if !interfaces.fmi2 && !interfaces.fmi3 {
        return Err("the FMU exists in neither FMI 2.0 nor FMI 3.0".into());
    }
    if interfaces.co_simulation.is_none() && !interfaces.model_exchange && !interfaces.scheduled_execution {
        return Err("the FMU offers no interface (Co-Simulation, Model Exchange or Scheduled Execution)".into());
    }
    if interfaces.scheduled_execution && !interfaces.fmi3 {
        return Err("Scheduled Execution exists in FMI 3.0 only".into());
    }
    if interfaces.fmi2 && interfaces.co_simulation.is_none() && !interfaces.model_exchange {
        return Err("in FMI 2.0 the FMU must offer Co-Simulation or Model Exchange".into());
    }
    let independents = table.all().iter().filter(|v| v.causality == Causality::Independent).count();
    if independents > 1 {
        return Err(format!("{independents} variables have causality independent; at most one may"));
    }
    for v in table.all() {
        check_variable(table, v, interfaces).map_err(|e| format!("variable \"{}\": {e}", v.name))?;
        check_aliases(table, v).map_err(|e| format!("variable \"{}\": {e}", v.name))?;
    }
    // Model Exchange needs neither states nor event indicators: a model of
    // time events alone (Stair) is legal (FMI 3.0 §3.1), so nothing is checked.
    if interfaces.scheduled_execution {
        let input_clocks = table.clocks().filter(|c| c.causality == Causality::Input).count();
        if input_clocks == 0 {
            return Err("Scheduled Execution needs at least one input clock (a model partition)".into());
        }
    }
    Ok(())
}

fn check_variable<B: Copy + PartialEq>(
    table: &Variables<B>,
    v: &Variable<B>,
    interfaces: &Interfaces,
) -> Result<(), String> {
    let fmi3_only_type = v.value_type.fmi2_name().is_none();
    if v.editions.has_fmi2() && interfaces.fmi2 {
        if fmi3_only_type {
            return Err(format!(
                "type {} exists in FMI 3.0 only: mark the variable only_fmi3()",
                v.value_type.fmi3_name()
            ));
        }
        if v.is_array() || !v.clocks.is_empty() || v.causality == Causality::StructuralParameter {
            return Err(
                "arrays, clocked variables and structural parameters exist in FMI 3.0 only: mark it only_fmi3()".into(),
            );
        }
    }
    if v.editions == Editions::Fmi3Only && !interfaces.fmi3 {
        return Err("the variable exists in FMI 3.0 only but the FMU has no FMI 3.0 edition".into());
    }
    if v.editions == Editions::Fmi2Only && !interfaces.fmi2 {
        return Err("the variable exists in FMI 2.0 only but the FMU has no FMI 2.0 edition".into());
    }
    check_kind(v)?;
    check_start(v)?;
    if let Some(unit) = v.unit {
        if !v.value_type.is_float() && v.value_type != ValueType::Real {
            return Err(format!("only Float32/Float64 variables have a unit (\"{unit}\")"));
        }
        if !table.info.units.iter().any(|u| u.name == unit) {
            return Err(format!("unit \"{unit}\" is not among the model's units"));
        }
    }
    if v.nominal.is_some() && !v.value_type.is_float() {
        return Err("only Float32/Float64 variables have a nominal".into());
    }
    if let Some(n) = v.nominal {
        if !(n.is_finite() && n > 0.0) {
            return Err(format!("nominal = {n} must be finite and > 0"));
        }
    }
    if let (Some(min), Some(max)) = (v.min, v.max) {
        if min > max {
            return Err(format!("min = {min} > max = {max}"));
        }
    }
    if let Some(state) = v.derivative_of {
        let Some(s) = table.by_value_reference(state) else {
            return Err(format!("it is der() of value reference {state}, which is no variable"));
        };
        if !s.value_type.is_float() || s.variability != Variability::Continuous {
            return Err(format!("its state \"{}\" must be a continuous Float64", s.name));
        }
        if !v.value_type.is_float() || v.variability != Variability::Continuous {
            return Err("a state derivative must be a continuous Float64".into());
        }
        if table.derivatives().filter(|d| d.derivative_of == Some(state)).count() > 1 {
            return Err(format!("the state \"{}\" has more than one derivative", s.name));
        }
        if s.dimensions != v.dimensions {
            return Err(format!("it and its state \"{}\" have different dimensions", s.name));
        }
    }
    if v.reinit && !table.derivatives().any(|d| d.derivative_of == Some(v.value_reference)) {
        return Err("reinit is for continuous states, and no der() names this variable".into());
    }
    for dimension in &v.dimensions {
        if let Dimension::Parameter(vr) = dimension {
            let Some(p) = table.by_value_reference(*vr) else {
                return Err(format!("its dimension refers to value reference {vr}, which is no variable"));
            };
            let integer = matches!(
                p.value_type,
                ValueType::UInt8
                    | ValueType::UInt16
                    | ValueType::UInt32
                    | ValueType::UInt64
                    | ValueType::Int8
                    | ValueType::Int16
                    | ValueType::Integer
                    | ValueType::Int64
            );
            if !(integer && (p.causality == Causality::StructuralParameter || p.variability == Variability::Constant)) {
                return Err(format!(
                    "its dimension \"{}\" must be an integer structural parameter or constant",
                    p.name
                ));
            }
        }
    }
    for clock in &v.clocks {
        match table.by_value_reference(*clock) {
            Some(c) if c.value_type == ValueType::Clock => {}
            _ => return Err(format!("it is clocked by value reference {clock}, which is no clock")),
        }
    }
    if v.value_type == ValueType::Clock {
        let Some(clock) = v.clock else { return Err("a clock needs its attributes".into()) };
        if !matches!(v.causality, Causality::Input | Causality::Output | Causality::Local) {
            return Err("a clock's causality is input, output or local".into());
        }
        check_clock(v, clock, interfaces)?;
    }
    Ok(())
}

/// The attributes of a clock (FMI 3.0.2 §2.4.4, the attributes of `ClockType`;
/// §2.2.8.2, the table of Clock types).
fn check_clock<B>(v: &Variable<B>, clock: ClockAttributes, interfaces: &Interfaces) -> Result<(), String> {
    use IntervalVariability::*;
    let periodic = matches!(clock.interval_variability, Constant | Fixed | Tunable);
    if v.causality == Causality::Output && clock.interval_variability != Triggered {
        return Err("an output clock's intervalVariability must be triggered".into());
    }
    if v.causality == Causality::Output && clock.priority.is_some() {
        return Err("an output clock must not have a priority".into());
    }
    if interfaces.scheduled_execution && v.causality == Causality::Input && clock.priority.is_none() {
        return Err("in Scheduled Execution every input clock needs a priority".into());
    }
    if interfaces.scheduled_execution && v.causality == Causality::Local {
        return Err("local clocks are not allowed in Scheduled Execution".into());
    }
    if clock.interval_variability == Constant && clock.interval.is_none() {
        return Err("a constant clock needs its interval (intervalDecimal)".into());
    }
    if let Some(interval) = clock.interval {
        if !periodic {
            return Err(format!(
                "intervalDecimal is for periodic clocks (constant, fixed, tunable), not {}",
                clock.interval_variability.name()
            ));
        }
        if !(interval.is_finite() && interval > 0.0) {
            return Err(format!("intervalDecimal = {interval} must be finite and > 0"));
        }
    }
    if let Some(shift) = clock.shift {
        if clock.interval.is_none() {
            return Err("shiftDecimal needs intervalDecimal".into());
        }
        if !(shift.is_finite() && shift >= 0.0) {
            return Err(format!("shiftDecimal = {shift} must be finite and >= 0"));
        }
    }
    Ok(())
}

/// FMI 3.0 aliases (FMI 3.0.2 §2.4.7.3): a name unique among all variables
/// and aliases, a display unit only on floats and one of the unit's, on a
/// variable of FMI 3.0 that is no element of a run (one FMI 3.0 array of
/// FMI 2.0 scalars: the alias would name an element). The display unit of the
/// variable itself obeys the same rules.
fn check_aliases<B: Copy + PartialEq>(table: &Variables<B>, v: &Variable<B>) -> Result<(), String> {
    let display_units_of_unit = |display_unit: &str| {
        let unit = v.unit.and_then(|name| table.info.units.iter().find(|u| u.name == name));
        unit.is_some_and(|u| u.display_units.iter().any(|d| d.name == display_unit))
    };
    if let Some(display_unit) = v.display_unit.filter(|_| v.display_unit_chosen) {
        if !display_units_of_unit(display_unit) {
            return Err(format!("display unit \"{display_unit}\" is no display unit of its unit"));
        }
    }
    if v.aliases.is_empty() {
        return Ok(());
    }
    if !v.editions.has_fmi3() {
        return Err("aliases exist in FMI 3.0 only, and the variable is of FMI 2.0 only".into());
    }
    if v.editions == Editions::Both && crate::arrays::parse_element_name(&v.name).is_some() {
        return Err("an element of an FMI 3.0 array of scalars cannot have aliases".into());
    }
    for alias in &v.aliases {
        let aliases_so_named = table.all().iter().flat_map(|other| &other.aliases).filter(|a| a.name == alias.name);
        if table.by_name(alias.name).is_some() || aliases_so_named.count() > 1 {
            return Err(format!("the alias name \"{}\" is used twice", alias.name));
        }
        if let Some(display_unit) = alias.display_unit {
            if !v.value_type.is_float() || !display_units_of_unit(display_unit) {
                return Err(format!(
                    "alias \"{}\": display unit \"{display_unit}\" is no display unit of the variable's unit",
                    alias.name
                ));
            }
        }
    }
    Ok(())
}

/// The combinations of causality, variability and initial FMI allows
/// (FMI 2.0 §2.2.7 table; FMI 3.0 §2.4.7.4).
fn check_kind<B>(v: &Variable<B>) -> Result<(), String> {
    use Causality::*;
    use Variability::*;
    let legal_variability = match v.causality {
        Parameter | CalculatedParameter => matches!(v.variability, Fixed | Tunable),
        StructuralParameter => matches!(v.variability, Fixed | Tunable),
        Input => matches!(v.variability, Discrete | Continuous),
        Output => matches!(v.variability, Constant | Discrete | Continuous),
        Local => true,
        Independent => v.variability == Continuous,
    };
    if !legal_variability {
        return Err(format!("causality {:?} cannot have variability {:?}", v.causality, v.variability));
    }
    if v.variability == Continuous && !v.value_type.is_float() {
        return Err("only Float32/Float64 variables can be continuous".into());
    }
    let legal_initial = match (v.causality, v.variability, v.initial) {
        (Independent, _, None) => true,
        (Independent, _, Some(_)) => false,
        (Input, _, None) => true,
        // FMI 3.0 allows initial = exact on inputs; FMI 2.0 forbids any.
        (Input, _, Some(Initial::Exact)) => v.editions == crate::variables::Editions::Fmi3Only,
        (Input, _, Some(_)) => false,
        (_, Constant, None | Some(Initial::Exact)) => true,
        (_, Constant, Some(_)) => false,
        (Parameter | StructuralParameter, _, None | Some(Initial::Exact)) => true,
        (Parameter | StructuralParameter, _, Some(_)) => false,
        (CalculatedParameter, _, None | Some(Initial::Calculated | Initial::Approx)) => true,
        (CalculatedParameter, _, Some(Initial::Exact)) => false,
        (Output | Local, _, _) => true,
    };
    if !legal_initial && v.value_type != ValueType::Clock {
        return Err(format!(
            "causality {:?} with variability {:?} cannot have initial {:?}",
            v.causality, v.variability, v.initial
        ));
    }
    Ok(())
}

/// Start values: where FMI requires one (parameters, inputs, constants,
/// `initial = exact` / `approx`), of the variable's type, inside `min`/`max`,
/// an item of its enumeration; none where FMI forbids it (`calculated`, independent).
fn check_start<B>(v: &Variable<B>) -> Result<(), String> {
    let has_start = v.start.is_some() || !v.array_start.is_empty();
    let needs = matches!(v.causality, Causality::Parameter | Causality::StructuralParameter | Causality::Input)
        || v.variability == Variability::Constant
        || matches!(v.initial, Some(Initial::Exact | Initial::Approx));
    if v.value_type == ValueType::Clock {
        return if has_start { Err("a clock has no start value".into()) } else { Ok(()) };
    }
    if needs && !has_start && v.value_type != ValueType::Binary {
        return Err("it needs a start value (parameter, input, constant or initial exact/approx)".into());
    }
    let forbidden = v.causality == Causality::Independent || v.initial == Some(Initial::Calculated);
    if forbidden && has_start {
        return Err("it must not have a start value (independent, or initial = calculated)".into());
    }
    let starts: Vec<Start> = v.start.into_iter().chain(v.array_start.iter().copied()).collect();
    for start in starts {
        check_start_value(v, start)?;
    }
    if v.is_array() && !v.array_start.is_empty() {
        let fixed: Option<usize> = v
            .dimensions
            .iter()
            .map(|d| match d {
                Dimension::Fixed(n) => Some(*n),
                Dimension::Parameter(_) => None,
            })
            .product();
        if let Some(n) = fixed {
            if v.array_start.len() != n && v.array_start.len() != 1 {
                return Err(format!("{} start values for an array of {n} elements", v.array_start.len()));
            }
        }
    }
    Ok(())
}

fn check_start_value<B>(v: &Variable<B>, start: Start) -> Result<(), String> {
    let number: Option<f64> = match (v.value_type, start) {
        (ValueType::Real, Start::Real(x)) => Some(x),
        (ValueType::Float32, Start::Float32(x)) => Some(f64::from(x)),
        (ValueType::Float32, Start::Real(x)) => Some(x),
        (ValueType::Boolean, Start::Boolean(_)) => None,
        (ValueType::String, Start::String(_)) => None,
        (ValueType::Binary, Start::Binary(_)) => None,
        (ValueType::Enumeration(ty), Start::Integer(n)) => {
            if ty.item(n).is_none() {
                return Err(format!("start {n} is no item of {}", ty.name));
            }
            Some(f64::from(n))
        }
        (ty, Start::Integer(n)) if is_integer(ty) => {
            check_integer_range(ty, i128::from(n))?;
            Some(f64::from(n))
        }
        (ty, Start::Int64(n)) if is_integer(ty) => {
            check_integer_range(ty, i128::from(n))?;
            Some(n as f64)
        }
        (ty, Start::UInt64(n)) if is_integer(ty) => {
            check_integer_range(ty, i128::from(n))?;
            Some(n as f64)
        }
        (ty, start) => return Err(format!("start {start:?} is not a value of type {}", ty.fmi3_name())),
    };
    if let Some(x) = number {
        if v.value_type.is_float() && !x.is_finite() {
            return Err(format!("start {x} is not finite"));
        }
        if v.min.is_some_and(|min| x < min) || v.max.is_some_and(|max| x > max) {
            return Err(format!("start {x} is outside [min, max]"));
        }
    }
    Ok(())
}

fn is_integer(ty: ValueType) -> bool {
    matches!(
        ty,
        ValueType::Int8
            | ValueType::UInt8
            | ValueType::Int16
            | ValueType::UInt16
            | ValueType::Integer
            | ValueType::UInt32
            | ValueType::Int64
            | ValueType::UInt64
    )
}

/// The range of an integer type.
pub fn integer_range(ty: ValueType) -> (i128, i128) {
    match ty {
        ValueType::Int8 => (i8::MIN.into(), i8::MAX.into()),
        ValueType::UInt8 => (0, u8::MAX.into()),
        ValueType::Int16 => (i16::MIN.into(), i16::MAX.into()),
        ValueType::UInt16 => (0, u16::MAX.into()),
        ValueType::Integer | ValueType::Enumeration(_) => (i32::MIN.into(), i32::MAX.into()),
        ValueType::UInt32 => (0, u32::MAX.into()),
        ValueType::Int64 => (i64::MIN.into(), i64::MAX.into()),
        ValueType::UInt64 => (0, u64::MAX.into()),
        _ => (0, 0),
    }
}

fn check_integer_range(ty: ValueType, n: i128) -> Result<(), String> {
    let (lo, hi) = integer_range(ty);
    if n < lo || n > hi {
        return Err(format!("start {n} is outside the range of {}", ty.fmi3_name()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::variables::{BaseUnit, DisplayUnit, ModelInfo, Unit, Variables};
    use crate::Interfaces;

    static UNITS: [Unit; 1] = [Unit {
        name: "m",
        base: BaseUnit { m: 1, ..BaseUnit::ONE },
        display_units: &[DisplayUnit { name: "ft", factor: 3.280839895, offset: 0.0 }],
    }];

    const BOTH: Interfaces = Interfaces {
        fmi2: true,
        fmi3: true,
        co_simulation: None,
        model_exchange: true,
        scheduled_execution: false,
        fmu_state: false,
        derivatives: false,
    };

    fn checked(info: &'static ModelInfo<u8>) -> Result<(), String> {
        super::check(&Variables::build(info)?, &BOTH)
    }

    static GOOD: ModelInfo<u8> = ModelInfo::new("Good", "", |t| {
        let h = t.state_local("h", 1.0, 0).with_unit("m").with_display_unit(None).with_reinit();
        h.with_alias("h_ft", "", Some("ft"));
        t.derivative(0, "der(h)", 1);
    })
    .with_units(&UNITS);

    static TAKEN: ModelInfo<u8> = ModelInfo::new("Taken", "", |t| {
        t.state_local("h", 1.0, 0).with_alias("der(h)", "", None);
        t.derivative(0, "der(h)", 1);
    });

    static TWICE: ModelInfo<u8> = ModelInfo::new("Twice", "", |t| {
        t.state_local("h", 1.0, 0).with_alias("y", "", None);
        t.derivative(0, "der(h)", 1).with_alias("y", "", None);
    });

    static FOREIGN_UNIT: ModelInfo<u8> = ModelInfo::new("ForeignUnit", "", |t| {
        t.state_local("h", 1.0, 0).with_alias("h_in", "", Some("in"));
        t.derivative(0, "der(h)", 1);
    });

    static ELEMENT: ModelInfo<u8> = ModelInfo::new("Element", "", |t| {
        t.state_local("x[1]", 1.0, 0).with_alias("first", "", None);
        t.derivative(0, "der(x[1])", 1);
    });

    #[test]
    fn aliases_follow_fmi3_2_4_7_3() {
        assert_eq!(checked(&GOOD), Ok(()));
        let built = Variables::build(&GOOD).unwrap();
        // The chosen "no display unit" survives the table's default (the unit's first).
        assert_eq!(built.by_name("h").unwrap().display_unit, None);
        assert!(checked(&TAKEN).unwrap_err().contains("alias name \"der(h)\" is used twice"));
        assert!(checked(&TWICE).unwrap_err().contains("alias name \"y\" is used twice"));
        assert!(checked(&FOREIGN_UNIT).unwrap_err().contains("display unit \"in\""));
        assert!(checked(&ELEMENT).unwrap_err().contains("element of an FMI 3.0 array"));
    }

    #[test]
    fn only_fmi3_descriptions_list_aliases() {
        let description = crate::Description::build(&GOOD, BOTH).unwrap();
        let fmi3 = &description.fmi3.as_ref().unwrap().xml;
        assert!(fmi3.contains(r#"<Alias name="h_ft" description="" displayUnit="ft"/>"#), "{fmi3}");
        let fmi2 = &description.fmi2.as_ref().unwrap().xml;
        assert!(!fmi2.contains("h_ft"), "{fmi2}");
        assert!(!fmi2.contains(r#"displayUnit="ft""#), "{fmi2}");
    }

    static NO_STEP: ModelInfo<u8> = ModelInfo::new("NoStep", "", |t| {
        t.state_local("h", 1.0, 0);
        t.derivative(0, "der(h)", 1);
    })
    .with_default_start_and_stop(0.0, 1.0);

    #[test]
    fn a_default_experiment_may_omit_its_step_size() {
        let description = crate::Description::build(&NO_STEP, BOTH).unwrap();
        for xml in [&description.fmi2.as_ref().unwrap().xml, &description.fmi3.as_ref().unwrap().xml] {
            assert!(xml.contains(r#"<DefaultExperiment startTime="0" stopTime="1"/>"#), "{xml}");
        }
    }

    #[test]
    fn fmi2_declares_reinit_only_with_model_exchange() {
        // FMI 2.0.5 §2.2.7: reinit "must not be present" in a Co-Simulation-only FMU.
        let with_exchange = crate::xml2::generate(&Variables::build(&GOOD).unwrap(), &BOTH).unwrap().xml;
        assert!(with_exchange.contains(r#"reinit="true""#), "{with_exchange}");
        let co_simulation = Interfaces {
            model_exchange: false,
            co_simulation: Some(crate::CoSimulationAttributes {
                variable_step_size: true,
                has_event_mode: false,
                might_return_early: false,
                fixed_internal_step: None,
            }),
            ..BOTH
        };
        let without = crate::xml2::generate(&Variables::build(&GOOD).unwrap(), &co_simulation).unwrap().xml;
        assert!(!without.contains("reinit"), "{without}");
    }
}
