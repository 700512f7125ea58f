//! This product's part of serialised FMU states: fmukit's portable writer and
//! reader (fmukit seals them in its envelope), and the one-byte codes of the
//! enumerations.

pub use fmukit::codec::{fnv1a64, DecodeError, Reader, Writer};

/// A value stored as a one-byte code from a fixed table (enumerations).
pub fn code_of<T: PartialEq + Copy>(value: T, codes: &[(u8, T)]) -> u8 {
    codes.iter().find(|(_, v)| *v == value).map_or(0, |(c, _)| *c)
}

/// The inverse of [`code_of`], naming `what` when the code is unknown.
pub fn decode_code<T: Copy>(code: u8, codes: &[(u8, T)], what: &str) -> Result<T, DecodeError> {
    codes
        .iter()
        .find(|(c, _)| *c == code)
        .map(|(_, v)| *v)
        .ok_or_else(|| DecodeError(format!("serialized state has an invalid {what} code {code}")))
}

/// The layout version of this product's serialised FMU states (docs/SAVED_STATE.md).
pub const FORMAT_VERSION: u32 = crate::description::vocabulary::STATE_VERSION;
