//! `documentation/index.html` of an `.fmu`: the model's hand-written
//! introduction ([`fmukit::Documentation`]) followed by the variable table,
//! generated from the same table as the XML so the two cannot disagree. Each
//! edition gets its page: the FMI 3.0 one lists the FMI 3.0 variables
//! (arrays as one row).

use std::fmt::Write as _;

use fmukit::{Causality, DescriptionInfo, Dimension, Edition, Start, ValueType, Variable};

const STYLE: &str = "body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em;line-height:1.4}\
table{border-collapse:collapse;font-size:90%}th,td{border:1px solid #ccc;padding:2px 6px;text-align:left;\
vertical-align:top}th{background:#eee}code{background:#f4f4f4}";

/// `"FMI 2.0"`, `"FMI 3.0"`.
pub fn label(edition: Edition) -> &'static str {
    match edition {
        Edition::Fmi2 => "FMI 2.0",
        Edition::Fmi3 => "FMI 3.0",
    }
}

/// The interfaces the FMU offers in `edition`, as the page's heading names them.
fn interfaces(description: &dyn DescriptionInfo, edition: Edition) -> String {
    let i = description.interfaces();
    let mut names = Vec::new();
    if i.model_exchange {
        names.push("Model Exchange");
    }
    if i.co_simulation.is_some() {
        names.push("Co-Simulation");
    }
    if i.scheduled_execution && edition == Edition::Fmi3 {
        names.push("Scheduled Execution");
    }
    match names.as_slice() {
        [] => String::new(),
        [one] => one.to_string(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}

/// The complete HTML page of the FMU `description` in `edition`.
pub fn index_html(description: &dyn DescriptionInfo, edition: Edition) -> String {
    let identifier = description.model_identifier();
    let documentation = description.documentation();
    let title = if documentation.title.is_empty() { description.model_description() } else { documentation.title };
    // The FMI 3.0 additions: what comes before the introduction, and (from its
    // first <h2> on) what comes after it.
    let (before, after) = match edition {
        Edition::Fmi2 => ("", ""),
        Edition::Fmi3 => match documentation.fmi3_introduction.find("<h2>") {
            Some(at) => documentation.fmi3_introduction.split_at(at),
            None => (documentation.fmi3_introduction, ""),
        },
    };
    let (title_suffix, identity) = match edition {
        Edition::Fmi2 => ("", format!("GUID <code>{}</code>", description.guid())),
        Edition::Fmi3 => {
            (" (FMI 3.0)", format!("Instantiation token <code>{}</code>", description.instantiation_token()))
        }
    };
    let mut html = String::new();
    // Writing into a String cannot fail.
    let _ = write!(
        html,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>{identifier} FMU{title_suffix}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n\
         <h1>{identifier}: {title} ({edition} {interfaces})</h1>\n\
         {before}{introduction}\n",
        title = escape(title),
        edition = label(edition),
        interfaces = interfaces(description, edition),
        introduction = documentation.introduction,
    );
    html.push_str(after);
    let version = description.authorship().version.map(|v| format!(", version {v}")).unwrap_or_default();
    let _ = write!(html, "<h2>Variables</h2>\n<p>{identity}{version}.</p>\n");
    let variables = description.variables();
    match edition {
        Edition::Fmi2 => {
            let mut fmi2: Vec<&Variable<()>> = variables.iter().filter(|v| v.editions.has_fmi2()).collect();
            fmi2.sort_by_key(|v| v.value_reference);
            html.push_str(&variable_table(&fmi2));
        }
        Edition::Fmi3 => html.push_str(&fmi3_variable_table(description, &variables)),
    }
    html.push_str("</body>\n</html>\n");
    html
}

/// The FMI 3.0 variables: one row per scalar or array, with the array's
/// dimensions, FMI 3.0 type names and the start values of every element.
pub fn fmi3_variable_table(description: &dyn DescriptionInfo, table: &[Variable<()>]) -> String {
    let by_vr = |vr: u32| table.iter().find(|v| v.value_reference == vr);
    let mut rows = String::from(
        "<table>\n<tr><th>Name</th><th>Dimensions</th><th>Causality</th><th>Type</th><th>Unit</th><th>Start</th>\
         <th>Description</th></tr>\n",
    );
    for v in description.fmi3_variables() {
        let elements: Vec<&Variable<()>> = v.elements.iter().filter_map(|&vr| by_vr(vr)).collect();
        let Some(head) = elements.first() else { continue };
        let dimensions: Vec<String> = v
            .dimensions
            .iter()
            .map(|d| match d {
                Dimension::Fixed(n) => n.to_string(),
                Dimension::Parameter(vr) => {
                    by_vr(*vr).map_or(vr.to_string(), |p| format!("<code>{}</code>", escape(&p.name)))
                }
            })
            .collect();
        let unit = if elements.iter().all(|e| e.unit == head.unit) { head.unit.unwrap_or("") } else { "per element" };
        let starts: Vec<String> = if v.is_run() {
            elements.iter().map(|e| start(e)).collect()
        } else if head.is_array() {
            head.array_start.iter().map(|s| start_text(*s, head.value_type)).collect()
        } else {
            vec![start(head)]
        };
        let _ = writeln!(
            rows,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&v.name),
            dimensions.join(" &times; "),
            causality(head.causality),
            fmi3_value_type(head.value_type),
            escape(unit),
            escape(starts.join(" ").trim()),
            escape(&description.fmi3_description(v)),
        );
    }
    rows.push_str("</table>\n");
    rows
}

fn fmi3_value_type(t: ValueType) -> &'static str {
    match t {
        ValueType::Enumeration(ty) => ty.name,
        other => other.fmi3_name(),
    }
}

fn variable_table(variables: &[&Variable<()>]) -> String {
    let mut rows = String::from(
        "<table>\n<tr><th>Name</th><th>Causality</th><th>Type</th><th>Unit</th><th>Start</th><th>Description</th></tr>\n",
    );
    for v in variables {
        let _ = writeln!(
            rows,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&v.name),
            causality(v.causality),
            value_type(v.value_type),
            escape(v.unit.unwrap_or("")),
            escape(&start(v)),
            escape(&v.description),
        );
    }
    rows.push_str("</table>\n");
    rows
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculated parameter",
        Causality::StructuralParameter => "structural parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn value_type(t: ValueType) -> &'static str {
    match t {
        ValueType::Enumeration(ty) => ty.name,
        other => other.fmi2_name().unwrap_or(other.fmi3_name()),
    }
}

/// Enumeration starts are shown with their item name (`2 (forward)`).
fn start(v: &Variable<()>) -> String {
    match v.start {
        None => String::new(),
        Some(s) => start_text(s, v.value_type),
    }
}

fn start_text(start: Start, value_type: ValueType) -> String {
    match (start, value_type) {
        (Start::Integer(n), ValueType::Enumeration(ty)) => match ty.item(n) {
            Some(item) => format!("{n} ({})", item.name),
            None => n.to_string(),
        },
        (Start::Integer(n), _) => n.to_string(),
        (Start::Int64(n), _) => n.to_string(),
        (Start::UInt64(n), _) => n.to_string(),
        (Start::Real(x), _) => x.to_string(),
        (Start::Float32(x), _) => x.to_string(),
        (Start::Boolean(b), _) => b.to_string(),
        (Start::String(s), _) => format!("\"{s}\""),
        (Start::Binary(bytes), _) => bytes.iter().map(|b| format!("{b:02x}")).collect(),
    }
}

fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
        }
    }
    out
}
