//! The Reference FMUs' `Clocks` (FMI 3.0 Scheduled Execution only): three
//! input clocks, each with a model partition, and an output clock.
//!
//! | clock | kind | partition |
//! |---|---|---|
//! | `inClock1` (1001) | periodic, constant interval 1 s, priority 0 | counts its ticks; at t = 4 announces `inClock3`'s countdown (interval 0) |
//! | `inClock2` (1002) | triggered (the importer decides), priority 1 | counts its ticks; `result2 += input2`, then `input2 = 0` |
//! | `inClock3` (1003) | countdown (the FMU announces), priority 2 | counts its ticks; `output3 = 1000` |
//! | `outClock` (1005) | triggered output | ticks when a partition makes `totalInClockTicks` a multiple of 5 and it had not ticked |
//!
//! Every partition also counts `totalInClockTicks`. `outClock` is read (and
//! so reset) with `fmi3GetClock`, `inClock3`'s interval with
//! `fmi3GetIntervalDecimal`: `fmi3IntervalNotYetKnown` until t = 4, then
//! `fmi3IntervalChanged` (0 s: the tick is at t = 4 itself) once, then
//! `fmi3IntervalUnchanged`, as upstream v0.0.39 reports it.
//!
//! Reproduced from upstream because the reference case shows it: the second
//! partition sets its own input `input2` back to 0 (an FMU writing an input
//! looks like a bug; the case reads `input2 = 0` after every activation).
//! Not reproduced: upstream's third partition burns CPU in a loop of 10^9
//! additions whose result nothing reads (it stands for a long low-priority
//! task), and upstream calls `fmi3ClockUpdateCallback` when `outClock` ticks
//! or the countdown is announced; fmukit calls no callback, so the importer
//! reads `fmi3GetClock` and `fmi3GetIntervalDecimal` after each activation, as
//! the reference case does (fmpy's callbacks do nothing).
use fmukit::prelude::*;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum V {
    Time,
    InClock1,
    InClock2,
    InClock3,
    OutClock,
    InClock1Ticks,
    InClock2Ticks,
    InClock3Ticks,
    TotalInClockTicks,
    Result2,
    Input2,
    Output3,
}

const IN_CLOCK1: u32 = 1001;
const IN_CLOCK2: u32 = 1002;
const IN_CLOCK3: u32 = 1003;
const OUT_CLOCK: u32 = 1005;
const INPUT2: u32 = 2006;

const fn clock(
    interval_variability: IntervalVariability,
    interval: Option<f64>,
    priority: Option<u32>,
) -> ClockAttributes {
    ClockAttributes { interval_variability, interval, shift: None, priority, can_be_deactivated: false }
}

fn build(t: &mut Table<V>) {
    use Causality::{Input, Output};
    use IntervalVariability::{Constant, Countdown, Triggered};
    t.time(V::Time);
    t.at(IN_CLOCK1);
    t.clock("inClock1", Input, clock(Constant, Some(1.0), Some(0)), V::InClock1);
    t.clock("inClock2", Input, clock(Triggered, None, Some(1)), V::InClock2);
    t.clock("inClock3", Input, clock(Countdown, None, Some(2)), V::InClock3).with_clocks(&[IN_CLOCK1]);
    t.at(OUT_CLOCK);
    t.clock("outClock", Output, clock(Triggered, None, None), V::OutClock)
        .with_clocks(&[IN_CLOCK1, IN_CLOCK2, IN_CLOCK3]);
    t.at(2001);
    let outputs: [(&str, V, &[u32]); 7] = [
        ("inClock1Ticks", V::InClock1Ticks, &[IN_CLOCK1]),
        ("inClock2Ticks", V::InClock2Ticks, &[IN_CLOCK2]),
        ("inClock3Ticks", V::InClock3Ticks, &[]),
        ("totalInClockTicks", V::TotalInClockTicks, &[IN_CLOCK1, IN_CLOCK2, IN_CLOCK3]),
        ("result2", V::Result2, &[IN_CLOCK2]),
        ("input2", V::Input2, &[]),
        ("output3", V::Output3, &[IN_CLOCK3]),
    ];
    for (name, binding, clocks) in outputs {
        if binding == V::Input2 {
            t.typed_input(name, ValueType::Integer, Variability::Discrete, Start::Integer(0), binding);
            continue;
        }
        let output = t.typed_output(name, ValueType::Integer, Variability::Discrete, binding);
        if !clocks.is_empty() {
            output.with_clocks(clocks);
        }
    }
}

/// Upstream's `ModelStructure`: each output depends on the clocks that tick
/// it (`result2` on `input2` too); the one initial unknown is `inClock3Ticks`.
fn structure(_: &[Variable<V>], v: &Variable<V>) -> Structure {
    let output = match v.binding {
        V::OutClock | V::TotalInClockTicks => vec![IN_CLOCK1, IN_CLOCK2, IN_CLOCK3],
        V::InClock1Ticks => vec![IN_CLOCK1],
        V::InClock2Ticks => vec![IN_CLOCK2],
        V::InClock3Ticks | V::Output3 => vec![IN_CLOCK3],
        V::Result2 => vec![IN_CLOCK2, INPUT2],
        _ => return Structure::default(),
    };
    let initial = (v.binding == V::InClock3Ticks).then_some(Dependencies::All);
    Structure { output: Some(Dependencies::Only(output)), derivative: None, initial }
}

static INFO: ModelInfo<V> = ModelInfo::new("Clocks", "Clocks of every kind in Scheduled Execution", build)
    .with_structure(structure)
    .with_default_experiment(0.0, 10.0, 1.0);

#[derive(Clone, Debug, Default)]
pub struct Clocks {
    /// What `fmi3GetIntervalDecimal(inClock3)` reports next.
    countdown: Interval,
    out_clock: bool,
    in_clock1_ticks: i32,
    in_clock2_ticks: i32,
    in_clock3_ticks: i32,
    total_in_clock_ticks: i32,
    result2: i32,
    input2: i32,
    output3: i32,
}

impl Clocks {
    /// One more tick of any partition; `outClock` ticks on every fifth, unless
    /// it ticked (and was not read) the time before.
    fn count_tick(&mut self) {
        self.total_in_clock_ticks = self.total_in_clock_ticks.wrapping_add(1);
        self.out_clock = !self.out_clock && self.total_in_clock_ticks % 5 == 0;
    }
}

impl Model for Clocks {
    type Binding = V;
    const INFO: &'static ModelInfo<V> = &INFO;

    fn get(&mut self, v: &Variable<V>, _: usize) -> ModelResult<Value<'_>> {
        Ok(Value::Integer(match v.binding {
            V::InClock1Ticks => self.in_clock1_ticks,
            V::InClock2Ticks => self.in_clock2_ticks,
            V::InClock3Ticks => self.in_clock3_ticks,
            V::TotalInClockTicks => self.total_in_clock_ticks,
            V::Result2 => self.result2,
            V::Input2 => self.input2,
            V::Output3 => self.output3,
            _ => return Err(format!("{} is not read with fmi3Get*", v.name)),
        }))
    }

    fn set(&mut self, v: &Variable<V>, _: usize, value: Value<'_>) -> ModelResult {
        match (v.binding, value) {
            (V::Input2, Value::Integer(n)) => self.input2 = n,
            _ => return Err(format!("{} cannot be set to {value:?}", v.name)),
        }
        Ok(())
    }
}

impl ScheduledExecution for Clocks {
    fn partitions() -> &'static [V] {
        &[V::InClock1, V::InClock2, V::InClock3]
    }

    fn activate_model_partition(&mut self, clock: &Variable<V>, time: f64) -> ModelResult {
        match clock.binding {
            V::InClock1 => {
                self.in_clock1_ticks = self.in_clock1_ticks.wrapping_add(1);
                // The second the activation falls in, as upstream's `(int)time`.
                if time as i32 == 4 {
                    self.countdown = Interval::Changed(0.0);
                }
            }
            V::InClock2 => {
                self.in_clock2_ticks = self.in_clock2_ticks.wrapping_add(1);
                self.result2 = self.result2.wrapping_add(self.input2);
                self.input2 = 0;
            }
            V::InClock3 => {
                self.in_clock3_ticks = self.in_clock3_ticks.wrapping_add(1);
                self.output3 = 1000;
            }
            _ => return Err(format!("{} has no model partition", clock.name)),
        }
        self.count_tick();
        Ok(())
    }

    fn interval(&mut self, clock: &Variable<V>) -> ModelResult<Interval> {
        if clock.binding != V::InClock3 {
            return Err(format!("{} has no interval the model decides", clock.name));
        }
        let reported = self.countdown;
        if let Interval::Changed(interval) = reported {
            self.countdown = Interval::Unchanged(interval);
        }
        Ok(reported)
    }

    fn output_clock(&mut self, clock: &Variable<V>) -> ModelResult<bool> {
        if clock.binding != V::OutClock {
            return Err(format!("{} is no output clock", clock.name));
        }
        Ok(std::mem::take(&mut self.out_clock))
    }
}

fmukit::export_fmus!(fmu::<Clocks>().scheduled_execution().only_fmi3().build());
