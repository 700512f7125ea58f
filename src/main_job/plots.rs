//! Paper-style figures of the scenario traces: one PNG per run, a title, and one
//! panel per quantity group (velocities, attitudes, rates, controls), angles in
//! degrees, axes labelled with units, a legend above each panel.
//!
//! The font is bundled (assets/LiberationSans-Regular.ttf, SIL OFL 1.1) and
//! registered with plotters' ab_glyph backend, so no system font is needed.

use std::path::Path;
use std::sync::Once;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontStyle;

use super::scenarios::Trace;

const FONT: &[u8] = include_bytes!("../../assets/LiberationSans-Regular.ttf");
const FAMILY: &str = "sans-serif";

/// Figure size in pixels: a 2×2 grid that stays legible when scaled to a page.
const WIDTH: u32 = 1400;
const HEIGHT: u32 = 1000;

/// Colour-blind-safe palette (Okabe-Ito), in series order.
const PALETTE: [RGBColor; 4] = [
    RGBColor(0, 114, 178),   // blue
    RGBColor(213, 94, 0),    // vermillion
    RGBColor(0, 158, 115),   // bluish green
    RGBColor(204, 121, 167), // reddish purple
];
const COMMAND: RGBColor = RGBColor(90, 90, 90);

pub(crate) fn register_font() -> Result<(), String> {
    static ONCE: Once = Once::new();
    let mut result = Ok(());
    ONCE.call_once(|| {
        result = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT)
            .map_err(|_| "the bundled font is not a valid TrueType font".to_string());
    });
    result
}

pub struct Series {
    pub label: String,
    pub color: RGBColor,
    /// Thin dashed line: a command or a limit, not a response.
    pub dashed: bool,
    pub points: Vec<(f64, f64)>,
    /// Listed in the panel's legend (the second line of a ± pair is not).
    pub in_legend: bool,
}

pub struct Panel {
    pub title: String,
    pub y_label: String,
    /// Smallest y span shown: rounding-level wiggles (1e-8°) must look flat,
    /// not like a response.
    pub min_span: f64,
    pub series: Vec<Series>,
}

pub struct Figure {
    pub title: String,
    pub panels: Vec<Panel>,
    /// Line width of the responses: 1 px for noisy runs, where wider lines
    /// merge the samples into a band and hide the mean.
    pub line_width: u32,
}

/// Which outputs go in which panel, with the factor to display units.
struct Group {
    title: &'static str,
    y_label: &'static str,
    factor: f64,
    min_span: f64,
    outputs: &'static [(&'static str, &'static str)],
    /// (output, the input that commands it)
    commands: &'static [(&'static str, &'static str)],
}

const GROUPS: [Group; 4] = [
    Group {
        title: "Translational velocities",
        y_label: "velocity [ft/s]",
        factor: 1.0,
        min_span: 2.0,
        outputs: &[("u", "u (forward)"), ("v", "v (lateral)"), ("w", "w (down)")],
        commands: &[("u", "u_ref"), ("v", "v_ref"), ("w", "w_ref")],
    },
    Group {
        title: "Attitude",
        y_label: "angle [deg]",
        factor: 180.0 / std::f64::consts::PI,
        min_span: 1.0,
        outputs: &[("phi", "φ (roll)"), ("theta", "θ (pitch)")],
        commands: &[("phi", "phi_ref"), ("theta", "theta_ref")],
    },
    Group {
        title: "Angular rates",
        y_label: "rate [deg/s]",
        factor: 180.0 / std::f64::consts::PI,
        min_span: 2.0,
        outputs: &[("p", "p (roll)"), ("q", "q (pitch)"), ("r", "r (yaw)")],
        commands: &[("r", "r_ref")],
    },
    Group {
        title: "Applied controls",
        y_label: "deflection [deg]",
        factor: 180.0 / std::f64::consts::PI,
        min_span: 2.0,
        outputs: &[
            ("delta_lat", "lateral cyclic"),
            ("delta_lon", "longitudinal cyclic"),
            ("delta_ped", "pedal"),
            ("delta_col", "collective"),
        ],
        commands: &[],
    },
];

/// The standard four-panel figure of one run. Commands (the scenario's nonzero
/// constant `*_ref` inputs) are drawn dashed next to the quantity they command.
pub fn scenario_figure(trace: &Trace) -> Result<Figure, String> {
    let feedforward = trace.scenario.law() == "feedforward";
    let mut panels = Vec::new();
    for g in &GROUPS {
        let mut series = Vec::new();
        for (k, (name, label)) in g.outputs.iter().enumerate() {
            let values = trace.column(name)?;
            series.push(Series {
                label: (*label).to_string(),
                color: PALETTE[k % PALETTE.len()],
                dashed: false,
                points: trace.time.iter().zip(values).map(|(t, v)| (*t, v * g.factor)).collect(),
                in_legend: true,
            });
        }
        for (output, input) in g.commands {
            let value = trace.scenario.command(input);
            if value == 0.0 {
                continue;
            }
            // The feedforward law tracks u, v, w, r only; say so where the
            // attitude command is drawn, or the gap would look like a failure.
            let label = if feedforward && (*input == "phi_ref" || *input == "theta_ref") {
                format!("{input} (not tracked)")
            } else {
                format!("{input} (command)")
            };
            let color = g.outputs.iter().position(|(n, _)| n == output).map_or(COMMAND, |k| PALETTE[k]);
            let t_end = *trace.time.last().unwrap_or(&0.0);
            series.push(Series {
                label,
                color,
                dashed: true,
                points: vec![(0.0, value * g.factor), (t_end, value * g.factor)],
                in_legend: true,
            });
        }
        if g.title == "Applied controls" {
            series.extend(limit_series(trace, g.factor));
        }
        panels.push(Panel { title: g.title.to_string(), y_label: g.y_label.to_string(), min_span: g.min_span, series });
    }
    if let Some(panel) = gust_panel(trace) {
        panels.push(panel);
    }
    Ok(Figure {
        title: trace.scenario.title.clone(),
        panels,
        line_width: if trace.scenario.has_noise() { 1 } else { 2 },
    })
}

/// `±delta_max[j]` as read from the FMU, dashed, one legend entry per distinct
/// limit (channels with equal travel share one pair of lines, in grey).
fn limit_series(trace: &Trace, factor: f64) -> Vec<Series> {
    let Some(limits) = trace.digital.as_ref().filter(|d| d.limits_on).map(|d| d.delta_max) else {
        return Vec::new();
    };
    let names = ["lat", "lon", "ped", "col"];
    let t_end = *trace.time.last().unwrap_or(&0.0);
    let mut out = Vec::new();
    let mut done = [false; 4];
    for j in 0..4 {
        if done[j] {
            continue;
        }
        let sharing: Vec<usize> = (j..4).filter(|&k| limits[k] == limits[j]).collect();
        let channels: Vec<&str> = sharing.iter().map(|&k| names[k]).collect();
        for &k in &sharing {
            done[k] = true;
        }
        let color = if sharing.len() == 1 { PALETTE[j] } else { COMMAND };
        let value = limits[j] * factor;
        for (sign, in_legend) in [(1.0, true), (-1.0, false)] {
            out.push(Series {
                label: format!("±{value:.2}° limit ({})", channels.join(", ")),
                color,
                dashed: true,
                points: vec![(0.0, sign * value), (t_end, sign * value)],
                in_legend,
            });
        }
    }
    out
}

/// A fifth panel with the gust inputs (`u_gust`, `v_gust`, `w_gust`) the run sets, if any.
fn gust_panel(trace: &Trace) -> Option<Panel> {
    let mut series = Vec::new();
    for (k, name) in ["u_gust", "v_gust", "w_gust"].iter().enumerate() {
        if let Some(i) = trace.scenario.inputs.iter().position(|(n, _)| n == name) {
            let values = &trace.input_columns[i];
            series.push(Series {
                label: format!("{name} ({})", ["along x", "along y", "along z, down"][k]),
                color: PALETTE[k],
                dashed: false,
                points: trace.time.iter().zip(values).map(|(t, v)| (*t, *v)).collect(),
                in_legend: true,
            });
        }
    }
    (!series.is_empty()).then(|| Panel {
        title: "Gusts (air velocity, body axes; held over each step)".into(),
        y_label: "velocity [ft/s]".into(),
        min_span: 2.0,
        series,
    })
}

/// What the y axis of a panel shows.
struct YAxis {
    lo: f64,
    hi: f64,
    /// Largest |y| left off scale, and when: the printed LQR answers a step
    /// command with control spikes ~1e4 times the later motion, which would
    /// flatten everything else to a line.
    clipped: Option<(f64, f64)>,
}

/// Range of every finite point, with a margin; never empty.
fn span_of<'a>(points: impl Iterator<Item = &'a (f64, f64)>) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &(_, y) in points {
        if y.is_finite() {
            lo = lo.min(y);
            hi = hi.max(y);
        }
    }
    lo.is_finite().then_some((lo, hi))
}

fn y_axis(panel: &Panel, t_end: f64) -> YAxis {
    let all = || panel.series.iter().flat_map(|s| &s.points);
    let Some((mut lo, mut hi)) = span_of(all()) else {
        return YAxis { lo: -1.0, hi: 1.0, clipped: None };
    };
    // Off scale only a spike in the first 1 % of the run that is more than 20
    // times the range of what follows; transients that matter (a w excursion,
    // a divergence) stay on scale.
    let mut clipped = None;
    let t_late = 0.01 * t_end;
    let peak = all().filter(|p| p.1.is_finite()).fold(
        (0.0, 0.0),
        |m: (f64, f64), p| {
            if p.1.abs() > m.0.abs() {
                (p.1, p.0)
            } else {
                m
            }
        },
    );
    if let Some((late_lo, late_hi)) = span_of(all().filter(|p| p.0 >= t_late)) {
        let late_span = (late_hi - late_lo).max(panel.min_span);
        if peak.1 < t_late && hi - lo > 20.0 * late_span {
            clipped = Some(peak);
            let mid = 0.5 * (late_lo + late_hi);
            (lo, hi) = (mid - 0.55 * late_span, mid + 0.55 * late_span);
        }
    }
    if hi - lo < panel.min_span {
        let mid = 0.5 * (lo + hi);
        (lo, hi) = (mid - 0.5 * panel.min_span, mid + 0.5 * panel.min_span);
    }
    let margin = 0.06 * (hi - lo);
    YAxis { lo: lo - margin, hi: hi + margin, clipped }
}

fn x_range(figure: &Figure) -> (f64, f64) {
    let t_end =
        figure.panels.iter().flat_map(|p| &p.series).flat_map(|s| s.points.last()).map(|p| p.0).fold(0.0, f64::max);
    (0.0, if t_end > 0.0 { t_end } else { 1.0 })
}

fn err<E: std::fmt::Debug>(path: &Path) -> impl Fn(E) -> String + '_ {
    move |e| format!("plotting {}: {e:?}", path.display())
}

/// Renders `figure` as a PNG at `path`.
pub fn render(figure: &Figure, path: &Path) -> Result<(), String> {
    register_font()?;
    let e = err(path);
    let cols = if figure.panels.len() > 1 { 2 } else { 1 };
    let rows = figure.panels.len().div_ceil(cols);
    // Two rows fill HEIGHT; a third row (the gust panel) adds its share.
    let height = HEIGHT * rows.max(2) as u32 / 2;
    let root = BitMapBackend::new(path, (WIDTH, height)).into_drawing_area();
    root.fill(&WHITE).map_err(&e)?;
    let (title_area, body) = root.split_vertically(56);
    title_area
        .draw_text(
            &figure.title,
            &TextStyle::from((FAMILY, 30).into_font()).pos(Pos::new(HPos::Center, VPos::Center)),
            (WIDTH as i32 / 2, 30),
        )
        .map_err(&e)?;

    let (x0, x1) = x_range(figure);
    let areas: Vec<_> = body.split_evenly((rows, cols)).iter().map(|a| a.margin(4, 8, 8, 14)).collect();
    // A strip above each plot holds the panel title and the legend, so the
    // legend can never hide a curve; all strips get the height of the tallest
    // legend so that the plots of a figure line up.
    let mut legend_bottom = LEGEND_ROW;
    for (area, panel) in areas.iter().zip(&figure.panels) {
        for (_, y) in legend_layout(area, panel).map_err(&e)? {
            legend_bottom = legend_bottom.max(y);
        }
    }
    let head_height = (legend_bottom + 16) as u32;
    for (area, panel) in areas.iter().zip(&figure.panels) {
        let (head, plot_area) = area.split_vertically(head_height);
        head.draw_text(
            &panel.title,
            &TextStyle::from((FAMILY, 23).into_font()).pos(Pos::new(HPos::Left, VPos::Top)),
            (LEFT, 2),
        )
        .map_err(&e)?;
        draw_legend(&head, panel).map_err(&e)?;

        let axis = y_axis(panel, x1);
        let (y0, y1) = (axis.lo, axis.hi);
        if let Some((peak, t)) = axis.clipped {
            // On the title line, right-aligned: never over a curve.
            let note = format!("off scale: peak {} at t = {t:.2} s", tick_label(peak, peak.abs()));
            let style = TextStyle::from((FAMILY, 17).into_font())
                .color(&RGBColor(110, 110, 110))
                .pos(Pos::new(HPos::Right, VPos::Top));
            head.draw_text(&note, &style, (head.dim_in_pixel().0 as i32 - 12, 6)).map_err(&e)?;
        }
        let mut chart = ChartBuilder::on(&plot_area)
            .margin_right(12)
            .x_label_area_size(48)
            .y_label_area_size(72)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(&e)?;
        chart
            .configure_mesh()
            .x_desc("time [s]")
            .y_desc(panel.y_label.as_str())
            .label_style((FAMILY, 17))
            .axis_desc_style((FAMILY, 19))
            .x_labels(8)
            .y_labels(7)
            .x_label_formatter(&|v| tick_label(*v, x1 - x0))
            .y_label_formatter(&|v| tick_label(*v, y1 - y0))
            .light_line_style(WHITE)
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()
            .map_err(&e)?;
        for s in &panel.series {
            // Clamp to the axis: plotters does not clip lines to the plotting
            // area, so an off-scale spike would cross the neighbouring panels.
            // Clamped, it runs along the frame, like a trace on an oscilloscope.
            let finite: Vec<(f64, f64)> =
                s.points.iter().filter(|p| p.1.is_finite()).map(|&(t, y)| (t, y.clamp(y0, y1))).collect();
            if s.dashed {
                chart.draw_series(DashedLineSeries::new(finite, 10, 6, s.color.stroke_width(2))).map_err(&e)?;
            } else if figure.line_width > 1 {
                // Wide polylines get mitred joins, and the acute zig-zags of the
                // stiff loop's first steps turn them into spikes across the
                // figure. Separate segments have no joins.
                let style = s.color.stroke_width(figure.line_width);
                chart.draw_series(finite.windows(2).map(|w| PathElement::new(vec![w[0], w[1]], style))).map_err(&e)?;
            } else {
                chart.draw_series(LineSeries::new(finite, s.color.stroke_width(1))).map_err(&e)?;
            }
        }
    }
    root.present().map_err(&e)?;
    Ok(())
}

/// Legend entries in one or two lines under the panel title, left to right.
fn draw_legend<DB: DrawingBackend>(
    head: &DrawingArea<DB, plotters::coord::Shift>,
    panel: &Panel,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let style = legend_style();
    for (s, (x, y)) in panel.series.iter().filter(|s| s.in_legend).zip(legend_layout(head, panel)?) {
        let stroke = s.color.stroke_width(3);
        if s.dashed {
            head.draw(&PathElement::new(vec![(x, y), (x + 10, y)], stroke))?;
            head.draw(&PathElement::new(vec![(x + 18, y), (x + 28, y)], stroke))?;
        } else {
            head.draw(&PathElement::new(vec![(x, y), (x + 28, y)], stroke))?;
        }
        head.draw_text(&s.label, &style, (x + 34, y))?;
    }
    Ok(())
}

fn legend_style() -> TextStyle<'static> {
    TextStyle::from((FAMILY, 17).into_font()).pos(Pos::new(HPos::Left, VPos::Center))
}

/// Where each legend entry starts: left to right from under the panel title,
/// wrapping to a second row when the panel is too narrow.
fn legend_layout<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    panel: &Panel,
) -> Result<Vec<(i32, i32)>, DrawingAreaErrorKind<DB::ErrorType>> {
    let width = area.dim_in_pixel().0 as i32;
    let (mut x, mut y) = (LEFT, LEGEND_ROW);
    let mut out = Vec::new();
    for s in panel.series.iter().filter(|s| s.in_legend) {
        let entry_w = 34 + area.estimate_text_size(&s.label, &legend_style())?.0 as i32 + 22;
        if x + entry_w > width && x > LEFT {
            (x, y) = (LEFT, y + LEGEND_ROW_HEIGHT);
        }
        out.push((x, y));
        x += entry_w;
    }
    Ok(out)
}

/// Left edge of panel titles and legends: the plot's y-label area.
const LEFT: i32 = 72;
/// Centre of the first legend row in the head strip, and the row pitch.
const LEGEND_ROW: i32 = 40;
const LEGEND_ROW_HEIGHT: i32 = 24;

/// Tick labels with as many decimals as the axis span needs, and an exponent
/// for the large values of a diverging open-loop response.
fn tick_label(v: f64, span: f64) -> String {
    let magnitude = v.abs().max(span);
    // Ticks computed as sums can land at ±1e-17 instead of 0: print "0", not "-0.0".
    if v.abs() <= 1e-9 * span {
        "0".into()
    } else if magnitude >= 1e5 {
        format!("{v:.1e}")
    } else if span >= 5.0 {
        format!("{v:.0}")
    } else if span >= 0.5 {
        format!("{v:.1}")
    } else if span >= 0.05 {
        format!("{v:.2}")
    } else {
        format!("{v:.1e}")
    }
}
