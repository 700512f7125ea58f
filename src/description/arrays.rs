//! The FMI 3.0 view of a variable table: runs of FMI 2.0 scalars named
//! `base[i]` or `base[i,j]` become one FMI 3.0 array variable (`Q`, `K`, …),
//! every other variable stays a scalar.
//!
//! The FMI 2.0 table stays the single source of truth: an array's value
//! reference is the FMI 2.0 value reference of its first element, and its
//! elements are the FMI 2.0 value references in row-major order (FMI 3.0
//! §2.2.7.1 serialises arrays row-major), so the runtime serves an array
//! element by element through the same bindings as FMI 2.0. Because the FMI 2.0
//! value references are dense and the elements of a run consecutive, the FMI
//! 3.0 value references are unique and ascending.
//!
//! Compiled by the library and by `build.rs`: std only.

use crate::description::variables::{Causality, Initial, ValueType, Variability, Variable, Variables};

/// One variable of the FMI 3.0 description: a scalar, or an array of FMI 2.0 scalars.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Fmi3Variable {
    /// `"Q"` for an array (its base name), the FMI 2.0 name for a scalar (`"u"`).
    pub name: String,
    /// FMI 3.0 `valueReference`: the FMI 2.0 value reference of the first element.
    pub value_reference: u32,
    /// The FMI 2.0 value references of the elements, row-major; `[value_reference]` for a scalar.
    pub elements: Vec<u32>,
    /// The extents of an array (`[13]`, `[4, 17]`); empty for a scalar.
    pub dimensions: Vec<usize>,
}

impl Fmi3Variable {
    /// Whether this is an array (has `<Dimension>` children).
    pub fn is_array(&self) -> bool {
        !self.dimensions.is_empty()
    }
}

/// The FMI 3.0 variables of `table`, in value-reference order.
///
/// A run of consecutive variables becomes one array when their names share a
/// base and the number of indices, their indices enumerate a complete
/// rectangle from 1 in row-major order, and they agree in everything an FMI 3.0
/// array declares once: causality, variability, initial and value type (see
/// [`same_declaration`]). Anything else is a scalar, and so is every element of a
/// run that the next element of the same base ends by being declared otherwise.
pub fn fmi3_variables<B: Copy + PartialEq>(table: &Variables<B>) -> Vec<Fmi3Variable> {
    let variables = table.all();
    let mut result = Vec::new();
    let mut first = 0;
    while first < variables.len() {
        let head = &variables[first];
        let (run_end, cut_short) = match parse_element_name(&head.name) {
            Some((base, indices)) => {
                let same_base = |v: &Variable<B>| {
                    parse_element_name(&v.name).is_some_and(|(b, i)| b == base && i.len() == indices.len())
                };
                let mut end = first + 1;
                while end < variables.len() && same_base(&variables[end]) && same_declaration(head, &variables[end]) {
                    end += 1;
                }
                // An element of the same base declared otherwise ends the run: then
                // none of them is an array (not `X` of one element beside `X[2]`).
                (end, end < variables.len() && same_base(&variables[end]))
            }
            None => (first + 1, false),
        };
        let run = &variables[first..run_end];
        match array_of(run).filter(|_| !cut_short) {
            Some(array) => result.push(array),
            None => result.extend(run.iter().map(scalar)),
        }
        first = run_end;
    }
    result
}

/// Whether two elements can share one FMI 3.0 declaration. Units, bounds and
/// nominals may differ (the LQR weights and gains have one unit per state):
/// the array then declares those only where all elements agree.
fn same_declaration<B>(a: &Variable<B>, b: &Variable<B>) -> bool {
    let kind = |v: &Variable<B>| -> (Causality, Variability, Option<Initial>, ValueType) {
        (v.causality, v.variability, v.initial, v.value_type)
    };
    kind(a) == kind(b) && a.derivative_of.is_none() && b.derivative_of.is_none()
}

fn scalar<B>(v: &Variable<B>) -> Fmi3Variable {
    Fmi3Variable {
        name: v.name.clone(),
        value_reference: v.value_reference,
        elements: vec![v.value_reference],
        dimensions: Vec::new(),
    }
}

/// The array the whole `run` forms, if its indices are exactly the row-major
/// enumeration of `[1..=n1] × [1..=n2] …`.
fn array_of<B>(run: &[Variable<B>]) -> Option<Fmi3Variable> {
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
        dimensions,
    })
}

/// The 1-based indices of the element at row-major `position` of an array of `dimensions`.
pub fn indices_at(position: usize, dimensions: &[usize]) -> Vec<usize> {
    let mut rest = position;
    let mut indices = vec![0; dimensions.len()];
    for (axis, &extent) in dimensions.iter().enumerate().rev() {
        indices[axis] = rest % extent + 1;
        rest /= extent;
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

/// The `description` of an FMI 3.0 variable. A scalar keeps its FMI 2.0
/// description. An array describes the whole array: its hand-written text
/// ([`ModelInfo::array_descriptions`](super::variables::ModelInfo::array_descriptions)) if it has one; else, when the element descriptions differ in one short phrase
/// only (`"… on u …"`, `"… on v …"`), that sentence with the phrases listed
/// (`"… on u, v, … …"`); else the first element's description, marked as such.
pub fn array_description<B: Copy + PartialEq>(table: &Variables<B>, variable: &Fmi3Variable) -> String {
    let element = |vr: u32| table.by_value_reference(vr).map_or("", |v| v.description.as_str());
    if !variable.is_array() {
        return element(variable.value_reference).to_string();
    }
    if let Some((_, text)) = table.info.array_descriptions.iter().find(|(name, _)| *name == variable.name) {
        return text.to_string();
    }
    let descriptions: Vec<&str> = variable.elements.iter().map(|&vr| element(vr)).collect();
    merged_description(&descriptions).unwrap_or_else(|| {
        // Not reached by this crate's tables (a test checks): a new array needs a written description.
        format!("{}[1]: {} (the other elements likewise)", variable.name, descriptions.first().copied().unwrap_or(""))
    })
}

/// `["Drift of u (ft/s)", "Drift of v (ft/s)"]` → `"Drift of u, v (ft/s)"`:
/// the words all descriptions begin and end with, around the words between,
/// listed. `None` unless what differs is a short phrase (at most
/// [`MAX_LISTED_WORDS`] words) in each description.
fn merged_description(descriptions: &[&str]) -> Option<String> {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::{controller, helicopter, plant, turbulence, Binding};

    fn helicopter_fmi3() -> Vec<Fmi3Variable> {
        fmi3_variables(&helicopter().variables)
    }

    fn find<'a>(variables: &'a [Fmi3Variable], name: &str) -> &'a Fmi3Variable {
        variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no FMI 3.0 variable {name}"))
    }

    fn vr(name: &str) -> u32 {
        helicopter().variables.by_name(name).unwrap_or_else(|| panic!("no {name}")).value_reference
    }

    #[test]
    fn q_is_an_array_of_13_with_the_vrs_of_its_elements() {
        let variables = helicopter_fmi3();
        let q = find(&variables, "Q");
        assert_eq!(q.dimensions, [13]);
        let expected: Vec<u32> = (1..=13).map(|i| vr(&format!("Q[{i}]"))).collect();
        assert_eq!(q.elements, expected);
        assert_eq!(q.value_reference, vr("Q[1]"));
    }

    #[test]
    fn k_is_a_4_by_13_matrix_in_row_major_order() {
        let variables = helicopter_fmi3();
        let k = find(&variables, "K");
        assert_eq!(k.dimensions, [4, 13]);
        let expected: Vec<u32> = (1..=4)
            .flat_map(|row| (1..=13).map(move |col| (row, col)))
            .map(|(r, c)| vr(&format!("K[{r},{c}]")))
            .collect();
        assert_eq!(k.elements, expected);
        assert_eq!(find(&variables, "Kd").dimensions, [4, 17]);
    }

    #[test]
    fn the_issue_s_arrays_exist() {
        let variables = helicopter_fmi3();
        for (name, dimensions) in [
            ("R", vec![4]),
            ("x_max", vec![13]),
            ("delta_max", vec![4]),
            ("noise_std", vec![13]),
            ("eig_re", vec![13]),
            ("eig_im", vec![13]),
        ] {
            assert_eq!(find(&variables, name).dimensions, dimensions, "{name}");
        }
    }

    #[test]
    fn time_and_other_scalars_keep_their_vr() {
        let variables = helicopter_fmi3();
        assert_eq!(
            variables[0],
            Fmi3Variable { name: "time".into(), value_reference: 0, elements: vec![0], dimensions: vec![] }
        );
        for v in variables.iter().filter(|v| !v.is_array()) {
            assert_eq!(v.elements, [v.value_reference], "{}", v.name);
            assert_eq!(helicopter().variables.by_value_reference(v.value_reference).unwrap().name, v.name);
        }
        let der_u = find(&variables, "der(u)");
        assert!(!der_u.is_array());
        assert_eq!(
            helicopter().variables.by_value_reference(der_u.value_reference).unwrap().binding,
            Binding::Derivative(0)
        );
    }

    #[test]
    fn every_fmi2_variable_is_exactly_one_element_and_vrs_ascend() {
        for description in [helicopter(), plant(), controller(), turbulence()] {
            let variables = fmi3_variables(&description.variables);
            let elements: Vec<u32> = variables.iter().flat_map(|v| v.elements.iter().copied()).collect();
            let all: Vec<u32> = (0..description.variables.len() as u32).collect();
            assert_eq!(elements, all, "{}", description.model_identifier());
            assert!(variables.windows(2).all(|w| w[0].value_reference < w[1].value_reference));
            for v in &variables {
                assert_eq!(v.elements.len(), v.dimensions.iter().product::<usize>(), "{}", v.name);
                assert_eq!(v.value_reference, v.elements[0]);
            }
        }
    }

    /// An array whose elements differ in unit declares none, so its
    /// description must say the units: it has to be a written one.
    #[test]
    fn arrays_of_mixed_units_have_a_written_description() {
        for description in [helicopter(), plant(), controller(), turbulence()] {
            let table = &description.variables;
            for v in fmi3_variables(table).iter().filter(|v| v.is_array()) {
                let unit = |vr: u32| table.by_value_reference(vr).unwrap().unit;
                if v.elements.iter().any(|&vr| unit(vr) != unit(v.value_reference)) {
                    assert!(table.info.array_descriptions.iter().any(|(name, _)| *name == v.name), "{}", v.name);
                }
            }
        }
    }

    #[test]
    fn every_array_reads_as_one_description() {
        for description in [helicopter(), plant(), controller(), turbulence()] {
            for v in fmi3_variables(&description.variables).iter().filter(|v| v.is_array()) {
                let text = array_description(&description.variables, v);
                assert!(!text.is_empty() && !text.contains("likewise"), "{}: {text}", v.name);
            }
        }
        let variables = helicopter_fmi3();
        assert_eq!(
            array_description(&helicopter().variables, find(&variables, "eig_re")),
            "Real part of eigenvalue 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13 of the open-loop A of the chosen \
             flight condition and variant"
        );
    }

    /// A table of another product (bindings `()`): consecutive elements that
    /// differ in what an FMI 3.0 array declares once stay scalars, and state
    /// derivatives never form arrays (each names its own state).
    #[test]
    fn elements_that_differ_in_declaration_stay_scalars() {
        use crate::description::variables::{DefaultExperiment, ModelInfo, Start, Structure, Table};
        fn build(table: &mut Table<()>) {
            table.time(());
            table.parameter("X[1]", ValueType::Real, Start::Real(1.0), ());
            table.output("X[2]", ());
            table.parameter("Y[1]", ValueType::Real, Start::Real(1.0), ());
            table.parameter("Y[2]", ValueType::Real, Start::Real(2.0), ());
            table.derivative(3, "Z[1]", ());
            table.derivative(4, "Z[2]", ());
        }
        static GENERIC: ModelInfo<()> = ModelInfo {
            model_identifier: "Generic",
            description: "A table with no helicopter in it",
            fmi2: true,
            co_simulation: true,
            model_exchange: false,
            sample_clock: None,
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 0.1 },
            units: &[],
            array_descriptions: &[],
            build,
            structure: |_, _| Structure::default(),
        };
        let shapes: Vec<(String, Vec<usize>)> =
            fmi3_variables(&Variables::new(&GENERIC)).into_iter().map(|v| (v.name, v.dimensions)).collect();
        let expected =
            [("time", vec![]), ("X[1]", vec![]), ("X[2]", vec![]), ("Y", vec![2]), ("Z[1]", vec![]), ("Z[2]", vec![])];
        assert_eq!(shapes, expected.map(|(name, dimensions)| (name.to_string(), dimensions)));
    }

    #[test]
    fn names_parse_as_structured_array_elements() {
        assert_eq!(parse_element_name("K[4,13]"), Some(("K", vec![4, 13])));
        assert_eq!(parse_element_name("Q[1]"), Some(("Q", vec![1])));
        for scalar in ["u", "der(u)", "Q[0]", "Q[]", "[1]", "Q[1", "Q[a]"] {
            assert_eq!(parse_element_name(scalar), None, "{scalar}");
        }
        assert_eq!(indices_at(0, &[4, 17]), [1, 1]);
        assert_eq!(indices_at(17, &[4, 17]), [2, 1]);
        assert_eq!(indices_at(67, &[4, 17]), [4, 17]);
    }

    #[test]
    fn element_descriptions_merge_around_the_phrase_that_differs() {
        assert_eq!(
            merged_description(&["Drift of u (ft/s)", "Drift of v (ft/s)"]).as_deref(),
            Some("Drift of u, v (ft/s)")
        );
        assert_eq!(
            merged_description(&["Gust of the u (longitudinal) axis", "Gust of the v (lateral) axis"]).as_deref(),
            Some("Gust of the u (longitudinal), v (lateral) axis")
        );
        assert_eq!(merged_description(&["Same", "Same"]).as_deref(), Some("Same"));
        assert_eq!(merged_description(&["A x", "A x y z w v"]), None, "a long or empty phrase does not list");
    }
}
