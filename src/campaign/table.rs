//! The campaign's table: one CSV row per run, sorted by run index. Every
//! number is written in Rust's shortest round-trip form, so that the same
//! spec and seed give the same bytes wherever the rows were computed; a
//! missing value (a diverged run's RMS, an unsettled run's settling time, a
//! failed run's metrics) is an empty field.

use super::metrics::{self, Metrics};
use super::runner::Sample;
use super::spec::Spec;
use heli_fmu::model::table3::NAMES;

/// The header line (no newline).
pub fn header(spec: &Spec) -> String {
    let mut names = vec!["run".to_string(), "status".to_string(), "error".to_string()];
    names.extend(spec.scales.iter().map(|(k, _)| format!("scale_{}", NAMES[*k])));
    names.push("noise_seed".into());
    names.push("turbulence_seed".into());
    names.extend(metrics::columns());
    names.join(",")
}

fn number(x: f64) -> String {
    if x.is_finite() {
        format!("{x}")
    } else {
        String::new()
    }
}

fn optional(x: Option<f64>) -> String {
    x.map_or_else(String::new, number)
}

/// A CSV field: quoted, with inner quotes doubled and line breaks flattened.
fn quoted(text: &str) -> String {
    format!("\"{}\"", text.replace('"', "\"\"").replace(['\n', '\r'], " "))
}

/// The row of one run (no newline): its sample, and its metrics or its error.
pub fn row(sample: &Sample, result: &Result<Metrics, String>) -> String {
    let mut fields = vec![sample.index.to_string()];
    match result {
        Ok(_) => fields.extend(["ok".to_string(), String::new()]),
        Err(e) => fields.extend(["error".to_string(), quoted(e)]),
    }
    fields.extend(sample.scales.iter().map(|&s| number(s)));
    fields.push(sample.noise_seed.to_string());
    fields.push(sample.turbulence_seed.to_string());
    match result {
        Ok(m) => {
            fields.push(if m.stable { "1" } else { "0" }.to_string());
            fields.push(optional(m.diverged_at));
            fields.extend(m.rms_error.iter().map(|&x| number(x)));
            fields.extend(m.max_abs_delta.iter().map(|&x| number(x)));
            fields.push(number(m.saturated_percent));
            fields.push(optional(m.settling_time));
        }
        Err(_) => fields.extend(std::iter::repeat_n(String::new(), metrics::columns().len())),
    }
    fields.join(",")
}

/// The run index a row starts with.
pub fn index_of_row(row: &str) -> Result<u64, String> {
    let first = row.split(',').next().unwrap_or("");
    first.parse().map_err(|_| format!("a chunk returned a row without a run index: {row:?}"))
}

/// Splits a CSV line into fields, honouring quotes (for reading the table back).
pub fn fields(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut field = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut field)),
            _ => field.push(c),
        }
    }
    out.push(field);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_error_row_keeps_its_message_and_its_columns() {
        let sample = Sample { index: 7, scales: vec![1.25], noise_seed: 3, turbulence_seed: 4 };
        let line = row(&sample, &Err("fmi2DoStep \"failed\",\nbadly".into()));
        let f = fields(&line);
        assert_eq!(f[0], "7");
        assert_eq!(f[1], "error");
        assert_eq!(f[2], "fmi2DoStep \"failed\", badly");
        assert_eq!(f[3], "1.25");
        assert_eq!(f.len(), 3 + 1 + 2 + metrics::columns().len());
        assert_eq!(index_of_row(&line), Ok(7));
    }
}
