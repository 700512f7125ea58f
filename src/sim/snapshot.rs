//! The saved state of a simulation, and its serialised form.
//!
//! The blob is plain, pointer-free, little-endian data, so a state written by one
//! instance or process restores in another:
//! `magic | format version | identity (the GUID) | phase | config | dynamic state | checksum`.
//! Everything is validated before use: a truncated, corrupt or foreign blob is
//! rejected with a message, never trusted.

use super::config::{Config, ControllerType, WeightSet};
use super::noise::Pcg32;
use super::Inputs;
use crate::control::digital::ControlDelay;
use crate::control::discretize::{CacheLayout, CACHE_SLOTS};
use crate::control::tracking::TrackingLaw;
use crate::model::layout::{N_GUSTS, N_INPUTS, N_STATES};
use crate::model::{FlightCondition, Variant};

/// Configuration plus dynamic state: everything needed to continue bit for bit.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    pub config: Config,
    pub dynamic: DynamicState,
}

/// What changes while stepping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicState {
    pub time: f64,
    pub x: [f64; N_STATES],
    pub inputs: Inputs,
    pub noise_rng: Pcg32,
    pub noise_sample_index: u64,
    pub noise_sample: [f64; N_STATES],
    pub noise_origin: f64,
    /// Which step lengths are discretised (see `DiscretizationCache`).
    pub cache: CacheLayout,
    /// The digital controller's commands and sample clock (zero when it does not act).
    pub digital: DigitalState,
    /// `t₀` of the controller's sample clock (the start time).
    pub sample_origin: f64,
}

/// What the digital controller remembers between samples.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DigitalState {
    /// `c_k`: the command of the latest sample.
    pub command: [f64; N_INPUTS],
    /// `c_{k−1}`: the command in flight (acting with one sample of delay).
    pub in_flight: [f64; N_INPUTS],
    /// Index of the next sample instant.
    pub next_sample: u64,
    /// Whether the time is the instant of the latest sample (inputs set now still count for it).
    pub at_sample: bool,
}

impl DynamicState {
    /// Checks that the dynamic state is one a simulation of `config` can be in:
    /// finite values, the noise sample index consistent with the time, a PCG
    /// increment that is odd, a cache layout of positive lengths packed first.
    /// (The checksum catches corruption; this catches a crafted blob.)
    pub fn validate(&self, config: &Config) -> Result<(), DecodeError> {
        let bad = |what: &str| Err(DecodeError(format!("serialized state is inconsistent: {what}")));
        let values = [self.time, self.noise_origin, self.sample_origin]
            .into_iter()
            .chain(self.x)
            .chain(self.noise_sample)
            .chain(self.digital.command)
            .chain(self.digital.in_flight);
        let inputs = self.inputs.references.iter().chain(&self.inputs.pilot).chain(&self.inputs.gust);
        let inputs = inputs.chain(&self.inputs.measured);
        if !values.chain(inputs.copied()).all(f64::is_finite) {
            return bad("non-finite values");
        }
        if self.noise_origin > self.time {
            return bad("the noise starts after the current time");
        }
        if self.noise_rng.increment.is_multiple_of(2) {
            return bad("the noise generator's increment is even");
        }
        if self.sample_origin > self.time {
            return bad("the controller's sample clock starts after the current time");
        }
        if config.is_digital() {
            // Sample k is at origin + k Ts; the next one is due after the current time.
            let expected = ((self.time - self.sample_origin) / config.sample_period).floor() + 1.0;
            let next = self.digital.next_sample as f64;
            if self.digital.next_sample == 0 || self.digital.next_sample >= 1 << 53 || (next - expected).abs() > 1.0 {
                return bad("the controller's sample index does not match the time");
            }
        }
        let noisy = config.controller_enabled && config.noise_std.iter().any(|&s| s != 0.0);
        if noisy {
            // Sample k covers [origin + k T, origin + (k+1) T); boundaries within
            // rounding of a step's end belong to the next sample: allow ±1.
            // Digital: the noise moves on only when the controller samples.
            let seen_at = if config.is_digital() {
                self.sample_origin + self.digital.next_sample.saturating_sub(1) as f64 * config.sample_period
            } else {
                self.time
            };
            let expected = ((seen_at - self.noise_origin) / config.noise_period).floor();
            let index = self.noise_sample_index as f64;
            if self.noise_sample_index >= 1 << 53 || (index - expected).abs() > 1.0 {
                return bad("the noise sample index does not match the time");
            }
        }
        let lengths = &self.cache.lengths;
        let used = lengths.iter().take_while(|&&h| h > 0.0).count();
        let valid_lengths =
            lengths.iter().all(|h| h.is_finite() && *h >= 0.0) && lengths[used..].iter().all(|&h| h == 0.0);
        if !valid_lengths || usize::from(self.cache.next_victim) >= CACHE_SLOTS {
            return bad("invalid discretisation cache layout");
        }
        Ok(())
    }
}

pub use crate::codec::DecodeError;
use crate::codec::{code_of, decode_code, Reader, Writer};

/// Writes `snapshot`'s bytes (fmukit seals them in its envelope).
pub fn encode(snapshot: &Snapshot, w: &mut Writer) {
    write_config(w, &snapshot.config);
    write_dynamic(w, &snapshot.dynamic);
}

/// The inverse of [`encode`], validated.
pub fn decode(r: &mut Reader<'_>) -> Result<Snapshot, DecodeError> {
    let config = read_config(r)?;
    let dynamic = read_dynamic(r)?;
    dynamic.validate(&config)?;
    r.finish()?;
    Ok(Snapshot { config, dynamic })
}

/// The parameters, in blob order.
pub fn write_config(w: &mut Writer, c: &Config) {
    w.u8(code_of(c.flight, &FLIGHT_CODES));
    w.u8(code_of(c.variant, &VARIANT_CODES));
    w.u8(code_of(c.tracking, &TRACKING_CODES));
    w.bool(c.controller_enabled);
    w.f64s(&c.q_diag);
    w.f64s(&c.r_diag);
    w.i32(c.noise_seed);
    w.f64s(&c.noise_std);
    w.f64(c.noise_period);
    w.u8(code_of(c.controller_type, &CONTROLLER_CODES));
    w.f64(c.sample_period);
    w.u8(c.control_delay.samples() as u8);
    w.bool(c.actuator_limits);
    w.f64s(&c.delta_max);
    w.u8(code_of(c.weights, &WEIGHT_CODES));
    w.f64s(&c.x_max);
    w.bool(c.plant_outside);
    w.f64s(&c.plant_scales);
    w.f64s(&c.design_scales);
    w.f64s(&c.initial_state);
}

/// The inverse of [`write_config`], validated.
pub fn read_config(r: &mut Reader) -> Result<Config, DecodeError> {
    let config = Config {
        flight: decode_code(r.u8()?, &FLIGHT_CODES, "flight condition")?,
        variant: decode_code(r.u8()?, &VARIANT_CODES, "model variant")?,
        tracking: decode_code(r.u8()?, &TRACKING_CODES, "tracking law")?,
        controller_enabled: r.bool("controller")?,
        q_diag: r.f64s()?,
        r_diag: r.f64s()?,
        noise_seed: r.i32()?,
        noise_std: r.f64s()?,
        noise_period: r.f64()?,
        controller_type: decode_code(r.u8()?, &CONTROLLER_CODES, "controller type")?,
        sample_period: r.f64()?,
        control_delay: decode_code(r.u8()?, &DELAY_CODES, "control delay")?,
        actuator_limits: r.bool("actuator limits")?,
        delta_max: r.f64s()?,
        weights: decode_code(r.u8()?, &WEIGHT_CODES, "weight set")?,
        x_max: r.f64s()?,
        plant_outside: r.bool("plant outside")?,
        plant_scales: r.f64s()?,
        design_scales: r.f64s()?,
        initial_state: r.f64s()?,
    };
    config.validate().map_err(|e| DecodeError(format!("serialized state holds an invalid parameter: {e}")))?;
    Ok(config)
}

fn write_dynamic(w: &mut Writer, d: &DynamicState) {
    w.f64(d.time);
    w.f64s(&d.x);
    w.f64s(&d.inputs.references);
    w.f64s(&d.inputs.pilot);
    w.f64s(&d.inputs.gust);
    w.f64s(&d.inputs.measured);
    w.u64(d.noise_rng.state);
    w.u64(d.noise_rng.increment);
    w.u64(d.noise_sample_index);
    w.f64s(&d.noise_sample);
    w.f64(d.noise_origin);
    w.f64s(&d.cache.lengths);
    w.u8(d.cache.next_victim);
    w.f64s(&d.digital.command);
    w.f64s(&d.digital.in_flight);
    w.u64(d.digital.next_sample);
    w.bool(d.digital.at_sample);
    w.f64(d.sample_origin);
}

fn read_dynamic(r: &mut Reader) -> Result<DynamicState, DecodeError> {
    Ok(DynamicState {
        time: r.f64()?,
        x: r.f64s()?,
        inputs: Inputs {
            references: r.f64s()?,
            pilot: r.f64s::<N_INPUTS>()?,
            gust: r.f64s::<N_GUSTS>()?,
            measured: r.f64s::<N_STATES>()?,
        },
        noise_rng: Pcg32 { state: r.u64()?, increment: r.u64()? },
        noise_sample_index: r.u64()?,
        noise_sample: r.f64s()?,
        noise_origin: r.f64()?,
        cache: CacheLayout { lengths: r.f64s::<CACHE_SLOTS>()?, next_victim: r.u8()? },
        digital: DigitalState {
            command: r.f64s()?,
            in_flight: r.f64s()?,
            next_sample: r.u64()?,
            at_sample: r.bool("at-sample")?,
        },
        sample_origin: r.f64()?,
    })
}

const FLIGHT_CODES: [(u8, FlightCondition); 2] = [(1, FlightCondition::Axial), (2, FlightCondition::Forward)];
const VARIANT_CODES: [(u8, Variant); 2] = [(1, Variant::Paper), (2, Variant::Physical)];
const TRACKING_CODES: [(u8, TrackingLaw); 2] = [(1, TrackingLaw::Feedforward), (2, TrackingLaw::StateError)];
const CONTROLLER_CODES: [(u8, ControllerType); 2] = [(1, ControllerType::Continuous), (2, ControllerType::Digital)];
const DELAY_CODES: [(u8, ControlDelay); 2] = [(0, ControlDelay::None), (1, ControlDelay::OneSample)];
const WEIGHT_CODES: [(u8, WeightSet); 2] = [(1, WeightSet::Custom), (2, WeightSet::Bryson)];

/// `snapshot` in fmukit's envelope with this product's magic and format
/// version, for the identity `identity` and `caller`'s instance data: what a
/// serialised FMU state of these FMUs holds (tests and tools of the layout).
pub fn seal(snapshot: &Snapshot, identity: &str, caller: &[u8]) -> Vec<u8> {
    use crate::description::vocabulary::{STATE_MAGIC, STATE_VERSION};
    let mut w = Writer(Vec::with_capacity(800));
    encode(snapshot, &mut w);
    fmukit::codec::seal(STATE_MAGIC, STATE_VERSION, identity, caller, &w.0)
}

/// The inverse of [`seal`]: the validated snapshot and the instance data.
pub fn open(bytes: &[u8], identity: &str) -> Result<(Snapshot, Vec<u8>), DecodeError> {
    use crate::description::vocabulary::{STATE_MAGIC, STATE_VERSION};
    let (caller, mut r) = fmukit::codec::open(bytes, STATE_MAGIC, STATE_VERSION, identity)?;
    Ok((decode(&mut r)?, caller))
}
