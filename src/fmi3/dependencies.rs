//! `fmi3GetNumberOfVariableDependencies` / `fmi3GetVariableDependencies`:
//! the dependencies the FMU's `ModelStructure` declares (`Output`,
//! `ContinuousStateDerivative`), element by element, at run time; a clocked
//! output's include its clock.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use super::exports::{call, check_length};
use super::types::*;
use crate::c_abi::{out, output_slice};
use crate::description::{Causality, Dependencies, Variable};
use crate::fmu::component::AnyInstance;
use crate::fmu::instance::{allowed, CallError, CallResult, Interface};

/// One dependency: `(element of the dependent, independent's FMI 3.0 value
/// reference, element of the independent)`; elements 1-based, 0 for a scalar.
type Dependency = (usize, u32, usize);

/// The dependencies of the FMI 3.0 variable `vr`, as its `ModelStructure`
/// entry (`Output`, `ContinuousStateDerivative`) declares them, element by element.
fn dependencies_of(i: &dyn AnyInstance, vr: u32) -> CallResult<Vec<Dependency>> {
    let description = i.description();
    let table = &description.variables;
    let variable =
        description.fmi3_variable(vr).ok_or_else(|| CallError::error(format!("unknown value reference {vr}")))?;
    let exchange = i.options().interface == Interface::ModelExchange;
    // A known of the other side: inputs, and in Model Exchange the continuous states.
    let is_known = |v: &Variable| {
        v.causality == Causality::Input
            || (exchange && table.all().iter().any(|d| d.derivative_of == Some(v.value_reference)))
    };
    let position = |element_vr: u32| -> Option<(u32, usize)> {
        let owner = description.fmi3.variables.iter().find(|v| v.elements.contains(&element_vr))?;
        let index = if owner.is_array() { owner.elements.iter().position(|&e| e == element_vr)? + 1 } else { 0 };
        Some((owner.value_reference, index))
    };
    let mut result = Vec::new();
    for (k, &element) in variable.elements.iter().enumerate() {
        let v = table
            .by_value_reference(element)
            .ok_or_else(|| CallError::error(format!("internal error: no element {element}")))?;
        let declared =
            v.output_dependencies.as_ref().or(if exchange { v.derivative_dependencies.as_ref() } else { None });
        let Some(declared) = declared else {
            return Err(CallError::error(format!(
                "{} (value reference {vr}) is not an output{}: it has no dependencies to report",
                variable.name,
                if exchange { " or a state derivative" } else { "" }
            )));
        };
        let independents: Vec<u32> = match declared {
            Dependencies::All => table.all().iter().filter(|v| is_known(v)).map(|v| v.value_reference).collect(),
            Dependencies::Only(list) => list.clone(),
        };
        let element_index = if variable.is_array() { k + 1 } else { 0 };
        for independent in independents {
            if let Some((owner, index)) = position(independent) {
                result.push((element_index, owner, index));
            }
        }
        // A clocked output depends on its clock (§2.4.8: "all dependencies
        // must be listed, also the dependencies of clocked variables on their
        // clocks"), as `ModelStructure` says.
        if let Some(clock) = description.fmi3.clock.as_ref().filter(|_| v.clocked) {
            result.push((element_index, clock.value_reference, 0));
        }
    }
    Ok(result)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: Fmi3Instance,
    vr: Fmi3ValueReference,
    n_dependencies: *mut usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetNumberOfVariableDependencies", |i| {
            i.require("GetNumberOfVariableDependencies", allowed::GET)?;
            let n = out(n_dependencies, "nDependencies")?;
            *n = dependencies_of(i, vr)?.len();
            Ok(())
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: Fmi3Instance,
    dependent: Fmi3ValueReference,
    element_indices_of_dependent: *mut usize,
    independents: *mut Fmi3ValueReference,
    element_indices_of_independents: *mut usize,
    dependency_kinds: *mut i32,
    n_dependencies: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetVariableDependencies", |i| {
            i.require("GetVariableDependencies", allowed::GET)?;
            let list = dependencies_of(i, dependent)?;
            check_length("nDependencies", n_dependencies, list.len(), "dependencies")?;
            let dependent_elements =
                output_slice(element_indices_of_dependent, n_dependencies, "elementIndicesOfDependent")?;
            let independent_vrs = output_slice(independents, n_dependencies, "independents")?;
            let independent_elements =
                output_slice(element_indices_of_independents, n_dependencies, "elementIndicesOfIndependents")?;
            let kinds = output_slice(dependency_kinds, n_dependencies, "dependencyKinds")?;
            for (k, (of_dependent, independent, of_independent)) in list.into_iter().enumerate() {
                dependent_elements[k] = of_dependent;
                independent_vrs[k] = independent;
                independent_elements[k] = of_independent;
                // Linear models: the factor is a function of the parameters, but
                // "dependent" is the kind every importer must accept.
                kinds[k] = FMI3_DEPENDENT;
            }
            Ok(())
        })
    }
}
