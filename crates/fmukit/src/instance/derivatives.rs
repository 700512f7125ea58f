//! `fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative` and
//! `fmi3GetAdjointDerivative`: exact partial derivatives, for any model that
//! offers them ([`crate::Derivatives`]).
//!
//! As FMI 2.0 (§2.1.9) defines them, the unknowns are outputs (and, in Model
//! Exchange, state derivatives) and the knowns inputs (and, in Model
//! Exchange, continuous states), all of a float type. The model gives each
//! entry of the Jacobian; fmukit multiplies by the seed.
//!
//! FMI 3.0 Initialization Mode has its own lists (§2.2.12, §2.4.8 "Knowns in
//! InitializationMode"): the unknowns are the `InitialUnknown`s of a
//! floating-point type (outputs, state derivatives, calculated parameters),
//! the knowns the inputs, the variables with `initial = exact` (parameters,
//! initial states) and the independent variable. An entry is served when it
//! is exact: zero where the unknown's `dependencies` do not list the known
//! (§2.4.8: "identically zero"), the model's entry for an output or state
//! derivative by an input (as at the start of the run); any other (an initial
//! value or a calculated parameter by a parameter or the start time) is
//! refused with a message: a model's entries are its equations' partial
//! derivatives, not derivatives of what it computes at initialization.

use super::{allowed, CallError, CallResult, ElementRef, Instance, Interface, Phase};
use crate::model::Model;
use crate::slots::{Capabilities, DerivativesSlot};
use crate::variables::{Causality, Dependencies, Initial, Variable};
use crate::Edition;

/// Which lists of unknowns and knowns a derivative call uses (FMI 3.0 §2.2.12).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Rule {
    /// Outputs by inputs (Co-Simulation; FMI 2.0 Initialization Mode keeps these lists).
    CoSimulation,
    /// Outputs and state derivatives by inputs and continuous states.
    ModelExchange,
    /// FMI 3.0 Initialization Mode: `InitialUnknown`s by inputs, exact
    /// variables and the independent variable.
    Initialization,
}

/// Whether `unknown`'s `InitialUnknown` entry lists `known` (no list: every known).
fn declared_dependency<B>(unknown: &Variable<B>, known: &Variable<B>) -> bool {
    match &unknown.initial_dependencies {
        Some(Dependencies::Only(list)) => list.contains(&known.value_reference),
        Some(Dependencies::All) | None => true,
    }
}

/// Whose derivative by whom: the checked elements of one call.
type Jacobian<B> = (Vec<ElementRef<B>>, Vec<ElementRef<B>>);

impl<M: Model, C: Capabilities<M>> Instance<M, C> {
    /// `dv_unknown = J · dv_known` for the Jacobian of `unknowns` by `knowns`.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[ElementRef<M::Binding>],
        knowns: &[ElementRef<M::Binding>],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> CallResult {
        let (unknown_vars, known_vars) = self.jacobian("GetDirectionalDerivative", unknowns, knowns, dv_known)?;
        let rule = self.rule();
        for (out, &unknown) in dv_unknown.iter_mut().zip(&unknown_vars) {
            let mut sum = 0.0;
            for (&known, seed) in known_vars.iter().zip(dv_known) {
                sum += self.entry(rule, unknown, known)? * seed;
            }
            *out = sum;
        }
        Ok(())
    }

    /// `sensitivity = Jᵀ · seed` for the same Jacobian: `seed` has one entry
    /// per unknown, `sensitivity` one per known.
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[ElementRef<M::Binding>],
        knowns: &[ElementRef<M::Binding>],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        let (unknown_vars, known_vars) = self.jacobian("GetAdjointDerivative", unknowns, knowns, seed)?;
        let rule = self.rule();
        for (out, &known) in sensitivity.iter_mut().zip(&known_vars) {
            let mut sum = 0.0;
            for (&unknown, s) in unknown_vars.iter().zip(seed) {
                sum += self.entry(rule, unknown, known)? * s;
            }
            *out = sum;
        }
        Ok(())
    }

    /// Which lists of unknowns and knowns apply now.
    fn rule(&self) -> Rule {
        match (self.options.edition, self.phase, self.options.interface) {
            (Edition::Fmi3, Phase::InitializationMode, _) => Rule::Initialization,
            (_, _, Interface::ModelExchange) => Rule::ModelExchange,
            _ => Rule::CoSimulation,
        }
    }

    /// One entry `∂unknown/∂known` under `rule` (the pairs `jacobian` accepted).
    #[inline]
    fn entry(&mut self, rule: Rule, unknown: ElementRef<M::Binding>, known: ElementRef<M::Binding>) -> CallResult<f64> {
        Ok(match rule {
            Rule::CoSimulation => C::Dd::partial(&mut self.model, unknown, known, false)?,
            Rule::ModelExchange => C::Dd::partial(&mut self.model, unknown, known, true)?,
            Rule::Initialization if !declared_dependency(unknown.0, known.0) => 0.0,
            // An output or a state derivative by an input: the equations of the
            // start of the run (the Model Exchange entries know the derivatives).
            Rule::Initialization => C::Dd::partial(&mut self.model, unknown, known, true)?,
        })
    }

    /// Checks the state, the causalities and the seeds of a derivative call.
    fn jacobian(
        &self,
        function: &str,
        unknowns: &[ElementRef<M::Binding>],
        knowns: &[ElementRef<M::Binding>],
        seed: &[f64],
    ) -> CallResult<Jacobian<M::Binding>> {
        self.require(function, allowed::DIRECTIONAL_DERIVATIVE)?;
        if !C::Dd::OFFERED {
            return Err(CallError::error(format!(
                "{}: this FMU does not provide derivatives (providesDirectionalDerivative{} = false)",
                self.options.edition.function(function),
                if self.options.edition == crate::Edition::Fmi3 { "s" } else { "" }
            )));
        }
        if self.rule() == Rule::Initialization {
            return initialization_jacobian(unknowns, knowns, seed);
        }
        let table = &self.description.variables;
        let exchange = self.options.interface == Interface::ModelExchange;
        let is_state =
            |v: &Variable<M::Binding>| table.derivatives().any(|d| d.derivative_of == Some(v.value_reference));
        let (unknown_rule, known_rule) = if exchange {
            ("unknowns must be outputs or state derivatives", "knowns must be inputs or continuous states")
        } else {
            ("unknowns must be outputs", "knowns must be inputs")
        };
        let check = |&(v, element): &ElementRef<M::Binding>,
                     role: &str,
                     legal: bool,
                     what: &str|
         -> CallResult<ElementRef<M::Binding>> {
            if !v.value_type.is_float() || !legal {
                return Err(CallError::error(format!(
                    "{} (value reference {}) cannot be {role}: {what}",
                    v.name, v.value_reference
                )));
            }
            Ok((v, element))
        };
        let unknown_vars = unknowns
            .iter()
            .map(|e| {
                let v = e.0;
                check(
                    e,
                    "an unknown",
                    v.causality == Causality::Output || (exchange && v.derivative_of.is_some()),
                    unknown_rule,
                )
            })
            .collect::<CallResult<Vec<_>>>()?;
        let known_vars = knowns
            .iter()
            .map(|e| {
                let v = e.0;
                check(e, "a known", v.causality == Causality::Input || (exchange && is_state(v)), known_rule)
            })
            .collect::<CallResult<Vec<_>>>()?;
        if let Some(bad) = seed.iter().find(|v| !v.is_finite()) {
            return Err(CallError::error(format!("the seed holds {bad}: seeds must be finite")));
        }
        Ok((unknown_vars, known_vars))
    }

    /// The elements behind FMI 2.0 value references, of any type (the
    /// derivative calls check types themselves).
    pub fn fmi2_refs(&self, vrs: &[u32], role: &str) -> CallResult<Vec<ElementRef<M::Binding>>> {
        vrs.iter()
            .map(|&vr| {
                self.description
                    .fmi2_variable(vr)
                    .map(|v| (v, 0))
                    .ok_or_else(|| CallError::error(format!("unknown value reference {vr} in the {role} list")))
            })
            .collect()
    }
}

/// FMI 3.0 Initialization Mode (§2.2.12, §2.4.8): every unknown a
/// floating-point `InitialUnknown`, every known an input, an exact variable
/// or the independent variable, and every entry one that can be given exactly
/// (see the module documentation); the call is refused otherwise.
fn initialization_jacobian<B>(
    unknowns: &[ElementRef<B>],
    knowns: &[ElementRef<B>],
    seed: &[f64],
) -> CallResult<Jacobian<B>> {
    for &(v, _) in unknowns {
        if !v.value_type.is_float() || v.initial_dependencies.is_none() {
            return Err(CallError::error(format!(
                "{} (value reference {}) cannot be an unknown: in Initialization Mode the unknowns are the \
                 InitialUnknowns of a floating-point type (FMI 3.0 §2.2.12)",
                v.name, v.value_reference
            )));
        }
    }
    for &(v, _) in knowns {
        let legal =
            matches!(v.causality, Causality::Input | Causality::Independent) || v.initial == Some(Initial::Exact);
        if !v.value_type.is_float() || !legal {
            return Err(CallError::error(format!(
                "{} (value reference {}) cannot be a known: in Initialization Mode the knowns are inputs, variables \
                 with initial = exact and the independent variable (FMI 3.0 §2.4.8)",
                v.name, v.value_reference
            )));
        }
    }
    for &(unknown, _) in unknowns {
        for &(known, _) in knowns {
            let by_input = known.causality == Causality::Input;
            let modelled = unknown.causality == Causality::Output || unknown.derivative_of.is_some();
            if declared_dependency(unknown, known) && !(by_input && modelled) {
                return Err(CallError::error(format!(
                    "the derivative of {} by {} in Initialization Mode is not provided: it is a derivative of what \
                     the model computes at initialization (its design, its initial values) by {}, not an entry of \
                     its equations",
                    unknown.name,
                    known.name,
                    if known.causality == Causality::Independent { "the start time" } else { "a parameter" }
                )));
            }
        }
    }
    if let Some(bad) = seed.iter().find(|v| !v.is_finite()) {
        return Err(CallError::error(format!("the seed holds {bad}: seeds must be finite")));
    }
    Ok((unknowns.to_vec(), knowns.to_vec()))
}
