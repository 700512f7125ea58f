//! The array pair beyond the Reference FMU (`Float64_array_input`, value
//! reference 35, 2 × 3; `Float64_array_output`, 36), through the in-process
//! FMI 3.0 API: no reference CSV covers it. The expected values are the
//! literals below (the start values the description declares, and what the
//! test sets), never read back from the model first.
use std::ffi::{c_void, CString};
use std::ptr;

use feedthrough::fmi3::API;
use fmukit::{Edition, Status};

const INPUT: u32 = 35;
const OUTPUT: u32 = 36;
/// `Float64_continuous_input`, a scalar beside the arrays.
const SCALAR_INPUT: u32 = 7;

fn instantiate_co_simulation() -> *mut c_void {
    let token = CString::new(feedthrough::FMUKIT_FMUS[0].identity(Edition::Fmi3)).unwrap();
    let name = CString::new("arrays").unwrap();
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
    assert!(!instance.is_null(), "fmi3InstantiateCoSimulation refused the port's own token");
    instance
}

fn get(instance: *mut c_void, vrs: &[u32], n_values: usize) -> (Status, Vec<f64>) {
    let mut values = vec![f64::NAN; n_values];
    // SAFETY: `vrs` and `values` are valid for their lengths.
    let status = unsafe { (API.fmi3GetFloat64)(instance, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), n_values) };
    (status, values)
}

fn set(instance: *mut c_void, vrs: &[u32], values: &[f64]) -> Status {
    // SAFETY: as for `get`.
    unsafe { (API.fmi3SetFloat64)(instance, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn the_output_array_follows_the_input_array_element_by_element() {
    let fmu = instantiate_co_simulation();
    let start = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
    // SAFETY: a live instance; the arguments are plain values.
    unsafe {
        assert_eq!((API.fmi3EnterInitializationMode)(fmu, 0, 0.0, 0.0, 1, 2.0), Status::Ok);
    }
    assert_eq!(get(fmu, &[INPUT], 6), (Status::Ok, start.to_vec()), "the declared start, row-major");
    assert_eq!(get(fmu, &[OUTPUT], 6), (Status::Ok, start.to_vec()));

    // Values whose bits matter: a negative zero, a subnormal, the largest double.
    let values = [-0.0, 5e-324, f64::MAX, -1.5, 0.1, -7.25];
    assert_eq!(set(fmu, &[INPUT], &values), Status::Ok);
    // SAFETY: as above.
    unsafe {
        assert_eq!((API.fmi3ExitInitializationMode)(fmu), Status::Ok);
    }
    let (status, output) = get(fmu, &[OUTPUT], 6);
    assert_eq!(status, Status::Ok);
    assert_eq!(bits(&output), bits(&values), "bit for bit, in row-major order");

    // Between steps (Step Mode) the input changes and the output follows.
    let (mut event, mut terminate, mut early, mut reached) = (0u8, 0u8, 0u8, 0.0);
    // SAFETY: as above; the out-pointers are live locals.
    let status = unsafe { (API.fmi3DoStep)(fmu, 0.0, 0.1, 1, &mut event, &mut terminate, &mut early, &mut reached) };
    assert_eq!(status, Status::Ok);
    let next = [6.0, 5.0, 4.0, 3.0, 2.0, 1.0];
    assert_eq!(set(fmu, &[INPUT], &next), Status::Ok);
    // An array and a scalar in one call: the array's six elements, then the scalar.
    let (status, mixed) = get(fmu, &[OUTPUT, SCALAR_INPUT], 7);
    assert_eq!(status, Status::Ok);
    assert_eq!(mixed, vec![6.0, 5.0, 4.0, 3.0, 2.0, 1.0, 0.0]);

    // SAFETY: as above.
    unsafe { (API.fmi3FreeInstance)(fmu) };
}

#[test]
fn a_refused_array_call_changes_nothing() {
    let fmu = instantiate_co_simulation();
    // SAFETY: a live instance.
    unsafe {
        assert_eq!((API.fmi3EnterInitializationMode)(fmu, 0, 0.0, 0.0, 0, 0.0), Status::Ok);
    }
    // Five values for an array of six: refused, and the input keeps its start.
    assert_eq!(set(fmu, &[INPUT], &[9.0; 5]), Status::Error);
    assert_eq!(get(fmu, &[INPUT], 6), (Status::Ok, vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]));
    // A non-finite element refuses the whole call.
    assert_eq!(set(fmu, &[INPUT], &[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0]), Status::Error);
    assert_eq!(get(fmu, &[OUTPUT], 6), (Status::Ok, vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]));
    // The output is not settable; reading too few values is refused.
    assert_eq!(set(fmu, &[OUTPUT], &[0.0; 6]), Status::Error);
    assert_eq!(get(fmu, &[OUTPUT], 1).0, Status::Error);
    // In FMI 3.0 an element has no value reference of its own.
    assert_eq!(get(fmu, &[INPUT + 2], 1).0, Status::Error);
    // SAFETY: as above.
    unsafe { (API.fmi3FreeInstance)(fmu) };
}

#[test]
fn the_arrays_are_in_the_fmi3_description_only() {
    let description = feedthrough::FMUKIT_FMUS[0].description().unwrap();
    let fmi3 = description.fmi3_xml().unwrap();
    let input = fmi3.find("name=\"Float64_array_input\"").expect("the FMI 3.0 description declares the input array");
    let declaration = &fmi3[input..input + fmi3[input..].find("</Float64>").unwrap()];
    assert!(declaration.contains("valueReference=\"35\""));
    assert!(declaration.contains("start=\"1.0 2.0 3.0 4.0 5.0 6.0\""));
    assert!(declaration.contains("<Dimension start=\"2\"/>") && declaration.contains("<Dimension start=\"3\"/>"));
    assert!(fmi3.contains("<Output valueReference=\"36\" dependencies=\"35\"/>"));
    let fmi2 = description.fmi2_xml().unwrap();
    assert!(!fmi2.contains("Float64_array"), "FMI 2.0 has no arrays");
}
