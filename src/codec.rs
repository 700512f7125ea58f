//! Plain little-endian bytes for saved states: what every model's part of a
//! serialised FMU state is written with, and read back with bounds checks.
//! No pointers, no platform-dependent layout: a blob restores in another process.

/// Why bytes could not be read back.
#[derive(Debug, Clone, PartialEq)]
pub struct DecodeError(pub String);

impl std::fmt::Display for DecodeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for DecodeError {}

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

/// First bytes of every serialised state of this crate.
pub const MAGIC: [u8; 8] = *b"HELIFMU\0";
/// Bumped whenever a layout changes (3: the helicopter FMUs' payload carries
/// the initial states, issue 24; docs/SAVED_STATE.md).
pub const FORMAT_VERSION: u32 = 3;
/// Most bytes of caller data a blob may carry.
pub const MAX_CALLER_BYTES: usize = 256;

/// The envelope of a serialised state: `magic | format version | identity
/// (the FMU's GUID) | caller data | payload | checksum`. `caller` is the FMI
/// layer's own data (at most [`MAX_CALLER_BYTES`]), `payload` the model's.
pub fn seal(identity: &str, caller: &[u8], payload: &[u8]) -> Vec<u8> {
    let caller = &caller[..caller.len().min(MAX_CALLER_BYTES)];
    let mut w = Writer(Vec::with_capacity(MAGIC.len() + 24 + identity.len() + caller.len() + payload.len()));
    w.bytes(&MAGIC);
    w.u32(FORMAT_VERSION);
    w.block(identity.as_bytes());
    w.block(caller);
    w.bytes(payload);
    let checksum = fnv1a64(&w.0);
    w.u64(checksum);
    w.0
}

/// The inverse of [`seal`] for the FMU `identity`: the caller data and a reader
/// over the payload. Refuses anything it did not write, naming why.
pub fn open<'a>(bytes: &'a [u8], identity: &str) -> Result<(Vec<u8>, Reader<'a>), DecodeError> {
    if bytes.len() < MAGIC.len() + 8 {
        return Err(DecodeError(format!("serialized state too short ({} bytes)", bytes.len())));
    }
    let (body, tail) = bytes.split_at(bytes.len() - 8);
    if !body.starts_with(&MAGIC) {
        return Err(DecodeError("not a heli-fmu serialized state (wrong magic bytes)".into()));
    }
    let mut r = Reader::new(body);
    r.take(MAGIC.len())?;
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(DecodeError(format!(
            "serialized state has format version {version}, this FMU reads version {FORMAT_VERSION}"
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
