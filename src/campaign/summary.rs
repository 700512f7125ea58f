//! The campaign's summary, computed from the table itself (so a local and a
//! distributed campaign, which share the table byte for byte, share the
//! summary too): probabilities with 95 % Wilson intervals, percentiles of
//! every metric, and which derivatives matter most (Spearman rank correlation
//! of each sampled scale with each metric, over the stable runs; for
//! stability itself, the point-biserial correlation with the 0/1 outcome).

use super::table::fields;

/// The table read back: column names and one column of numbers each (NaN for
/// an empty or non-numeric field), plus the error messages.
pub struct Table {
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
    pub errors: Vec<(u64, String)>,
}

impl Table {
    pub fn parse(csv: &str) -> Table {
        let mut lines = csv.lines();
        let names: Vec<String> = lines.next().map(fields).unwrap_or_default();
        let mut columns = vec![Vec::new(); names.len()];
        let mut errors = Vec::new();
        for line in lines {
            let f = fields(line);
            if f.get(1).map(String::as_str) == Some("error") {
                errors.push((f[0].parse().unwrap_or(0), f.get(2).cloned().unwrap_or_default()));
            }
            for (c, column) in columns.iter_mut().enumerate() {
                column.push(f.get(c).and_then(|x| x.parse().ok()).unwrap_or(f64::NAN));
            }
        }
        Table { names, columns, errors }
    }

    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names.iter().position(|n| n == name).map(|k| self.columns[k].as_slice())
    }

    /// The names of the sampled scale columns.
    pub fn scale_names(&self) -> Vec<String> {
        self.names.iter().filter(|n| n.starts_with("scale_")).cloned().collect()
    }

    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }
}

/// The 95 % Wilson score interval of `k` successes in `n` trials.
pub fn wilson(k: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (f64::NAN, f64::NAN);
    }
    let z = 1.959963984540054;
    let (n, p) = (n as f64, k as f64 / n as f64);
    let centre = (p + z * z / (2.0 * n)) / (1.0 + z * z / n);
    let half = z / (1.0 + z * z / n) * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// The `q`-quantile (0..=1) of the finite values, linear between order
/// statistics (numpy's default); NaN if there are none.
pub fn quantile(values: &[f64], q: f64) -> f64 {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let position = q * (v.len() - 1) as f64;
    let (lo, hi) = (position.floor() as usize, position.ceil() as usize);
    v[lo] + (v[hi] - v[lo]) * (position - lo as f64)
}

/// Average ranks (ties share the mean rank).
fn ranks(values: &[f64]) -> Vec<f64> {
    let mut order: Vec<usize> = (0..values.len()).collect();
    order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
    let mut r = vec![0.0; values.len()];
    let mut i = 0;
    while i < order.len() {
        let mut j = i;
        while j + 1 < order.len() && values[order[j + 1]] == values[order[i]] {
            j += 1;
        }
        let mean = (i + j) as f64 / 2.0 + 1.0;
        for &k in &order[i..=j] {
            r[k] = mean;
        }
        i = j + 1;
    }
    r
}

/// Pearson correlation of the pairs where both are finite; NaN if undefined.
pub fn pearson(x: &[f64], y: &[f64]) -> f64 {
    let pairs: Vec<(f64, f64)> =
        x.iter().zip(y).filter(|(a, b)| a.is_finite() && b.is_finite()).map(|(a, b)| (*a, *b)).collect();
    let n = pairs.len() as f64;
    if pairs.len() < 3 {
        return f64::NAN;
    }
    let (mx, my) = (pairs.iter().map(|p| p.0).sum::<f64>() / n, pairs.iter().map(|p| p.1).sum::<f64>() / n);
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in &pairs {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx) * (a - mx);
        syy += (b - my) * (b - my);
    }
    if sxx == 0.0 || syy == 0.0 {
        return f64::NAN;
    }
    sxy / (sxx * syy).sqrt()
}

/// Spearman rank correlation over the pairs where both are finite.
pub fn spearman(x: &[f64], y: &[f64]) -> f64 {
    let (a, b): (Vec<f64>, Vec<f64>) = finite_pairs(x, y).into_iter().unzip();
    pearson(&ranks(&a), &ranks(&b))
}

fn finite_pairs(x: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    x.iter().zip(y).filter(|(a, b)| a.is_finite() && b.is_finite()).map(|(a, b)| (*a, *b)).collect()
}

/// How many standard errors a correlation `r` over `n` pairs is from 0 when
/// there is no relation (`r √(n − 1)`, the large-sample null distribution of
/// Spearman's ρ and of Pearson's r).
fn z_score(r: f64, n: usize) -> f64 {
    r.abs() * (n.saturating_sub(1) as f64).sqrt()
}

/// A correlation this many standard errors from 0 is counted as an influence.
pub const SIGNIFICANT_Z: f64 = 3.0;

/// The metrics the influence ranking and the plots use.
pub const KEY_METRICS: [&str; 4] = ["rms_error_u", "saturated_percent", "max_abs_delta_lon", "settling_time"];

/// `(scale name, |correlation| with each key metric and with stability, the
/// largest z-score of those)`, most influential first. Ranked by z-score, not
/// by |ρ|: a metric that only some runs have (the settling time) has wider
/// chance correlations.
pub fn influence(table: &Table) -> Vec<(String, Vec<f64>, f64)> {
    let mut out: Vec<(String, Vec<f64>, f64)> = table
        .scale_names()
        .into_iter()
        .map(|name| {
            let x = table.column(&name).expect("listed");
            let mut values = Vec::new();
            let mut largest: f64 = 0.0;
            for (metric, rank) in KEY_METRICS.iter().map(|m| (*m, true)).chain([("stable", false)]) {
                let Some(y) = table.column(metric) else {
                    values.push(f64::NAN);
                    continue;
                };
                let r = if rank { spearman(x, y) } else { pearson(x, y) };
                let z = z_score(r, finite_pairs(x, y).len());
                if z.is_finite() {
                    largest = largest.max(z);
                }
                values.push(r.abs());
            }
            (name, values, largest)
        })
        .collect();
    out.sort_by(|a, b| b.2.total_cmp(&a.2).then_with(|| a.0.cmp(&b.0)));
    out
}

fn cell(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.4}")
    } else {
        "–".to_string()
    }
}

/// The summary as Markdown.
pub fn markdown(table: &Table, title: &str) -> String {
    let n = table.rows();
    let errors = table.errors.len();
    let stable = table.column("stable").unwrap_or(&[]);
    let ok = stable.iter().filter(|s| s.is_finite()).count();
    let unstable = stable.iter().filter(|&&s| s == 0.0).count();
    let saturated = table.column("saturated_percent").map_or(0, |c| c.iter().filter(|&&s| s > 0.0).count());
    let stable_runs = ok - unstable;
    let mut md = format!("# {title}\n\n{n} runs: {ok} completed, {errors} failed (their rows carry the error).\n\n");
    md.push_str("| event | runs | probability | 95 % interval (Wilson) |\n|---|---|---|---|\n");
    for (what, k, of) in [
        ("loses stability (a state beyond the bound)", unstable, ok),
        ("saturates after the transient (stable runs)", saturated, stable_runs),
    ] {
        let (lo, hi) = wilson(k, of);
        md.push_str(&format!(
            "| {what} | {k} / {of} | {} | [{}, {}] |\n",
            cell(k as f64 / of.max(1) as f64),
            cell(lo),
            cell(hi)
        ));
    }
    md.push_str("\nPercentiles over the stable runs:\n\n| metric | 5 % | 50 % | 95 % | max |\n|---|---|---|---|---|\n");
    for (name, column) in table.names.iter().zip(&table.columns) {
        let is_metric = name.starts_with("rms_error_")
            || name.starts_with("max_abs_delta_")
            || name == "saturated_percent"
            || name == "settling_time";
        if !is_metric {
            continue;
        }
        let values: Vec<f64> = column.iter().zip(stable).filter(|(_, &s)| s == 1.0).map(|(v, _)| *v).collect();
        md.push_str(&format!(
            "| {name} | {} | {} | {} | {} |\n",
            cell(quantile(&values, 0.05)),
            cell(quantile(&values, 0.5)),
            cell(quantile(&values, 0.95)),
            cell(quantile(&values, 1.0))
        ));
    }
    let ranking = influence(table);
    if !ranking.is_empty() {
        md.push_str(&format!(
            "\nMost influential derivatives: |Spearman ρ| of the scale with each metric over the runs that have \
             it (stability: |point-biserial r|), ranked by the largest z = |ρ| √(n − 1); with no relation z \
             exceeds {SIGNIFICANT_Z} by chance in about 1 of 370 cases. Top 10:\n\n| scale | largest z |"
        ));
        for m in KEY_METRICS {
            md.push_str(&format!(" {m} |"));
        }
        md.push_str(" stable |\n|---|---|");
        md.push_str(&"---|".repeat(KEY_METRICS.len() + 1));
        md.push('\n');
        for (name, values, z) in ranking.iter().take(10) {
            md.push_str(&format!("| {name} | {z:.1} |"));
            for v in values {
                md.push_str(&format!(" {} |", cell(*v)));
            }
            md.push('\n');
        }
    }
    if errors > 0 {
        md.push_str("\nFailed runs (first 5):\n\n");
        for (run, e) in table.errors.iter().take(5) {
            md.push_str(&format!("- run {run}: {e}\n"));
        }
    }
    md
}

/// The main job's section of `REPORT.md`: what was run, the headline in one
/// paragraph (computed from the table), the summary and the figures.
pub fn report_section(table: &Table, seconds: f64, jobs: usize) -> String {
    let stable = table.column("stable").unwrap_or(&[]);
    let ok = stable.iter().filter(|s| s.is_finite()).count();
    let unstable = stable.iter().filter(|&&s| s == 0.0).count();
    let saturated = table.column("saturated_percent").map_or(0, |c| c.iter().filter(|&&s| s > 0.0).count());
    let (lo, hi) = wilson(unstable, ok);
    let (slo, shi) = wilson(saturated, ok - unstable);
    let top: Vec<String> = influence(table)
        .iter()
        .filter(|(_, _, z)| *z > SIGNIFICANT_Z)
        .take(5)
        .map(|(name, values, z)| {
            let largest = values.iter().copied().filter(|v| v.is_finite()).fold(0.0, f64::max);
            format!("`{}` (|ρ| up to {largest:.2}, z = {z:.1})", name.trim_start_matches("scale_"))
        })
        .collect();
    let body = markdown(table, "");
    let body = body.split_once('\n').map_or("", |(_, rest)| rest);
    format!(
        "\n## Uncertainty campaign (issue 18)\n\n\
         `campaigns/bryson_20pct.toml`: {} runs; every Table 3 derivative of the flown plant multiplied by its own \
         U(0.8, 1.2) factor (`scale_<name>`), the controller designed on the nominal model (Bryson weights, digital \
         at 100 Hz, one sample of delay, actuator limits, sensor noise); forward flight, u_ref = 10 ft/s, Dryden \
         turbulence (W20 = 30 ft/s), 20 s at h = 0.01 s. Each run went through the packaged FMUs' C API; {seconds:.2} s \
         on {jobs} threads. Table: [`campaign/runs.csv`](campaign/runs.csv).\n\n\
         **Result.** The design lost stability in {unstable} of {ok} runs (95 % interval [{:.3}, {:.3}]) and \
         saturated an actuator after the transient in {saturated} of the {} stable runs ([{:.3}, {:.3}]). \
         The derivatives that matter most (z > {SIGNIFICANT_Z}, the five most significant first; with many \
         scales, z > {SIGNIFICANT_Z} also happens about once in 370 tests by chance): {}.\n{body}\n\
         ![Histograms of the key metrics](campaign/histograms.png)\n\n\
         ![Key metrics against the most influential derivatives](campaign/influence.png)\n",
        table.rows(),
        lo,
        hi,
        ok - unstable,
        slo,
        shi,
        if top.is_empty() { format!("none with z > {SIGNIFICANT_Z}") } else { top.join(", ") },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_matches_the_textbook_values() {
        // 0 of 10: [0, 0.2775]; 5 of 10: [0.2366, 0.7634] (Wilson 1927, z = 1.96).
        let (lo, hi) = wilson(0, 10);
        assert_eq!(lo, 0.0);
        assert!((hi - 0.2775).abs() < 5e-4, "{hi}");
        let (lo, hi) = wilson(5, 10);
        assert!((lo - 0.2366).abs() < 5e-4 && (hi - 0.7634).abs() < 5e-4, "{lo} {hi}");
    }

    #[test]
    fn quantiles_and_rank_correlation_of_small_samples() {
        assert_eq!(quantile(&[3.0, 1.0, 2.0, f64::NAN, 4.0], 0.5), 2.5);
        assert_eq!(quantile(&[1.0, 2.0, 3.0, 4.0, 5.0], 0.25), 2.0);
        // A monotone but nonlinear relation has ρ = 1; a reversed one −1.
        let x = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert!((spearman(&x, &[1.0, 8.0, 27.0, 64.0, 125.0]) - 1.0).abs() < 1e-15);
        assert!((spearman(&x, &[5.0, 4.0, 3.0, 2.0, 1.0]) + 1.0).abs() < 1e-15);
    }
}
