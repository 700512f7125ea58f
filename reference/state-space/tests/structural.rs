//! StateSpace's structural parameters through the in-process FMI 3.0 API:
//! where they may be set (FMI 3.0.2 §2.3.6 Configuration Mode, §2.3.7
//! Reconfiguration Mode), their bounds, and a Co-Simulation whose number of
//! states grows in Reconfiguration Mode. The expected states are computed
//! here by a forward Euler written out for the start matrices (A = B = I, so
//! der(x)_i = x_i + u_i), not read from the model.
use std::ffi::{c_void, CString};
use std::ptr;

use fmukit::{Edition, Status};
use state_space::fmi3::API;

const N: u32 = 2;
const M: u32 = 1;
const U: u32 = 9;
const X: u32 = 11;
const STEP: f64 = 1e-3;

fn instantiate_co_simulation() -> *mut c_void {
    let token = CString::new(state_space::FMUKIT_FMUS[0].identity(Edition::Fmi3)).unwrap();
    let name = CString::new("structural").unwrap();
    // SAFETY: NUL-terminated strings that outlive the call; no callbacks.
    let instance = unsafe {
        (API.fmi3InstantiateCoSimulation)(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            0,
            0,
            0,
            0,
            ptr::null(),
            0,
            ptr::null_mut(),
            None,
            None,
        )
    };
    assert!(!instance.is_null());
    instance
}

fn set_sizes(fmu: *mut c_void, vrs: &[u32], values: &[u64]) -> Status {
    // SAFETY: slices valid for their lengths.
    unsafe { (API.fmi3SetUInt64)(fmu, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
}

fn get_float64(fmu: *mut c_void, vr: u32, n: usize) -> (Status, Vec<f64>) {
    let mut values = vec![f64::NAN; n];
    // SAFETY: as above.
    let status = unsafe { (API.fmi3GetFloat64)(fmu, &vr, 1, values.as_mut_ptr(), n) };
    (status, values)
}

fn do_step(fmu: *mut c_void, t: f64, h: f64) -> Status {
    let (mut event, mut terminate, mut early, mut reached) = (0u8, 0u8, 0u8, 0.0);
    // SAFETY: a live instance; the out-pointers are live locals.
    unsafe { (API.fmi3DoStep)(fmu, t, h, 1, &mut event, &mut terminate, &mut early, &mut reached) }
}

/// `steps` forward Euler steps of der(x)_i = x_i + u_i from `x`.
fn euler(mut x: Vec<f64>, u: &[f64], steps: usize) -> Vec<f64> {
    for _ in 0..steps {
        for (xi, ui) in x.iter_mut().zip(u) {
            *xi += STEP * (*xi + ui);
        }
    }
    x
}

#[test]
fn structural_parameters_are_set_only_in_the_configuration_modes_and_within_their_bounds() {
    let fmu = instantiate_co_simulation();
    assert_eq!(set_sizes(fmu, &[N], &[2]), Status::Error, "Instantiated is not Configuration Mode");
    // SAFETY: a live instance.
    unsafe { assert_eq!((API.fmi3EnterConfigurationMode)(fmu), Status::Ok) };
    assert_eq!(set_sizes(fmu, &[M], &[6]), Status::Error, "m has max = 5");
    assert_eq!(set_sizes(fmu, &[M, N], &[2, 6]), Status::Error, "one bad value refuses the call");
    assert_eq!(set_sizes(fmu, &[N], &[4]), Status::Ok);
    // SAFETY: as above.
    unsafe {
        assert_eq!((API.fmi3ExitConfigurationMode)(fmu), Status::Ok);
        assert_eq!((API.fmi3EnterInitializationMode)(fmu, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
    }
    // (FMI 3.0.2 §2.3.6 lists no fmi3Get* in Configuration Mode: read them here.)
    let mut sizes = [0u64; 3];
    // SAFETY: as above.
    unsafe { assert_eq!((API.fmi3GetUInt64)(fmu, [M, N, 3].as_ptr(), 3, sizes.as_mut_ptr(), 3), Status::Ok) };
    assert_eq!(sizes, [3, 4, 3], "the refused calls changed nothing; n is 4");
    assert_eq!(get_float64(fmu, U, 3), (Status::Ok, vec![1.0, 2.0, 3.0]), "u keeps m = 3 elements");
    assert_eq!(get_float64(fmu, X, 3).0, Status::Error, "x has n = 4 elements, not 3");
    assert_eq!(get_float64(fmu, X, 4), (Status::Ok, vec![0.0; 4]));
    // SAFETY: as above.
    unsafe { (API.fmi3FreeInstance)(fmu) };
}

#[test]
fn the_number_of_states_can_grow_in_reconfiguration_mode() {
    let fmu = instantiate_co_simulation();
    // SAFETY: a live instance.
    unsafe {
        assert_eq!((API.fmi3EnterInitializationMode)(fmu, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
        assert_eq!((API.fmi3ExitInitializationMode)(fmu), Status::Ok);
    }
    // m = n = r = 3, u = (1, 2, 3): 100 internal steps.
    assert_eq!(do_step(fmu, 0.0, 0.1), Status::Ok);
    let after_first = euler(vec![0.0; 3], &[1.0, 2.0, 3.0], 100);
    assert_eq!(get_float64(fmu, X, 3), (Status::Ok, after_first.clone()));

    // Reconfiguration Mode from Step Mode: four states and four inputs
    // (u[4] = 4 and the fourth state 0: upstream's start values beyond m, n).
    // SAFETY: as above.
    unsafe { assert_eq!((API.fmi3EnterConfigurationMode)(fmu), Status::Ok) };
    assert_eq!(set_sizes(fmu, &[M, N], &[4, 4]), Status::Ok);
    // SAFETY: as above.
    unsafe { assert_eq!((API.fmi3ExitConfigurationMode)(fmu), Status::Ok) };
    assert_eq!(do_step(fmu, 0.1, 0.1), Status::Ok, "the solver integrates the four states");
    let mut grown = after_first;
    grown.push(0.0);
    let expected = euler(grown, &[1.0, 2.0, 3.0, 4.0], 100);
    assert_eq!(get_float64(fmu, X, 4), (Status::Ok, expected));
    // SAFETY: as above.
    unsafe { (API.fmi3FreeInstance)(fmu) };
}
