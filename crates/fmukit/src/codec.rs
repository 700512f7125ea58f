//! The portable layout of serialised FMU states: plain little-endian bytes,
//! written with [`Writer`] and read back with bounds checks by [`Reader`], in
//! fmukit's envelope ([`seal`], [`open`]): magic, format version, the FMU's
//! identity, fmukit's own instance data, the model's bytes and a checksum.
//! No pointers, no platform-dependent layout: a blob restores in another
//! process, on another platform.
//!
//! | bytes | field |
//! |---|---|
//! | 8 | magic (the model's [`ModelInfo::state_magic`](crate::ModelInfo::state_magic), default `FMUKIT\0\0`) |
//! | 4 | format version, `u32` ([`ModelInfo::state_version`](crate::ModelInfo::state_version)) |
//! | 4 + n | identity: the FMU's GUID (FMI 2.0) or instantiation token (FMI 3.0), UTF-8 |
//! | 4 + m | fmukit's instance data: phase code `u8`, start time `f64`, stop time defined `bool`, stop time `f64`, then the solver's state if fmukit steps the model |
//! | … | the model's bytes ([`Snapshot::encode`](crate::Snapshot::encode)) |
//! | 8 | checksum: FNV-1a 64 of every byte before it |

/// Why bytes could not be read back.
#[derive(Debug, Clone, PartialEq)]
pub struct DecodeError(pub String);

impl std::fmt::Display for DecodeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for DecodeError {}

impl From<DecodeError> for String {
    fn from(e: DecodeError) -> String {
        e.0
    }
}

/// FNV-1a, 64 bit: detects corruption (not tampering; the blob is not a secret).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |hash, &b| (hash ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3))
}

/// Appends values to a byte vector.
#[derive(Debug, Default)]
pub struct Writer(pub Vec<u8>);

impl Writer {
    pub fn bytes(&mut self, bytes: &[u8]) {
        self.0.extend_from_slice(bytes);
    }
    pub fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    pub fn bool(&mut self, v: bool) {
        self.0.push(v as u8);
    }
    pub fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn i32(&mut self, v: i32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f64s(&mut self, values: &[f64]) {
        values.iter().for_each(|&v| self.f64(v));
    }
    pub fn i64(&mut self, v: i64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f32(&mut self, v: f32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// A length-prefixed UTF-8 string.
    pub fn str(&mut self, s: &str) {
        self.block(s.as_bytes());
    }
    /// A length-prefixed byte string.
    pub fn block(&mut self, bytes: &[u8]) {
        self.u32(bytes.len() as u32);
        self.bytes(bytes);
    }
}

/// Reads values back, refusing to run past the end.
#[derive(Debug)]
pub struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes, at: 0 }
    }

    pub fn take(&mut self, n: usize) -> Result<&'a [u8], DecodeError> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len());
        let end = end.ok_or_else(|| DecodeError("serialized state is truncated".into()))?;
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], DecodeError> {
        let mut out = [0u8; N];
        out.copy_from_slice(self.take(N)?);
        Ok(out)
    }
    pub fn u8(&mut self) -> Result<u8, DecodeError> {
        Ok(self.array::<1>()?[0])
    }
    pub fn bool(&mut self, what: &str) -> Result<bool, DecodeError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            other => Err(DecodeError(format!("serialized state has an invalid {what} flag {other}"))),
        }
    }
    pub fn u32(&mut self) -> Result<u32, DecodeError> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    pub fn i32(&mut self) -> Result<i32, DecodeError> {
        Ok(i32::from_le_bytes(self.array()?))
    }
    pub fn u64(&mut self) -> Result<u64, DecodeError> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    pub fn f64(&mut self) -> Result<f64, DecodeError> {
        Ok(f64::from_le_bytes(self.array()?))
    }
    pub fn i64(&mut self) -> Result<i64, DecodeError> {
        Ok(i64::from_le_bytes(self.array()?))
    }
    pub fn f32(&mut self) -> Result<f32, DecodeError> {
        Ok(f32::from_le_bytes(self.array()?))
    }
    /// A length-prefixed UTF-8 string of at most `max` bytes.
    pub fn str(&mut self, max: usize, what: &str) -> Result<String, DecodeError> {
        let bytes = self.block(max, what)?;
        String::from_utf8(bytes.to_vec())
            .map_err(|_| DecodeError(format!("serialized state has a {what} that is not UTF-8")))
    }
    /// A finite `f64`, or an error naming `what`.
    pub fn finite(&mut self, what: &str) -> Result<f64, DecodeError> {
        let v = self.f64()?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(DecodeError(format!("serialized state has {what} = {v}, which is not finite")))
        }
    }
    pub fn f64s<const N: usize>(&mut self) -> Result<[f64; N], DecodeError> {
        let mut out = [0.0; N];
        for v in &mut out {
            *v = self.f64()?;
        }
        Ok(out)
    }
    /// A length-prefixed byte string of at most `max` bytes.
    pub fn block(&mut self, max: usize, what: &str) -> Result<&'a [u8], DecodeError> {
        let len = self.u32()? as usize;
        if len > max {
            return Err(DecodeError(format!("serialized state has {len} bytes of {what}, at most {max}")));
        }
        self.take(len)
    }
    /// How many bytes are left.
    pub fn remaining(&self) -> usize {
        self.bytes.len() - self.at
    }
    /// Fails unless every byte was read.
    pub fn finish(&self) -> Result<(), DecodeError> {
        match self.bytes.len() - self.at {
            0 => Ok(()),
            extra => Err(DecodeError(format!("serialized state has {extra} unexpected trailing bytes"))),
        }
    }
}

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

/// Most bytes of instance data a blob may carry.
pub const MAX_CALLER_BYTES: usize = 4096;

/// The envelope of a serialised state: `magic | format version | identity
/// | caller data | payload | checksum`. `caller` is fmukit's own data (at
/// most [`MAX_CALLER_BYTES`]), `payload` the model's.
pub fn seal(magic: [u8; 8], version: u32, identity: &str, caller: &[u8], payload: &[u8]) -> Vec<u8> {
    let caller = &caller[..caller.len().min(MAX_CALLER_BYTES)];
    let mut w = Writer(Vec::with_capacity(magic.len() + 24 + identity.len() + caller.len() + payload.len()));
    w.bytes(&magic);
    w.u32(version);
    w.block(identity.as_bytes());
    w.block(caller);
    w.bytes(payload);
    let checksum = fnv1a64(&w.0);
    w.u64(checksum);
    w.0
}

/// The inverse of [`seal`] for the FMU `identity`: the caller data and a reader
/// over the payload. Refuses anything it did not write, naming why.
pub fn open<'a>(
    bytes: &'a [u8],
    magic: [u8; 8],
    version: u32,
    identity: &str,
) -> Result<(Vec<u8>, Reader<'a>), DecodeError> {
    if bytes.len() < magic.len() + 8 {
        return Err(DecodeError(format!("serialized state too short ({} bytes)", bytes.len())));
    }
    let (body, tail) = bytes.split_at(bytes.len() - 8);
    if !body.starts_with(&magic) {
        return Err(DecodeError(format!(
            "not a serialized state of this FMU (wrong magic bytes; expected \"{}\")",
            String::from_utf8_lossy(&magic).trim_end_matches('\0')
        )));
    }
    let mut r = Reader::new(body);
    r.take(magic.len())?;
    let stored_version = r.u32()?;
    if stored_version != version {
        return Err(DecodeError(format!(
            "serialized state has format version {stored_version}, this FMU reads version {version}"
        )));
    }
    let stored_checksum = u64::from_le_bytes(tail.try_into().map_err(|_| DecodeError("truncated".into()))?);
    if stored_checksum != fnv1a64(body) {
        return Err(DecodeError("serialized state is corrupt (checksum mismatch)".into()));
    }
    let stored_identity = r.block(usize::MAX, "identity")?;
    if stored_identity != identity.as_bytes() {
        return Err(DecodeError(format!(
            "serialized state belongs to another model (GUID {}), this is {identity}",
            String::from_utf8_lossy(stored_identity)
        )));
    }
    let caller = r.block(MAX_CALLER_BYTES, "instance data")?.to_vec();
    Ok((caller, r))
}

/// A value that writes itself into a serialised state and reads itself back
/// ([`crate::snapshot_fields!`] serialises a model field by field with it).
pub trait Field: Sized {
    fn write(&self, w: &mut Writer);
    fn read(r: &mut Reader<'_>) -> Result<Self, DecodeError>;
}

macro_rules! field_by_le_bytes {
    ($($ty:ty),*) => {$(
        impl Field for $ty {
            fn write(&self, w: &mut Writer) {
                w.bytes(&self.to_le_bytes());
            }
            fn read(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
                let bytes = r.take(std::mem::size_of::<$ty>())?;
                Ok(<$ty>::from_le_bytes(bytes.try_into().map_err(|_| DecodeError("serialized state is truncated".into()))?))
            }
        }
    )*};
}

field_by_le_bytes!(f64, f32, i8, u8, i16, u16, i32, u32, i64, u64);

impl Field for bool {
    fn write(&self, w: &mut Writer) {
        w.bool(*self);
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        r.bool("boolean")
    }
}

impl Field for String {
    fn write(&self, w: &mut Writer) {
        w.str(self);
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        r.str(usize::MAX >> 1, "string")
    }
}

impl<T: Field> Field for Vec<T> {
    fn write(&self, w: &mut Writer) {
        w.u32(self.len() as u32);
        self.iter().for_each(|v| v.write(w));
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        let n = r.u32()? as usize;
        // Each element takes at least one byte: a longer count is a corrupt blob.
        if n > r.remaining() {
            return Err(DecodeError(format!("serialized state announces {n} elements in {} bytes", r.remaining())));
        }
        (0..n).map(|_| T::read(r)).collect()
    }
}

impl<T: Field + Copy + Default, const N: usize> Field for [T; N] {
    fn write(&self, w: &mut Writer) {
        self.iter().for_each(|v| v.write(w));
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        let mut out = [T::default(); N];
        for v in &mut out {
            *v = T::read(r)?;
        }
        Ok(out)
    }
}

impl<T: Field> Field for Option<T> {
    fn write(&self, w: &mut Writer) {
        w.bool(self.is_some());
        if let Some(v) = self {
            v.write(w);
        }
    }
    fn read(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        Ok(if r.bool("option")? { Some(T::read(r)?) } else { None })
    }
}

/// Implements [`crate::Snapshot`] for a model whose whole state is the listed
/// fields ([`Field`]s): saved by cloning the model, serialised field by field
/// in the order listed. Every field that matters to the model's future must be
/// listed (the others come back as their `Default` from a serialised state).
///
/// ```ignore
/// fmukit::snapshot_fields!(Dahlquist { x, k });
/// ```
#[macro_export]
macro_rules! snapshot_fields {
    ($ty:ty { $($field:ident),* $(,)? }) => {
        impl $crate::Snapshot for $ty {
            type Saved = Self;
            fn save(&self) -> Self {
                self.clone()
            }
            fn restore(&mut self, saved: &Self, _initialized: bool) -> $crate::ModelResult {
                *self = saved.clone();
                Ok(())
            }
            fn encode(saved: &Self, w: &mut $crate::codec::Writer) {
                $( $crate::codec::Field::write(&saved.$field, w); )*
            }
            fn decode(r: &mut $crate::codec::Reader<'_>) -> $crate::ModelResult<Self> {
                let mut saved = <$ty as ::std::default::Default>::default();
                $( saved.$field = $crate::codec::Field::read(r)?; )*
                Ok(saved)
            }
        }
    };
}
