//! The VanDerPol port's exact partial derivatives against central finite
//! differences of its own state derivatives, in Model Exchange of both
//! editions, at states across the limit cycle and for several `mu`; and its
//! state derivatives against the equations written out here.
use fmukit::component::AnyInstance;
use fmukit::logging::Logger;
use fmukit::{Edition, Interface, Options};

const X0: u32 = 1;
const DER_X0: u32 = 2;
const X1: u32 = 3;
const DER_X1: u32 = 4;
const MU: u32 = 5;

/// The van der Pol equations, written out again.
fn f(x: [f64; 2], mu: f64) -> [f64; 2] {
    [x[1], mu * ((1.0 - x[0] * x[0]) * x[1]) - x[0]]
}

/// A Model Exchange instance in Continuous-Time Mode with parameter `mu`.
fn instance(edition: Edition, mu: f64) -> Box<dyn AnyInstance> {
    let options =
        Options { interface: Interface::ModelExchange, edition, event_mode_used: false, early_return_allowed: false };
    let fmu = &van_der_pol::FMUKIT_REGISTRY.fmus()[0];
    let mut i = match fmu.instantiate(Logger::new(None, "fd", false), options, None, "fd") {
        Ok(i) => i,
        Err((_, e)) => panic!("instantiate: {}", e.message),
    };
    i.set_f64("SetReal", &[MU], &[mu]).unwrap();
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i.new_discrete_states().unwrap();
    i.enter_continuous_time_mode().unwrap();
    i
}

fn derivatives(i: &mut dyn AnyInstance, x: [f64; 2]) -> [f64; 2] {
    i.set_continuous_states(&x).unwrap();
    let mut dx = [0.0; 2];
    i.get_derivatives(&mut dx).unwrap();
    dx
}

const POINTS: [[f64; 2]; 6] = [[2.0, 0.0], [-1.3, 0.7], [0.2, -2.5], [3.0, 1.0], [0.0, 0.0], [-0.9, -1.8]];

#[test]
fn directional_derivatives_equal_finite_differences() {
    for edition in [Edition::Fmi2, Edition::Fmi3] {
        for mu in [1.0, 0.5, 3.0] {
            let mut i = instance(edition, mu);
            for x in POINTS {
                assert_eq!(derivatives(&mut *i, x), f(x, mu), "{edition:?} mu = {mu} x = {x:?}");
                // Column j of the Jacobian: the directional derivative along state j.
                for (j, known) in [X0, X1].into_iter().enumerate() {
                    let step = 1e-6 * (1.0 + x[j].abs());
                    let (mut up, mut down) = (x, x);
                    up[j] += step;
                    down[j] -= step;
                    let (f_up, f_down) = (derivatives(&mut *i, up), derivatives(&mut *i, down));
                    i.set_continuous_states(&x).unwrap();
                    let mut column = [0.0; 2];
                    i.directional_derivative(&[DER_X0, DER_X1], &[known], &[1.0], &mut column).unwrap();
                    for k in 0..2 {
                        let difference = (f_up[k] - f_down[k]) / (up[j] - down[j]);
                        let scale = 1.0 + difference.abs();
                        assert!(
                            (column[k] - difference).abs() <= 1e-7 * scale,
                            "{edition:?} mu = {mu} x = {x:?}: d der(x{k}) / d x{j} = {} but finite differences give {difference}",
                            column[k]
                        );
                    }
                    // The outputs are the states themselves.
                    let mut outputs = [0.0; 2];
                    i.directional_derivative(&[X0, X1], &[known], &[1.0], &mut outputs).unwrap();
                    assert_eq!(outputs, if j == 0 { [1.0, 0.0] } else { [0.0, 1.0] });
                }
            }
        }
    }
}

#[test]
fn adjoint_derivatives_are_the_transposed_jacobian() {
    let mut i = instance(Edition::Fmi3, 2.0);
    for x in POINTS {
        i.set_continuous_states(&x).unwrap();
        let seed = [0.75, -1.25];
        let mut forward = [[0.0; 2]; 2];
        for (j, known) in [X0, X1].into_iter().enumerate() {
            let mut column = [0.0; 2];
            i.directional_derivative(&[DER_X0, DER_X1], &[known], &[1.0], &mut column).unwrap();
            forward[0][j] = column[0];
            forward[1][j] = column[1];
        }
        let mut adjoint = [0.0; 2];
        i.adjoint_derivative(&[DER_X0, DER_X1], &[X0, X1], &seed, &mut adjoint).unwrap();
        for j in 0..2 {
            let expected = forward[0][j] * seed[0] + forward[1][j] * seed[1];
            assert!((adjoint[j] - expected).abs() <= 1e-14 * (1.0 + expected.abs()), "x = {x:?}: {adjoint:?}");
        }
    }
}

#[test]
fn parameters_are_no_knowns() {
    // fmukit's knowns are inputs and continuous states (FMI 2.0.5 §2.1.9); mu is a parameter.
    let mut i = instance(Edition::Fmi2, 1.0);
    let mut out = [0.0];
    let refused = i.directional_derivative(&[DER_X1], &[MU], &[1.0], &mut out).unwrap_err();
    assert!(refused.message.contains("cannot be a known"), "{}", refused.message);
}
