//! `fmi2GetDirectionalDerivative` / `fmi3GetDirectionalDerivative` /
//! `fmi3GetAdjointDerivative`: exact partial derivatives, for any model.
//!
//! As FMI 2.0 (section 2.1.9) defines it, the unknowns are Real outputs (and,
//! in Model Exchange, state derivatives) and the knowns Real inputs (and, in
//! Model Exchange, continuous states). Calculated parameters are refused as
//! unknowns: their derivatives with respect to parameters are not provided.
//! The models are linear, so the Jacobian is constant between parameter
//! changes (and, digital, between samples); each model gives its entries
//! ([`Model::partial`], and [`Model::exchange_partial`] in Model Exchange:
//! `∂x'/∂x`, `∂x'/∂u`, `∂y/∂x`, `∂y/∂u`).
//!
//! FMI 3.0 Initialization Mode has its own lists (§2.2.12, §2.4.8 "Knowns in
//! InitializationMode"): the unknowns are the `InitialUnknown`s of a floating
//! point type (outputs, state derivatives, calculated parameters), the knowns
//! the inputs, the variables with `initial = exact` (parameters) and the
//! independent variable. An entry is served when it is exact: zero where the
//! unknown's `dependencies` do not list the known (§2.4.8: "identically
//! zero"), the model's entry for an output or state derivative by an input;
//! the others (an initial value or a design result such as `K` or the
//! eigenvalues by a parameter or the start time) would need the derivative of
//! the design (Riccati equations, eigenvalues) and are refused with a message
//! (docs/FMI3.md, "Where the FMUs answer otherwise than the state machines").

use super::instance::{allowed, CallError, CallResult, Instance, Interface, Phase};
use super::model::Model;
use super::Edition;
use crate::description::{Causality, Dependencies, Initial, ValueType, Variable, Variables};

fn checked(
    table: &'static Variables,
    vr: u32,
    role: &str,
    legal: impl Fn(&Variable) -> bool,
    what: &str,
) -> CallResult<&'static Variable> {
    let variable = table
        .by_value_reference(vr)
        .ok_or_else(|| CallError::error(format!("unknown value reference {vr} in the {role} list")))?;
    if variable.value_type != ValueType::Real || !legal(variable) {
        return Err(CallError::error(format!("{} (value reference {vr}) cannot be {role}: {what}", variable.name)));
    }
    Ok(variable)
}

/// Whose derivative by whom: the checked variables of one call.
type Jacobian = (Vec<&'static Variable>, Vec<&'static Variable>);

impl<M: Model> Instance<M> {
    /// `dv_unknown = J · dv_known` for the Jacobian of `unknowns` by `knowns`
    /// (`fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative`).
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> CallResult {
        let (unknown_vars, known_vars) = self.jacobian("GetDirectionalDerivative", unknowns, knowns, dv_known)?;
        let rule = self.rule();
        let model = self.model()?;
        for (out, unknown) in dv_unknown.iter_mut().zip(&unknown_vars) {
            *out = known_vars.iter().zip(dv_known).map(|(known, seed)| entry(model, rule, unknown, known) * seed).sum();
        }
        Ok(())
    }

    /// `sensitivity = Jᵀ · seed` for the same Jacobian (`fmi3GetAdjointDerivative`):
    /// `seed` has one entry per unknown, `sensitivity` one per known.
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        let (unknown_vars, known_vars) = self.jacobian("GetAdjointDerivative", unknowns, knowns, seed)?;
        let rule = self.rule();
        let model = self.model()?;
        for (out, known) in sensitivity.iter_mut().zip(&known_vars) {
            *out = unknown_vars.iter().zip(seed).map(|(unknown, s)| entry(model, rule, unknown, known) * s).sum();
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

    /// Checks the state, the causalities and the seeds of a derivative call.
    fn jacobian(&self, function: &str, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> CallResult<Jacobian> {
        self.require(function, allowed::DIRECTIONAL_DERIVATIVE)?;
        if self.rule() == Rule::Initialization {
            return initialization_jacobian(&M::description().variables, unknowns, knowns, seed);
        }
        let table = &M::description().variables;
        let exchange = self.options.interface == Interface::ModelExchange;
        let is_state = |v: &Variable| table.all().iter().any(|d| d.derivative_of == Some(v.value_reference));
        let (unknown_rule, known_rule) = if exchange {
            ("unknowns must be outputs or state derivatives", "knowns must be inputs or continuous states")
        } else {
            ("unknowns must be outputs", "knowns must be inputs")
        };
        let unknown_vars = unknowns
            .iter()
            .map(|&vr| {
                checked(
                    table,
                    vr,
                    "an unknown",
                    |v| v.causality == Causality::Output || (exchange && v.derivative_of.is_some()),
                    unknown_rule,
                )
            })
            .collect::<CallResult<Vec<_>>>()?;
        let known_vars = knowns
            .iter()
            .map(|&vr| {
                checked(
                    table,
                    vr,
                    "a known",
                    |v| v.causality == Causality::Input || (exchange && is_state(v)),
                    known_rule,
                )
            })
            .collect::<CallResult<Vec<_>>>()?;
        if let Some(bad) = seed.iter().find(|v| !v.is_finite()) {
            return Err(CallError::error(format!("the seed holds {bad}: seeds must be finite")));
        }
        Ok((unknown_vars, known_vars))
    }
}

/// Which lists of unknowns and knowns a derivative call uses (FMI 3.0 §2.2.12).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Rule {
    /// Outputs by inputs (FMI 2.0 and FMI 3.0 Step Mode, and FMI 2.0
    /// Initialization Mode, which keeps these lists).
    CoSimulation,
    /// Outputs and state derivatives by inputs and continuous states.
    ModelExchange,
    /// FMI 3.0 Initialization Mode: `InitialUnknown`s by inputs, exact
    /// variables and the independent variable.
    Initialization,
}

/// One entry `∂unknown/∂known`. Co-Simulation: the knowns are inputs only, and
/// the states have no feedthrough (`partial`). Model Exchange: state
/// derivatives and states too. Initialization Mode: only the pairs
/// [`initialization_jacobian`] accepted (zero where no dependency is declared).
fn entry<M: Model>(model: &M, rule: Rule, unknown: &Variable, known: &Variable) -> f64 {
    match rule {
        Rule::CoSimulation => model.partial(unknown, known),
        Rule::ModelExchange => model.exchange_partial(unknown, known),
        Rule::Initialization if !declared_dependency(unknown, known) => 0.0,
        // An output or a state derivative by an input: the same equations as
        // at the start of the run (`exchange_partial` knows the derivatives;
        // for outputs it agrees with `partial`).
        Rule::Initialization => model.exchange_partial(unknown, known),
    }
}

/// Whether `unknown`'s `InitialUnknown` entry lists `known` (no list: every known).
fn declared_dependency(unknown: &Variable, known: &Variable) -> bool {
    match &unknown.initial_dependencies {
        Some(Dependencies::Only(list)) => list.contains(&known.value_reference),
        Some(Dependencies::All) | None => true,
    }
}

/// FMI 3.0 Initialization Mode (§2.2.12, §2.4.8): checks that every unknown
/// is a floating-point `InitialUnknown`, every known an input, an exact
/// variable or the independent variable, and that every entry can be given
/// exactly (see the module documentation); refuses the call otherwise.
fn initialization_jacobian(
    table: &'static Variables,
    unknowns: &[u32],
    knowns: &[u32],
    seed: &[f64],
) -> CallResult<Jacobian> {
    let unknown_vars = unknowns
        .iter()
        .map(|&vr| {
            checked(
                table,
                vr,
                "an unknown",
                |v| v.initial_dependencies.is_some(),
                "in Initialization Mode the unknowns are the InitialUnknowns (FMI 3.0 §2.2.12)",
            )
        })
        .collect::<CallResult<Vec<_>>>()?;
    let known_vars = knowns
        .iter()
        .map(|&vr| {
            checked(
                table,
                vr,
                "a known",
                |v| {
                    matches!(v.causality, Causality::Input | Causality::Independent)
                        || v.initial == Some(Initial::Exact)
                },
                "in Initialization Mode the knowns are inputs, variables with initial = exact and the independent \
                 variable (FMI 3.0 §2.4.8)",
            )
        })
        .collect::<CallResult<Vec<_>>>()?;
    for unknown in &unknown_vars {
        for known in &known_vars {
            let by_input = known.causality == Causality::Input;
            let modelled = unknown.causality == Causality::Output || unknown.derivative_of.is_some();
            if declared_dependency(unknown, known) && !(by_input && modelled) {
                return Err(CallError::error(format!(
                    "the derivative of {} by {} in Initialization Mode is not provided: it would need the derivative \
                     of the model's design (Riccati equations, eigenvalues, initial values) by {}, which these FMUs \
                     do not compute exactly (docs/FMI3.md)",
                    unknown.name,
                    known.name,
                    match known.causality {
                        Causality::Independent => "the start time",
                        // The state outputs' exact start values (issue 24).
                        Causality::Output => "an initial state",
                        _ => "a parameter",
                    }
                )));
            }
        }
    }
    if let Some(bad) = seed.iter().find(|v| !v.is_finite()) {
        return Err(CallError::error(format!("the seed holds {bad}: seeds must be finite")));
    }
    Ok((unknown_vars, known_vars))
}
