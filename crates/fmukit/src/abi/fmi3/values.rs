//! `fmi3Get*` / `fmi3Set*` of every type, arrays as their elements
//! (FMI 3.0 §2.2.6): each value reference names a scalar or a whole array,
//! and `nValues` counts every element.
#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use super::functions::call;
use super::types::*;
use crate::abi::c_abi::{input_slice, output_slice, text};
use crate::instance::{CallError, CallResult};

/// A get/set pair of one numeric type, through the instance's typed methods.
macro_rules! typed {
    ($get:ident, $set:ident, $ty:ty, $iget:ident, $iset:ident, $name:literal) => {
        pub unsafe extern "C" fn $get(
            instance: Fmi3Instance,
            vrs: *const Fmi3ValueReference,
            n_vrs: usize,
            values: *mut $ty,
            n_values: usize,
        ) -> Status {
            unsafe {
                call(instance, stringify!($get), |i| {
                    let vrs = input_slice(vrs, n_vrs, "valueReferences")?;
                    let out = output_slice(values, n_values, "values")?;
                    i.$iget(concat!("Get", $name), vrs, out)
                })
            }
        }

        pub unsafe extern "C" fn $set(
            instance: Fmi3Instance,
            vrs: *const Fmi3ValueReference,
            n_vrs: usize,
            values: *const $ty,
            n_values: usize,
        ) -> Status {
            unsafe {
                call(instance, stringify!($set), |i| {
                    let vrs = input_slice(vrs, n_vrs, "valueReferences")?;
                    let values = input_slice(values, n_values, "values")?;
                    i.$iset(concat!("Set", $name), vrs, values)
                })
            }
        }
    };
}

typed!(fmi3GetFloat64, fmi3SetFloat64, Fmi3Float64, get_f64, set_f64, "Float64");
typed!(fmi3GetFloat32, fmi3SetFloat32, Fmi3Float32, get_f32, set_f32, "Float32");
typed!(fmi3GetInt8, fmi3SetInt8, Fmi3Int8, get_i8, set_i8, "Int8");
typed!(fmi3GetUInt8, fmi3SetUInt8, Fmi3UInt8, get_u8, set_u8, "UInt8");
typed!(fmi3GetInt16, fmi3SetInt16, Fmi3Int16, get_i16, set_i16, "Int16");
typed!(fmi3GetUInt16, fmi3SetUInt16, Fmi3UInt16, get_u16, set_u16, "UInt16");
typed!(fmi3GetInt32, fmi3SetInt32, Fmi3Int32, get_i32, set_i32, "Int32");
typed!(fmi3GetUInt32, fmi3SetUInt32, Fmi3UInt32, get_u32, set_u32, "UInt32");
// Int64 also serves Enumerations (FMI 3.0 §2.4.7.5).
typed!(fmi3GetInt64, fmi3SetInt64, Fmi3Int64, get_i64, set_i64, "Int64");
typed!(fmi3GetUInt64, fmi3SetUInt64, Fmi3UInt64, get_u64, set_u64, "UInt64");

pub unsafe extern "C" fn fmi3GetBoolean(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *mut Fmi3Boolean,
    n_values: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetBoolean", |i| {
            let vrs = input_slice(vrs, n_vrs, "valueReferences")?;
            let out = output_slice(values, n_values, "values")?;
            let mut flags = vec![false; n_values];
            i.get_bool("GetBoolean", vrs, &mut flags)?;
            out.iter_mut().zip(flags).for_each(|(o, v)| *o = fmi3_boolean(v));
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi3SetBoolean(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *const Fmi3Boolean,
    n_values: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3SetBoolean", |i| {
            let vrs = input_slice(vrs, n_vrs, "valueReferences")?;
            let flags: Vec<bool> = input_slice(values, n_values, "values")?.iter().map(|&b| boolean(b)).collect();
            i.set_bool("SetBoolean", vrs, &flags)
        })
    }
}

/// `fmi3GetString`: the pointers stay valid until the next string call on
/// this instance (FMI 3.0 §2.2.6.1).
pub unsafe extern "C" fn fmi3GetString(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *mut Fmi3String,
    n_values: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetString", |i| {
            let vrs = input_slice(vrs, n_vrs, "valueReferences")?;
            let out = output_slice(values, n_values, "values")?;
            let strings = i.get_strings("GetString", vrs, Some(n_values))?;
            out.iter_mut().zip(strings).for_each(|(o, s)| *o = s.as_ptr());
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi3SetString(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    values: *const Fmi3String,
    n_values: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3SetString", |i| {
            let vrs = input_slice(vrs, n_vrs, "valueReferences")?;
            let pointers = input_slice(values, n_values, "values")?;
            let texts = pointers.iter().map(|&p| text(p, "a string value")).collect::<CallResult<Vec<_>>>()?;
            i.set_strings("SetString", vrs, &texts)
        })
    }
}

/// `fmi3GetBinary`: sizes and pointers, valid until the next binary call.
pub unsafe extern "C" fn fmi3GetBinary(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    value_sizes: *mut usize,
    values: *mut *const Fmi3Byte,
    n_values: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3GetBinary", |i| {
            let vrs = input_slice(vrs, n_vrs, "valueReferences")?;
            let sizes = output_slice(value_sizes, n_values, "valueSizes")?;
            let out = output_slice(values, n_values, "values")?;
            let binaries = i.get_binaries(vrs, n_values)?;
            for ((size, pointer), bytes) in sizes.iter_mut().zip(out.iter_mut()).zip(binaries) {
                *size = bytes.len();
                *pointer = bytes.as_ptr();
            }
            Ok(())
        })
    }
}

pub unsafe extern "C" fn fmi3SetBinary(
    instance: Fmi3Instance,
    vrs: *const Fmi3ValueReference,
    n_vrs: usize,
    value_sizes: *const usize,
    values: *const *const Fmi3Byte,
    n_values: usize,
) -> Status {
    unsafe {
        call(instance, "fmi3SetBinary", |i| {
            let vrs = input_slice(vrs, n_vrs, "valueReferences")?;
            let sizes = input_slice(value_sizes, n_values, "valueSizes")?;
            let pointers = input_slice(values, n_values, "values")?;
            let mut slices: Vec<&[u8]> = Vec::with_capacity(n_values);
            for (k, (&size, &pointer)) in sizes.iter().zip(pointers).enumerate() {
                if size > 0 && pointer.is_null() {
                    return Err(CallError::error(format!("values[{k}] is NULL but valueSizes[{k}] = {size}")));
                }
                slices.push(input_slice(pointer, size, "a binary value")?);
            }
            i.set_binaries(vrs, &slices)
        })
    }
}
