//! `fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative` and
//! `fmi3GetAdjointDerivative`: exact partial derivatives, for any model that
//! offers them ([`crate::Derivatives`]).
//!
//! As FMI 2.0 (§2.1.9) defines them, the unknowns are outputs (and, in Model
//! Exchange, state derivatives) and the knowns inputs (and, in Model
//! Exchange, continuous states), all of a float type. The model gives each
//! entry of the Jacobian; fmukit multiplies by the seed.

use super::{allowed, CallError, CallResult, ElementRef, Instance, Interface};
use crate::model::Model;
use crate::slots::{Capabilities, DerivativesSlot};
use crate::variables::{Causality, Variable};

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
        let exchange = self.options.interface == Interface::ModelExchange;
        for (out, &unknown) in dv_unknown.iter_mut().zip(&unknown_vars) {
            let mut sum = 0.0;
            for (&known, seed) in known_vars.iter().zip(dv_known) {
                sum += C::Dd::partial(&mut self.model, unknown, known, exchange)? * seed;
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
        let exchange = self.options.interface == Interface::ModelExchange;
        for (out, &known) in sensitivity.iter_mut().zip(&known_vars) {
            let mut sum = 0.0;
            for (&unknown, s) in unknown_vars.iter().zip(seed) {
                sum += C::Dd::partial(&mut self.model, unknown, known, exchange)? * s;
            }
            *out = sum;
        }
        Ok(())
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
