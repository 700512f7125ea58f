//! The campaign's figures: a histogram of every key metric over the stable
//! runs, and each key metric against the three most influential derivatives.

use std::path::{Path, PathBuf};

use plotters::prelude::*;

use super::summary::{Summary, Table, KEY_METRICS};

const FAMILY: &str = "sans-serif";
const BLUE: RGBColor = RGBColor(0, 114, 178);
const VERMILLION: RGBColor = RGBColor(213, 94, 0);

fn err<E: std::fmt::Debug>(path: &Path) -> impl Fn(E) -> String + '_ {
    move |e| format!("plotting {}: {e:?}", path.display())
}

/// The finite values of `column` over the stable runs.
fn stable_values(column: &[f64], stable: &[f64]) -> Vec<f64> {
    column.iter().zip(stable).filter(|(v, &s)| s == 1.0 && v.is_finite()).map(|(v, _)| *v).collect()
}

/// What a histogram of `name` counts: the stable runs, or, for the settling
/// time, the stable runs that settled (the others have no settling time).
fn counted(name: &str, values: usize, stable_runs: usize) -> String {
    if name == "settling_time" {
        format!("{values} of {stable_runs} stable runs settled")
    } else {
        format!("{values} stable runs")
    }
}

fn span(values: &[f64]) -> (f64, f64) {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-9 * lo.abs().max(1.0));
    (lo - pad, hi + pad)
}

/// Writes `histograms.png` and `influence.png` into `dir`; returns their paths.
pub fn write(table: &Table, summary: &Summary, dir: &Path) -> Result<Vec<PathBuf>, String> {
    crate::main_job::plots::register_font()?;
    let histograms = dir.join("histograms.png");
    draw_histograms(table, &histograms)?;
    let scatter = dir.join("influence.png");
    draw_influence(table, summary, &scatter)?;
    Ok(vec![histograms, scatter])
}

fn draw_histograms(table: &Table, path: &Path) -> Result<(), String> {
    let e = err(path);
    let mut names: Vec<&str> = KEY_METRICS.to_vec();
    names.push("stable");
    let mut columns = table.columns(&names)?;
    let stable = columns.pop().flatten().unwrap_or_default();
    let stable_runs = stable.iter().filter(|&&s| s == 1.0).count();
    let root = BitMapBackend::new(path, (1400, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(&e)?;
    for ((area, name), column) in root.split_evenly((2, 2)).iter().zip(KEY_METRICS).zip(columns) {
        let values = stable_values(&column.unwrap_or_default(), &stable);
        let (lo, hi) = span(&values);
        const BINS: usize = 30;
        let width = (hi - lo) / BINS as f64;
        let mut counts = [0u32; BINS];
        for v in &values {
            counts[(((v - lo) / width) as usize).min(BINS - 1)] += 1;
        }
        let top = counts.iter().copied().max().unwrap_or(1).max(1);
        let mut chart = ChartBuilder::on(&area.margin(10, 10, 10, 10))
            .caption(format!("{name} ({})", counted(name, values.len(), stable_runs)), (FAMILY, 22))
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(lo..hi, 0u32..top + top / 10 + 1)
            .map_err(&e)?;
        chart.configure_mesh().x_desc(name).y_desc("runs").label_style((FAMILY, 15)).draw().map_err(&e)?;
        chart
            .draw_series(counts.iter().enumerate().map(|(k, &c)| {
                let x0 = lo + k as f64 * width;
                Rectangle::new([(x0, 0), (x0 + width, c)], BLUE.mix(0.7).filled())
            }))
            .map_err(&e)?;
    }
    root.present().map_err(&e)
}

fn draw_influence(table: &Table, summary: &Summary, path: &Path) -> Result<(), String> {
    let e = err(path);
    let top: Vec<&String> = summary.ranking.iter().take(3).map(|(n, _, _)| n).collect();
    let metrics = ["rms_error_u", "saturated_percent"];
    let root = BitMapBackend::new(path, (1500, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(&e)?;
    if top.is_empty() {
        root.draw_text("no scale was varied", &(FAMILY, 30).into_text_style(&root), (600, 440)).map_err(&e)?;
        return root.present().map_err(&e);
    }
    let mut names: Vec<&str> = metrics.to_vec();
    names.push("stable");
    names.extend(top.iter().map(|n| n.as_str()));
    let columns: Vec<Vec<f64>> = table.columns(&names)?.into_iter().map(Option::unwrap_or_default).collect();
    let stable = &columns[metrics.len()];
    let areas = root.split_evenly((metrics.len(), top.len()));
    for (m, metric) in metrics.iter().enumerate() {
        for (d, derivative) in top.iter().enumerate() {
            let area = &areas[m * top.len() + d];
            let x = &columns[metrics.len() + 1 + d];
            let y = &columns[m];
            let stable_points: Vec<(f64, f64)> = x
                .iter()
                .zip(y)
                .zip(stable)
                .filter(|((a, b), &s)| s == 1.0 && a.is_finite() && b.is_finite())
                .map(|((a, b), _)| (*a, *b))
                .collect();
            let unstable_x: Vec<f64> =
                x.iter().zip(stable).filter(|(a, &s)| s == 0.0 && a.is_finite()).map(|(a, _)| *a).collect();
            let (x0, x1) = span(x);
            let (y0, y1) = span(&stable_points.iter().map(|p| p.1).collect::<Vec<_>>());
            let mut chart = ChartBuilder::on(&area.margin(10, 10, 10, 10))
                .caption(format!("{metric} vs {derivative}"), (FAMILY, 20))
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(&e)?;
            chart
                .configure_mesh()
                .x_desc(derivative.as_str())
                .y_desc(*metric)
                .label_style((FAMILY, 14))
                .draw()
                .map_err(&e)?;
            chart.draw_series(stable_points.iter().map(|&p| Circle::new(p, 2, BLUE.mix(0.5).filled()))).map_err(&e)?;
            // Unstable runs have no metric: marked at the bottom, in the other colour.
            chart
                .draw_series(unstable_x.iter().map(|&a| Cross::new((a, y0), 4, VERMILLION.stroke_width(2))))
                .map_err(&e)?;
        }
    }
    root.present().map_err(&e)
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_settling_time_histogram_counts_the_runs_that_settled() {
        assert_eq!(super::counted("settling_time", 297, 1000), "297 of 1000 stable runs settled");
        assert_eq!(super::counted("rms_error_u", 1000, 1000), "1000 stable runs");
    }
}
