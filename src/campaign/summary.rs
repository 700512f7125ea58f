//! The campaign's summary, computed from the table itself (so a local and a
//! distributed campaign, which share the table byte for byte, share the
//! summary too): probabilities with 95 % Wilson intervals, percentiles of
//! every metric, and which derivatives matter most (Spearman rank correlation
//! of each sampled scale with each metric, over the stable runs; for
//! stability itself, the point-biserial correlation with the 0/1 outcome).

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};

use super::table::fields;

/// The table read back, a few columns at a time (issue 25): a table of 10⁶
/// runs is about a gigabyte of text, so it is read again for each batch of
/// columns instead of being held; the numbers are the ones the old in-memory
/// parse gave (NaN for an empty or non-numeric field).
pub struct Table {
    source: Source,
    pub names: Vec<String>,
    rows: usize,
    /// The first failed runs (index, message); `failed` counts them all.
    pub errors: Vec<(u64, String)>,
    pub failed: usize,
}

enum Source {
    File(PathBuf),
    #[cfg(test)]
    Text(String),
}

/// Failed runs whose message is kept for the summary.
const ERRORS_KEPT: usize = 5;
/// Memory for the columns of one pass over the table.
const COLUMN_BUDGET_BYTES: usize = 64 << 20;

/// Calls `f(k, field)` for every field of a CSV line; the fields are slices
/// of the line unless it holds a quote (only an error message does).
fn each_field(line: &str, mut f: impl FnMut(usize, &str)) {
    if line.contains('"') {
        for (k, field) in fields(line).iter().enumerate() {
            f(k, field);
        }
    } else {
        for (k, field) in line.split(',').enumerate() {
            f(k, field);
        }
    }
}

impl Table {
    /// Reads `runs.csv`'s header, counts its rows and keeps the first errors.
    pub fn open(path: &Path) -> Result<Table, String> {
        Table::read(Source::File(path.to_path_buf()))
    }

    /// The table of a CSV text.
    #[cfg(test)]
    pub fn parse(csv: &str) -> Table {
        Table::read(Source::Text(csv.to_string())).expect("a text has no I/O errors")
    }

    fn read(source: Source) -> Result<Table, String> {
        let mut table = Table { source, names: Vec::new(), rows: 0, errors: Vec::new(), failed: 0 };
        let (mut names, mut rows, mut errors, mut failed) = (None, 0, Vec::new(), 0);
        table.each_line(|line, is_header| {
            if is_header {
                names = Some(fields(line));
                return;
            }
            rows += 1;
            if line.split(',').nth(1) == Some("error") {
                failed += 1;
                if errors.len() < ERRORS_KEPT {
                    let f = fields(line);
                    errors.push((f[0].parse().unwrap_or(0), f.get(2).cloned().unwrap_or_default()));
                }
            }
        })?;
        (table.names, table.rows, table.errors, table.failed) = (names.unwrap_or_default(), rows, errors, failed);
        Ok(table)
    }

    /// Calls `f(line, is_header)` for every line, as `str::lines` splits them.
    fn each_line(&self, mut f: impl FnMut(&str, bool)) -> Result<(), String> {
        match &self.source {
            #[cfg(test)]
            Source::Text(text) => {
                for (k, line) in text.lines().enumerate() {
                    f(line, k == 0);
                }
            }
            Source::File(path) => {
                let io = |e: std::io::Error| format!("{}: {e}", path.display());
                let mut reader = BufReader::with_capacity(1 << 20, std::fs::File::open(path).map_err(io)?);
                let mut line = String::new();
                let mut first = true;
                loop {
                    line.clear();
                    if reader.read_line(&mut line).map_err(io)? == 0 {
                        break;
                    }
                    let text = line.strip_suffix('\n').unwrap_or(&line);
                    f(text.strip_suffix('\r').unwrap_or(text), first);
                    first = false;
                }
            }
        }
        Ok(())
    }

    /// The columns `names` (None for a name the table lacks), in one pass.
    pub fn columns(&self, names: &[&str]) -> Result<Vec<Option<Vec<f64>>>, String> {
        let wanted: Vec<Option<usize>> = names.iter().map(|n| self.names.iter().position(|h| h == n)).collect();
        let mut columns: Vec<Option<Vec<f64>>> =
            wanted.iter().map(|w| w.map(|_| Vec::with_capacity(self.rows))).collect();
        let mut slot = vec![None; self.names.len()];
        for (j, w) in wanted.iter().enumerate() {
            if let Some(k) = w {
                slot[*k] = Some(j);
            }
        }
        let mut row = vec![f64::NAN; names.len()];
        self.each_line(|line, is_header| {
            if is_header {
                return;
            }
            row.fill(f64::NAN);
            each_field(line, |k, field| {
                if let Some(Some(j)) = slot.get(k) {
                    row[*j] = field.parse().unwrap_or(f64::NAN);
                }
            });
            for (column, value) in columns.iter_mut().zip(&row) {
                if let Some(column) = column {
                    column.push(*value);
                }
            }
        })?;
        Ok(columns)
    }

    /// How many columns fit in [`COLUMN_BUDGET_BYTES`] at once.
    fn columns_per_pass(&self) -> usize {
        (COLUMN_BUDGET_BYTES / (8 * self.rows.max(1))).max(1)
    }

    /// The names of the sampled scale columns.
    pub fn scale_names(&self) -> Vec<String> {
        self.names.iter().filter(|n| n.starts_with("scale_")).cloned().collect()
    }

    pub fn rows(&self) -> usize {
        self.rows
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

/// What the summary, the report and the figures say, computed from the
/// table once.
pub struct Summary {
    pub runs: usize,
    /// Runs that completed (stable or not), that lost stability, and stable
    /// runs that saturated after the transient.
    pub completed: usize,
    pub unstable: usize,
    pub saturated: usize,
    pub failed: usize,
    pub errors: Vec<(u64, String)>,
    /// `(metric, [5 %, 50 %, 95 %, max])` over the stable runs, in column order.
    pub percentiles: Vec<(String, [f64; 4])>,
    /// [`influence`]'s ranking.
    pub ranking: Vec<(String, Vec<f64>, f64)>,
}

fn is_metric(name: &str) -> bool {
    name.starts_with("rms_error_")
        || name.starts_with("max_abs_delta_")
        || name == "saturated_percent"
        || name == "settling_time"
}

impl Summary {
    pub fn of(table: &Table) -> Result<Summary, String> {
        let mut columns = table.columns(&["stable", "saturated_percent"])?.into_iter();
        let stable = columns.next().flatten().unwrap_or_default();
        let saturated = columns.next().flatten().map_or(0, |c| c.iter().filter(|&&s| s > 0.0).count());
        let completed = stable.iter().filter(|s| s.is_finite()).count();
        let unstable = stable.iter().filter(|&&s| s == 0.0).count();
        let metrics: Vec<&str> = table.names.iter().map(String::as_str).filter(|n| is_metric(n)).collect();
        let mut percentiles = Vec::new();
        for batch in metrics.chunks(table.columns_per_pass()) {
            for (name, column) in batch.iter().zip(table.columns(batch)?) {
                let column = column.expect("a name of the table");
                let values: Vec<f64> = column.iter().zip(&stable).filter(|(_, &s)| s == 1.0).map(|(v, _)| *v).collect();
                percentiles.push((
                    name.to_string(),
                    [quantile(&values, 0.05), quantile(&values, 0.5), quantile(&values, 0.95), quantile(&values, 1.0)],
                ));
            }
        }
        Ok(Summary {
            runs: table.rows(),
            completed,
            unstable,
            saturated,
            failed: table.failed,
            errors: table.errors.clone(),
            percentiles,
            ranking: influence(table)?,
        })
    }
}

/// `(scale name, |correlation| with each key metric and with stability, the
/// largest z-score of those)`, most influential first. Ranked by z-score, not
/// by |ρ|: a metric that only some runs have (the settling time) has wider
/// chance correlations.
pub fn influence(table: &Table) -> Result<Vec<(String, Vec<f64>, f64)>, String> {
    let outcomes: Vec<&str> = KEY_METRICS.iter().copied().chain(["stable"]).collect();
    let outcome_columns = table.columns(&outcomes)?;
    let scales = table.scale_names();
    let scales: Vec<&str> = scales.iter().map(String::as_str).collect();
    // The outcome columns stay; the scales come in as many passes as the budget needs.
    let per_pass = table.columns_per_pass();
    let mut out: Vec<(String, Vec<f64>, f64)> = Vec::new();
    for batch in scales.chunks(per_pass) {
        for (name, x) in batch.iter().zip(table.columns(batch)?) {
            let x = x.expect("a name of the table");
            let mut values = Vec::new();
            let mut largest: f64 = 0.0;
            for (k, y) in outcome_columns.iter().enumerate() {
                let Some(y) = y else {
                    values.push(f64::NAN);
                    continue;
                };
                let rank = k < KEY_METRICS.len();
                let r = if rank { spearman(&x, y) } else { pearson(&x, y) };
                let z = z_score(r, finite_pairs(&x, y).len());
                if z.is_finite() {
                    largest = largest.max(z);
                }
                values.push(r.abs());
            }
            out.push((name.to_string(), values, largest));
        }
    }
    out.sort_by(|a, b| b.2.total_cmp(&a.2).then_with(|| a.0.cmp(&b.0)));
    Ok(out)
}

fn cell(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.4}")
    } else {
        "–".to_string()
    }
}

/// The summary as Markdown.
pub fn markdown(summary: &Summary, title: &str) -> String {
    let n = summary.runs;
    let errors = summary.failed;
    let (ok, unstable, saturated) = (summary.completed, summary.unstable, summary.saturated);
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
    for (name, [p5, p50, p95, max]) in &summary.percentiles {
        md.push_str(&format!("| {name} | {} | {} | {} | {} |\n", cell(*p5), cell(*p50), cell(*p95), cell(*max)));
    }
    let ranking = &summary.ranking;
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
        for (run, e) in summary.errors.iter().take(5) {
            md.push_str(&format!("- run {run}: {e}\n"));
        }
    }
    md
}

/// The main job's section of `REPORT.md`: what was run, the headline in one
/// paragraph (computed from the table), the summary and the figures.
pub fn report_section(summary: &Summary, seconds: f64, jobs: usize) -> String {
    let (ok, unstable, saturated) = (summary.completed, summary.unstable, summary.saturated);
    let (lo, hi) = wilson(unstable, ok);
    let (slo, shi) = wilson(saturated, ok - unstable);
    let top: Vec<String> = summary
        .ranking
        .iter()
        .filter(|(_, _, z)| *z > SIGNIFICANT_Z)
        .take(5)
        .map(|(name, values, z)| {
            let largest = values.iter().copied().filter(|v| v.is_finite()).fold(0.0, f64::max);
            format!("`{}` (|ρ| up to {largest:.2}, z = {z:.1})", name.trim_start_matches("scale_"))
        })
        .collect();
    let body = markdown(summary, "");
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
        summary.runs,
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
    fn a_table_is_read_back_column_by_column_from_text_and_file() {
        let csv = "run,status,error,scale_Xu,stable,saturated_percent\n0,ok,,1.5,1,0\n\
                   1,error,\"bad, \"\"quoted\"\"\",0.5,,\n2,ok,,2.5,0,\n";
        let path = std::env::temp_dir().join(format!("heli-summary-{}.csv", std::process::id()));
        std::fs::write(&path, csv).unwrap();
        for table in [Table::parse(csv), Table::open(&path).unwrap()] {
            assert_eq!((table.rows(), table.failed), (3, 1));
            assert_eq!(table.errors, vec![(1, "bad, \"quoted\"".to_string())]);
            assert_eq!(table.scale_names(), ["scale_Xu"]);
            let columns = table.columns(&["scale_Xu", "stable", "nothing"]).unwrap();
            assert_eq!(columns[0], Some(vec![1.5, 0.5, 2.5]));
            let stable = columns[1].as_ref().unwrap();
            assert!(stable[0] == 1.0 && stable[1].is_nan() && stable[2] == 0.0, "{stable:?}");
            assert!(columns[2].is_none());
            let summary = Summary::of(&table).unwrap();
            assert_eq!((summary.completed, summary.unstable, summary.saturated, summary.failed), (2, 1, 0, 1));
        }
        std::fs::remove_file(&path).unwrap();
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
