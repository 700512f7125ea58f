//! The C ABIs of both editions over the edition-neutral core: the only
//! `unsafe` of an FMU, at its C boundary. [`c_abi`] is what both share (the
//! instance pointer, the panic barrier, checked conversions of C arrays and
//! strings); [`fmi2`] and [`fmi3`] the functions of each edition.

pub mod c_abi;
pub mod fmi2;
pub mod fmi3;
