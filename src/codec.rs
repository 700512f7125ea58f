//! This product's part of serialised FMU states: fmukit's portable writer and
//! reader (fmukit seals them in its envelope) and the one-byte codes of the
//! enumerations, and this product's layout version.

pub use fmukit::codec::{code_of, decode_code, fnv1a64, DecodeError, Reader, Writer};

/// The layout version of this product's serialised FMU states (docs/SAVED_STATE.md).
pub const FORMAT_VERSION: u32 = crate::description::vocabulary::STATE_VERSION;
