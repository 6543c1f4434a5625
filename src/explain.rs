//! Revisions turned into the sentences a person judges (the paper's Section 6.3 "User
//! Feedback"): distances between configurations, eq. furthestStates, and plain-English
//! phrasing of input valuations. Plain data in, strings and numbers out.

use crate::abstraction::grid::cell_centre;
use crate::spec::Workspace;

/// Euclidean distance in metres between the centres of two grid cells (docs/SEMANTICS.md
/// §9: cell centre × cell size).
pub fn distance_m(ws: &Workspace, a: u32, b: u32) -> f64 {
    let (ax, ay) = cell_centre(ws, a);
    let (bx, by) = cell_centre(ws, b);
    (ax - bx).hypot(ay - by)
}

/// Eq. furthestStates: of the `(committed cell, forced cell)` pairs, the one farthest apart,
/// with its distance `dist_i` in metres. Ties go to the first pair; `None` for no pairs.
pub fn furthest_pair(
    ws: &Workspace,
    pairs: impl IntoIterator<Item = (u32, u32)>,
) -> Option<(u32, u32, f64)> {
    let mut best: Option<(u32, u32, f64)> = None;
    for (a, b) in pairs {
        let d = distance_m(ws, a, b);
        if best.is_none_or(|(_, _, m)| d > m) {
            best = Some((a, b, d));
        }
    }
    best
}

/// A distance as printed in explanations: one decimal and the unit (`2.2 m`).
pub fn format_distance(metres: f64) -> String {
    format!("{metres:.1} m")
}

/// `a`, `a or b`, `a, b or c` (with `joiner` = "or"; "and" likewise).
pub fn list(items: &[String], joiner: &str) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} {joiner} {last}", init.join(", ")),
    }
}

fn truth(value: bool) -> &'static str {
    if value { "true" } else { "false" }
}

/// "sen to true", "a to true and b to false".
fn settings(valuation: &[(String, bool)]) -> String {
    let parts: Vec<String> = valuation
        .iter()
        .map(|(name, v)| format!("{name} to {}", truth(*v)))
        .collect();
    list(&parts, "and")
}

/// The deadlock explanation of one `(R_i, dist_i, ψ2)` triple, in the paper's words:
/// "When within 2.2 m of r2, never set sen to true." Several inputs: "never set a to true and
/// b to false at once". A distance below 5 cm (the committed configuration is the forced one)
/// reads "When in r2"; no distance reads "Near r2".
pub fn deadlock_sentence(
    place: &str,
    distance: Option<f64>,
    forbidden: &[(String, bool)],
) -> String {
    let when = match distance {
        Some(d) if d >= 0.05 => format!("When within {} of {place}", format_distance(d)),
        Some(_) => format!("When in {place}"),
        None => format!("Near {place}"),
    };
    let at_once = if forbidden.len() > 1 { " at once" } else { "" };
    format!("{when}, never set {}{at_once}.", settings(forbidden))
}

/// The continuous models' deadlock sentence, with the distance the revision formula uses
/// (centimetres): "When within 1.32 m of station_1, never set s1_occupied to true."
pub fn zone_sentence(region: &str, metres: f64, forbidden: &[(String, bool)]) -> String {
    let at_once = if forbidden.len() > 1 { " at once" } else { "" };
    format!(
        "When within {metres:.2} m of {region}, never set {}{at_once}.",
        settings(forbidden)
    )
}

/// The system-safety revision (eq. sysSafety) in words: "Do not move S into x5 while sen is
/// true." (`command` is `None` for a start cell: "Do not start in x5 …").
pub fn sys_revision_sentence(
    cell: &str,
    command: Option<&str>,
    forbidden: &[(String, bool)],
) -> String {
    let states: Vec<String> = forbidden
        .iter()
        .map(|(name, v)| format!("{name} is {v}"))
        .collect();
    let condition = if states.is_empty() {
        String::new()
    } else {
        format!(" while {}", list(&states, "and"))
    };
    match command {
        Some(c) => format!("Do not move {c} into {cell}{condition}."),
        None => format!("Do not start in {cell}{condition}."),
    }
}

/// "sen must be off", "a must be off and b on".
fn requirement_phrase(required: &[(String, bool)]) -> String {
    let on_off = |v: bool| if v { "on" } else { "off" };
    match required {
        [] => "the environment must let it move on".into(),
        [(name, v)] => format!("{name} must be {}", on_off(*v)),
        [(first, v), rest @ ..] => {
            let mut parts = vec![format!("{first} must be {}", on_off(*v))];
            parts.extend(rest.iter().map(|(n, v)| format!("{n} {}", on_off(*v))));
            list(&parts, "and")
        }
    }
}

/// The livelock explanation: "Infinitely often, when the robot waits to enter r2 from x7, sen
/// must be off." `cells` are the cut configurations, `target` the region the robot is kept
/// from (if known), `required` the input values the assumption asks for (empty when they
/// differ between the cut states: then a generic phrase).
pub fn livelock_sentence(
    cells: &[String],
    target: Option<&str>,
    required: &[(String, bool)],
) -> String {
    format!(
        "Infinitely often, when the robot {}, {}.",
        waiting(cells, target, "waits"),
        requirement_phrase(required)
    )
}

/// The explanation of a [`crate::revision::livelock::LivenessForm::Waiting`] revision: "If
/// the robot keeps waiting to enter B from x14, door_open must be on infinitely often."
pub fn waiting_sentence(
    cells: &[String],
    target: Option<&str>,
    required: &[(String, bool)],
) -> String {
    format!(
        "If the robot {}, {} infinitely often.",
        waiting(cells, target, "keeps waiting"),
        requirement_phrase(required)
    )
}

/// "waits to enter r2 from x3 or x7", "waits at x7".
fn waiting(cells: &[String], target: Option<&str>, verb: &str) -> String {
    let from = list(cells, "or");
    match target {
        Some(region) => format!("{verb} to enter {region} from {from}"),
        None => format!("{verb} at {from}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ws4() -> Workspace {
        Workspace {
            cell_size: 1.0,
            rows: 4,
            cols: 4,
            map: vec![vec!['.'; 4]; 4],
            obstacles: vec![],
            regions: vec![],
        }
    }

    fn v(pairs: &[(&str, bool)]) -> Vec<(String, bool)> {
        pairs.iter().map(|(n, b)| ((*n).to_string(), *b)).collect()
    }

    #[test]
    fn furthest_pair_of_example_5() {
        // Committed x1, x2, x5, x6 against x9: the farthest is x2, sqrt(5) m.
        let pairs = [0, 1, 4, 5].map(|c| (c, 8));
        let (a, b, d) = furthest_pair(&ws4(), pairs).unwrap();
        assert_eq!((a, b), (1, 8));
        assert!((d - 5f64.sqrt()).abs() < 1e-12);
        assert_eq!(format_distance(d), "2.2 m");
        assert!(furthest_pair(&ws4(), []).is_none());
    }

    #[test]
    fn sentences() {
        assert_eq!(
            deadlock_sentence("r2", Some(5f64.sqrt()), &v(&[("sen", true)])),
            "When within 2.2 m of r2, never set sen to true."
        );
        assert_eq!(
            deadlock_sentence("x9", Some(0.0), &v(&[("a", true), ("b", false)])),
            "When in x9, never set a to true and b to false at once."
        );
        assert_eq!(
            livelock_sentence(&["x7".into()], Some("r2"), &v(&[("sen", false)])),
            "Infinitely often, when the robot waits to enter r2 from x7, sen must be off."
        );
        assert_eq!(
            livelock_sentence(
                &["x3".into(), "x7".into(), "x10".into()],
                None,
                &v(&[("a", false), ("b", true)])
            ),
            "Infinitely often, when the robot waits at x3, x7 or x10, a must be off and b on."
        );
    }
}
