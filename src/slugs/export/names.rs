//! The slugs identifiers of an exported game: the inputs' own names made safe, and one name
//! per bit of the cell and the command, least significant first (`xbit0 … xbit4`, as the
//! paper's own unicycle file lists its bits).

use std::collections::HashSet;

/// A slugs-safe form of `name`: letters, digits and `_` kept, anything else (`'`, `@`, `-`,
/// spaces, the operators `! & | ^ $ ?`) replaced by `_`, and a leading `_` when the name
/// would start with a digit (so it is never the constant `0` or `1`) or be empty.
pub(super) fn sanitize(name: &str) -> String {
    let mut out: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, '_');
    }
    out
}

/// Names handed out so far; every new one is distinct from all of them.
#[derive(Default)]
pub(super) struct Taken(HashSet<String>);

impl Taken {
    /// `base` (sanitized), with `_` appended until it is new.
    pub(super) fn fresh(&mut self, base: &str) -> String {
        let mut name = sanitize(base);
        while self.0.contains(&name) {
            name.push('_');
        }
        self.0.insert(name.clone());
        name
    }
}

/// The bit names of one finite-domain variable: `{field}bit{k}` for each field of `fields`
/// (`(name, width)`, least significant field first), in order, so entry `i` is value bit `i`.
pub(super) fn bit_names(fields: &[(String, u32)], taken: &mut Taken) -> Vec<String> {
    fields
        .iter()
        .flat_map(|(field, width)| (0..*width).map(move |k| format!("{field}bit{k}")))
        .map(|base| taken.fresh(&base))
        .collect()
}

/// "5 bits, least significant first (c0 … c4)": how a field's bits are named in the file's
/// comments (`bits` is not empty).
pub(super) fn bits_read(bits: &[String]) -> String {
    format!(
        "{} bits, least significant first ({} … {})",
        bits.len(),
        bits.first().map_or("", String::as_str),
        bits.last().map_or("", String::as_str)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_become_slugs_identifiers() {
        assert_eq!(sanitize("door_open"), "door_open");
        assert_eq!(sanitize("s1-occupied'"), "s1_occupied_");
        assert_eq!(sanitize("1st"), "_1st");
        assert_eq!(sanitize(""), "_");
        let mut taken = Taken::default();
        assert_eq!(taken.fresh("a-b"), "a_b");
        assert_eq!(taken.fresh("a_b"), "a_b_");
        let bits = bit_names(&[("theta".into(), 2), ("x".into(), 1)], &mut taken);
        assert_eq!(bits, ["thetabit0", "thetabit1", "xbit0"]);
    }
}
