//! The FMI 3.0 view of a variable table.
//!
//! - A run of scalars of both editions named `base[i]` or `base[i,j]` becomes
//!   one FMI 3.0 array variable (`Q`, `K`, …). The FMI 2.0 scalars stay the
//!   source of truth: the array's value reference is its first element's, its
//!   elements are the scalars' value references in row-major order (FMI 3.0
//!   §2.2.7.1 serialises arrays row-major), and the runtime serves it element
//!   by element through the same bindings as FMI 2.0.
//! - A variable of FMI 3.0 only is itself: a scalar, or an array with its own
//!   [`Dimension`]s (fixed, or set by a structural parameter), served as one
//!   variable whose elements the model indexes.
//! - Every other variable stays a scalar.

use crate::variables::{Causality, Dimension, Editions, Initial, ValueType, Variability, Variable, Variables};

/// One variable of the FMI 3.0 description.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Fmi3Variable {
    /// `"Q"` for a run (its base name), the table's name otherwise.
    pub name: String,
    /// FMI 3.0 `valueReference`: the table's value reference (a run: its first element's).
    pub value_reference: u32,
    /// The table's value references this variable is made of: a run's
    /// elements row-major, `[value_reference]` otherwise.
    pub elements: Vec<u32>,
    /// The extents: a run's (fixed), an FMI 3.0 array's own, none for a scalar.
    pub dimensions: Vec<Dimension>,
    pub shape: Shape,
}

/// What an FMI 3.0 variable is made of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// One scalar of the table.
    Scalar,
    /// A run of the table's scalars, served element by element.
    Run,
    /// One array variable of the table (FMI 3.0 only), whose elements the model indexes.
    Array,
}

impl Fmi3Variable {
    /// Whether this is an array (has `<Dimension>` children).
    pub fn is_array(&self) -> bool {
        self.shape != Shape::Scalar
    }

    /// Whether this is a run of the table's scalars (served element by element).
    pub fn is_run(&self) -> bool {
        self.shape == Shape::Run
    }
}

/// The FMI 3.0 variables of `table`, in ascending value reference.
///
/// A run of consecutive scalars of both editions becomes one array when their
/// names share a base and the number of indices, their indices enumerate a
/// complete rectangle from 1 in row-major order, and they agree in everything
/// an FMI 3.0 array declares once: causality, variability, initial and value
/// type (see [`same_declaration`]). Anything else is a scalar, and so is every
/// element of a run that the next element of the same base ends by being
/// declared otherwise.
pub fn fmi3_variables<B: Copy + PartialEq>(table: &Variables<B>) -> Vec<Fmi3Variable> {
    let variables: Vec<&Variable<B>> = table.all().iter().filter(|v| v.editions.has_fmi3()).collect();
    let groupable = |v: &Variable<B>| v.editions == Editions::Both && !v.is_array();
    let mut result = Vec::new();
    let mut first = 0;
    while first < variables.len() {
        let head = variables[first];
        let parsed = if groupable(head) { parse_element_name(&head.name) } else { None };
        let is_element = parsed.is_some();
        let (run_end, cut_short) = match parsed {
            Some((base, indices)) => {
                let same_base = |v: &Variable<B>| {
                    groupable(v)
                        && parse_element_name(&v.name).is_some_and(|(b, i)| b == base && i.len() == indices.len())
                };
                let mut end = first + 1;
                while end < variables.len() && same_base(variables[end]) && same_declaration(head, variables[end]) {
                    end += 1;
                }
                // An element of the same base declared otherwise ends the run: then
                // none of them is an array (not `X` of one element beside `X[2]`).
                (end, end < variables.len() && same_base(variables[end]))
            }
            None => (first + 1, false),
        };
        let run = &variables[first..run_end];
        match array_of(run).filter(|_| !cut_short && is_element) {
            Some(array) => result.push(array),
            None => result.extend(run.iter().map(|v| own(v))),
        }
        first = run_end;
    }
    result.sort_by_key(|v| v.value_reference);
    result
}

/// Whether two elements can share one FMI 3.0 declaration. Units, bounds and
/// nominals may differ (one unit per element): the array then declares those
/// only where all elements agree.
fn same_declaration<B>(a: &Variable<B>, b: &Variable<B>) -> bool {
    let kind = |v: &Variable<B>| -> (Causality, Variability, Option<Initial>, ValueType) {
        (v.causality, v.variability, v.initial, v.value_type)
    };
    kind(a) == kind(b) && a.derivative_of.is_none() && b.derivative_of.is_none() && a.clocks == b.clocks
}

/// A variable as the table declares it: a scalar, or an FMI 3.0 array of its own.
fn own<B>(v: &Variable<B>) -> Fmi3Variable {
    Fmi3Variable {
        name: v.name.clone(),
        value_reference: v.value_reference,
        elements: vec![v.value_reference],
        dimensions: v.dimensions.clone(),
        shape: if v.is_array() { Shape::Array } else { Shape::Scalar },
    }
}

/// The array the whole `run` forms, if its indices are exactly the row-major
/// enumeration of `[1..=n1] × [1..=n2] …`.
fn array_of<B>(run: &[&Variable<B>]) -> Option<Fmi3Variable> {
    let parsed: Vec<(&str, Vec<usize>)> = run.iter().map(|v| parse_element_name(&v.name)).collect::<Option<_>>()?;
    let (base, first_indices) = parsed.first()?;
    let rank = first_indices.len();
    let dimensions: Vec<usize> =
        (0..rank).map(|axis| parsed.iter().map(|(_, indices)| indices[axis]).max().unwrap_or(0)).collect();
    if dimensions.iter().product::<usize>() != run.len() {
        return None;
    }
    let row_major =
        parsed.iter().enumerate().all(|(position, (_, indices))| *indices == indices_at(position, &dimensions));
    row_major.then(|| Fmi3Variable {
        name: base.to_string(),
        value_reference: run[0].value_reference,
        elements: run.iter().map(|v| v.value_reference).collect(),
        dimensions: dimensions.into_iter().map(Dimension::Fixed).collect(),
        shape: Shape::Run,
    })
}

/// The 1-based indices of the element at row-major `position` of an array of `dimensions`.
pub fn indices_at(position: usize, dimensions: &[usize]) -> Vec<usize> {
    let mut rest = position;
    let mut indices = vec![0; dimensions.len()];
    for (axis, &extent) in dimensions.iter().enumerate().rev() {
        indices[axis] = rest % extent.max(1) + 1;
        rest /= extent.max(1);
    }
    indices
}

/// `"K[4,13]"` → `("K", [4, 13])`; `None` for a name that is not an array element.
/// Indices are 1-based unsigned integers, as FMI's structured naming writes them.
pub fn parse_element_name(name: &str) -> Option<(&str, Vec<usize>)> {
    let inner = name.strip_suffix(']')?;
    let open = inner.find('[')?;
    let (base, indices) = (&inner[..open], &inner[open + 1..]);
    if base.is_empty() || base.contains(['(', ')', '[', ']']) {
        return None;
    }
    let indices: Vec<usize> = indices
        .split(',')
        .map(|index| index.trim().parse::<usize>().ok().filter(|&i| i >= 1))
        .collect::<Option<_>>()?;
    Some((base, indices))
}

/// The `description` of an FMI 3.0 variable. A scalar or an FMI 3.0 array
/// keeps its own. A run describes the whole array: its hand-written text
/// ([`ModelInfo::array_descriptions`](crate::ModelInfo::array_descriptions)) if it has one; else, when
/// the element descriptions differ in one short phrase only (`"… on u …"`,
/// `"… on v …"`), that sentence with the phrases listed (`"… on u, v, … …"`);
/// else the first element's description, marked as such.
pub fn array_description<B: Copy + PartialEq>(table: &Variables<B>, variable: &Fmi3Variable) -> String {
    let element = |vr: u32| table.by_value_reference(vr).map_or("", |v| v.description.as_str());
    if !variable.is_run() {
        return element(variable.value_reference).to_string();
    }
    if let Some((_, text)) = table.info.array_descriptions.iter().find(|(name, _)| *name == variable.name) {
        return text.to_string();
    }
    let descriptions: Vec<&str> = variable.elements.iter().map(|&vr| element(vr)).collect();
    merged_description(&descriptions).unwrap_or_else(|| {
        format!("{}[1]: {} (the other elements likewise)", variable.name, descriptions.first().copied().unwrap_or(""))
    })
}

/// `["Drift of u (ft/s)", "Drift of v (ft/s)"]` → `"Drift of u, v (ft/s)"`:
/// the words all descriptions begin and end with, around the words between,
/// listed. `None` unless what differs is a short phrase (at most
/// [`MAX_LISTED_WORDS`] words) in each description.
pub fn merged_description(descriptions: &[&str]) -> Option<String> {
    let words: Vec<Vec<&str>> = descriptions.iter().map(|d| d.split(' ').collect()).collect();
    let first = words.first()?;
    let shortest = words.iter().map(Vec::len).min()?;
    let prefix = (0..shortest).take_while(|&i| words.iter().all(|w| w[i] == first[i])).count();
    let suffix = (0..shortest - prefix)
        .take_while(|&i| words.iter().all(|w| w[w.len() - 1 - i] == first[first.len() - 1 - i]))
        .count();
    let middles: Vec<String> = words.iter().map(|w| w[prefix..w.len() - suffix].join(" ")).collect();
    if middles.iter().any(|m| m.is_empty() || m.split(' ').count() > MAX_LISTED_WORDS) {
        return (middles.iter().all(String::is_empty)).then(|| first.join(" "));
    }
    let mut merged: Vec<String> = first[..prefix].iter().map(|w| w.to_string()).collect();
    merged.push(middles.join(", "));
    merged.extend(first[first.len() - suffix..].iter().map(|w| w.to_string()));
    Some(merged.join(" "))
}

/// The longest phrase per element that [`merged_description`] lists.
const MAX_LISTED_WORDS: usize = 3;
