//! The saved state of a turbulence generator, and its serialised form.
//!
//! Plain, pointer-free, little-endian data (fmukit seals it in its envelope):
//! `magic | format version | identity (the GUID) | caller data | parameters |
//! dynamic state | FNV-1a 64 checksum`. A blob is checked (length, magic,
//! version, checksum, identity) and then validated ([`TurbulenceSnapshot::validate`])
//! before use: a truncated, corrupt, foreign or crafted blob is refused with a
//! message, never trusted.

use super::dryden::TurbulenceParameters;
use super::filter::FilterState;
pub use crate::codec::{fnv1a64, DecodeError};
use crate::codec::{Reader, Writer};
use crate::sim::noise::Pcg32;

/// Everything a [`super::Turbulence`] needs to continue bit for bit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurbulenceSnapshot {
    pub parameters: TurbulenceParameters,
    /// The current time (s).
    pub time: f64,
    /// The start time: sample `k` is held on `[origin + k T, origin + (k+1) T)`.
    pub origin: f64,
    /// The index `k` of the sample held now.
    pub sample_index: u64,
    /// The held standard-normal samples `z_k` of the axes `u v w`.
    pub sample: [f64; 3],
    /// The filter states `[x_u, x_v₁, x_v₂, x_w₁, x_w₂]` (ft/s).
    pub filter: FilterState,
    /// The noise generator after drawing `sample`.
    pub rng: Pcg32,
}

/// Where sample `k` starts: `origin + k T` (the one formula the stepping uses).
#[inline]
pub fn sample_start(origin: f64, period: f64, k: u64) -> f64 {
    origin + k as f64 * period
}

impl TurbulenceSnapshot {
    /// Checks that this is a state a generator can be in: valid parameters,
    /// finite values, the sample index the one whose interval holds the time
    /// (`origin + k T ≤ time < origin + (k+1) T`, exactly as stepping keeps it),
    /// an odd PCG increment. (A checksum catches corruption; this catches a
    /// crafted blob or a hand-made snapshot.)
    pub fn validate(&self) -> Result<(), DecodeError> {
        let bad = |what: &str| Err(DecodeError(format!("turbulence state is inconsistent: {what}")));
        self.parameters
            .validate()
            .map_err(|e| DecodeError(format!("turbulence state holds an invalid parameter: {e}")))?;
        let values = [self.time, self.origin].into_iter().chain(self.sample).chain(self.filter);
        if !values.into_iter().all(f64::is_finite) {
            return bad("non-finite values");
        }
        if self.rng.increment.is_multiple_of(2) {
            return bad("the noise generator's increment is even");
        }
        let period = self.parameters.sample_period;
        let k = self.sample_index;
        let within = k < 1 << 53
            && sample_start(self.origin, period, k) <= self.time
            && self.time < sample_start(self.origin, period, k + 1);
        if !within {
            return bad("the sample index does not match the time");
        }
        Ok(())
    }
}

/// The parameters, in blob order.
pub fn write_parameters(w: &mut Writer, p: &TurbulenceParameters) {
    w.f64s(&[p.altitude, p.airspeed, p.wind_20ft, p.sample_period]);
    w.i32(p.seed);
}

/// The inverse of [`write_parameters`] (not yet validated).
pub fn read_parameters(r: &mut Reader) -> Result<TurbulenceParameters, DecodeError> {
    let [altitude, airspeed, wind_20ft, sample_period] = r.f64s()?;
    Ok(TurbulenceParameters { altitude, airspeed, wind_20ft, sample_period, seed: r.i32()? })
}

/// A snapshot, in blob order.
pub fn write(w: &mut Writer, snapshot: &TurbulenceSnapshot) {
    write_parameters(w, &snapshot.parameters);
    w.f64s(&[snapshot.time, snapshot.origin]);
    w.u64(snapshot.sample_index);
    w.f64s(&snapshot.sample);
    w.f64s(&snapshot.filter);
    w.u64(snapshot.rng.state);
    w.u64(snapshot.rng.increment);
}

/// The inverse of [`write`], validated.
pub fn read(r: &mut Reader) -> Result<TurbulenceSnapshot, DecodeError> {
    let parameters = read_parameters(r)?;
    let [time, origin] = r.f64s()?;
    let snapshot = TurbulenceSnapshot {
        parameters,
        time,
        origin,
        sample_index: r.u64()?,
        sample: r.f64s()?,
        filter: r.f64s()?,
        rng: Pcg32 { state: r.u64()?, increment: r.u64()? },
    };
    snapshot.validate()?;
    Ok(snapshot)
}

/// `snapshot` in fmukit's envelope with this product's magic and format
/// version, for the identity `identity` with `caller`'s instance data (tests
/// and tools of the layout; the FMU's own blobs are fmukit's).
pub fn seal(snapshot: &TurbulenceSnapshot, identity: &str, caller: &[u8]) -> Vec<u8> {
    use crate::description::vocabulary::{STATE_MAGIC, STATE_VERSION};
    let mut w = Writer(Vec::with_capacity(160));
    write(&mut w, snapshot);
    fmukit::codec::seal(STATE_MAGIC, STATE_VERSION, identity, caller, &w.0)
}

/// The inverse of [`seal`]: the validated snapshot and the instance data.
pub fn open(bytes: &[u8], identity: &str) -> Result<(TurbulenceSnapshot, Vec<u8>), DecodeError> {
    use crate::description::vocabulary::{STATE_MAGIC, STATE_VERSION};
    let (caller, mut r) = fmukit::codec::open(bytes, STATE_MAGIC, STATE_VERSION, identity)?;
    let snapshot = read(&mut r)?;
    r.finish()?;
    Ok((snapshot, caller))
}
